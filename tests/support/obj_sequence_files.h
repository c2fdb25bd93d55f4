#pragma once
// A generated per-frame OBJ sequence for the tests (../shared/data has none): a 2 x 2-quad
// grid that slides along +x by 0.25 per frame while its centre vertex rises by 0.125 per
// frame, with vertex normals and two .mtl materials (plastic and glass).

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace reel::test {

inline const char* obj_sequence_mtl() {
    return "newmtl plastic\n"
           "Kd 0.8 0.2 0.1\nKs 0.5 0.5 0.5\nNs 64\n"
           "newmtl glass\n"
           "Kd 1 1 1\nNi 1.5\nillum 7\n";
}

// The OBJ text of frame `f`: 9 vertices, 8 triangles (4 plastic, then 4 glass), 9 normals.
inline std::string obj_sequence_frame(int f) {
    std::string s = "# frame " + std::to_string(f) + "\nmtllib seq.mtl\n";
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            const double x = i + 0.25 * f, y = (i == 1 && j == 1) ? 0.125 * f : 0.0;
            s +=
                "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(j) + "\n";
            s += "vn 0 1 0\n";
        }
    auto v = [](int i, int j) { return std::to_string(j * 3 + i + 1); };
    auto corner = [&](int i, int j) { return " " + v(i, j) + "//" + v(i, j); };
    for (int j = 0; j < 2; ++j) {
        s += std::string("usemtl ") + (j == 0 ? "plastic" : "glass") + "\n";
        for (int i = 0; i < 2; ++i) {
            s += "f" + corner(i, j) + corner(i, j + 1) + corner(i + 1, j + 1) + "\n";
            s += "f" + corner(i, j) + corner(i + 1, j + 1) + corner(i + 1, j) + "\n";
        }
    }
    return s;
}

// Writes seq.mtl and, for each index in `frames`, the file `name(index)` into `folder`.
template <typename Name>
void write_obj_sequence(const std::filesystem::path& folder, const std::vector<int>& frames,
                        Name name) {
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "seq.mtl", std::ios::binary) << obj_sequence_mtl();
    for (const int f : frames)
        std::ofstream(folder / name(f), std::ios::binary) << obj_sequence_frame(f);
}

// "frame_0007.obj"
inline std::string padded_frame_name(int f) {
    std::string digits = std::to_string(f);
    if (digits.size() < 4) digits.insert(0, 4 - digits.size(), '0');
    return "frame_" + digits + ".obj";
}

}  // namespace reel::test
