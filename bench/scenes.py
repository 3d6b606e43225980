#!/usr/bin/env python3
"""The reference scenes S1-S4 in Sahne's own format, from their neutral description.

This is the repository's own generator: the benchmark of Sahne needs nothing outside the
checkout. The scenes are the ones `shared/peers/scenes.py` describes (the peers' formats, POV-Ray,
Mitsuba and Blender, still come from there when it is beside the checkout); the Sahne files this
script writes are byte for byte the ones that script writes (checked by diffing the two outputs,
see bench/README.md).

  S1 "paper"        Whitted: checker floor, glass, mirror, two diffuse spheres, 2 point lights
  S2 "many spheres" N spheres on a jittered grid (a counter-based splitmix64 layout)
  S3 "mesh"         a displaced torus of 1k .. 4M triangles (Wavefront .obj)
  S4 "cornell"      the Cornell box for the path tracer (+ its .obj parts, and a Mitsuba 3 .xml)

Conventions of the neutral description: right-handed, +y up; a pinhole camera with `eye`,
`look_at`, `up` and a horizontal field of view `hfov` in degrees; pixel (i, j) (column, row from
the top) is centred on (i + 0.5, j + 0.5). Random numbers: splitmix64 with seed S, its k-th
output (k = 1, 2, ...) mapped to [0, 1) as (z >> 11) * 2^-53, so any language can rebuild S2 from
(N, seed).

Standard library only (no numpy).

Usage:
    python3 bench/scenes.py --out DIR [--only S1,S2,S3,S4] [--max-spheres 1e6] [--max-tris 4e6]
    python3 bench/scenes.py --cornell-toml scenes/cornell.toml   # S4 as one file of triangles
"""
import argparse
import json
import math
import os
import sys
from array import array

# ---------------------------------------------------------------- RNG ----
_MASK = (1 << 64) - 1
_GOLDEN = 0x9E3779B97F4A7C15
_M1 = 0xBF58476D1CE4E5B9
_M2 = 0x94D049BB133111EB


def splitmix64_uniform(seed, start, count):
    """Outputs start+1 .. start+count of splitmix64(seed), as floats in [0, 1).

    Counter-based: output k is a function of seed + k * golden alone (Steele, Lea and Flood,
    "Fast splittable pseudorandom number generators", OOPSLA 2014), exact in 64-bit integers."""
    out = []
    for k in range(start + 1, start + count + 1):
        z = (seed + k * _GOLDEN) & _MASK
        z = ((z ^ (z >> 30)) * _M1) & _MASK
        z = ((z ^ (z >> 27)) * _M2) & _MASK
        z ^= z >> 31
        out.append((z >> 11) * (1.0 / 9007199254740992.0))
    return out


