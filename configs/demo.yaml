# The default job: `make demo` renders it with `reel render configs/demo.yaml --overwrite`.
#
# builtin:demo is a procedural clip built into reel (sequences/procedural_clips.h), so this job
# needs no files: a checkered ground, a twisting column with a Blinn-Phong highlight, a mirror
# sphere and a glass torus (ior 1.5) orbiting it, an emissive lamp, and a spot light plus a
# directional light that both cast shadows. Its motion loops every 2 s.
#
# Every key below has a default; only `scene` is required. Relative paths resolve against this
# file's folder (configs/), so output.dir ../out/demo means out/demo at the repository root.
# Any key can be overridden from the command line, e.g.
#   reel render configs/demo.yaml --set image.width=320 --set image.height=180 --frames 0-3
# and `reel render configs/demo.yaml --dry-run` prints the resolved job and its frame list.

scene: builtin:demo            # builtin:demo:detail=2 doubles the triangles (~28K at detail 1)

# Choices inside a glTF file (`reel info FILE` lists them), each an index or a name. This clip
# has none to choose: with it, any gltf_scene and any animation other than 0 are errors.
# animation: 0                 # default: the file's first animation (if any)
# gltf_scene: 1                # default: the file's default scene (its "scene"), else scene 0

frames: {start: 0, end: 47, step: 1}   # inclusive; 48 frames = the clip's 2 s loop at 24 fps
# OBJ sequences only: a frame without its file is an error (the default), or shows the
# nearest earlier file with `missing: hold` (said in the log), e.g.
# frames: {start: 1, end: 120, missing: hold}
fps: 24                        # frame f shows the scene at time f / fps seconds
# glTF only: a texture whose image cannot be decoded (corrupt, truncated, missing, a format
# reel does not read) stops the job naming the file and the image (the default, error), or is
# left out with one warning per image and its materials drawn with their factors alone:
# textures: skip-broken

# No camera key: the clip's own camera (swaying around the scene) is used. An explicit one:
# camera: {position: [0, 3.3, 9.6], look_at: [0, 1.1, 0], up: [0, 1, 0], fov_y: 40}

image: {width: 640, height: 360, spp: 4}   # spp: stratified samples per pixel (2 x 2)

render:
  max_depth: 6                 # mirror/glass bounces after the primary hit
  background: [0.05, 0.05, 0.08]   # linear RGB returned by rays that miss
  ambient: 0.03                # constant ambient term, times the albedo

lights: []                     # extra lights, added to the clip's spot and sun, e.g.
# lights:
#   - {type: point, position: [0, 4, 0], color: [1, 1, 1], intensity: 50}       # candela
#   - {type: spot, position: [3, 6, 3], direction: [-0.4, -1, -0.4], intensity: 200,
#      inner_cone: 20, outer_cone: 30}                                           # degrees
#   - {type: directional, direction: [0.3, -1, 0.2], intensity: 1.5}            # lux

# The per-frame BVH: rebuilt from scratch on the device every frame (binned SAH). Every key is
# optional; the values shown are the defaults.
bvh:
  builder: gpu                 # gpu (the device builder), lbvh (the faster-building Morton
                               # device builder), auto (per frame, whichever of the two a cost
                               # model learned from the frames before predicts is faster) or
                               # a host reference builder: binned-cpu | sweep | embree |
                               # embree-medium
  bins: 16                     # bins per axis over a node's centroid bounds, 4..64
  top_bins: 64                 # bins per axis for nodes of more than top_bins_threshold
  top_bins_threshold: 4096     #   triangles, where few nodes decide most of the SAH cost
  leaf_size: 4                 # a node of at most this many triangles is always a leaf
  max_leaf_size: 16            # SAH may stop splitting only at or below this size
  k_traversal: 1.0             # SAH cost of visiting an inner node
  k_intersect: 1.0             # SAH cost of one ray/triangle test
  small_threshold: 256         # nodes below this many triangles take the small stage
  large_threshold: 32768       # nodes above this many triangles take the large stage
  max_depth: 64                # depth cap (root = 0): deeper nodes become leaves

device:
  type: any                    # gpu | cpu | any; gpu/cpu fall back to another type with a warning
  # platform: pocl             # one OpenCL implementation: a case-insensitive part of the
                               # platform's name, vendor or ICD file (pocl, rusticl, oclgrind);
                               # unset: a GPU that is not a CPU, then PoCL, then rusticl, then
                               # the rest (README "Picking a device")

output:
  dir: ../out/demo             # relative to this file's folder
  pattern: frame_%04d.exr      # one %d for the frame number
  stats: stats.csv             # one row per frame, inside dir
  half: true                   # 16-bit half EXR channels (false: 32-bit float)
  preview: true                # an sRGB PNG beside each EXR, for a quick look
  # Made in dir from the PNG previews once every frame and stats.csv are on disk (`reel preview
  # DIR` makes the same from a finished render): false (the default), true (mp4 and
  # contact_sheet), or a mapping. Any movie writes the previews too, whatever `preview` says.
  # mp4 and gif need ffmpeg, the contact sheet a font (fonts-dejavu-core); both are checked
  # before the first frame. If the step fails after the frames, reel render exits 3.
  movie:
    mp4: true                  # movie.mp4: H.264 (libx264), yuv420p, `fps` frames a second,
                               # one video frame per frame (an odd width or height is padded
                               # by repeating the last column or row)
    gif: false                 # movie.gif: an animated GIF, one palette for the clip (GIF
                               # delays are whole 1/100 s: at 24 fps a frame shows 4 or 5)
    contact_sheet: true        # contact_sheet.png: every k-th frame in a grid, numbered
    every: 0                   # the contact sheet's k; 0: the smallest k that keeps the sheet
                               # to 24 thumbnails (2 for these 48 frames)
