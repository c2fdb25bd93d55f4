# One small posed frame of CesiumMan for Oclgrind (tests/opencl_impls): skinning on the device
# (kernels/rig/pose.cl) and a baseColor texture.
scene: "../../../shared/data/gltf/CesiumMan/CesiumMan.glb"
frames: {start: 12, end: 12}
image: {width: 16, height: 24, spp: 1}
render: {max_depth: 2}
output: {preview: false}
