# BoxAnimated (Cesium, CC-BY 4.0): a lidded box whose inner box rises out of it, spins and drops
# back in: node TRS animation (rotation, translation), LINEAR, 3.7 s = 89 frames at 24 fps.
#
# Renders at its defaults in about 15 s on PoCL here (2 shared cores); for a quick look:
#   reel render configs/box-animated.yaml --frames 0-47:12 \
#       --set image.width=320 --set image.height=180
# Relative paths resolve against this file's folder (configs/).

scene: ../../shared/data/gltf/BoxAnimated/BoxAnimated.glb
fps: 24                 # no frames: key, so the whole clip is rendered

# Explicit: the file has no camera, and the framing camera (fitted to the first frame)
# would cut off the inner box at the top of its jump (y = 3.1).
camera: {position: [3.2, 2.6, 5.8], look_at: [0, 1.35, 0], up: [0, 1, 0], fov_y: 42}

image: {width: 640, height: 360, spp: 4}
render: {max_depth: 4, background: [0.05, 0.05, 0.08], ambient: 0.04}

# Added to the scene's lights. The file has none, so reel also adds its default key light
# (a directional light from above, front right, that casts shadows).
lights:
  - {type: point, position: [-3, 4, 3], color: [1.0, 0.9, 0.8], intensity: 25}   # warm fill

output: {dir: ../out/box-animated, preview: true}
