#!/usr/bin/env python3
"""Writes the example OBJ sequence of this folder: frames/blob_0001.obj .. blob_0012.obj and
frames/blob.mtl. A once-subdivided octahedron wobbles (a travelling bump) above a ground quad,
next to a small mirror octahedron; vertex normals, three materials. Deterministic; rerun it to
regenerate the files (they are committed, ~25 KB)."""
import math
import os

FRAMES = range(1, 13)  # files start at 1, as Blender exports them: the job sets frames.start: 1
HERE = os.path.dirname(os.path.abspath(__file__))


def subdivided_octahedron():
    verts = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    faces = [(0, 2, 4), (4, 2, 1), (1, 2, 5), (5, 2, 0), (4, 3, 0), (1, 3, 4), (5, 3, 1), (0, 3, 5)]
    mids = {}

    def mid(a, b):
        key = (min(a, b), max(a, b))
        if key not in mids:
            p = [(verts[a][k] + verts[b][k]) / 2 for k in range(3)]
            n = math.sqrt(sum(c * c for c in p))
            verts.append(tuple(c / n for c in p))
            mids[key] = len(verts) - 1
        return mids[key]

    out = []
    for a, b, c in faces:
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return verts, out


def frame_text(f, verts, faces):
    phase = 2 * math.pi * (f - 1) / len(FRAMES)
    lines = [f"# reel example OBJ sequence, frame {f}", "mtllib blob.mtl"]
    # The blob: radius 1 plus a bump that travels around y; normals are the radial direction
    # (smooth enough for an example).
    for x, y, z in verts:
        bump = 0.25 * math.cos(math.atan2(z, x) * 2 - phase) * (1 - y * y)
        r = 1 + bump
        lines.append(f"v {x * r:.4f} {y * r + 1.2:.4f} {z * r:.4f}")
        lines.append(f"vn {x:.4f} {y:.4f} {z:.4f}")
    # The mirror octahedron, bobbing.
    base = len(verts)
    lift = 0.6 + 0.2 * math.sin(phase)
    small = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    for x, y, z in small:
        lines.append(f"v {0.45 * x + 2.2:.4f} {0.45 * y + lift:.4f} {0.45 * z + 0.4:.4f}")
    # The ground quad.
    ground = base + len(small)
    for x, z in [(-4, -4), (4, -4), (4, 4), (-4, 4)]:
        lines.append(f"v {x} 0 {z}")
    lines.append("usemtl blob")
    lines += [f"f {a + 1}//{a + 1} {b + 1}//{b + 1} {c + 1}//{c + 1}" for a, b, c in faces]
    lines.append("usemtl mirror")
    for a, b, c in [(0, 2, 4), (4, 2, 1), (1, 2, 5), (5, 2, 0), (4, 3, 0), (1, 3, 4), (5, 3, 1),
                    (0, 3, 5)]:
        lines.append(f"f {base + a + 1} {base + b + 1} {base + c + 1}")
    lines.append("usemtl ground")
    lines.append(f"f {ground + 1} {ground + 4} {ground + 3} {ground + 2}")
    return "\n".join(lines) + "\n"


MTL = """# reel example materials: Kd, Ks/Ns (Blinn-Phong), illum 3 (mirror)
newmtl blob
Kd 0.8 0.25 0.1
Ks 0.5 0.5 0.5
Ns 60
newmtl mirror
Kd 0.9 0.9 0.9
Ks 0.9 0.9 0.9
Ns 200
illum 3
newmtl ground
Kd 0.6 0.6 0.55
"""


def main():
    out = os.path.join(HERE, "frames")
    os.makedirs(out, exist_ok=True)
    verts, faces = subdivided_octahedron()
    with open(os.path.join(out, "blob.mtl"), "w") as f:
        f.write(MTL)
    for frame in FRAMES:
        with open(os.path.join(out, f"blob_{frame:04d}.obj"), "w") as f:
            f.write(frame_text(frame, verts, faces))


if __name__ == "__main__":
    main()
