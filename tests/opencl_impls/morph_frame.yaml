# One small frame of AnimatedMorphCube for Oclgrind (tests/opencl_impls): morph targets posed on
# the device.
scene: "../../../shared/data/gltf/AnimatedMorphCube/AnimatedMorphCube.glb"
frames: {start: 25, end: 25}
image: {width: 16, height: 16, spp: 1}
render: {max_depth: 2}
output: {preview: false}
