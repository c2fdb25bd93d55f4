# AnimatedCube (Norbert Nopper / UX3D, CC0): a textured cube turning about its vertical axis: node
# rotation, LINEAR, 2 s = 48 frames.
#
# Renders at its defaults in about 12 s on PoCL here (2 shared cores); for a quick look:
#   reel render configs/animated-cube.yaml --frames 0-47:12 \
#       --set image.width=320 --set image.height=180
# Relative paths resolve against this file's folder (configs/).

scene: ../../shared/data/gltf/AnimatedCube/AnimatedCube.gltf
fps: 24                 # no frames: key, so the whole clip is rendered

# Explicit: the file has no camera; this one leaves room for the corners of the turning
# cube (it reaches 1.4 from the axis).
camera: {position: [3.4, 2.4, 4.8], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 40}

image: {width: 640, height: 360, spp: 4}
render: {max_depth: 4, background: [0.05, 0.05, 0.08], ambient: 0.04}

# Added to the scene's lights. The file has none, so reel also adds its default key light
# (a directional light from above, front right, that casts shadows).
lights:
  - {type: point, position: [-4, 2, 3], color: [0.8, 0.85, 1.0], intensity: 12}  # cool fill, left

output: {dir: ../out/animated-cube, preview: true}
