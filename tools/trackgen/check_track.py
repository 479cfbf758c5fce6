#!/usr/bin/env python3
"""Independent checks of a generated track (standard library only):

    python3 tools/trackgen/check_track.py tracks/apex_park/apex_park.gltf \
        [--render layout.png [--scale PX_PER_M] [--window X0 Y0 X1 Y1]]

Reads the glTF + .bin back, converts to the apex world frame (x, y, z) = (X, -Z, Y) and checks: finite data,
indices in range, unit normals, unit tangents orthogonal to the normals with w = +-1, every triangle wound
counter-clockwise consistently with its vertex normals, every surface triangle (road, run-off, curbs, terrain)
facing up (normal z > 0.5), barrier faces pointing away from the barrier body, the sidecar's centreline and
spawn lying on asphalt, and the terrain under every surface. --render writes a top view coloured by material.
"""
import json
import math
import os
import re
import struct
import sys
import zlib

SURFACES = {"asphalt", "pit_asphalt", "start_line", "curb", "grass", "gravel", "terrain_grass"}
COLOURS = {"terrain_grass": (96, 130, 70), "grass": (70, 150, 60), "gravel": (200, 180, 140),
           "asphalt": (60, 60, 66), "pit_asphalt": (100, 100, 120), "start_line": (255, 255, 255),
           "curb": (220, 40, 40), "concrete_barrier": (255, 230, 0)}
ORDER = ["terrain_grass", "grass", "gravel", "pit_asphalt", "asphalt", "curb", "start_line", "concrete_barrier"]


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def load(path):
    g = json.load(open(path))
    base = os.path.dirname(path)
    buf = open(os.path.join(base, g["buffers"][0]["uri"]), "rb").read()
    if len(buf) != g["buffers"][0]["byteLength"]:
        fail("buffer length")

    def acc(i):
        a = g["accessors"][i]
        v = g["bufferViews"][a["bufferView"]]
        n = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[a["type"]]
        fmt = {5126: "f", 5125: "I"}[a["componentType"]]
        off = v.get("byteOffset", 0) + a.get("byteOffset", 0)
        flat = struct.unpack_from("<%d%s" % (a["count"] * n, fmt), buf, off)
        return [flat[k * n:(k + 1) * n] for k in range(a["count"])] if n > 1 else list(flat), a

    meshes = {}
    for node in g["nodes"]:
        mesh = g["meshes"][node["mesh"]]
        prim = mesh["primitives"][0]
        mat = g["materials"][prim["material"]]["name"]
        if node["name"] != mat or "matrix" in node or "translation" in node:
            fail("node %s: name must equal the material, no transforms" % node["name"])
        at = prim["attributes"]
        P, pa = acc(at["POSITION"])
        for k in range(3):
            lo = min(p[k] for p in P)
            hi = max(p[k] for p in P)
            f32 = lambda v: struct.unpack("<f", struct.pack("<f", v))[0]
            if lo != f32(pa["min"][k]) or hi != f32(pa["max"][k]):
                fail("%s: POSITION min/max do not match the data" % mat)
        N, _ = acc(at["NORMAL"])
        T, _ = acc(at["TANGENT"])
        UV, _ = acc(at["TEXCOORD_0"])
        I, _ = acc(prim["indices"])
        w = lambda v: (v[0], -v[2], v[1])  # glTF (X, Y, Z) -> world (x, y, z)
        meshes[mat] = dict(P=[w(p) for p in P], N=[w(n) for n in N], T=[w(t) + (t[3],) for t in T], UV=UV, I=I)
    return g, meshes


def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def norm(a): return math.sqrt(dot(a, a))


