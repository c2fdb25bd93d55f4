# An OBJ sequence job: one .obj (+ .mtl) per frame, as Blender, Houdini or a simulation export.
#
# frames/ holds 12 small files, blob_0001.obj .. blob_0012.obj, written by make_frames.py (a
# wobbling blob, a mirror octahedron and a ground quad; Kd, Ks/Ns and illum 3 in blob.mtl).
# `reel info configs/obj-sequence/job.yaml` lists what they hold.
#
# Your own sequence: point `scene` at its files with a printf pattern (frames/f_%04d.obj) or a
# run of '#' (frames/f_####.obj, the same as %04d); the frame number is only allowed in the file
# name. Frame f (at time f / fps) shows file number f, each file with the .mtl its `mtllib`
# names (relative to the .obj). Without frames.end the job renders up to the last file found.
# Exporters usually start at 1, hence frames.start: 1 below; frame 0 would be an error that
# names frames/blob_0000.obj.

scene: frames/blob_####.obj

# missing: error (default) stops at a frame whose file is absent, naming the file; hold shows
# the nearest earlier file instead (the gaps are listed as a warning when the job starts).
frames: {start: 1, step: 1, missing: hold}
fps: 12

image: {width: 480, height: 270, spp: 4}
render: {max_depth: 4, background: [0.05, 0.05, 0.08], ambient: 0.03}
# No camera key: a camera framing the first file, fixed for the whole sequence. No lights in an
# OBJ: reel adds a white directional key light; more can be listed here.
lights:
  - {type: point, position: [3, 5, 4], intensity: 40}

output:
  dir: ../../out/obj-sequence  # relative to this file's folder: out/obj-sequence at the root
  pattern: frame_%04d.exr
  preview: true
