/* A deliberate data race (tests/opencl_impls): every work-item of the group writes its slot of
 * a local array and, with no barrier between, reads its neighbour's, so the read may come
 * before or after the neighbour's write. Oclgrind's race check must report it; the test that
 * runs this fails if it does not, which shows that a clean log of the real kernels means
 * something. (A neighbour's slot, not one shared int: the compiler forwards a work-item's own
 * store to its load and then drops a store that nothing reads.) */
__kernel void race_probe(__global int* out) {
    __local int slots[64];
    const int lid = (int)get_local_id(0);
    slots[lid] = lid;
    out[get_global_id(0)] = slots[(lid + 1) % 64];
}