def check_mesh(mat, m):
    P, N, T, I = m["P"], m["N"], m["T"], m["I"]
    if len(I) % 3:
        fail(mat + ": index count")
    for v in P + N + T + m["UV"]:
        if not all(math.isfinite(c) for c in v):
            fail(mat + ": non-finite vertex data")
    if any(i >= len(P) for i in I):
        fail(mat + ": index out of range")
    for n, t in zip(N, T):
        if abs(norm(n) - 1) > 1e-5:
            fail(mat + ": normal not unit")
        if abs(norm(t[:3]) - 1) > 1e-5 or abs(dot(n, t[:3])) > 1e-5 or t[3] not in (1.0, -1.0):
            fail(mat + ": tangent not unit / not orthogonal / bad w")
    worst_up, worst_ccw = 1.0, 1.0
    for k in range(0, len(I), 3):
        a, b, c = (P[i] for i in I[k:k + 3])
        fn = cross(sub(b, a), sub(c, a))
        l = norm(fn)
        if l < 1e-9:
            fail(mat + ": degenerate triangle")
        fn = (fn[0] / l, fn[1] / l, fn[2] / l)
        vn = [N[i] for i in I[k:k + 3]]
        worst_ccw = min(worst_ccw, min(dot(fn, n) for n in vn))
        if mat in SURFACES:
            worst_up = min(worst_up, fn[2])
    if worst_ccw <= 0:
        fail(mat + ": a triangle is wound against its vertex normals (%.3f)" % worst_ccw)
    if mat in SURFACES and worst_up <= 0.5:
        fail(mat + ": a surface triangle faces down or is too steep (normal z %.3f)" % worst_up)
    print("  %-17s %7d tris  ok   (min face.vertex-normal %.3f%s)" % (
        mat, len(I) // 3, worst_ccw, ", min normal z %.3f" % worst_up if mat in SURFACES else ""))


def check_barrier_outward(m):
    """Walls are solids (barrier prisms, the pit wall, the skirts of the test pads): every face must point away
    from the solid. The solid's local centre is taken as the centroid of the wall vertices within 0.9 m
    (horizontally) of the face's centroid: both faces of a 0.6 m barrier and its top, or the body behind an end
    cap. A face whose normal points towards that centre by more than 2 cm is wound inwards."""
    P, I = m["P"], m["I"]
    buckets = {}
    for p in P:
        buckets.setdefault((math.floor(p[0]), math.floor(p[1])), []).append(p)
    bad = 0
    for k in range(0, len(I), 3):
        a, b, cc = (P[i] for i in I[k:k + 3])
        fn = cross(sub(b, a), sub(cc, a))
        fn = tuple(v / norm(fn) for v in fn)
        c = [(a[j] + b[j] + cc[j]) / 3 for j in range(3)]
        near = [p for i in (-1, 0, 1) for j in (-1, 0, 1)
                for p in buckets.get((math.floor(c[0]) + i, math.floor(c[1]) + j), [])
                if (p[0] - c[0]) ** 2 + (p[1] - c[1]) ** 2 < 0.81] + [a, b, cc]
        centre = [sum(p[j] for p in near) / len(near) for j in range(3)]
        if dot(fn, sub(c, centre)) < -0.02:
            bad += 1
            if bad <= 5:
                print("    inward face at (%.2f, %.2f, %.2f), normal (%.2f, %.2f, %.2f)" % (tuple(c) + fn))
    print("  concrete_barrier: faces pointing into their solid: %d of %d" % (bad, len(I) // 3))
    return bad


class Grid:
    """2D bucket grid over triangles, for point queries."""

    def __init__(self, meshes, mats, cell=10.0):
        self.cell, self.b = cell, {}
        for mat in mats:
            m = meshes[mat]
            P, I = m["P"], m["I"]
            for k in range(0, len(I), 3):
                tri = [P[i] for i in I[k:k + 3]]
                xs, ys = [p[0] for p in tri], [p[1] for p in tri]
                for i in range(int(math.floor(min(xs) / cell)), int(math.floor(max(xs) / cell)) + 1):
                    for j in range(int(math.floor(min(ys) / cell)), int(math.floor(max(ys) / cell)) + 1):
                        self.b.setdefault((i, j), []).append((mat, tri))

    def query(self, x, y):
        """(material, z) of every triangle over (x, y)."""
        out = []
        for mat, (a, b, c) in self.b.get((int(math.floor(x / self.cell)), int(math.floor(y / self.cell))), []):
            d = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
            if abs(d) < 1e-12:
                continue
            l1 = ((b[0] - x) * (c[1] - y) - (c[0] - x) * (b[1] - y)) / d
            l2 = ((c[0] - x) * (a[1] - y) - (a[0] - x) * (c[1] - y)) / d
            l3 = 1 - l1 - l2
            if min(l1, l2, l3) >= -1e-9:
                out.append((mat, l1 * a[2] + l2 * b[2] + l3 * c[2]))
        return out


def sidecar_points(toml_path):
    text = open(toml_path).read()
    m = re.search(r"points_m = \[(.*?)\n\]", text, re.S)
    pts = [tuple(float(v) for v in p) for p in re.findall(r"\[(-?[\d.]+), (-?[\d.]+), (-?[\d.]+)\]", m.group(1))]
    spawn = tuple(float(v) for v in re.search(r"\[spawn\]\nposition_m = \[([^\]]*)\]", text).group(1).split(","))
    areas = [(n, tuple(float(v) for v in p.split(",")))
             for n, p in re.findall(r'name = "(\w+)"\nposition_m = \[([^\]]*)\]', text)]
    return pts, spawn, areas


def render(meshes, path, px_per_m=0.5, window=None):
    if window:
        x0, ylo, x1, y1 = window
    else:
        xs = [p[0] for m in meshes.values() for p in m["P"]]
        ys = [p[1] for m in meshes.values() for p in m["P"]]
        x0, ylo, x1, y1 = min(xs), min(ys), max(xs), max(ys)
    W = int((x1 - x0) * px_per_m) + 1
    H = int((y1 - ylo) * px_per_m) + 1
    img = bytearray(W * H * 3)
    for mat in ORDER:
        if mat not in meshes:
            continue
        col = bytes(COLOURS[mat])
        P, I = meshes[mat]["P"], meshes[mat]["I"]
        for k in range(0, len(I), 3):
            t = [((P[i][0] - x0) * px_per_m, (y1 - P[i][1]) * px_per_m) for i in I[k:k + 3]]
            if max(q[0] for q in t) < 0 or min(q[0] for q in t) > W or max(q[1] for q in t) < 0 or \
                    min(q[1] for q in t) > H:
                continue
            (ax, ay), (bx, by), (cx, cy) = t
            d = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
            if abs(d) < 1e-12:
                # vertical wall: draw its edge
                for (px, py) in t:
                    i, j = int(px), int(py)
                    if 0 <= i < W and 0 <= j < H:
                        img[3 * (j * W + i):3 * (j * W + i) + 3] = col
                continue
            for j in range(max(0, int(min(ay, by, cy))), min(H, int(max(ay, by, cy)) + 1)):
                for i in range(max(0, int(min(ax, bx, cx))), min(W, int(max(ax, bx, cx)) + 1)):
                    px, py = i + 0.5, j + 0.5
                    l1 = ((bx - px) * (cy - py) - (cx - px) * (by - py)) / d
                    l2 = ((cx - px) * (ay - py) - (ax - px) * (cy - py)) / d
                    if l1 >= 0 and l2 >= 0 and l1 + l2 <= 1:
                        img[3 * (j * W + i):3 * (j * W + i) + 3] = col
    raw = b"".join(b"\0" + bytes(img[3 * W * j:3 * W * (j + 1)]) for j in range(H))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xffffffff)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 2, 0, 0, 0)) + \
        chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    open(path, "wb").write(png)
    print("rendered %s (%d x %d px, %.2f px/m, x0 = %.1f, y top = %.1f)" % (path, W, H, px_per_m, x0, y1))


def main():
    path = sys.argv[1]
    g, meshes = load(path)
    print("meshes:", ", ".join(meshes))
    for mat, m in meshes.items():
        check_mesh(mat, m)
    if check_barrier_outward(meshes["concrete_barrier"]):
        fail("barrier faces pointing inwards")

    drive = Grid(meshes, ["asphalt", "pit_asphalt", "start_line", "curb", "grass", "gravel"])
    terr = Grid(meshes, ["terrain_grass"], cell=20.0)
    pts, spawn, areas = sidecar_points(os.path.splitext(path)[0] + ".toml")
    worst = 0.0
    for p in pts + [spawn] + [a[1] for a in areas]:
        hits = [h for h in drive.query(p[0], p[1]) if h[0] in ("asphalt", "start_line")]
        if not hits:
            fail("point %s is not over asphalt" % (p,))
        worst = max(worst, min(abs(z - p[2]) for _, z in hits))
    print("  centreline (%d points), spawn and %d areas lie on asphalt; worst height error %.4f m" % (
        len(pts), len(areas), worst))
    # Terrain under every surface vertex.
    low = 1e9
    for mat in ["asphalt", "pit_asphalt", "start_line", "curb", "grass", "gravel"]:
        for p in meshes[mat]["P"]:
            t = terr.query(p[0], p[1])
            if not t:
                fail("no terrain under %s" % (p,))
            low = min(low, p[2] - max(z for _, z in t))
    if low <= 0:
        fail("terrain pokes through a surface (%.3f m)" % low)
    print("  terrain is at least %.3f m below every surface vertex" % low)
    if "--render" in sys.argv:
        # --render OUT.png [--scale PX_PER_M] [--window X0 Y0 X1 Y1]
        a = sys.argv
        scale = float(a[a.index("--scale") + 1]) if "--scale" in a else 0.5
        win = [float(v) for v in a[a.index("--window") + 1:a.index("--window") + 5]] if "--window" in a else None
        render(meshes, a[a.index("--render") + 1], scale, win)
    print("all checks passed")


if __name__ == "__main__":
    main()
