#include "renderer/batch/fault_point.h"

#include <signal.h>

#include <array>
#include <cstdlib>
#include <string_view>

#include "kernels/host/error.h"

namespace reel {
namespace {

constexpr std::array<std::string_view, 5> kPoints = {"claimed", "exr-temporary", "exr", "preview",
                                                     "row"};

}  // namespace

void FaultPoint::reach(const char* at, int at_frame) const {
    if (at_frame != frame || point != at) return;
    ::raise(action == Action::kill ? SIGKILL : SIGSTOP);
}

std::optional<FaultPoint> fault_point_from_environment() {
    const char* value = std::getenv("REEL_FAULT");
    if (value == nullptr || *value == '\0') return std::nullopt;
    const std::string text = value;
    const auto bad = [&](const std::string& why) {
        return Error("REEL_FAULT=" + text + ": " + why +
                     " (expected ACTION:POINT:FRAME, e.g. kill:exr:21; see fault_point.h)");
    };
    const std::size_t a = text.find(':');
    const std::size_t b = a == std::string::npos ? a : text.find(':', a + 1);
    if (b == std::string::npos) throw bad("not three fields");
    FaultPoint fault;
    const std::string action = text.substr(0, a);
    if (action == "kill")
        fault.action = FaultPoint::Action::kill;
    else if (action == "stop")
        fault.action = FaultPoint::Action::stop;
    else
        throw bad("unknown action '" + action + "'");
    fault.point = text.substr(a + 1, b - a - 1);
    bool known = false;
    for (const std::string_view p : kPoints) known = known || p == fault.point;
    if (!known) throw bad("unknown point '" + fault.point + "'");
    const std::string frame = text.substr(b + 1);
    char* end = nullptr;
    const long f = std::strtol(frame.c_str(), &end, 10);
    if (frame.empty() || *end != '\0' || f < 0 || f > 1'000'000'000) throw bad("bad frame");
    fault.frame = static_cast<int>(f);
    return fault;
}

}  // namespace reel
