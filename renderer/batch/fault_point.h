#pragma once
// Deterministic faults for the tests of interrupted and concurrent renders: the environment
// variable REEL_FAULT = "ACTION:POINT:FRAME" makes `reel render` kill or stop itself at a
// named point of one frame's output sequence. A test can thus die exactly between two of the
// files a frame consists of, or hold a frame's claim for as long as it wants, which timing
// alone can never do reliably. Unset, nothing happens.
//   ACTION  kill  raise SIGKILL: the process dies as in a power cut, with no cleanup at all
//           stop  raise SIGSTOP: the process stays alive, holding its locks, until SIGCONT
//   POINT   claimed        the frame's claim is taken, nothing rendered yet
//           exr-temporary  the EXR is complete under its temporary name, not yet renamed
//           exr            the EXR is in place, the preview not yet made
//           preview        the preview is in place, the stats.csv row not yet written
//           row            the row is in stats.csv, the claim not yet released

#include <optional>
#include <string>

namespace reel {

struct FaultPoint {
    enum class Action { kill, stop };
    Action action = Action::kill;
    std::string point;
    int frame = 0;

    // Raises the fault when `point` and `frame` are this one's.
    void reach(const char* at, int at_frame) const;
};

// REEL_FAULT parsed; nothing when unset. Throws Error naming the variable for a malformed
// value or an unknown point, so that a mistyped test cannot pass by never faulting.
std::optional<FaultPoint> fault_point_from_environment();

// Reaches `point` of `frame` when `fault` is set.
inline void reach_fault_point(const std::optional<FaultPoint>& fault, const char* point,
                              int frame) {
    if (fault) fault->reach(point, frame);
}

}  // namespace reel
