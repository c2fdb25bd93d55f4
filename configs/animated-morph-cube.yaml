# AnimatedMorphCube (Microsoft, CC0): a cube that morphs between two targets: morph-target weights,
# LINEAR, 4.2 s = 101 frames.
#
# Renders at its defaults in about 20 s on PoCL here (2 shared cores); for a quick look:
#   reel render configs/animated-morph-cube.yaml --frames 0-47:12 \
#       --set image.width=320 --set image.height=180
# Relative paths resolve against this file's folder (configs/).

scene: ../../shared/data/gltf/AnimatedMorphCube/AnimatedMorphCube.glb
fps: 24                 # no frames: key, so the whole clip is rendered

# Explicit: the file has no camera; this one sees the three faces that the morph moves.
camera: {position: [3.0, 2.2, 4.4], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 40}

image: {width: 640, height: 360, spp: 4}
render: {max_depth: 4, background: [0.05, 0.05, 0.08], ambient: 0.04}

# Added to the scene's lights. The file has none, so reel also adds its default key light
# (a directional light from above, front right, that casts shadows).
lights:
  - {type: point, position: [-3, 1, 3], color: [0.7, 0.85, 1.0], intensity: 10}   # cool fill

output: {dir: ../out/animated-morph-cube, preview: true}
