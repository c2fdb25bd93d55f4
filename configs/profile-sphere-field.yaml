# A profiling job: the per-frame BVH build at scale. builtin:sphere-field:n=1000000 is a static
# field of spheres of about one million triangles (sequences/builtin_meshes.h); a static scene
# has one frame, so `frames` repeats it, and every frame rebuilds the BVH from scratch as always,
# which gives eight build timings of one input. The image is small so that the trace does not
# hide the build: compare build_ms and the per-stage columns (build_large_ms, build_medium_ms,
# build_small_ms) in out/profile-sphere-field/stats.csv, and the summary's build mean/median/max.
#
# Takes about 20 s on PoCL here (2 shared cores), nearly all of it in the 8 builds.
# Scale it with --set scene=builtin:sphere-field:n=4000000, or compare settings, e.g.
#   reel render configs/profile-sphere-field.yaml --overwrite --set bvh.bins=32
#   reel render configs/profile-sphere-field.yaml --overwrite --set bvh.builder=binned-cpu
# For build-only timing without tracing, see `reel bvh` and `reel bench`.

scene: builtin:sphere-field:n=1000000
frames: {start: 0, end: 7}     # eight rebuilds of the same triangles
image: {width: 160, height: 90, spp: 1}
render: {max_depth: 1}         # primary rays and shadows; no mirror chains to time
bvh: {builder: gpu, bins: 16, leaf_size: 4, k_traversal: 1.0, k_intersect: 1.0}
device: {type: any}
output: {dir: ../out/profile-sphere-field, half: true, preview: false}
