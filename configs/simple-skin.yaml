# SimpleSkin (javagl, CC0): a flat strip of 8 triangles bent by two joints: skinning, LINEAR, 5.5 s
# = 132 frames.
#
# Renders at its defaults in about 20 s on PoCL here (2 shared cores); for a quick look:
#   reel render configs/simple-skin.yaml --frames 0-47:12 \
#       --set image.width=320 --set image.height=180
# Relative paths resolve against this file's folder (configs/).

scene: ../../shared/data/gltf/SimpleSkin/SimpleSkin.gltf
fps: 24                 # no frames: key, so the whole clip is rendered

# Explicit: the strip lies in the z = 0 plane and bends within it, so look at it from the
# front (+z).
camera: {position: [1.2, 1.3, 4.4], look_at: [0, 1.0, 0], up: [0, 1, 0], fov_y: 40}

image: {width: 640, height: 360, spp: 4}
render: {max_depth: 4, background: [0.05, 0.05, 0.08], ambient: 0.04}

# Added to the scene's lights. The file has none, so reel also adds its default key light
# (a directional light from above, front right, that casts shadows).
lights:
  - {type: point, position: [0, 1.5, 3], color: [1.0, 0.95, 0.9], intensity: 3}   # front fill

output: {dir: ../out/simple-skin, preview: true}
