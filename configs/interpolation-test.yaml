# InterpolationTest (Khronos, CC0): nine cubes, one per clip: STEP, LINEAR and CUBICSPLINE
# interpolation of translation, rotation and scale. Only the chosen clip's cube moves; pick another
# with --set animation='Step Scale' (or an index 0..8; reel render --dry-run shows the clip).
#
# Renders at its defaults in about 15 s on PoCL here (2 shared cores); for a quick look:
#   reel render configs/interpolation-test.yaml --frames 0-40:10 \
#       --set image.width=320 --set image.height=180
# Relative paths resolve against this file's folder (configs/).

scene: ../../shared/data/gltf/InterpolationTest/InterpolationTest.glb
animation: 'CubicSpline Rotation'
fps: 24                 # no frames: key, so the whole clip is rendered

# Explicit: the file has no camera; a near-frontal view keeps the 3 x 3 grid and the
# labels below it readable.
camera: {position: [1.8, 3.6, 17.0], look_at: [0, 2.9, 0], up: [0, 1, 0], fov_y: 40}

image: {width: 640, height: 360, spp: 4}
render: {max_depth: 4, background: [0.05, 0.05, 0.08], ambient: 0.04}

# Added to the scene's lights. The file has none, so reel also adds its default key light
# (a directional light from above, front right, that casts shadows).
lights:
  - {type: directional, direction: [0.4, -0.3, -1], color: [1, 1, 1], intensity: 0.5}   # front fill

output: {dir: ../out/interpolation-test, preview: true}
