# CesiumMan (Cesium, CC-BY 4.0 + trademark limitation): a textured figure walking on the spot:
# skinning (19 joints), LINEAR, 2 s = 48 frames.
#
# Renders at its defaults in about 12 s on PoCL here (2 shared cores); for a quick look:
#   reel render configs/cesium-man.yaml --frames 0-47:12 \
#       --set image.width=320 --set image.height=180
# Relative paths resolve against this file's folder (configs/).

scene: ../../shared/data/gltf/CesiumMan/CesiumMan.glb
fps: 24                 # no frames: key, so the whole clip is rendered

# Explicit: the file has no camera; a three-quarter side view shows the stride.
camera: {position: [2.4, 1.2, 1.9], look_at: [0, 0.75, 0], up: [0, 1, 0], fov_y: 38}

image: {width: 640, height: 360, spp: 4}
render: {max_depth: 4, background: [0.05, 0.05, 0.08], ambient: 0.04}

# Added to the scene's lights. The file has none, so reel also adds its default key light
# (a directional light from above, front right, that casts shadows).
lights:
  - {type: spot, position: [-2, 3, 2.5], direction: [0.6, -0.7, -0.7], color: [1.0, 0.95, 0.85],
     intensity: 30, inner_cone: 25, outer_cone: 40}                  # key, front left

output: {dir: ../out/cesium-man, preview: true}
