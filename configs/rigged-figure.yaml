# RiggedFigure (Cesium, CC-BY 4.0): an untextured figure raising its arms: skinning (19 joints),
# LINEAR, 1.25 s = 30 frames.
#
# Renders at its defaults in about 9 s on PoCL here (2 shared cores); for a quick look:
#   reel render configs/rigged-figure.yaml --frames 0-28:7 \
#       --set image.width=320 --set image.height=180
# Relative paths resolve against this file's folder (configs/).

scene: ../../shared/data/gltf/RiggedFigure/RiggedFigure.glb
fps: 24                 # no frames: key, so the whole clip is rendered

# Explicit: the file has no camera; this frames the figure with its arms out.
camera: {position: [1.6, 1.35, 2.9], look_at: [0, 0.78, 0.05], up: [0, 1, 0], fov_y: 38}

image: {width: 640, height: 360, spp: 4}
render: {max_depth: 4, background: [0.05, 0.05, 0.08], ambient: 0.04}

# Added to the scene's lights. The file has none, so reel also adds its default key light
# (a directional light from above, front right, that casts shadows).
lights:
  - {type: point, position: [-2.5, 2.5, 2], color: [1.0, 0.8, 0.6], intensity: 10}   # warm fill
  - {type: point, position: [1.5, 2.5, -2.5], color: [0.6, 0.8, 1.0], intensity: 10}  # cool rim

output: {dir: ../out/rigged-figure, preview: true}