# --------------------------------------------------------- S1 "paper" ----
def scene_s1():
    """The paper's scene: Whitted/Phong materials, a checker floor, 1920x1080, depth 5."""
    return {
        "name": "S1_paper",
        "width": 1920, "height": 1080, "spp": 1, "max_depth": 5,
        "camera": {"eye": [0.0, 2.0, 7.0], "look_at": [0.0, 0.8, 0.0], "up": [0, 1, 0], "hfov": 60.0},
        "background": [0.40, 0.60, 0.90],
        "ambient_light": [1.0, 1.0, 1.0],
        "lights": [
            {"pos": [-5.0, 8.0, 6.0], "color": [0.70, 0.70, 0.70]},
            {"pos": [6.0, 6.0, 3.0], "color": [0.50, 0.50, 0.50]},
        ],
        # Whitted/Phong: ka, kd, ks with exponent n, kr (mirror), kt (refraction, ior)
        "materials": {
            "floor": {"checker": [[0.9, 0.9, 0.9], [0.15, 0.15, 0.15]], "tile": 1.0,
                      "ka": 0.1, "kd": 0.8, "ks": 0.0, "n": 1, "kr": 0.1, "kt": 0.0},
            "mirror": {"color": [0.95, 0.95, 0.95], "ka": 0.0, "kd": 0.05, "ks": 0.8, "n": 200,
                       "kr": 0.9, "kt": 0.0},
            "glass": {"color": [1.0, 1.0, 1.0], "ka": 0.0, "kd": 0.0, "ks": 0.8, "n": 200,
                      "kr": 0.1, "kt": 0.9, "ior": 1.5},
            "red": {"color": [0.85, 0.15, 0.10], "ka": 0.1, "kd": 0.8, "ks": 0.4, "n": 40,
                    "kr": 0.0, "kt": 0.0},
            "blue": {"color": [0.15, 0.30, 0.85], "ka": 0.1, "kd": 0.8, "ks": 0.4, "n": 40,
                     "kr": 0.0, "kt": 0.0},
        },
        "objects": [
            {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"},
            {"type": "sphere", "center": [-1.3, 1.0, 0.0], "radius": 1.0, "material": "glass"},
            {"type": "sphere", "center": [1.2, 1.0, -1.2], "radius": 1.0, "material": "mirror"},
            {"type": "sphere", "center": [0.1, 0.5, 1.8], "radius": 0.5, "material": "red"},
            {"type": "sphere", "center": [2.6, 0.7, 0.9], "radius": 0.7, "material": "blue"},
        ],
    }


# -------------------------------------------------- S2 "many spheres" ----
S2_SIZES = [1000, 10000, 100000, 1000000]
S2_PALETTE = [[0.80, 0.20, 0.20], [0.20, 0.70, 0.20], [0.20, 0.30, 0.85], [0.85, 0.80, 0.20],
              [0.80, 0.40, 0.80], [0.20, 0.80, 0.80], [0.90, 0.55, 0.15], [0.75, 0.75, 0.75]]


def scene_s2(n):
    """N spheres, one point light with shadows, a floor plane, 1280x720, 1 spp."""
    return {
        "name": "S2_spheres_%d" % n, "n": n, "seed": 12345,
        "width": 1280, "height": 720, "spp": 1, "max_depth": 1,
        "camera": {"eye": [0.0, 1.3, 6.0], "look_at": [0.0, -0.05, 0.0], "up": [0, 1, 0], "hfov": 45.0},
        "background": [0.05, 0.05, 0.08],
        "light": {"pos": [4.0, 6.0, 5.0], "color": [1.0, 1.0, 1.0]},
        "floor_y": -1.0, "floor_color": [0.6, 0.6, 0.6],
        "material": {"ka": 0.05, "kd": 0.9},
        "palette": S2_PALETTE,
    }


def s2_spheres(n, seed=12345):
    """Centres, radii and palette indices of the S2 layout.

    A jittered grid: g = ceil(n^(1/3)) cells per axis in the cube [-1, 1]^3, sphere i in cell
    (i % g, (i // g) % g, i // g^2) (x, y, z); five draws u0..u4 = rng[5i+1 .. 5i+5]:
    r = c (0.15 + 0.25 u0) with c = 2/g, centre = cell_min + r + (c - 2r) (u1, u2, u3), palette
    index floor(8 u4). The spheres never overlap."""
    g = int(math.ceil(round(n ** (1.0 / 3.0), 9)))
    while g ** 3 < n:
        g += 1
    c = 2.0 / g
    u = splitmix64_uniform(seed, 0, 5 * n)
    centres, radii, pal = [], [], []
    npal = len(S2_PALETTE)
    for i in range(n):
        u0, u1, u2, u3, u4 = u[5 * i:5 * i + 5]
        cell = (float(i % g), float((i // g) % g), float(i // (g * g)))
        r = c * (0.15 + 0.25 * u0)
        w = c - 2 * r
        # the same operation order as the neutral reference: ((-1 + cell c) + r) + (c - 2r) u
        centres.append([-1.0 + cell[k] * c + r + w * uk for k, uk in enumerate((u1, u2, u3))])
        radii.append(r)
        pal.append(min(int(u4 * npal), npal - 1))
    return centres, radii, pal


# --------------------------------------------------------- S3 "mesh" ----
S3_SIZES = {"1k": 16, "10k": 50, "100k": 158, "1m": 500, "4m": 1000}  # name -> nv


def scene_s3(name):
    """A displaced torus of 4 nv^2 triangles, one point light, 1920x1080, 1 spp."""
    nv = S3_SIZES[name]
    return {
        "name": "S3_mesh_%s" % name, "nu": 2 * nv, "nv": nv, "triangles": 4 * nv * nv,
        "width": 1920, "height": 1080, "spp": 1,
        "camera": {"eye": [0.0, 2.1, 3.2], "look_at": [0.0, -0.1, 0.0], "up": [0, 1, 0], "hfov": 50.0},
        "background": [0.05, 0.05, 0.08],
        "light": {"pos": [3.0, 5.0, 4.0], "color": [1.0, 1.0, 1.0]},
        "material": {"color": [0.8, 0.8, 0.8], "ka": 0.05, "kd": 0.9},
    }


def s3_mesh(nu, nv):
    """Vertices (float32, as a flat array x, y, z, ...) and triangles (flat 0-based indices).

    Torus R = 1, r(u, v) = 0.35 (1 + 0.12 sin(9u) sin(4v) + 0.05 sin(31u + 17v)),
    p = ((R + r cos v) cos u, r sin v, (R + r cos v) sin u), u = 2 pi i / nu, v = 2 pi j / nv;
    vertex index i nv + j; quad (i, j) gives the triangles (a, d, c) and (a, c, b) with
    a = (i, j), b = (i+1, j), c = (i+1, j+1), d = (i, j+1), wrapping round in both directions
    (this winding makes the normals point outwards)."""
    R = 1.0
    vs = [2 * math.pi * j / nv for j in range(nv)]
    sin4v = [math.sin(4 * v) for v in vs]
    cosv = [math.cos(v) for v in vs]
    sinv = [math.sin(v) for v in vs]
    flat = []
    for i in range(nu):
        u = 2 * math.pi * i / nu
        s9, cu, su = math.sin(9 * u), math.cos(u), math.sin(u)
        for j in range(nv):
            r = 0.35 * (1 + 0.12 * s9 * sin4v[j] + 0.05 * math.sin(31 * u + 17 * vs[j]))
            ring = R + r * cosv[j]
            flat += (ring * cu, r * sinv[j], ring * su)
    verts = array("f", flat)  # rounded to float32, as the reference's float32 arrays
    tris = array("l")
    for i in range(nu):
        i1 = (i + 1) % nu
        for j in range(nv):
            j1 = (j + 1) % nv
            a, b, c, d = i * nv + j, i1 * nv + j, i1 * nv + j1, i * nv + j1
            tris.extend((a, d, c, a, c, b))
    return verts, tris


def write_obj(path, verts, tris, name="mesh"):
    """A Wavefront .obj of flat vertex and triangle arrays (1-based faces), 6 decimals."""
    with open(path, "w") as f:
        f.write("# generated by scenes.py\no %s\n" % name)
        f.write("".join("v %.6f %.6f %.6f\n" % (verts[k], verts[k + 1], verts[k + 2])
                        for k in range(0, len(verts), 3)))
        f.write("".join("f %d %d %d\n" % (tris[k] + 1, tris[k + 1] + 1, tris[k + 2] + 1)
                        for k in range(0, len(tris), 3)))


# ------------------------------------------------------ S4 "cornell" ----
def scene_s4():
    """The Cornell box: the box [-1, 1]^3 open at the front (+z), two white boxes, a ceiling
    light; diffuse (Lambert) two-sided surfaces, a one-sided emitter facing -y."""
    white = [0.725, 0.71, 0.68]
    return {
        "name": "S4_cornell", "width": 512, "height": 512, "spp": 64,
        # indirect bounces after the first hit, as Cycles' max_bounces counts them;
        # Sahne's max_depth = max_bounces + 1 and Mitsuba's max_depth = max_bounces + 2
        "max_bounces": 6,
        "camera": {"eye": [0.0, 0.0, 3.8], "look_at": [0.0, 0.0, 0.0], "up": [0, 1, 0], "hfov": 39.3077},
        "light": {"radiance": [18.387, 13.9873, 6.75357], "y": 0.99, "half": [0.235, 0.19]},
        "materials": {"white": white, "red": [0.63, 0.065, 0.05], "green": [0.14, 0.45, 0.091]},
        "walls": {"floor": ("white", [[-1, -1, 1], [1, -1, 1], [1, -1, -1], [-1, -1, -1]]),
                  "ceiling": ("white", [[-1, 1, 1], [-1, 1, -1], [1, 1, -1], [1, 1, 1]]),
                  "back": ("white", [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]),
                  "left": ("red", [[-1, -1, 1], [-1, -1, -1], [-1, 1, -1], [-1, 1, 1]]),
                  "right": ("green", [[1, -1, -1], [1, -1, 1], [1, 1, 1], [1, 1, -1]])},
        # centre, half sizes, rotation about +y in degrees
        "boxes": {"tallbox": ("white", [-0.335, -0.4, -0.29], [0.29, 0.6, 0.29], 17.0),
                  "shortbox": ("white", [0.33, -0.7, 0.32], [0.29, 0.3, 0.29], -17.0)},
    }


# outward-facing quads of a box's corners (corner index = 4x + 2y + z, each 0 or 1), in the
# order -x, +x, -y, +y, -z, +z
BOX_QUADS = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
BOX_FACES = ["-x", "+x", "-y", "+y", "-z", "+z"]


def box_corners(c, h, deg):
    """The 8 corners of a box (centre c, half sizes h) turned by deg about +y (right-hand rule:
    +z towards +x), in corner order 4x + 2y + z."""
    a = math.radians(deg)
    ca, sa = math.cos(a), math.sin(a)
    out = []
    for x in (-1, 1):
        for y in (-1, 1):
            for z in (-1, 1):
                p = (x * h[0], y * h[1], z * h[2])
                out.append([ca * p[0] + sa * p[2] + c[0], p[1] + c[1], -sa * p[0] + ca * p[2] + c[2]])
    return out


def s4_parts(s):
    """Every part as (name, material or None for the light, vertices, triangles): the walls'
    quads as two triangles, each box as 12, the light as 2 (its normal is -y)."""
    parts = []
    for name, (mat, quad) in s["walls"].items():
        parts.append((name, mat, [[float(x) for x in p] for p in quad], [[0, 1, 2], [0, 2, 3]]))
    for name, (mat, c, h, deg) in s["boxes"].items():
        tris = []
        for q in BOX_QUADS:
            tris += [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]
        parts.append((name, mat, box_corners(c, h, deg), tris))
    hx, hz = s["light"]["half"]
    y = s["light"]["y"]
    lv = [[-hx, y, -hz], [hx, y, -hz], [hx, y, hz], [-hx, y, hz]]
    parts.append(("light", None, lv, [[0, 1, 2], [0, 2, 3]]))
    return parts


def s4_triangles(s):
    """Every triangle of S4 as (part name, face or None, material or None, [a, b, c]): the face
    is a box's side ("-x" .. "+z", see BOX_FACES), None for walls and the light."""
    out = []
    for name, mat, v, t in s4_parts(s):
        for k, tri in enumerate(t):
            face = BOX_FACES[k // 2] if name in s["boxes"] else None
            out.append((name, face, mat, [v[i] for i in tri]))
    return out


def write_s4_obj(path, name, verts, tris):
    with open(path, "w") as f:
        f.write("# generated by scenes.py\no %s\n" % name)
        f.write("".join("v %.6f %.6f %.6f\n" % tuple(p) for p in verts))
        f.write("".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in tris))


def mitsuba_s4_xml(s, objdir_rel, spp=None, width=None, height=None):
    """S4 for Mitsuba 3: path tracer of max_depth max_bounces + 2, box filter, independent
    sampler; two-sided diffuse surfaces; the light a one-sided area emitter with a black BSDF."""
    cam = s["camera"]
    w, h = width or s["width"], height or s["height"]
    g = lambda v: ", ".join("%.9g" % x for x in v)  # noqa: E731
    lines = ['<?xml version="1.0"?>', "<!-- generated by bench/scenes.py: S4 Cornell box -->",
             '<scene version="3.0.0">',
             '  <default name="spp" value="%d"/>' % (spp or s["spp"]),
             '  <integrator type="path"><integer name="max_depth" value="%d"/></integrator>'
             % (s["max_bounces"] + 2),
             '  <sensor type="perspective">',
             '    <string name="fov_axis" value="x"/><float name="fov" value="%.9g"/>' % cam["hfov"],
             '    <transform name="to_world"><lookat origin="%s" target="%s" up="%s"/></transform>'
             % (g(cam["eye"]), g(cam["look_at"]), g(cam["up"])),
             '    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>',
             '    <film type="hdrfilm"><integer name="width" value="%d"/><integer name="height" value="%d"/>'
             % (w, h),
             '      <rfilter type="box"/></film>',
             "  </sensor>"]
    for name, rgb in s["materials"].items():
        lines.append('  <bsdf type="twosided" id="%s"><bsdf type="diffuse">'
                     '<rgb name="reflectance" value="%s"/></bsdf></bsdf>' % (name, g(rgb)))
    for name, mat, _, _ in s4_parts(s):
        fn = "%s/%s.obj" % (objdir_rel, name)
        if mat is None:
            lines.append('  <shape type="obj" id="%s"><string name="filename" value="%s"/>'
                         '<boolean name="face_normals" value="true"/>'
                         '<bsdf type="diffuse"><rgb name="reflectance" value="0, 0, 0"/></bsdf>'
                         '<emitter type="area"><rgb name="radiance" value="%s"/></emitter></shape>'
                         % (name, fn, g(s["light"]["radiance"])))
        else:
            lines.append('  <shape type="obj" id="%s"><string name="filename" value="%s"/>'
                         '<boolean name="face_normals" value="true"/><ref id="%s"/></shape>'
                         % (name, fn, mat))
    lines.append("</scene>")
    return "\n".join(lines) + "\n"


# ------------------------------------------------- Sahne scene format ----
def _vfov(hfov, width, height):
    """Sahne's camera takes the vertical field of view."""
    return math.degrees(2 * math.atan(math.tan(math.radians(hfov) / 2) * height / width))


def _r(v):
    return [round(float(x), 6) for x in v]


def _sahne_base(width, height, spp, max_depth, background, ambient, cam, integrator="whitted"):
    return {"version": 1,
            "render": {"width": width, "height": height, "samples": spp, "max_depth": max_depth,
                       "background": _r(background), "ambient": _r(ambient), "integrator": integrator},
            "camera": {"position": _r(cam["eye"]), "look_at": _r(cam["look_at"]), "up": _r(cam["up"]),
                       "fov": round(_vfov(cam["hfov"], width, height), 6)},
            "materials": {}, "objects": [], "lights": []}


def _sahne_material(m):
    out = {}
    if "checker" in m:
        a, b = m["checker"]
        out["color"] = {"type": "checker", "even": _r(a), "odd": _r(b), "scale": m["tile"]}
    else:
        out["color"] = _r(m["color"])
    out["ambient"], out["diffuse"] = m["ka"], m["kd"]
    if m.get("ks", 0) > 0:
        out["specular"], out["shininess"] = m["ks"], m["n"]
    if m.get("kr", 0) > 0:
        out["reflection"] = m["kr"]
    if m.get("kt", 0) > 0:
        out["transparency"] = m["kt"]
    if "ior" in m:
        out["ior"] = m["ior"]
    return out


def _sahne_point(light):
    return {"type": "point", "position": _r(light["pos"]), "color": _r(light["color"])}


def sahne_s1(s):
    d = _sahne_base(s["width"], s["height"], s["spp"], s["max_depth"], s["background"],
                    s["ambient_light"], s["camera"])
    d["materials"] = {name: _sahne_material(m) for name, m in s["materials"].items()}
    for o in s["objects"]:
        if o["type"] == "plane":
            d["objects"].append({"type": "plane", "point": _r(o["point"]), "normal": _r(o["normal"]),
                                 "material": o["material"]})
        else:
            d["objects"].append({"type": "sphere", "center": _r(o["center"]), "radius": o["radius"],
                                 "material": o["material"]})
    d["lights"] = [_sahne_point(light) for light in s["lights"]]
    return d


def sahne_s2(p):
    centres, radii, pal = s2_spheres(p["n"], p["seed"])
    m = p["material"]
    d = _sahne_base(p["width"], p["height"], p["spp"], max(1, p["max_depth"]), p["background"],
                    [1, 1, 1], p["camera"])
    d["materials"]["floor"] = _sahne_material({"color": p["floor_color"], "ka": m["ka"], "kd": m["kd"]})
    for k, col in enumerate(p["palette"]):
        d["materials"]["t%d" % k] = _sahne_material({"color": col, "ka": m["ka"], "kd": m["kd"]})
    d["lights"] = [_sahne_point(p["light"])]
    d["objects"].append({"type": "plane", "point": [0, p["floor_y"], 0], "normal": [0, 1, 0],
                         "material": "floor"})
    for (x, y, z), rr, t in zip(centres, radii, pal):
        d["objects"].append({"type": "sphere", "center": [round(x, 6), round(y, 6), round(z, 6)],
                             "radius": round(rr, 6), "material": "t%d" % t})
    return d


def sahne_s3(p, objname):
    m = p["material"]
    d = _sahne_base(p["width"], p["height"], p["spp"], 1, p["background"], [1, 1, 1], p["camera"])
    d["materials"]["grey"] = _sahne_material({"color": m["color"], "ka": m["ka"], "kd": m["kd"]})
    d["lights"] = [_sahne_point(p["light"])]
    d["objects"].append({"type": "mesh", "file": objname, "material": "grey"})
    return d


def _sahne_s4_head(s):
    # max_depth counts rays: the camera ray has depth 1, then max_bounces more (scene format,
    # "The path integrator": 7 here is Mitsuba's 8 and Cycles' 6)
    d = _sahne_base(s["width"], s["height"], s["spp"], s["max_bounces"] + 1, [0, 0, 0], [0, 0, 0],
                    s["camera"], integrator="path")
    for name, rgb in s["materials"].items():
        d["materials"][name] = {"color": _r(rgb), "ambient": 0, "diffuse": 1}
    d["materials"]["light"] = {"color": [0, 0, 0], "ambient": 0, "diffuse": 0,
                               "emission": _r(s["light"]["radiance"])}
    d.pop("lights")
    return d


def sahne_s4(s, objdir_rel):
    """S4 with each part a mesh from an .obj file (the benchmark's form)."""
    d = _sahne_s4_head(s)
    for name, mat, _, _ in s4_parts(s):
        d["objects"].append({"type": "mesh", "name": name, "file": "%s/%s.obj" % (objdir_rel, name),
                             "material": mat or "light"})
    return d


def sahne_s4_inline(s):
    """S4 as one file: every part's triangles as `triangle` objects, named part or part/face."""
    d = _sahne_s4_head(s)
    for name, face, mat, tri in s4_triangles(s):
        d["objects"].append({"type": "triangle", "name": name + ("/" + face if face else ""),
                             "vertices": [_r(p) for p in tri], "material": mat or "light"})
    return d


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (int, float)):
        return "%.6g" % v if isinstance(v, float) else str(v)
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join("%s = %s" % (k, _toml_value(x)) for k, x in v.items()) + " }"
    raise TypeError(v)


def to_toml(d, title):
    """A scene dict as TOML: top-level values, then [render], [camera], [materials.NAME],
    [[objects]], [[lights]] in the dict's order."""
    out = ["# generated by scenes.py -- %s" % title]
    for k, v in d.items():
        if not isinstance(v, (dict, list)) or (isinstance(v, list) and v and not isinstance(v[0], dict)):
            out.append("%s = %s" % (k, _toml_value(v)))
    for k, v in d.items():
        if isinstance(v, dict) and k == "materials":
            for name, m in v.items():
                out += ["", "[materials.%s]" % name] + ["%s = %s" % (a, _toml_value(b)) for a, b in m.items()]
        elif isinstance(v, dict):
            out += ["", "[%s]" % k] + ["%s = %s" % (a, _toml_value(b)) for a, b in v.items()]
        elif isinstance(v, list) and v and isinstance(v[0], dict):
            for item in v:
                out += ["", "[[%s]]" % k] + ["%s = %s" % (a, _toml_value(b)) for a, b in item.items()]
    return "\n".join(out) + "\n"


def _write(path, text):
    with open(path, "w") as f:
        f.write(text)


def write_sahne(base, d, title, toml=True):
    """BASE.sahne.json (compact past 100 objects) and, with toml, BASE.toml."""
    with open(base + ".sahne.json", "w") as f:
        json.dump(d, f, indent=None if len(d["objects"]) > 100 else 1)
    if toml:
        _write(base + ".toml", to_toml(d, title))


CORNELL_HEADER = """\
# The Cornell box (benchmark scene S4), for the path tracer: written by
# `python3 bench/scenes.py --cornell-toml scenes/cornell.toml` from the neutral description in
# bench/scenes.py (the same scene as bench/work/scenes/S4_cornell.toml, whose parts are .obj files).
# The box [-1, 1]^3 is open towards the camera (+z); red wall at x = -1, green at x = +1; the
# light is a one-sided emitter just under the ceiling, facing down. max_depth = 7 is Mitsuba 3's
# max_depth = 8 and Cycles' max_bounces = 6. crates/sahne-testkit/tests/cornell.rs renders it.
"""


# ---------------------------------------------------------------- main ----
def generate(out, only, max_spheres=1e6, max_tris=4e6, log=print):
    """Writes the Sahne files of the scenes in `only` (a set of "S1".."S4") into `out`. The big
    S2/S3 files are written only when missing (delete them to regenerate)."""
    os.makedirs(out, exist_ok=True)
    if "S1" in only:
        write_sahne(os.path.join(out, "S1_paper"), sahne_s1(scene_s1()), "S1 paper (Whitted)")
    if "S2" in only:
        for n in S2_SIZES:
            if n > max_spheres:
                continue
            p = scene_s2(n)
            base = os.path.join(out, p["name"])
            if not os.path.exists(base + ".sahne.json") or (n <= 10000 and not os.path.exists(base + ".toml")):
                write_sahne(base, sahne_s2(p), p["name"], toml=n <= 10000)
    if "S3" in only:
        for name in S3_SIZES:
            p = scene_s3(name)
            if p["triangles"] > max_tris:
                continue
            base = os.path.join(out, p["name"])
            write_sahne(base, sahne_s3(p, p["name"] + ".obj"), p["name"])
            if not os.path.exists(base + ".obj"):
                v, t = s3_mesh(p["nu"], p["nv"])
                write_obj(base + ".obj", v, t, p["name"])
    if "S4" in only:
        s = scene_s4()
        d = os.path.join(out, "S4_parts")
        os.makedirs(d, exist_ok=True)
        for name, _, v, t in s4_parts(s):
            write_s4_obj(os.path.join(d, name + ".obj"), name, v, t)
        write_sahne(os.path.join(out, "S4_cornell"), sahne_s4(s, "S4_parts"), "S4 cornell (path)")
        _write(os.path.join(out, "S4_cornell.mitsuba.xml"), mitsuba_s4_xml(s, "S4_parts"))
    log("scenes written to %s" % out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "work", "scenes"))
    ap.add_argument("--max-spheres", type=float, default=1e6)
    ap.add_argument("--max-tris", type=float, default=4e6)
    ap.add_argument("--only", default="S1,S2,S3,S4")
    ap.add_argument("--cornell-toml", metavar="PATH",
                    help="write S4 as one TOML file of triangle objects to PATH, and nothing else")
    a = ap.parse_args()
    if a.cornell_toml:
        text = to_toml(sahne_s4_inline(scene_s4()), "S4 cornell (path), one file")
        _write(a.cornell_toml, CORNELL_HEADER + text.split("\n", 1)[1])
        print("written", a.cornell_toml)
        return 0
    generate(a.out, {s.strip().upper() for s in a.only.split(",")}, a.max_spheres, a.max_tris)
    return 0


if __name__ == "__main__":
    sys.exit(main())
