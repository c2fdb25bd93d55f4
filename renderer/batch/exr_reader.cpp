#include "renderer/batch/exr_reader.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>

#include "kernels/host/error.h"

namespace reel {

Image read_exr_image(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(FileLoc{path}, "cannot read: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < 3)
        throw Error(FileLoc{path}, "has " + std::to_string(spec.nchannels) +
                                       " channels; a preview needs R, G and B");
    Image image{spec.width, spec.height,
                std::vector<float>(static_cast<std::size_t>(spec.width) * spec.height * 4, 1.0f)};
    // Straight into the RGBA layout: 3 or 4 channels of each pixel, 4 floats apart.
    const int channels = std::min(spec.nchannels, 4);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, image.rgba.data(),
                        4 * sizeof(float)))
        throw Error(FileLoc{path}, "cannot read: " + in->geterror());
    return image;
}

std::map<std::string, std::string> read_exr_text_attributes(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(FileLoc{path}, "cannot read: " + OIIO::geterror());
    std::map<std::string, std::string> text;
    for (const OIIO::ParamValue& p : in->spec().extra_attribs)
        if (p.type() == OIIO::TypeDesc::STRING) text[p.name().string()] = p.get_string();
    return text;
}

}  // namespace reel
