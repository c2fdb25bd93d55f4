#pragma once
// glibc's malloc returns large freed blocks to the kernel: a block above the mmap threshold
// is unmapped on free, and the heap's top is trimmed past the trim threshold, both thresholds
// moving with what the program frees. A frame of a million triangles allocates its scene's
// arrays (tens of MB each) and frees them when the next frame replaces them, so each frame
// mapped them afresh and faulted every page in again, zeroed by the kernel: at 1M triangles
// longer than the frame's build (kernels/NOTES.md). Keeping freed memory in the process lets
// the next frame reuse it.

namespace reel {

// Raises both thresholds out of a frame's reach, once, before the first frame: the `reel` CLI
// calls it first thing. Does nothing where the user set malloc tunables of their own
// (GLIBC_TUNABLES with a glibc.malloc. entry), or off glibc. Returns whether it changed them.
bool keep_freed_memory_for_reuse();

}  // namespace reel
