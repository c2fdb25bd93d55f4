# One small frame of the demo clip for Oclgrind (tests/opencl_impls): mirror, glass, the
# checkered ground, emission, the clip's spot and sun, and a point light added here, so
# that every light type and material variant of the Whitted kernel runs.
scene: "builtin:demo:detail=0.1"
frames: {start: 12, end: 12}
image: {width: 24, height: 16, spp: 1}
render: {max_depth: 4}
lights:
  - {type: point, position: [0, 4, 0], intensity: 50}
output: {preview: false}
