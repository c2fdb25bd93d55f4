# CesiumMilkTruck (Cesium, CC-BY 4.0 + trademark limitation): a textured truck whose wheels turn:
# node rotation ('Wheels'), LINEAR, 1.25 s = 30 frames (one wheel turn; the clip loops).
#
# Renders at its defaults in about 35 s on PoCL here (2 shared cores); for a quick look:
#   reel render configs/cesium-milk-truck.yaml --frames 0-28:7 \
#       --set image.width=320 --set image.height=180
# Relative paths resolve against this file's folder (configs/).

scene: ../../shared/data/gltf/CesiumMilkTruck/CesiumMilkTruck.glb
fps: 24                 # no frames: key, so the whole clip is rendered

# Explicit: the file has no camera; a low side view shows the turning wheels.
camera: {position: [6.2, 2.0, 3.6], look_at: [0, 1.1, 0], up: [0, 1, 0], fov_y: 40}

image: {width: 640, height: 360, spp: 4}
render: {max_depth: 4, background: [0.05, 0.05, 0.08], ambient: 0.04}

# Added to the scene's lights. The file has none, so reel also adds its default key light
# (a directional light from above, front right, that casts shadows).
lights:
  - {type: point, position: [4, 5, -4], color: [0.9, 0.9, 1.0], intensity: 30}  # rim, behind

output: {dir: ../out/cesium-milk-truck, preview: true}
