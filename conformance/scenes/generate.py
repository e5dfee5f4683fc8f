#!/usr/bin/env python3
"""Writes the conformance scenes as JSON, one file per scene, into OUTDIR.

The scenes are generated, not written by hand: the fixed-function features cross each
other (light type x LOCALVIEWER x SPECULARENABLE x material source x NORMALIZENORMALS),
then each remaining feature is varied on its own (attenuation and Range, spot cones,
several lights, LIGHTING off, pre-transformed vertices, cull, fill, depth and shade
modes, primitive types), then the stability sweep (inputs where the equations or the
rasteriser break down), the temporal scene, the tessellation series and D3DX's shapes under
each light type. A scene's name
says what it tests.

Usage: generate.py OUTDIR
"""
import json
import math
import os
import sys

# --- D3D9 values used by the scenes (d3d9types.h) ---
POINT, SPOT, DIRECTIONAL = 1, 2, 3
CULL_NONE, CULL_CW, CULL_CCW = 1, 2, 3
FILL_POINT, FILL_WIREFRAME, FILL_SOLID = 1, 2, 3
SHADE_FLAT, SHADE_GOURAUD = 1, 2
MATERIAL, COLOR1, COLOR2 = 0, 1, 2
CMP = dict(never=1, less=2, equal=3, lessequal=4, greater=5, notequal=6, greaterequal=7, always=8)


# --- Matrices (row vectors, left-handed, as D3DX) ---
def identity():
    return [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0]


def mul(a, b):
    return [sum(a[r * 4 + k] * b[k * 4 + c] for k in range(4)) for r in range(4) for c in range(4)]


def scaling(x, y, z):
    return [x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1.0]


def rotation_y(a):
    c, s = math.cos(a), math.sin(a)
    return [c, 0, -s, 0, 0, 1.0, 0, 0, s, 0, c, 0, 0, 0, 0, 1.0]


def rotation_x(a):
    c, s = math.cos(a), math.sin(a)
    return [1.0, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1.0]


def look_at(eye, at, up):
    def sub(a, b): return [a[i] - b[i] for i in range(3)]
    def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    def dot(a, b): return sum(a[i] * b[i] for i in range(3))
    def norm(a):
        n = math.sqrt(dot(a, a))
        return [x / n for x in a]
    z = norm(sub(at, eye))
    x = norm(cross(up, z))
    y = cross(z, x)
    return [x[0], y[0], z[0], 0, x[1], y[1], z[1], 0, x[2], y[2], z[2], 0,
            -dot(x, eye), -dot(y, eye), -dot(z, eye), 1.0]


def perspective(fovy, aspect, zn, zf):
    h = 1.0 / math.tan(fovy / 2)
    w = h / aspect
    return [w, 0, 0, 0, 0, h, 0, 0, 0, 0, zf / (zf - zn), 1.0, 0, 0, -zn * zf / (zf - zn), 0]


VIEW = look_at([0, 3, -5], [0, 0, 0], [0, 1, 0])
PROJ = perspective(math.pi / 4, 1.0, 1.0, 100.0)


# --- Meshes ---
def sphere(stacks=12, slices=24, radius=1.0, colors=False):
    verts, idx = [], []
    for i in range(stacks + 1):
        phi = math.pi * i / stacks
        for j in range(slices + 1):
            th = 2 * math.pi * j / slices
            n = [math.sin(phi) * math.cos(th), math.cos(phi), math.sin(phi) * math.sin(th)]
            v = {"p": [radius * c for c in n], "n": n}
            if colors:
                v["d"] = 0xFF000000 | (int(255 * j / slices) << 16) | (int(255 * i / stacks) << 8) | 0x60
                v["s"] = 0xFF000000 | (0x40 << 16) | (int(255 * (1 - j / slices)) << 8) | 0xC0
            verts.append(v)
    for i in range(stacks):
        for j in range(slices):
            a, b = i * (slices + 1) + j, (i + 1) * (slices + 1) + j
            idx += [a, a + 1, b, b, a + 1, b + 1]   # clockwise seen from outside
    return verts, idx


def cylinder(segments, colors=False):
    """The Lights tutorial's cylinder: a strip of 2 x segments vertices, radius 1, y in [-1, 1]."""
    verts = []
    for i in range(segments):
        th = 2 * math.pi * i / (segments - 1)
        n = [math.sin(th), 0.0, math.cos(th)]
        verts.append({"p": [n[0], -1.0, n[2]], "n": n})
        verts.append({"p": [n[0], 1.0, n[2]], "n": n})
    return verts


def grid(n=8, size=2.0, y=-1.0):
    """A flat square facing +y, for light patterns (spot cones, attenuation)."""
    verts, idx = [], []
    for i in range(n + 1):
        for j in range(n + 1):
            verts.append({"p": [-size + 2 * size * j / n, y, -size + 2 * size * i / n], "n": [0.0, 1.0, 0.0]})
    for i in range(n):
        for j in range(n):
            a, b = i * (n + 1) + j, (i + 1) * (n + 1) + j
            idx += [a, b, a + 1, a + 1, b, b + 1]
    return verts, idx


# --- Lights and materials ---
def light(kind, index=0, **kw):
    l = {"index": index, "type": kind, "diffuse": [1.0, 0.9, 0.8, 1.0], "specular": [1.0, 1.0, 1.0, 1.0],
         "ambient": [0.1, 0.1, 0.15, 1.0], "position": [1.5, 2.5, -2.5], "direction": [-0.3, -0.8, 0.5],
         "range": 50.0, "attenuation": [1.0, 0.05, 0.0], "theta": 0.6, "phi": 1.2, "falloff": 1.0}
    if kind == SPOT:
        l["position"] = [0.0, 3.0, -1.0]
        l["direction"] = [0.0, -1.0, 0.33]
    l.update(kw)
    return l


MATERIAL_DEFAULT = {"diffuse": [0.8, 0.7, 0.3, 1.0], "ambient": [0.5, 0.5, 0.6, 1.0],
                    "specular": [0.9, 0.9, 0.9, 1.0], "emissive": [0.05, 0.0, 0.1, 1.0], "power": 12.0}


def scene(name, category="ffp", size=(64, 64), vertices=None, indices=None, primitive="trianglelist",
          fvf=None, world=None, lights=(), material=None, states=None, **extra):
    s = {"name": name, "category": category, "size": list(size), "clear": 0xFF000000,
         "fvf": fvf or {"normal": True}, "primitive": primitive, "vertices": vertices,
         "world": world or identity(), "view": VIEW, "projection": PROJ, "lights": list(lights),
         "material": material or MATERIAL_DEFAULT, "states": states or {}}
    if indices is not None:
        s["indices"] = indices
    s.update(extra)
    return s


# Material source variants: name -> (render states, has diffuse, has specular)
SOURCES = {
    "all-material": ({"DIFFUSEMATERIALSOURCE": MATERIAL, "SPECULARMATERIALSOURCE": MATERIAL}, False, False),
    "diffuse-color1": ({"DIFFUSEMATERIALSOURCE": COLOR1}, True, False),
    "diffuse-color1-absent": ({"DIFFUSEMATERIALSOURCE": COLOR1}, False, False),
    "diffuse-color2": ({"DIFFUSEMATERIALSOURCE": COLOR2}, True, True),
    "ambient-color1": ({"AMBIENTMATERIALSOURCE": COLOR1}, True, False),
    "specular-color2": ({"SPECULARMATERIALSOURCE": COLOR2}, True, True),
    "specular-color2-absent": ({"SPECULARMATERIALSOURCE": COLOR2}, True, False),
    "emissive-color1": ({"EMISSIVEMATERIALSOURCE": COLOR1}, True, False),
    "colorvertex-off": ({"COLORVERTEX": 0, "DIFFUSEMATERIALSOURCE": COLOR1}, True, True),
}


def ffp_cross():
    out = []
    names = {POINT: "point", SPOT: "spot", DIRECTIONAL: "directional"}
    for kind in (DIRECTIONAL, POINT, SPOT):
        for lv in (1, 0):
            for spec in (1, 0):
                for src, (src_states, has_d, has_s) in SOURCES.items():
                    for normalize in (0, 1):
                        verts, idx = sphere(colors=True)
                        states = {"LOCALVIEWER": lv, "SPECULARENABLE": spec, "NORMALIZENORMALS": normalize,
                                  "AMBIENT": 0xFF202020}
                        states.update(src_states)
                        # A world scale makes NORMALIZENORMALS matter.
                        world = mul(scaling(1.3, 1.3, 1.3), rotation_y(0.4))
                        name = f"ffp_{names[kind]}_lv{lv}_spec{spec}_{src}_norm{normalize}"
                        out.append(scene(name, vertices=verts, indices=idx, world=world,
                                         fvf={"normal": True, "diffuse": has_d, "specular": has_s},
                                         lights=[light(kind)], states=states))
    return out


def one_at_a_time():
    out = []
    gv, gi = grid(12)
    for att in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [0.2, 0.3, 0.1]):
        for rng in (50.0, 2.6):
            name = f"atten_{'-'.join(str(a) for a in att)}_range{rng}"
            out.append(scene("point_" + name, vertices=gv, indices=gi,
                             lights=[light(POINT, position=[0.3, 0.5, -0.2], attenuation=att, range=rng)],
                             states={"SPECULARENABLE": 1}))
            out.append(scene("spot_" + name, vertices=gv, indices=gi,
                             lights=[light(SPOT, attenuation=att, range=rng)], states={"SPECULARENABLE": 1}))
    for theta, phi, falloff in ((0.3, 0.9, 1.0), (0.6, 1.2, 0.0), (0.6, 1.2, 4.0), (0.1, 2.5, 0.5), (1.0, 1.0, 1.0)):
        out.append(scene(f"spot_cone_theta{theta}_phi{phi}_falloff{falloff}", vertices=gv, indices=gi,
                         lights=[light(SPOT, theta=theta, phi=phi, falloff=falloff)]))
    sv, si = sphere(colors=True)
    for count in (2, 4, 8, 9):
        kinds = [DIRECTIONAL, POINT, SPOT]
        ls = []
        for k in range(count):
            a = 2 * math.pi * k / count
            ls.append(light(kinds[k % 3], index=3 * k + 1, position=[2.5 * math.cos(a), 2.0, 2.5 * math.sin(a) - 1],
                            direction=[-math.cos(a), -1.0, -math.sin(a)],
                            diffuse=[0.3 + 0.1 * (k % 3), 0.25, 0.2 + 0.05 * k, 1.0]))
        out.append(scene(f"lights_{count}_mixed_sparse_indices", vertices=sv, indices=si, lights=ls,
                         states={"SPECULARENABLE": 1}))
    out.append(scene("lights_disabled_and_undefined_type", vertices=sv, indices=si,
                     lights=[light(POINT, index=0, enabled=False), light(9, index=1), light(DIRECTIONAL, index=2)]))
    out.append(scene("lights_global_and_light_ambient_only", vertices=sv, indices=si,
                     lights=[light(POINT, diffuse=[0, 0, 0, 1], specular=[0, 0, 0, 1], ambient=[0.4, 0.2, 0.1, 1])],
                     states={"AMBIENT": 0xFF304050}))
    out.append(scene("lighting_off_vertex_colors", vertices=sv, indices=si, fvf={"normal": True, "diffuse": True,
                                                                                "specular": True},
                     states={"LIGHTING": 0, "SPECULARENABLE": 1}))
    out.append(scene("lighting_off_no_colors_is_white", vertices=sv, indices=si, states={"LIGHTING": 0}))
    out.append(scene("no_normals_ambient_only", vertices=[{"p": v["p"]} for v in sv], indices=si,
                     fvf={"normal": False}, lights=[light(POINT)], states={"AMBIENT": 0xFF405060}))
    return out


def tl(x, y, z=0.5, rhw=1.0, color=0xFFFFFFFF, specular=0):
    return {"p": [x, y, z, rhw], "d": color, "s": specular}


def raster():
    out = []
    tlfvf = {"xyzrhw": True, "diffuse": True}
    # Pre-transformed triangles with edges exactly on pixel centres: the top-left rule.
    edges = [tl(4, 4, color=0xFFFF0000), tl(20, 4, color=0xFF00FF00), tl(4, 20, color=0xFF0000FF),
             tl(20, 4, color=0xFF00FF00), tl(20, 20, color=0xFFFFFF00), tl(4, 20, color=0xFF0000FF),
             tl(24.5, 3.25, color=0xFFFFFFFF), tl(60.75, 30.5, color=0xFF808080), tl(30.125, 58.0, color=0xFF204080)]
    for cull, cname in ((CULL_NONE, "none"), (CULL_CW, "cw"), (CULL_CCW, "ccw")):
        out.append(scene(f"raster_pretransformed_cull_{cname}", category="raster", vertices=edges, fvf=tlfvf,
                         states={"CULLMODE": cull}))
    out.append(scene("raster_flat_shading_first_vertex", category="raster", vertices=edges, fvf=tlfvf,
                     states={"SHADEMODE": SHADE_FLAT, "CULLMODE": CULL_NONE}))
    out.append(scene("raster_pretransformed_perspective_rhw", category="raster", fvf=tlfvf,
                     vertices=[tl(2, 2, 0.1, 1.0, 0xFFFF0000), tl(62, 2, 0.9, 0.1, 0xFF00FF00),
                               tl(2, 62, 0.5, 0.5, 0xFF0000FF)], states={"CULLMODE": CULL_NONE}))
    sv, si = sphere(colors=True)
    out.append(scene("raster_fill_point", category="raster", vertices=sv, indices=si,
                     fvf={"normal": True, "diffuse": True}, states={"FILLMODE": FILL_POINT, "LIGHTING": 0}))
    out.append(scene("raster_fill_wireframe", category="raster", vertices=sv, indices=si,
                     fvf={"normal": True, "diffuse": True}, states={"FILLMODE": FILL_WIREFRAME, "LIGHTING": 0},
                     tolerance=24, note="a pixel where two edges meet takes the colour of the edge drawn last; "
                     "whether an edge reaches it can turn on float against double rounding of the minor axis"))
    # Depth: two interpenetrating spheres, in each comparison mode.
    a, ai = sphere(8, 16, 1.0, colors=True)
    b, bi = sphere(8, 16, 1.0)
    both = [{"p": [v["p"][0] - 0.5, v["p"][1], v["p"][2]], "n": v["n"], "d": v["d"]} for v in a] + \
           [{"p": [v["p"][0] + 0.5, v["p"][1], v["p"][2] - 0.3], "n": v["n"], "d": 0xFF30C060} for v in b]
    bidx = ai + [i + len(a) for i in bi]
    for func in ("less", "lessequal", "greater", "always", "never", "equal", "notequal", "greaterequal"):
        out.append(scene(f"depth_zfunc_{func}", category="raster", vertices=both, indices=bidx,
                         fvf={"normal": True, "diffuse": True}, states={"ZFUNC": CMP[func], "LIGHTING": 0}))
    out.append(scene("depth_zwrite_off", category="raster", vertices=both, indices=bidx,
                     fvf={"normal": True, "diffuse": True}, states={"ZWRITEENABLE": 0, "LIGHTING": 0}))
    out.append(scene("depth_disabled", category="raster", vertices=both, indices=bidx,
                     fvf={"normal": True, "diffuse": True}, states={"ZENABLE": 0, "LIGHTING": 0}))
    cv = cylinder(24)
    out.append(scene("primitive_strip_lights_cylinder", vertices=cv, primitive="trianglestrip",
                     lights=[light(DIRECTIONAL)], states={"CULLMODE": CULL_NONE},
                     world=rotation_x(0.3)))
    fan = [{"p": [0.0, 0.0, 0.0], "n": [0.0, 0.0, -1.0]}] + [
        {"p": [math.cos(a), math.sin(a), 0.0], "n": [0.3 * math.cos(a), 0.3 * math.sin(a), -1.0]}
        for a in [2 * math.pi * k / 12 for k in range(13)]]
    out.append(scene("primitive_fan_flat", vertices=fan, primitive="trianglefan", lights=[light(POINT)],
                     states={"SHADEMODE": SHADE_FLAT, "CULLMODE": CULL_NONE}))
    lines = [tl(2.5, 3.0, color=0xFFFF0000), tl(60.0, 10.5, color=0xFF00FF00), tl(10, 60, color=0xFFFFFFFF),
             tl(11.5, 2.0, color=0xFF0000FF), tl(32.0, 32.0), tl(32.0, 32.0)]
    for last in (1, 0):
        out.append(scene(f"primitive_lines_lastpixel{last}", category="raster", vertices=lines, fvf=tlfvf,
                         primitive="linelist", states={"LASTPIXEL": last}))
    out.append(scene("primitive_points", category="raster", vertices=lines, fvf=tlfvf, primitive="pointlist"))
    return out


def stability():
    """Inputs where the equations or the rasteriser break down; each note says what is expected."""
    out = []
    sv, si = sphere()
    gv, gi = grid(12)

    def case(name, note, **kw):
        kw.setdefault("vertices", sv)
        kw.setdefault("indices", si)
        out.append(scene("stability_" + name, category="stability", note=note, **kw))

    case("power0", "Power 0: (N.H)^0 = 1 where N.L > 0 and N.H > 0 (DXVK, wined3d, Nine)",
         material=dict(MATERIAL_DEFAULT, power=0.0), lights=[light(POINT)], states={"SPECULARENABLE": 1})
    case("attenuation_all_zero", "all three coefficients 0: 1/0 clamps to FLT_MAX (DXVK), colours saturate",
         lights=[light(POINT, attenuation=[0, 0, 0])], states={"SPECULARENABLE": 1})
    case("range_zero", "Range 0: every vertex is beyond it, the light gives nothing", vertices=gv, indices=gi,
         lights=[light(POINT, range=0.0)])
    # A grid vertex at (0.5, -1, 0.5) is exactly 2 from the light at (0.5, 1, 0.5): d <= Range lights it.
    case("vertex_exactly_at_range", "a vertex at exactly Range is lit (d <= Range)", vertices=gv, indices=gi,
         lights=[light(POINT, position=[0.5, 1.0, 0.5], range=2.0)])
    case("spot_theta_ge_phi", "Theta >= Phi: out of the documented range; inside cos(Phi/2) full, else none",
         vertices=gv, indices=gi, lights=[light(SPOT, theta=1.2, phi=0.8)])
    case("spot_falloff_zero", "Falloff 0: (x)^0 = 1 inside Phi", vertices=gv, indices=gi,
         lights=[light(SPOT, falloff=0.0)])
    for nscale, label in ((0.0, "zero"), (1e20, "huge"), (0.1, "short")):
        verts = [{"p": v["p"], "n": [c * nscale for c in v["n"]]} for v in sv]
        for normalize in (0, 1):
            case(f"normals_{label}_normalize{normalize}",
                 "zero normals light nothing but ambient; huge ones saturate unless normalised",
                 vertices=verts, lights=[light(DIRECTIONAL)],
                 states={"NORMALIZENORMALS": normalize, "SPECULARENABLE": 1})
    case("world_scale_zero", "a singular world matrix stands for its own inverse in the normal matrix (as on Windows)",
         world=scaling(1.0, 0.0, 1.0), lights=[light(DIRECTIONAL)], states={"SPECULARENABLE": 1})
    # A quad facing away from the camera, lit from behind it along the view direction: with
    # LOCALVIEWER FALSE, L = -V and H = 0.
    f = [0.0, -3.0 / math.sqrt(34), 5.0 / math.sqrt(34)]  # the camera's forward direction
    back = [{"p": p, "n": f} for p in ([-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [-1.0, 1.0, 0.0], [1.0, 1.0, 0.0])]
    case("half_vector_zero", "light exactly opposite the viewer (LOCALVIEWER FALSE): H = 0, no specular",
         vertices=back, indices=[0, 1, 2, 2, 1, 3], lights=[light(DIRECTIONAL, direction=[-c for c in f])],
         states={"LOCALVIEWER": 0, "SPECULARENABLE": 1, "CULLMODE": CULL_NONE})
    near = [{"p": [-1.0, -0.5, -4.5], "n": [0, 0, -1.0]}, {"p": [1.0, -0.5, -4.5], "n": [0, 0, -1.0]},
            {"p": [0.0, 0.5, -3.0], "n": [0, 0, -1.0]},
            {"p": [-2.0, -1.0, -6.0], "n": [0, 0, -1.0]}, {"p": [2.0, -1.0, -6.0], "n": [0, 0, -1.0]},
            {"p": [0.0, 1.0, 2.0], "n": [0, 0, -1.0]}]
    case("near_plane_crossing", "triangles through and behind the near plane are clipped at z = 0",
         vertices=near, indices=None, lights=[light(DIRECTIONAL)], states={"CULLMODE": CULL_NONE})
    # One vertex a hair in front of the eye's plane (w ~ 1e-7, half a unit above the eye along the
    # camera's up axis, so that the triangle's plane misses the eye), two in the scene.
    up = [0.0, 5.0 / math.sqrt(34), 3.0 / math.sqrt(34)]
    wzero = [{"p": [0.5 * up[0], 3.0 + 0.5 * up[1] - 3e-7 / math.sqrt(34), -5.0 + 0.5 * up[2] + 5e-7 / math.sqrt(34)],
              "n": [0, 0, -1.0]},
             {"p": [-1.0, -0.5, 0.0], "n": [0, 0, -1.0]}, {"p": [1.0, -0.5, 0.0], "n": [0, 0, -1.0]}]
    case("w_near_zero", "vertices with w near 0 (at the eye plane) are clipped, not divided", vertices=wzero,
         indices=None, lights=[light(DIRECTIONAL)], states={"CULLMODE": CULL_NONE})
    big = [{"p": [-1e6, -1.0, 1e6], "n": [0, 1.0, 0]}, {"p": [1e6, -1.0, 1e6], "n": [0, 1.0, 0]},
           {"p": [0.0, -1.0, -4.0], "n": [0, 1.0, 0]}]
    case("coordinates_1e6", "a triangle a million units wide: the guard band keeps it exact on screen",
         vertices=big, indices=None, lights=[light(DIRECTIONAL)], states={"CULLMODE": CULL_NONE})
    tiny = [{"p": [0.0, 0.0, 0.0], "n": [0, 0, -1.0]}, {"p": [1e-6, 0.0, 0.0], "n": [0, 0, -1.0]},
            {"p": [0.0, 1e-6, 0.0], "n": [0, 0, -1.0]}]
    case("coordinates_1e-6", "a triangle a millionth wide covers no pixel centre", vertices=tiny, indices=None,
         lights=[light(DIRECTIONAL)], states={"CULLMODE": CULL_NONE})
    nan_pos = [dict(v) for v in sv]
    for k in range(0, len(nan_pos), 7):
        nan_pos[k] = {"p": ["nan", sv[k]["p"][1], "inf"], "n": sv[k]["n"]}
    case("nan_inf_positions", "triangles with a NaN or Inf position are not drawn; the rest are",
         vertices=nan_pos, lights=[light(DIRECTIONAL)])
    nan_n = [{"p": v["p"], "n": ["nan", v["n"][1], v["n"][2]] if k % 5 == 0 else
              ["inf", v["n"][1], "-inf"] if k % 5 == 1 else v["n"]} for k, v in enumerate(sv)]
    case("nan_inf_normals", "a NaN or Inf normal lights to NaN or Inf, which saturate: never garbage",
         vertices=nan_n, lights=[light(DIRECTIONAL)], states={"SPECULARENABLE": 1})
    case("nan_material_and_light_colours", "NaN colours saturate to 0 (never garbage)",
         material=dict(MATERIAL_DEFAULT, diffuse=["nan", 0.5, 0.5, 1.0], specular=[0.5, "inf", 0.5, 1.0]),
         lights=[light(POINT, diffuse=[1.0, "nan", 1.0, 1.0])], states={"SPECULARENABLE": 1})
    sliver = [tl(2, 10), tl(62, 10.6), tl(2, 10.3), tl(30.2, 30.2), tl(30.6, 30.2), tl(30.2, 30.6),
              tl(40, 40), tl(40.001, 60), tl(40.002, 40)]
    case("sliver_and_subpixel_triangles", "slivers and sub-pixel triangles cover only the centres they contain",
         vertices=sliver, indices=None, fvf={"xyzrhw": True, "diffuse": True}, states={"CULLMODE": CULL_NONE})
    cop = [tl(4, 4, 0.5, 1, 0xFFFF0000), tl(60, 4, 0.5, 1, 0xFFFF0000), tl(4, 60, 0.5, 1, 0xFFFF0000),
           tl(4, 4, 0.5, 1, 0xFF00FF00), tl(60, 4, 0.5, 1, 0xFF00FF00), tl(4, 60, 0.5, 1, 0xFF00FF00)]
    case("coplanar_lessequal", "coplanar triangles: equal depths, the later wins with LESSEQUAL", vertices=cop,
         indices=None, fvf={"xyzrhw": True, "diffuse": True}, states={"CULLMODE": CULL_NONE})
    case("coplanar_less", "coplanar triangles: equal depths, the earlier stays with LESS", vertices=cop,
         indices=None, fvf={"xyzrhw": True, "diffuse": True}, states={"CULLMODE": CULL_NONE, "ZFUNC": CMP["less"]})
    return out


TUTORIAL_VIEW = look_at([0, 3, -5], [0, 0, 0], [0, 1, 0])


def tutorial_light(angle):
    d = [math.cos(angle), 1.0, math.sin(angle)]
    return light(DIRECTIONAL, diffuse=[1.0, 1.0, 1.0, 1.0], specular=[0, 0, 0, 0], ambient=[0, 0, 0, 0],
                 direction=d, range=1000.0, attenuation=[0, 0, 0])


TUTORIAL_MATERIAL = {"diffuse": [1.0, 1.0, 0.0, 1.0], "ambient": [1.0, 1.0, 0.0, 1.0],
                     "specular": [0, 0, 0, 0], "emissive": [0, 0, 0, 0], "power": 0.0}


def lights_scene(name, segments, size, category, frames=None, **extra):
    s = scene(name, category=category, size=size, vertices=cylinder(segments), primitive="trianglestrip",
              world=rotation_x(0.7), lights=[tutorial_light(0.6)], material=TUTORIAL_MATERIAL,
              states={"CULLMODE": CULL_NONE, "AMBIENT": 0xFF202020}, **extra)
    s["view"] = TUTORIAL_VIEW
    s["projection"] = perspective(math.pi / 4, size[0] / size[1], 1.0, 100.0)
    if frames:
        s["frames"] = [{"lights": [tutorial_light(2 * math.pi * f / frames)]} for f in range(frames)]
    return s


def series():
    out = [lights_scene("temporal_lights_360_frames", 50, (96, 72), "temporal", frames=360,
                        note="the Lights scene over 360 frames of light rotation; frame-to-frame change reported")]
    for seg in (8, 12, 16, 24, 32, 50, 64, 100, 200, 400):
        out.append(lights_scene(f"tessellation_lights_cylinder_{seg:03d}", seg, (320, 240), "tessellation",
                                ideal_cylinder={"radius": 1.0, "half_height": 1.0}))
    out.append(lights_scene("chart_lights_640x480", 50, (640, 480), "chart"))
    sv, si = sphere(24, 48)
    ls = [light([DIRECTIONAL, POINT, SPOT][k % 3], index=k,
                position=[2.5 * math.cos(k), 2.0, 2.5 * math.sin(k) - 1], direction=[-math.cos(k), -1.0, -math.sin(k)],
                diffuse=[0.2 + 0.1 * (k % 3), 0.2, 0.15 + 0.05 * k, 1.0]) for k in range(8)]
    out.append(scene("chart_8_lights_640x480", category="chart", size=(640, 480), vertices=sv, indices=si, lights=ls,
                     states={"SPECULARENABLE": 1}))
    return out


# --- The pixel pipeline: textures, stages, samplers, texgen, fog, alpha and stencil tests ---
TOP = dict(selectarg1=2, selectarg2=3, modulate=4, modulate2x=5, modulate4x=6, add=7, addsigned=8,
           addsigned2x=9, subtract=10, addsmooth=11, blenddiffusealpha=12, blendtexturealpha=13,
           blendfactoralpha=14, blendtexturealphapm=15, blendcurrentalpha=16, modulatealpha_addcolor=18,
           modulatecolor_addalpha=19, modulateinvalpha_addcolor=20, modulateinvcolor_addalpha=21,
           dotproduct3=24, multiplyadd=25, lerp=26)
TOP_DISABLE, TOP_BUMPENVMAP = 1, 22
TA_DIFFUSE, TA_CURRENT, TA_TEXTURE, TA_TFACTOR, TA_SPECULAR, TA_TEMP, TA_CONSTANT = 0, 1, 2, 3, 4, 5, 6
TA_COMPLEMENT, TA_ALPHAREPLICATE = 0x10, 0x20
ADDRESS = dict(wrap=1, mirror=2, clamp=3, border=4, mirroronce=5)
TEXF_NONE, TEXF_POINT, TEXF_LINEAR = 0, 1, 2
STENCILOP = dict(keep=1, zero=2, replace=3, incrsat=4, decrsat=5, invert=6, incr=7, decr=8)


def f32(x):
    """A float render state as its DWORD bits."""
    import struct
    return struct.unpack("<I", struct.pack("<f", x))[0]


def texture(size=8, levels=4, stage=0):
    """A texture whose texels all differ (and whose levels differ), alpha varying too."""
    out = []
    for l in range(levels):
        n = max(1, size >> l)
        lv = []
        for y in range(n):
            for x in range(n):
                r = (37 * x + 91 * y + 60 * l) % 256
                g = (255 - 29 * x + 53 * y + 90 * l) % 256
                b = (17 * x * y + 40 + 70 * l) % 256
                a = (64 + 23 * x + 41 * y + 50 * l) % 256
                lv.append(a << 24 | r << 16 | g << 8 | b)
        out.append(lv)
    return {"stage": stage, "size": [size, size], "levels": out}


def tex_quad(x0=8, y0=8, x1=40, y1=40, u0=0.0, v0=0.0, u1=1.0, v1=1.0, z=0.5, colors=None, specular=0x00000000):
    """A pre-transformed quad over pixels [x0, x1) x [y0, y1) (two triangles, clockwise)."""
    c = colors or [0xFFFF8040, 0xFF40FF80, 0xFF8040FF, 0xFFFFFFFF]
    corners = [(x0, y0, u0, v0), (x1, y0, u1, v0), (x0, y1, u0, v1), (x1, y1, u1, v1)]
    vs = [{"p": [x - 0.5, y - 0.5, z, 1.0], "d": c[i], "s": specular, "t": [u, v]} for i, (x, y, u, v) in enumerate(corners)]
    return [vs[0], vs[1], vs[2], vs[2], vs[1], vs[3]]


TEX_FVF = {"xyzrhw": True, "diffuse": True, "specular": True, "tex": 2}


def tex_scene(name, stages=None, samplers=None, states=None, textures=None, vertices=None, **kw):
    return scene(name, category=kw.pop("category", "pixel"), vertices=vertices or tex_quad(), fvf=kw.pop("fvf", TEX_FVF),
                 states=states or {}, textures=[texture()] if textures is None else textures,
                 stages=stages or [{}], samplers=samplers or [{}], **kw)


def pixel_pipeline():
    out = []
    # Every stage operation: ARG1 the texture, ARG2 the diffuse colour, ARG0 the texture factor.
    for name, op in TOP.items():
        st = {"COLOROP": op, "COLORARG1": TA_TEXTURE, "COLORARG2": TA_DIFFUSE, "COLORARG0": TA_TFACTOR,
              "ALPHAOP": op, "ALPHAARG1": TA_TEXTURE, "ALPHAARG2": TA_DIFFUSE, "ALPHAARG0": TA_TFACTOR}
        # The alpha reaches the colour through a second stage (X8R8G8B8 keeps no alpha).
        st2 = {"COLOROP": TOP["modulate"], "COLORARG1": TA_CURRENT | TA_ALPHAREPLICATE, "COLORARG2": TA_CURRENT}
        out.append(tex_scene(f"stage_op_{name}", stages=[st, st2], states={"TEXTUREFACTOR": 0x9060A0C0}))
    # Arguments and modifiers.
    sel = lambda a: {"COLOROP": TOP["selectarg1"], "COLORARG1": a}
    out.append(tex_scene("stage_arg_complement", stages=[sel(TA_TEXTURE | TA_COMPLEMENT)]))
    out.append(tex_scene("stage_arg_alphareplicate", stages=[sel(TA_TEXTURE | TA_ALPHAREPLICATE)]))
    out.append(tex_scene("stage_arg_specular", stages=[{"COLOROP": TOP["add"], "COLORARG1": TA_TEXTURE,
                                                        "COLORARG2": TA_SPECULAR}], specular_quad=True,
                         vertices=tex_quad(specular=0x00403020)))
    out.append(tex_scene("stage_arg_constant", stages=[{"COLOROP": TOP["modulate"], "COLORARG1": TA_TEXTURE,
                                                        "COLORARG2": TA_CONSTANT, "CONSTANT": 0xFF80C040}]))
    out.append(tex_scene("stage_temp_resultarg", stages=[
        {"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TEXTURE, "RESULTARG": TA_TEMP},
        {"COLOROP": TOP["selectarg1"], "COLORARG1": TA_DIFFUSE},
        {"COLOROP": TOP["lerp"], "COLORARG0": TA_TFACTOR, "COLORARG1": TA_CURRENT, "COLORARG2": TA_TEMP}],
        states={"TEXTUREFACTOR": 0xFF406080}))
    out.append(tex_scene("stage_no_texture_passes_current", textures=[],
                         stages=[{"COLOROP": TOP["modulate"], "COLORARG1": TA_TEXTURE, "COLORARG2": TA_DIFFUSE}]))
    out.append(tex_scene("stage_disable_ends_cascade",
                         stages=[{"COLOROP": 1}, {"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TFACTOR}]))
    out.append(tex_scene("stage_specular_added_after", states={"SPECULARENABLE": 1},
                         vertices=tex_quad(specular=0x00304050)))
    # Samplers: magnified (4 pixels a texel) with coordinates from -1 to 2, every address mode.
    for aname, mode in ADDRESS.items():
        for fname, filt in (("point", TEXF_POINT), ("linear", TEXF_LINEAR)):
            out.append(tex_scene(f"sampler_{fname}_{aname}", vertices=tex_quad(0, 0, 48, 48, -1.0, -1.0, 2.0, 2.0),
                                 stages=[sel(TA_TEXTURE)],
                                 samplers=[{"ADDRESSU": mode, "ADDRESSV": mode, "BORDERCOLOR": 0xFF2080FF,
                                            "MAGFILTER": filt, "MINFILTER": filt}], tolerance=2))
    # Mip levels on screen-aligned quads: 8x8 texels on 4x4 pixels (level of detail 1).
    for mname, mip in (("none", TEXF_NONE), ("point", TEXF_POINT), ("linear", TEXF_LINEAR)):
        for bias in (-0.4, 0.0, 0.7):
            out.append(tex_scene(f"sampler_mip_{mname}_bias{bias:+.1f}", vertices=tex_quad(8, 8, 12, 12),
                                 stages=[sel(TA_TEXTURE)],
                                 samplers=[{"MIPFILTER": mip, "MIPMAPLODBIAS": f32(bias), "MINFILTER": TEXF_POINT}],
                                 tolerance=2))
    out.append(tex_scene("sampler_maxmiplevel", vertices=tex_quad(8, 8, 40, 40), stages=[sel(TA_TEXTURE)],
                         samplers=[{"MIPFILTER": TEXF_POINT, "MAXMIPLEVEL": 2}]))
    # A floor receding from the eye: minification growing with distance, trilinear.
    floor_v = []
    for (x, z, u, v) in [(-2, 0.5, 0, 0), (2, 0.5, 8, 0), (-2, 12, 0, 16), (2, 12, 8, 16)]:
        floor_v.append({"p": [x, -1.0, z], "t": [u, v], "d": 0xFFFFFFFF})
    fl = [floor_v[2], floor_v[3], floor_v[0], floor_v[0], floor_v[3], floor_v[1]]
    persp = perspective(math.pi / 3, 1.0, 0.25, 50.0)
    out.append(scene("sampler_trilinear_perspective_floor", category="pixel", vertices=fl,
                     fvf={"diffuse": True, "tex": 2}, projection=persp, view=identity(),
                     states={"LIGHTING": 0, "CULLMODE": CULL_NONE}, textures=[texture()], stages=[sel(TA_TEXTURE)],
                     samplers=[{"MINFILTER": TEXF_LINEAR, "MAGFILTER": TEXF_LINEAR, "MIPFILTER": TEXF_LINEAR}],
                     tolerance=40,
                     note="lavapipe takes one level of detail per 2x2 quad and approximates it (the CPU backend "
                          "matches the reference exactly here); on this texture of all-different texels a level "
                          "of detail off by half a level moves a channel by up to 34/255"))
    # Texture coordinates generated in camera space, through a texture transform into [0, 1].
    sv, si = sphere(16, 32)
    to_unit = [0.4, 0, 0, 0, 0, -0.4, 0, 0, 0, 0, 1, 0, 0.5, 0.5, 0, 1]
    for gname, gen in (("cameraspacenormal", 1), ("cameraspaceposition", 2), ("cameraspacereflectionvector", 3),
                       ("spheremap", 4)):
        flags = 0 if gen == 4 else 2
        matrix = identity() if gen == 4 else (mul([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5.83, 1], to_unit)
                                             if gen == 2 else to_unit)
        for lv in (0, 1) if gen == 3 else (1,):
            out.append(scene(f"texgen_{gname}" + ("" if gen != 3 else f"_localviewer{lv}"), category="pixel",
                             vertices=sv, indices=si, fvf={"normal": True},
                             states={"LIGHTING": 0, "LOCALVIEWER": lv, "NORMALIZENORMALS": 1},
                             textures=[texture()],
                             stages=[{"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TEXTURE,
                                      "TEXCOORDINDEX": gen << 16, "TEXTURETRANSFORMFLAGS": flags}],
                             samplers=[{"MINFILTER": TEXF_LINEAR, "MAGFILTER": TEXF_LINEAR}],
                             texture_matrix=matrix, tolerance=3))
    # The Textures tutorial's projection: camera-space position through the projection into [0, 1], divided by w.
    proj_tex = mul(PROJ, [0.5, 0, 0, 0, 0, -0.5, 0, 0, 0, 0, 1, 0, 0.5, 0.5, 0, 1])
    out.append(scene("texgen_projected_count4", category="pixel", vertices=sv, indices=si, fvf={"normal": True},
                     states={"LIGHTING": 0}, textures=[texture()],
                     stages=[{"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TEXTURE, "TEXCOORDINDEX": 2 << 16,
                              "TEXTURETRANSFORMFLAGS": 4 | 256}],
                     samplers=[{"MINFILTER": TEXF_LINEAR, "MAGFILTER": TEXF_LINEAR}], texture_matrix=proj_tex,
                     tolerance=3))
    scroll = identity()
    scroll[8], scroll[9] = 0.25, 0.5  # 2D coordinates (u, v, 1, 0): the third row translates
    out.append(tex_scene("texture_transform_count2_scroll", stages=[dict(sel(TA_TEXTURE), TEXTURETRANSFORMFLAGS=2)],
                         fvf={"diffuse": True, "tex": 2}, projection=identity(), view=identity(),
                         vertices=[{"p": p, "t": t, "d": 0xFFFFFFFF} for p, t in
                                   [([-0.5, 0.5, 0.5], [0, 0]), ([0.5, 0.5, 0.5], [1, 0]), ([-0.5, -0.5, 0.5], [0, 1]),
                                    ([-0.5, -0.5, 0.5], [0, 1]), ([0.5, 0.5, 0.5], [1, 0]), ([0.5, -0.5, 0.5], [1, 1])]],
                         states={"LIGHTING": 0, "CULLMODE": CULL_NONE}, texture_matrix=scroll))
    # Fog: per vertex (depth, range), per pixel (from w under a perspective projection, from z
    # under an affine one), and from the specular alpha.
    fog = {"FOGENABLE": 1, "FOGCOLOR": 0xFF8090A0, "FOGSTART": f32(3.0), "FOGEND": f32(9.0), "FOGDENSITY": f32(0.2)}
    for fname, mode in (("exp", 1), ("exp2", 2), ("linear", 3)):
        for rng in (0, 1):
            out.append(scene(f"fog_vertex_{fname}" + ("_range" if rng else ""), category="pixel", vertices=sv,
                             indices=si, fvf={"normal": True}, lights=[light(DIRECTIONAL)],
                             states=dict(fog, FOGVERTEXMODE=mode, RANGEFOGENABLE=rng)))
        out.append(scene(f"fog_table_{fname}_w", category="pixel", vertices=sv, indices=si, fvf={"normal": True},
                         lights=[light(DIRECTIONAL)], states=dict(fog, FOGTABLEMODE=mode)))
    ortho = [0.4, 0, 0, 0, 0, 0.4, 0, 0, 0, 0, 0.1, 0, 0, 0, 0.1, 1]
    out.append(scene("fog_table_linear_z", category="pixel", vertices=sv, indices=si, fvf={"normal": True},
                     lights=[light(DIRECTIONAL)], projection=ortho,
                     states=dict(fog, FOGTABLEMODE=3, FOGSTART=f32(0.3), FOGEND=f32(0.7))))
    out.append(tex_scene("fog_from_specular_alpha", textures=[], vertices=tex_quad(specular=0x60000000),
                         states=dict(fog, SPECULARENABLE=1), stages=[{}]))
    # The alpha test on the texture's alpha (which steps by 23 and 41 per texel: none equals 128).
    for fname, func in CMP.items():
        out.append(tex_scene(f"alpha_test_{fname}", stages=[{"ALPHAOP": TOP["selectarg1"], "ALPHAARG1": TA_TEXTURE}],
                             states={"ALPHATESTENABLE": 1, "ALPHAREF": 128, "ALPHAFUNC": func}, exact_coverage=True))
    # The stencil test: two overlapping quads in one draw; the first writes, the second tests.
    two = tex_quad(8, 8, 32, 32) + tex_quad(20, 20, 44, 44)
    for fname, func in CMP.items():
        out.append(tex_scene(f"stencil_func_{fname}", textures=[], vertices=two, stages=[{}],
                             states={"STENCILENABLE": 1, "STENCILFUNC": func, "STENCILREF": 1,
                                     "STENCILPASS": STENCILOP["incr"], "ZENABLE": 0}))
    for oname, op in STENCILOP.items():
        # Pass writes with `op`, then EQUAL against the value the operation should have left.
        out.append(tex_scene(f"stencil_op_{oname}", textures=[], vertices=two, stages=[{}],
                             states={"STENCILENABLE": 1, "STENCILFUNC": CMP["lessequal"], "STENCILREF": 1,
                                     "STENCILPASS": op, "STENCILFAIL": STENCILOP["invert"], "STENCILMASK": 0xFE,
                                     "STENCILWRITEMASK": 0x7F, "ZENABLE": 0}))
    ccw = tex_quad(8, 8, 32, 32)
    back = tex_quad(20, 20, 44, 44)
    back = [back[0], back[2], back[1], back[3], back[5], back[4]]  # counter-clockwise
    out.append(tex_scene("stencil_two_sided", textures=[], vertices=ccw + back + tex_quad(14, 14, 38, 38), stages=[{}],
                         states={"STENCILENABLE": 1, "TWOSIDEDSTENCILMODE": 1, "STENCILFUNC": CMP["equal"],
                                 "STENCILPASS": STENCILOP["incr"], "CCW_STENCILFUNC": CMP["always"],
                                 "CCW_STENCILPASS": STENCILOP["replace"], "STENCILREF": 0, "ZENABLE": 0,
                                 "CULLMODE": CULL_NONE}))
    # Bump mapping: stage 0's signed (du, dv) through BUMPENVMAT move stage 1's coordinates.
    def bump_map(fmt):
        lv = []
        for y in range(8):
            for x in range(8):
                du = int(100 * math.sin(x * 0.8)) & 0xFF
                dv = int(90 * math.cos(y * 0.7 + x * 0.3)) & 0xFF
                lum = (40 + 25 * x + 10 * y) & 0xFF
                lv.append(du | dv << 8 | (lum << 16 if fmt == "X8L8V8U8" else 0))
        return {"stage": 0, "format": fmt, "size": [8, 8], "levels": [lv]}
    env = texture(stage=1, levels=1)
    for op, fmt in ((22, "V8U8"), (23, "X8L8V8U8")):
        out.append(tex_scene("stage_op_bumpenvmap" + ("luminance" if op == 23 else ""),
                             textures=[bump_map(fmt), env],
                             stages=[{"COLOROP": op, "COLORARG1": TA_TEXTURE, "BUMPENVMAT00": f32(0.2),
                                      "BUMPENVMAT01": f32(0.05), "BUMPENVMAT10": f32(-0.05), "BUMPENVMAT11": f32(0.15),
                                      "BUMPENVLSCALE": f32(1.5), "BUMPENVLOFFSET": f32(0.1)},
                                     {"COLOROP": TOP["modulate"], "COLORARG1": TA_TEXTURE, "COLORARG2": TA_CURRENT,
                                      "TEXCOORDINDEX": 0}],
                             samplers=[{}, {"MAGFILTER": TEXF_LINEAR, "MINFILTER": TEXF_LINEAR}], tolerance=2))
    # Depth bias: a second coplanar quad drawn over the first only when pulled forward.
    out.append(tex_scene("depth_bias_constant", textures=[], stages=[{}],
                         vertices=tex_quad(8, 8, 40, 40, z=0.5) + tex_quad(16, 16, 48, 48, z=0.5, colors=[0xFF00FF00] * 4),
                         states={"ZFUNC": CMP["less"], "DEPTHBIAS": f32(-0.0005)}))
    slope = tex_quad(8, 8, 40, 40, z=0.5)
    for i, v in enumerate(slope):
        v["p"][2] = 0.3 + 0.01 * v["p"][0]
    out.append(tex_scene("depth_bias_slope", textures=[], stages=[{}], vertices=slope,
                         states={"SLOPESCALEDEPTHBIAS": f32(2.0), "DEPTHBIAS": f32(0.001)}))
    return out


def d3dx_shapes():
    """D3DX's shapes, each under each light type, drawn with DrawSubset (the runner makes the
    mesh and gives its vertices to the reference)."""
    shapes = {"box": [1.2, 1.0, 1.4], "sphere": [1.0, 24, 16], "cylinder": [0.6, 0.35, 1.6, 20, 4],
              "torus": [0.3, 0.75, 16, 24], "polygon": [0.9, 7], "teapot": []}
    names = {POINT: "point", SPOT: "spot", DIRECTIONAL: "directional"}
    out = []
    for shape, args in shapes.items():
        size = 1.1 if shape == "teapot" else 1.6  # the teapot is about three units long
        # The polygon faces +z: turned round to face the camera.
        turn = rotation_y(math.pi + 0.7) if shape == "polygon" else rotation_y(0.7)
        world = mul(scaling(size, size, size), mul(rotation_x(0.5), turn))
        for kind in (DIRECTIONAL, POINT, SPOT):
            out.append(scene(f"shapes_{shape}_{names[kind]}", category="shapes", size=(96, 96), vertices=[],
                             world=world, lights=[light(kind)], d3dx={"shape": shape, "args": args},
                             states={"AMBIENT": 0xFF202020, "SPECULARENABLE": 1, "NORMALIZENORMALS": 1}))
    return out


def d3dx_text():
    """Lines of ID3DXFont text over a clear colour and over a lit sphere: Windows' faces mapped
    to Debian's metric-compatible ones, a cell height and an em height, regular, bold and
    italic, opaque and half-transparent colours."""
    texts = {
        "arial_cell20": dict(face="Arial", height=20, text="Hello, fixed function! 0123", color=0xFFFFFFFF),
        "times_em18_bold": dict(face="Times New Roman", height=-18, weight=700, text="Lights: F2 toggles",
                                color=0xFFFFFF00),
        "courier_em14_italic": dict(face="Courier New", height=-14, italic=True, text="fps = 59.94 {x[i]}",
                                    color=0xFF40C0FF),
        "arial_cell16_half": dict(face="Arial", height=16, text="Half transparent", color=0x80FF8040),
    }
    out = []
    for name, t in texts.items():
        t = dict(t)
        t["at"] = [4, 6]
        extra = {}
        if t["color"] >> 24 != 0xFF:
            extra = {"exact_coverage": False,
                     "note": "a glyph edge whose coverage times the colour's alpha rounds to 0 is rejected by the "
                             "sprite's alpha test on one backend and kept on the other (8-bit rounding D3D9 leaves open)"}
        out.append(scene(f"text_{name}", category="text", size=(192, 32), vertices=[], lights=[], texts=[t],
                         clear=0xFF203050, **extra))
    verts, idx = sphere(colors=False)  # text over a lit, depth-tested scene, as a HUD is drawn
    over = dict(face="Arial", height=-13, text="Over the sphere", color=0xFFFFFFFF, at=[6, 26])
    out.append(scene("text_over_sphere", category="text", size=(128, 64), vertices=verts, indices=idx,
                     lights=[light(DIRECTIONAL)], texts=[over]))
    return out


def clip_planes():
    """User clip planes (world space): a lit sphere cut by one, two and six planes, moved by
    its world matrix and seen from a turned camera; lines, points, wireframe, a textured
    quad cut through its texture coordinates, and CLIPPING off."""
    out = []
    sv, si = sphere(colors=True)
    lit = {"lights": [light(DIRECTIONAL)], "fvf": {"normal": True, "diffuse": True, "specular": True},
           "states": {"SPECULARENABLE": 1, "DIFFUSEMATERIALSOURCE": COLOR1}}

    def case(name, planes, enable, **kw):
        args = dict(lit)
        args.update(kw)
        args["states"] = dict(lit["states"], CLIPPLANEENABLE=enable, **kw.get("states", {}))
        out.append(scene("clip_" + name, category="clip", vertices=kw.pop("vertices", sv),
                         indices=kw.pop("indices", si), clipPlanes=planes,
                         **{k: v for k, v in args.items() if k not in ("vertices", "indices")}))

    case("one_plane", [[1.0, 0.3, 0.0, -0.2]], 1)
    case("two_planes", [[1.0, 0.0, 0.0, 0.1], [0.0, -1.0, 0.2, 0.35]], 3)
    case("six_planes", [[1, 0, 0, 0.7], [-1, 0, 0, 0.7], [0, 1, 0, 0.6], [0, -1, 0, 0.6], [0, 0, 1, 0.8],
                        [0.5, 0.5, -1, 0.9]], 0x3F)
    case("plane_not_enabled", [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]], 2)
    case("world_moved", [[1.0, 0.0, 0.0, -0.3]], 1, world=mul(rotation_y(0.9), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0,
                                                                                  0.4, 0.1, 0.2, 1]))
    case("camera_turned", [[0.0, 1.0, 0.5, 0.1]], 1, view=look_at([2.0, 1.5, -3.5], [0, 0, 0], [0, 1, 0]))
    case("clipping_off", [[1.0, 0.0, 0.0, 0.0]], 1, states={"CLIPPING": 0})
    case("wireframe", [[1.0, 0.3, 0.0, -0.2]], 1, states={"FILLMODE": FILL_WIREFRAME, "LIGHTING": 0},
         tolerance=40, note="as raster_fill_wireframe: where two edges meet, the edge drawn last (here with "
         "the vertex specular added, so neighbours differ more)")
    case("point_fill", [[1.0, 0.3, 0.0, -0.2]], 1, states={"FILLMODE": FILL_POINT, "LIGHTING": 0})
    # A line fan from the centre and the sphere's vertices as points.
    rays = []
    for k in range(16):
        a = 2 * math.pi * k / 16
        rays += [{"p": [0.0, 0.0, 0.0], "n": [0, 0, -1], "d": 0xFFFFFFFF},
                 {"p": [1.6 * math.cos(a), 1.6 * math.sin(a), 0.0], "n": [0, 0, -1], "d": 0xFF40C0FF}]
    out.append(scene("clip_lines", category="clip", vertices=rays, primitive="linelist",
                     fvf={"normal": True, "diffuse": True}, clipPlanes=[[1.0, -0.5, 0.0, 0.15]],
                     states={"LIGHTING": 0, "CLIPPLANEENABLE": 1}))
    # Turned a little: the sphere's rings would put points exactly on pixel edges.
    out.append(scene("clip_points", category="clip", vertices=sv, primitive="pointlist", world=rotation_y(0.37),
                     fvf={"normal": True, "diffuse": True}, clipPlanes=[[0.0, 1.0, 0.0, -0.1]],
                     states={"LIGHTING": 0, "CLIPPLANEENABLE": 1}))
    return out


def cube_texture(size=8, levels=4, stage=0, smooth=False):
    """A cube texture: six faces of `levels` levels, faces in D3DCUBEMAP_FACES order. Its
    texels all differ (face, level and place), or with `smooth` vary gently across each face
    (a tint of its own), so that a level of detail a little off moves little."""
    faces = []
    for f in range(6):
        for l in range(levels):
            n = max(1, size >> l)
            lv = []
            for y in range(n):
                for x in range(n):
                    if smooth:
                        r = (40 * f + 160 * x // n + 30 * l) % 256
                        g = (255 - 35 * f - 120 * y // n) % 256
                        b = (90 + 25 * f + 60 * (x + y) // n + 20 * l) % 256
                    else:
                        r = (37 * x + 91 * y + 60 * l + 43 * f) % 256
                        g = (255 - 29 * x + 53 * y + 90 * l + 71 * f) % 256
                        b = (17 * x * y + 40 + 70 * l + 113 * f) % 256
                    lv.append(0xFF << 24 | r << 16 | g << 8 | b)
            faces.append(lv)
    return {"stage": stage, "size": [size, size], "cube": True, "levels": faces}


def cube_maps():
    """Cube textures: directions across every face (point and linear, the linear filter
    reaching over the faces' edges), and environment mapping by texgen on a sphere and on
    D3DX's teapot: the reflection vector (with and without a local viewer, through a COUNT3
    turn), the camera-space normal, mipmapped and modulated with lighting."""
    out = []
    sel = lambda a: {"COLOROP": TOP["selectarg1"], "COLORARG1": a}
    # Clamped, as cube maps are drawn (lavapipe clamps them whatever the address modes).
    CLAMP = {"ADDRESSU": ADDRESS["clamp"], "ADDRESSV": ADDRESS["clamp"]}
    # A window onto the cube: looking along +z (or back along -z), the corners' directions
    # reach the four side faces; pre-transformed, so the directions interpolate linearly.
    corners = [(4, 4), (60, 4), (4, 60), (60, 60)]  # TL, TR, BL, BR
    for view, z in (("front", 1.0), ("back", -1.0)):
        dirs = [[-2.5 * z, 1.7, z], [2.5 * z, 1.7, z], [-2.5 * z, -1.7, z], [2.5 * z, -1.7, z]]
        quad_v = [{"p": [x - 0.5, y - 0.5, 0.5, 1.0], "d": 0xFFFFFFFF, "t": d} for (x, y), d in zip(corners, dirs)]
        quad = [quad_v[0], quad_v[1], quad_v[2], quad_v[2], quad_v[1], quad_v[3]]
        for fname, filt in (("point", TEXF_POINT), ("linear", TEXF_LINEAR)):
            out.append(scene(f"cube_directions_{view}_{fname}", category="cube", vertices=quad,
                             fvf={"xyzrhw": True, "diffuse": True, "tex": 3}, states={"CULLMODE": CULL_NONE},
                             textures=[cube_texture(8, 1)], stages=[sel(TA_TEXTURE)],
                             samplers=[dict(CLAMP, MINFILTER=filt, MAGFILTER=filt)]))
    sv, si = sphere(16, 32)
    env = {"LIGHTING": 0, "NORMALIZENORMALS": 1}
    bilinear = dict(CLAMP, MINFILTER=TEXF_LINEAR, MAGFILTER=TEXF_LINEAR)
    trilinear = dict(bilinear, MIPFILTER=TEXF_LINEAR)
    turn = rotation_y(0.8)
    for name, gen, lv, flags, matrix in (("reflection", 3, 0, 0, identity()), ("reflection_localviewer", 3, 1, 0, identity()),
                                         ("reflection_turned", 3, 1, 3, turn), ("normal", 1, 0, 0, identity())):
        out.append(scene(f"cube_{name}_sphere", category="cube", vertices=sv, indices=si, fvf={"normal": True},
                         states=dict(env, LOCALVIEWER=lv), textures=[cube_texture(16, 5, smooth=True)],
                         stages=[{"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TEXTURE,
                                  "TEXCOORDINDEX": gen << 16, "TEXTURETRANSFORMFLAGS": flags}],
                         samplers=[bilinear], texture_matrix=matrix, tolerance=3))
    # The environment-mapped teapot: lit, the reflection modulated with the lit colour.
    world = mul(scaling(1.1, 1.1, 1.1), mul(rotation_x(0.5), rotation_y(0.7)))
    out.append(scene("cube_teapot_lit_reflection", category="cube", size=(96, 96), vertices=[], world=world,
                     lights=[light(DIRECTIONAL)], d3dx={"shape": "teapot", "args": []},
                     states={"AMBIENT": 0xFF202020, "NORMALIZENORMALS": 1, "LOCALVIEWER": 1},
                     textures=[cube_texture(16, 5, smooth=True)],
                     stages=[{"COLOROP": TOP["modulate"], "COLORARG1": TA_TEXTURE, "COLORARG2": TA_DIFFUSE,
                              "TEXCOORDINDEX": 3 << 16}],
                     samplers=[trilinear], tolerance=24,
                     note="mipmapped: lavapipe takes one level of detail per 2x2 quad from its own cube "
                          "derivatives (the CPU backend matches the reference within 3/255); where the teapot's "
                          "curvature changes fast the level differs by up to half a level"))
    return out


def volume_texture(size=4, depth=4, levels=1, stage=0):
    """A volume texture whose texels all differ: `levels` levels of max(1, depth >> l) slices."""
    out = []
    for l in range(levels):
        n, d = max(1, size >> l), max(1, depth >> l)
        lv = []
        for z in range(d):
            for y in range(n):
                for x in range(n):
                    r = (61 * x + 23 * y + 97 * z + 50 * l) % 256
                    g = (255 - 47 * x + 71 * z + 80 * l) % 256
                    b = (29 * y + 89 * z + 40 + 60 * l) % 256
                    lv.append(0xFF << 24 | r << 16 | g << 8 | b)
        out.append(lv)
    return {"stage": stage, "size": [size, size, depth], "levels": out}


def volume_maps():
    """Volume textures: a quad whose third coordinate runs through the slices, point and
    linear, under each ADDRESSW; mip levels by MAXMIPLEVEL; and a sphere whose camera-space
    positions, through a COUNT3 transform into [0, 1], sample the volume (a solid texture)."""
    out = []
    sel = {"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TEXTURE}
    # (Values that put no pixel centre on a texel's edge, where float and double could part.)
    corners = [(4, 4, 0.1131, 0.2173, -0.3917), (60, 4, 0.9071, 0.0937, 0.3231), (4, 60, 0.1713, 0.8291, 0.6871),
               (60, 60, 0.8537, 0.9113, 1.4173)]
    qv = [{"p": [x - 0.5, y - 0.5, 0.5, 1.0], "d": 0xFFFFFFFF, "t": [u, v, w]} for x, y, u, v, w in corners]
    quad = [qv[0], qv[1], qv[2], qv[2], qv[1], qv[3]]
    fvf = {"xyzrhw": True, "diffuse": True, "tex": 3}
    for fname, filt in (("point", TEXF_POINT), ("linear", TEXF_LINEAR)):
        for aname in ("wrap", "clamp", "mirror"):
            # Trilinear within a level: three lerps in a row, each rounded on lavapipe.
            out.append(scene(f"volume_slices_{fname}_{aname}", category="volume", vertices=quad, fvf=fvf,
                             states={"CULLMODE": CULL_NONE}, textures=[volume_texture()], stages=[sel],
                             samplers=[{"MINFILTER": filt, "MAGFILTER": filt, "ADDRESSW": ADDRESS[aname]}],
                             tolerance=2 if filt == TEXF_LINEAR else 1))
    out.append(scene("volume_maxmiplevel", category="volume", vertices=quad, fvf=fvf, states={"CULLMODE": CULL_NONE},
                     textures=[volume_texture(8, 8, 3)], stages=[sel],
                     samplers=[{"MIPFILTER": TEXF_POINT, "MAXMIPLEVEL": 1}]))
    sv, si = sphere(16, 32)
    to_unit = [0.4, 0, 0, 0, 0, 0.4, 0, 0, 0, 0, 0.4, 0, 0.5, 0.5, -5.83 * 0.4 + 0.5, 1]
    # Linear only, as the 2D texgen scenes: point sampling of transformed positions flips
    # texels where float and double round a position across a texel's edge.
    out.append(scene("volume_solid_sphere", category="volume", vertices=sv, indices=si,
                     fvf={"normal": True}, states={"LIGHTING": 0}, textures=[volume_texture(8, 8)],
                     stages=[dict(sel, TEXCOORDINDEX=2 << 16, TEXTURETRANSFORMFLAGS=3)],
                     samplers=[{"MINFILTER": TEXF_LINEAR, "MAGFILTER": TEXF_LINEAR}], texture_matrix=to_unit,
                     tolerance=3))
    return out


def points():
    """Points: D3DRS_POINTSIZE, each vertex's PSIZE clamped by POINTSIZE_MIN/MAX,
    POINTSCALEENABLE by the eye distance, point sprites with a texture across each square,
    pre-transformed points with PSIZE. (Centres and squares' edges lie at least 1/100 pixel
    from pixel centres: lavapipe snaps points to 1/256 pixel, and an edge on a centre falls
    either way.)"""
    out = []
    grid_pts = []
    for i in range(5):
        for j in range(5):
            x, y = -0.7933 + 0.4 * j + 0.013 * i, -0.7948 + 0.4 * i + 0.021 * j
            grid_pts.append({"p": [x, y, 0.3 + 0.1 * i], "d": 0xFF000000 | (50 * j + 30) << 16 | (50 * i + 30) << 8 | 0xA0,
                             "ps": 1.0 + 3.7 * (i + j)})
    flat = {"LIGHTING": 0, "CULLMODE": CULL_NONE}
    ident = identity()
    for name, states, psize in (("size_state_5", {"POINTSIZE": f32(5.0)}, False),
                                ("size_state_4", {"POINTSIZE": f32(4.0)}, False),
                                ("psize_clamped", {"POINTSIZE_MIN": f32(3.0), "POINTSIZE_MAX": f32(12.0)}, True),
                                ("psize_past_caps", {}, True)):
        out.append(scene(f"points_{name}", category="points", vertices=grid_pts, primitive="pointlist",
                         fvf={"diffuse": True, "psize": psize}, world=ident, view=ident, projection=ident,
                         states=dict(flat, **states)))
    # Scaled by distance: C = 1, so the size is height x size / d, under a perspective camera.
    depth_pts = []
    for k in range(12):
        depth_pts.append({"p": [-1.6 + 0.29 * k, 0.2 * math.sin(k), 1.0 + 0.7 * k], "d": 0xFFFFC040 - 0x1500 * k})
    persp = perspective(math.pi / 3, 1.0, 0.25, 50.0)
    out.append(scene("points_scaled_by_distance", category="points", vertices=depth_pts, primitive="pointlist",
                     fvf={"diffuse": True}, world=ident, view=ident, projection=persp,
                     states=dict(flat, POINTSIZE=f32(0.7), POINTSCALEENABLE=1, POINTSCALE_A=0, POINTSCALE_B=0,
                                 POINTSCALE_C=f32(1.0))))
    # Sprites: the texture across each square (point sampled), sizes from PSIZE.
    out.append(scene("points_sprites_textured", category="points", vertices=grid_pts, primitive="pointlist",
                     fvf={"diffuse": True, "psize": True}, world=ident, view=ident, projection=ident,
                     states=dict(flat, POINTSPRITEENABLE=1), textures=[texture(8, 1)],
                     stages=[{"COLOROP": TOP["modulate"], "COLORARG1": TA_TEXTURE, "COLORARG2": TA_DIFFUSE}],
                     samplers=[{}]))
    out.append(scene("points_sprites_scaled", category="points", vertices=depth_pts, primitive="pointlist",
                     fvf={"diffuse": True}, world=ident, view=ident, projection=persp, textures=[texture(8, 1)],
                     stages=[{"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TEXTURE}], samplers=[{}],
                     states=dict(flat, POINTSIZE=f32(0.9), POINTSCALEENABLE=1, POINTSCALE_A=0, POINTSCALE_B=0,
                                 POINTSCALE_C=f32(1.0), POINTSPRITEENABLE=1)))
    # Pre-transformed, with PSIZE (no scaling for XYZRHW).
    tl_pts = [{"p": [6.37 + 7.1 * k, 9.41 + 4.3 * k, 0.5, 1.0], "d": 0xFF20E0A0, "ps": 2.0 + k} for k in range(8)]
    out.append(scene("points_pretransformed_psize", category="points", vertices=tl_pts, primitive="pointlist",
                     fvf={"xyzrhw": True, "diffuse": True, "psize": True},
                     states=dict(flat, POINTSCALEENABLE=1)))
    return out


def variants(scenes, chosen, category, field, values):
    """Copies of the chosen scenes, one for each value of `field`, named category_value_name."""
    by_name = {s["name"]: s for s in scenes}
    out = []
    for name in chosen:
        for value in values:
            s = json.loads(json.dumps(by_name[name]))
            s["name"] = f"{category}_{value}_{name}"
            s["category"] = category
            s[field] = value
            out.append(s)
    return out


def streams(scenes):
    """Scenes of the other categories drawn again through vertex declarations: over three
    streams, and packed in declaration types (SHORT4N normals, UBYTE4N diffuse, FLOAT4
    specular). The reference reads the vertices as it always does."""
    return variants(scenes, ["ffp_spot_lv1_spec1_specular-color2_norm1", "ffp_point_lv0_spec1_diffuse-color1_norm0",
                             "lights_8_mixed_sparse_indices", "lighting_off_vertex_colors", "fog_from_specular_alpha",
                             "stage_op_modulate", "stage_arg_specular",
                             "texgen_cameraspacereflectionvector_localviewer1", "sampler_trilinear_perspective_floor"],
                    "streams", "streams", ("three", "packed"))


def vertex_blending():
    """Vertex blending: a lit sphere whose vertices are weighted between two, three and four
    world matrices (rotations, a scale, a translation; the weights vary over the sphere), the
    normals blended with them (lighting and camera-space-normal texgen show them), and a
    tube bent at its middle by two bones, the textbook skinned arm."""
    out = []
    sv, si = sphere(16, 32)
    def rot_z(a):
        c, s_ = math.cos(a), math.sin(a)
        return [c, s_, 0, 0, -s_, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    mats = [rotation_y(0.4), mul(rot_z(0.5), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.3, 0.1, 0, 1]),
            scaling(0.6, 1.3, 0.8), mul(rotation_x(-0.6), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -0.2, -0.2, 0.1, 1])]
    lit = {"AMBIENT": 0xFF202020, "SPECULARENABLE": 1, "NORMALIZENORMALS": 1}
    for n in (2, 3, 4):
        verts = json.loads(json.dumps(sv))
        for v in verts:
            x, y, z = v["p"]
            w = [0.5 + 0.5 * x, 0.25 + 0.25 * y, 0.2 + 0.1 * z][:n - 1]  # the last matrix gets the rest
            v["b"] = w
        out.append(scene(f"blend_{n - 1}_weights_lit", category="blend", vertices=verts, indices=si,
                         fvf={"normal": True}, lights=[light(DIRECTIONAL), light(POINT, 1)], states=lit,
                         blend_matrices=mats[:n]))
    verts = json.loads(json.dumps(sv))
    for v in verts:
        v["b"] = [0.5 + 0.5 * v["p"][1]]
    to_unit = [0.4, 0, 0, 0, 0, -0.4, 0, 0, 0, 0, 1, 0, 0.5, 0.5, 0, 1]
    out.append(scene("blend_1_weight_normal_texgen", category="blend", vertices=verts, indices=si,
                     fvf={"normal": True}, states={"LIGHTING": 0, "NORMALIZENORMALS": 1}, textures=[texture()],
                     stages=[{"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TEXTURE, "TEXCOORDINDEX": 1 << 16,
                              "TEXTURETRANSFORMFLAGS": 2}],
                     samplers=[{"MINFILTER": TEXF_LINEAR, "MAGFILTER": TEXF_LINEAR}], texture_matrix=to_unit,
                     blend_matrices=mats[:2], tolerance=3))
    # The arm: a tube along x from -1.5 to 1.5, weighted from the shoulder bone (x < 0) to
    # the elbow bone, bent 50 degrees at x = 0.
    rings, seg = 12, 16
    arm, ai = [], []
    for i in range(rings + 1):
        x = -1.5 + 3.0 * i / rings
        for j in range(seg + 1):
            th = 2 * math.pi * j / seg
            n = [0.0, math.cos(th), math.sin(th)]
            w = min(1.0, max(0.0, 0.5 - x / 1.0))  # 1 at the shoulder, 0 past the elbow
            arm.append({"p": [x, 0.35 * n[1], 0.35 * n[2]], "n": n, "b": [w]})
    for i in range(rings):
        for j in range(seg):
            a, b = i * (seg + 1) + j, (i + 1) * (seg + 1) + j
            ai += [a, b, a + 1, a + 1, b, b + 1]
    bend = rot_z(0.87)
    out.append(scene("blend_skinned_arm", category="blend", vertices=arm, indices=ai, fvf={"normal": True},
                     lights=[light(DIRECTIONAL)], states=lit, blend_matrices=[identity(), bend]))
    return out


def state_blocks(scenes):
    """Scenes of the other categories with their states set through state blocks: recorded
    between BeginStateBlock and EndStateBlock then applied, and captured (D3DSBT_ALL) then
    applied over spoiled states. The reference reads the states as they are."""
    return variants(scenes, ["ffp_spot_lv1_spec1_specular-color2_norm1", "lights_8_mixed_sparse_indices",
                             "fog_from_specular_alpha", "stage_op_modulate",
                             "texgen_cameraspacereflectionvector_localviewer1", "clip_two_planes",
                             "cube_reflection_turned_sphere", "volume_solid_sphere"],
                    "stateblock", "state_block", ("recorded", "captured"))


def drawn_textures():
    """Textures drawn into, then sampled: a render-target texture holding a lit sphere
    (X8R8G8B8, drawn through SetRenderTarget), on a quad point-sampled, and bilinear
    modulated with the quad's colours; a depth-stencil texture holding the same sphere's
    depth, on a quad whose third coordinate runs across the sphere's depths: the shadow test
    point-sampled, bilinear (2x2 percentage-closer), and beyond the edge with a border."""
    out = []
    sv, si = sphere(16, 32)
    lit = scene("drawn_lit_sphere", category="drawn", size=(32, 32), vertices=sv, indices=si,
                lights=[light(DIRECTIONAL)], states={"AMBIENT": 0xFF202020, "SPECULARENABLE": 1})
    lit["clear"] = 0xFF203048
    sel = {"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TEXTURE}
    point = {"MINFILTER": TEXF_POINT, "MAGFILTER": TEXF_POINT}
    bilinear = {"MINFILTER": TEXF_LINEAR, "MAGFILTER": TEXF_LINEAR,
                "ADDRESSU": ADDRESS["clamp"], "ADDRESSV": ADDRESS["clamp"]}
    target = {"stage": 0, "format": "X8R8G8B8", "size": [32, 32], "drawn": lit}
    # (Coordinates that put no pixel centre on a texel's edge, where float and double could part.)
    quad = tex_quad(4, 4, 60, 60, 0.0123, 0.0071, 0.9917, 0.9953)
    out.append(tex_scene("rendertarget_texture_point", textures=[target], stages=[sel], samplers=[point],
                         vertices=quad, category="drawn"))
    out.append(tex_scene("rendertarget_texture_linear_modulated", textures=[target],
                         stages=[{"COLOROP": TOP["modulate"], "COLORARG1": TA_TEXTURE, "COLORARG2": TA_DIFFUSE}],
                         samplers=[bilinear], vertices=quad, category="drawn", tolerance=2))
    # The sphere's front lies at depths of about 0.80 to 0.83 (1 where it is not): the
    # reference depth runs from 0.7951 at the left to 0.8282 at the right, down the quad alike.
    depth = {"stage": 0, "format": "D24S8", "size": [32, 32], "drawn": lit}
    corners = [(4, 4, 0.0123, 0.0071, 0.7951), (60, 4, 0.9917, 0.0071, 0.8282), (4, 60, 0.0123, 0.9953, 0.7951),
               (60, 60, 0.9917, 0.9953, 0.8282)]
    qv = [{"p": [x - 0.5, y - 0.5, 0.5, 1.0], "d": 0xFFFFFFFF, "t": [u, v, r]} for x, y, u, v, r in corners]
    quad = [qv[0], qv[1], qv[2], qv[2], qv[1], qv[3]]
    fvf = {"xyzrhw": True, "diffuse": True, "tex": 3}
    for fname, filt in (("point", point), ("linear", bilinear)):
        out.append(scene(f"depth_texture_shadow_test_{fname}", category="drawn", vertices=quad, fvf=fvf,
                         states={"CULLMODE": CULL_NONE}, textures=[depth], stages=[sel], samplers=[filt]))
    # Past the map's edge: the border colour's red is the depth there (0x80: about 0.5).
    wide = [dict(v, t=[v["t"][0] * 1.57 - 0.27, v["t"][1] * 1.57 - 0.27, v["t"][2]]) for v in quad]
    out.append(scene("depth_texture_shadow_test_border", category="drawn", vertices=wide, fvf=fvf,
                     states={"CULLMODE": CULL_NONE}, textures=[depth], stages=[sel],
                     samplers=[dict(point, ADDRESSU=ADDRESS["border"], ADDRESSV=ADDRESS["border"],
                                    BORDERCOLOR=0xFF80FFFF)]))
    return out


# --- Windows' own answers: cases of Wine's Direct3D 9 visual tests (dlls/d3d9/tests/visual.c) ---
# Each scene redraws one of the test's draws as the test sets it up (640 x 480, its matrices,
# states and vertices) with the pixels the test reads and the colours Windows' drivers give
# there, within the test's tolerance; "source" names the test and the case.
ZERO_MATERIAL = {"diffuse": [0.0, 0.0, 0.0, 0.0], "ambient": [0.0, 0.0, 0.0, 0.0], "specular": [0.0, 0.0, 0.0, 0.0],
                 "emissive": [0.0, 0.0, 0.0, 0.0], "power": 0.0}
# What LightEnable gives a light never set: white diffuse along +z.
DEFAULT_LIGHT = {"index": 0, "type": DIRECTIONAL, "diffuse": [1.0, 1.0, 1.0, 0.0], "specular": [0.0, 0.0, 0.0, 0.0],
                 "ambient": [0.0, 0.0, 0.0, 0.0], "position": [0.0, 0.0, 0.0], "direction": [0.0, 0.0, 1.0],
                 "range": 0.0, "attenuation": [0.0, 0.0, 0.0], "theta": 0.0, "phi": 0.0, "falloff": 0.0}
WINE_STATES = {"CLIPPING": 0, "ZENABLE": 0, "FOGENABLE": 0, "STENCILENABLE": 0, "CULLMODE": CULL_NONE}
# The quarters of the screen the tests draw their quads in (x, y before the identity
# transforms), each in the tests' vertex order for indices 0, 1, 2, 2, 3, 0.
LOWER_LEFT = ((-1.0, -1.0), (-1.0, 0.0), (0.0, 0.0), (0.0, -1.0))
UPPER_LEFT = ((-1.0, 0.0), (-1.0, 1.0), (0.0, 1.0), (0.0, 0.0))
LOWER_RIGHT = ((0.0, -1.0), (0.0, 0.0), (1.0, 0.0), (1.0, -1.0))
UPPER_RIGHT = ((0.0, 0.0), (0.0, 1.0), (1.0, 1.0), (1.0, 0.0))
# The tests' full-screen quad, in their strip order.
FULL_SCREEN = ((-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0))


def full_screen_strip(z=0.1, **fields):
    """FULL_SCREEN's vertices at depth z, each with the same other fields (colour "d", ...)."""
    return [{"p": [x, y, z], **fields} for x, y in FULL_SCREEN]


def windows(name, source, probes, vertices, indices=None, primitive="trianglelist", fvf=None, world=None,
            lights=(), material=None, states=None, clear=0xFFFFFFFF, projection=None, **extra):
    st = dict(WINE_STATES)
    st.update(states or {})
    s = scene("windows_" + name, category="windows", size=(640, 480), vertices=vertices, indices=indices,
              primitive=primitive, fvf=fvf, world=world, lights=lights, material=material or ZERO_MATERIAL,
              states=st, view=identity(), projection=projection or identity(), clear=clear,
              source="visual.c " + source, probes=[list(p) for p in probes], **extra)
    return s


def windows_lighting():
    out = []
    quad = [0, 1, 2, 2, 3, 0]

    def q(corners, color, normal=None):
        return [dict({"p": list(c), "d": color}, **({"n": list(normal)} if normal else {})) for c in corners]

    def at(quarter, z=0.1):
        return [(x, y, z) for x, y in quarter]
    lower_left, upper_left, lower_right, upper_right = (at(LOWER_LEFT), at(UPPER_LEFT), at(LOWER_RIGHT),
                                                        at(UPPER_RIGHT))
    # Without lights: unlit quads keep their colour, lit ones are black.
    for name, corners, color, normal, lit, probe, want in (
            ("unlit_no_normals", lower_left, 0xFFFF0000, None, 0, (160, 360), 0xFF0000),
            ("lit_no_normals", upper_left, 0xFF00FF00, None, 1, (160, 120), 0x000000),
            ("unlit_normals", lower_right, 0xFF0000FF, (1.0, 1.0, 1.0), 0, (480, 360), 0x0000FF),
            ("lit_normals", upper_right, 0xFFFFFF00, (1.0, 1.0, 1.0), 1, (480, 120), 0x000000)):
        out.append(windows(f"lighting_{name}", f"lighting_test: {name.replace('_', ' ')}", [(*probe, want, 0)],
                           q(corners, color, normal), quad, fvf={"normal": normal is not None, "diffuse": True},
                           states={"LIGHTING": lit}))
    # The default light through four world matrices: identity, singular, a rotation with a
    # translation, and a non-affine one (whose normal matrix takes the normal to zero).
    nquad = q(([-1.0, -1.0, 0.0], [-1.0, 1.0, 0.0], [1.0, 1.0, 0.0], [1.0, -1.0, 0.0]), 0xFF0000FF, (0.0, 0.0, -1.0))
    rotated = q(([-10.0, -11.0, 11.0], [-10.0, -9.0, 11.0], [-10.0, -9.0, 9.0], [-10.0, -11.0, 9.0]), 0xFF0000FF,
                (-1.0, 0.0, 0.0))
    translated = q(([-11.0, -11.0, -10.0], [-11.0, -9.0, -10.0], [-9.0, -9.0, -10.0], [-9.0, -11.0, -10.0]),
                   0xFF0000FF, (0.0, 0.0, -1.0))
    singular = [1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.5, 1.0]
    transf = [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 10.0, 10.0, 10.0, 1.0]
    nonaffine = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, -1.0, 10.0, 10.0, 10.0, 0.0]
    for name, world, verts, want in (("identity", identity(), nquad, 0x0000FF), ("singular_world", singular, nquad, 0x0000FF),
                                     ("transformed_world", transf, rotated, 0x0000FF),
                                     ("nonaffine_world", nonaffine, translated, 0x000000)):
        out.append(windows(f"lighting_default_light_{name}", f"lighting_test: lit quad, {name.replace('_', ' ')}",
                           [(320, 240, want, 0)], verts, quad, fvf={"normal": True, "diffuse": True}, world=world,
                           lights=[DEFAULT_LIGHT]))
    # Lit without a normal, the material's diffuse alpha (1) as the vertex alpha, shown by
    # ALPHAREPLICATE: white, whatever the vertices' 0x80 alpha.
    strip = [{"p": [-1.0, -1.0, 0.1], "d": 0x8000FF00}, {"p": [1.0, -1.0, 0.1], "d": 0x80000000},
             {"p": [-1.0, 1.0, 0.1], "d": 0x8000FF00}, {"p": [1.0, 1.0, 0.1], "d": 0x80000000}]
    mat = dict(ZERO_MATERIAL, diffuse=[0.0, 0.0, 0.0, 1.0])
    out.append(windows("lighting_material_alpha", "lighting_test: lit vertex alpha", [(320, 240, 0xFFFFFF, 0)], strip,
                       primitive="trianglestrip", fvf={"normal": False, "diffuse": True}, material=mat,
                       states={"DIFFUSEMATERIALSOURCE": MATERIAL, "SPECULARMATERIALSOURCE": MATERIAL},
                       stages=[{"COLOROP": TOP["selectarg1"], "COLORARG1": TA_DIFFUSE | TA_ALPHAREPLICATE}]))
    return out


def windows_fog():
    out = []
    quad = [0, 1, 2, 2, 3, 0]

    def q(corners, z, diffuse=0xFFFF0000, specular=0xFF000000):
        return [{"p": [x, y, z], "d": diffuse, "s": specular} for x, y in corners]
    lower_left, upper_left = LOWER_LEFT, UPPER_LEFT
    un1, un2, un3 = q(lower_left, 0.1), q(upper_left, 1.0), q(FULL_SCREEN, 0.5)
    far1, far2 = q(lower_left, 0.5), q(upper_left, 1.5)

    def t(corners):
        return [{"p": [x, y, 1.0, 1.0], "d": 0xFFFFFF00, "s": 0xFF000000} for x, y in corners]
    tr1 = t(((320.0, 0.0), (640.0, 0.0), (640.0, 240.0), (320.0, 240.0)))
    tr2 = t(((320.0, 240.0), (640.0, 240.0), (640.0, 480.0), (320.0, 480.0)))
    rev = []
    for corners, z in ((LOWER_LEFT, 0.1), (LOWER_RIGHT, 0.9), (UPPER_RIGHT, 0.4), (UPPER_LEFT, 0.7)):
        rev += [{"p": [x, y, z], "d": 0x000000FF} for x, y in corners]
    rev_idx = [i + 4 * k for k in range(4) for i in quad]
    NONE, LINEAR = 0, 3
    fog = {"ZENABLE": 0, "LIGHTING": 0, "FOGENABLE": 1, "FOGCOLOR": 0xFF00FF00, "CLIPPING": 1, "CULLMODE": CULL_CCW}
    xyz = {"normal": False, "diffuse": True, "specular": True}
    xyzrhw = {"xyzrhw": True, "diffuse": True, "specular": True}
    translate_z = lambda z: [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, z, 1.0]
    ortho = [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, -1.0, 1.0]

    def case(name, what, probes, verts, vertex, table, start, end, fvf=xyz, primitive="trianglelist", indices=quad,
             clear=0xFFFF00FF, states=None, **kw):
        st = dict(fog, FOGVERTEXMODE=vertex, FOGTABLEMODE=table, FOGSTART=f32(start), FOGEND=f32(end))
        st.update(states or {})
        out.append(windows(f"fog_{name}", f"fog_test: {what}", probes, verts, indices if primitive == "trianglelist" else None,
                           primitive=primitive, fvf=fvf, states=st, clear=clear, **kw))
    case("none_specular_alpha", "untransformed, no vertex or table fog: the specular alpha",
         [(160, 360, 0xFF0000, 0)], un1, NONE, NONE, 0.0, 1.0)
    case("vertex_linear_z", "untransformed, linear vertex fog from z", [(160, 120, 0x00FF00, 1)], un2, LINEAR, NONE, 0.0, 1.0)
    case("transformed_vertex_linear", "transformed, vertex fog: the specular alpha", [(480, 120, 0xFFFF00, 0)], tr1,
         LINEAR, NONE, 0.0, 1.0, fvf=xyzrhw)
    case("transformed_table_linear", "transformed, table fog from z", [(480, 360, 0x00FF00, 1)], tr2, LINEAR, LINEAR,
         0.0, 1.0, fvf=xyzrhw)
    case("start_equals_end_near", "FOGSTART == FOGEND, z = 0.1: all fog", [(160, 360, 0x00FF00, 1)], un1, LINEAR, NONE,
         512.0, 512.0, clear=0xFF0000FF)
    case("start_equals_end_far", "FOGSTART == FOGEND, z = 1.0: all fog", [(160, 120, 0x00FF00, 1)], un2, LINEAR, NONE,
         512.0, 512.0, clear=0xFF0000FF)
    case("start_equals_end_transformed", "FOGSTART == FOGEND, transformed: the specular alpha",
         [(480, 120, 0xFFFF00, 0)], tr1, LINEAR, NONE, 512.0, 512.0, fvf=xyzrhw, clear=0xFF0000FF)
    case("reversed_vertex", "reversed vertex fog (start 0.8, end 0.2)",
         [(160, 360, 0x00FF00, 1), (160, 120, 0x002BD4, 2), (480, 120, 0x00AA55, 2), (480, 360, 0x0000FF, 0)], rev,
         LINEAR, NONE, 0.8, 0.2, fvf={"normal": False, "diffuse": True}, indices=rev_idx, clear=0xFFFF0000)
    case("table_world_near", "table fog through a world matrix: unfogged", [(160, 360, 0xFF0000, 4)], far1, NONE,
         LINEAR, 0.0, 1.0, world=translate_z(-0.5))
    case("table_world_far", "table fog through a world matrix: fogged out", [(160, 120, 0x00FF00, 1)], far2, NONE,
         LINEAR, 0.0, 1.0, world=translate_z(-0.5))
    case("table_ortho_near", "table fog, orthogonal projection: partly fogged", [(160, 360, 0xE51900, 4)], un1, NONE,
         LINEAR, 0.0, 1.0, world=translate_z(1.0), projection=ortho)
    case("table_ortho_far", "table fog, orthogonal projection: fogged out", [(160, 120, 0x00FF00, 1)], un2, NONE,
         LINEAR, 0.0, 1.0, world=translate_z(1.0), projection=ortho)
    corners = [(10, 10), (630, 10), (10, 470), (630, 470)]
    case("range_table", "RANGEFOGENABLE with table fog: z, not the range", [(x, y, 0xFF0000, 0) for x, y in corners],
         un3, NONE, LINEAR, 0.75, 0.75001, primitive="trianglestrip", states={"RANGEFOGENABLE": 1})
    case("range_vertex", "RANGEFOGENABLE with vertex fog: the range", [(x, y, 0x00FF00, 1) for x, y in corners],
         un3, LINEAR, NONE, 0.75, 0.75001, primitive="trianglestrip", states={"RANGEFOGENABLE": 1})
    return out


def windows_fog_more():
    out = []
    NONE, EXP, LINEAR = 0, 1, 3
    # test_fog_interpolation: the fog factor (from the specular alpha or vertex fog) is
    # interpolated across the quad in FLAT shading too; table fog is per pixel.
    strip = [{"p": [-1.0, -1.0, 0.0], "d": 0xFFFF0000, "s": 0xFF000000}, {"p": [-1.0, 1.0, 0.0], "d": 0xFFFF0000, "s": 0xFF000000},
             {"p": [1.0, -1.0, 1.0], "d": 0xFFFF0000, "s": 0x00000000}, {"p": [1.0, 1.0, 1.0], "d": 0xFFFF0000, "s": 0x00000000}]
    for i, (vfog, tfog, shade, middle) in enumerate(((NONE, NONE, SHADE_FLAT, 0x007F80), (NONE, NONE, SHADE_GOURAUD, 0x007F80),
                                                     (EXP, NONE, SHADE_FLAT, 0x007F80), (EXP, NONE, SHADE_GOURAUD, 0x007F80),
                                                     (NONE, EXP, SHADE_FLAT, 0x00EA15), (NONE, EXP, SHADE_GOURAUD, 0x00EA15),
                                                     (EXP, EXP, SHADE_FLAT, 0x00EA15), (EXP, EXP, SHADE_GOURAUD, 0x00EA15))):
        names = {NONE: "none", EXP: "exp"}
        name = f"vertex_{names[vfog]}_table_{names[tfog]}_{'flat' if shade == SHADE_FLAT else 'gouraud'}"
        out.append(windows(f"fog_interpolation_{name}", f"test_fog_interpolation: case {i}",
                           [(0, 240, 0x0000FF, 2), (320, 240, middle, 2), (639, 240, 0x00FD02, 2)], strip,
                           primitive="trianglestrip", fvf={"normal": False, "diffuse": True, "specular": True},
                           clear=0x00808080, stages=[{"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TFACTOR}],
                           states={"LIGHTING": 0, "ZENABLE": 0, "FOGENABLE": 1, "FOGCOLOR": 0x0000FF00,
                                   "FOGDENSITY": f32(5.0), "TEXTUREFACTOR": 0x000000FF, "SHADEMODE": shade,
                                   "FOGVERTEXMODE": vfog, "FOGTABLEMODE": tfog, "CLIPPING": 1, "CULLMODE": CULL_CCW}))
    # test_negative_fixedfunction_fog: a negative z. Table fog takes it as it is (GeForce 8
    # and later take its absolute value: Wine marks that broken()); vertex fog takes the
    # absolute value of the camera-space z before the equation, on every GPU.
    tquad = [{"p": [x, y, -0.5, 1.0], "d": 0xFFFF0000} for x, y in ((0.0, 0.0), (640.0, 0.0), (0.0, 480.0), (640.0, 480.0))]
    quad = full_screen_strip(-0.5, d=0xFFFF0000)
    zero = [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1.0]
    for i, (name, verts, fvf, proj, start, end, vfog, tfog, want) in enumerate((
            ("table_rhw", tquad, {"xyzrhw": True, "diffuse": True}, identity(), 0.0, 1.0, NONE, LINEAR, 0xFF0000),
            ("table_rhw_negative_range", tquad, {"xyzrhw": True, "diffuse": True}, identity(), -1.0, 0.0, NONE, LINEAR,
             0x808000),
            ("vertex_linear", quad, {"normal": False, "diffuse": True}, zero, 0.0, 1.0, LINEAR, NONE, 0x808000),
            ("vertex_linear_negative_range", quad, {"normal": False, "diffuse": True}, zero, -1.0, 0.0, LINEAR, NONE,
             0x00FF00),
            ("vertex_exp", quad, {"normal": False, "diffuse": True}, zero, 0.0, 1.0, EXP, NONE, 0x9B6400))):
        out.append(windows(f"fog_negative_z_{name}", f"test_negative_fixedfunction_fog: case {i}", [(320, 240, want, 2)],
                           verts, primitive="trianglestrip", fvf=fvf, projection=proj, clear=0xFF0000FF,
                           states={"LIGHTING": 0, "ZENABLE": 0, "FOGENABLE": 1, "FOGCOLOR": 0x0000FF00, "CLIPPING": 0,
                                   "CULLMODE": CULL_CCW, "FOGSTART": f32(start), "FOGEND": f32(end),
                                   "FOGVERTEXMODE": vfog, "FOGTABLEMODE": tfog}))
    # test_table_fog_zw: table fog on pre-transformed vertices takes z, whatever the rhw (0
    # too) and the depth test.
    for i, (z, w, ztest, want) in enumerate(((0.7, 0.0, 1, 0x4CB200), (0.7, 0.0, 0, 0x4CB200), (0.7, 0.3, 1, 0x4CB200),
                                            (0.7, 0.3, 0, 0x4CB200), (0.7, 3.0, 1, 0x4CB200), (0.7, 3.0, 0, 0x4CB200),
                                            (0.3, 0.0, 1, 0xB24C00), (0.3, 0.0, 0, 0xB24C00))):
        verts = [{"p": [x, y, z, w], "d": 0xFFFF0000} for x, y in ((0.0, 0.0), (640.0, 0.0), (0.0, 480.0), (640.0, 480.0))]
        out.append(windows(f"fog_table_zw_z{z}_rhw{w}_ztest{ztest}", f"test_table_fog_zw: case {i}", [(320, 240, want, 2)],
                           verts, primitive="trianglestrip", fvf={"xyzrhw": True, "diffuse": True}, clear=0xFF0000FF,
                           states={"LIGHTING": 0, "FOGENABLE": 1, "FOGCOLOR": 0x0000FF00, "CLIPPING": 0,
                                   "CULLMODE": CULL_CCW, "FOGTABLEMODE": LINEAR, "ZENABLE": ztest}))
    return out


def windows_specular():
    side = 5
    verts = [{"p": [x * 2.0 / (side - 1) - 1.0, y * 2.0 / (side - 1) - 1.0, 1.0], "n": [0.0, 0.0, -1.0]}
             for y in range(side) for x in range(side)]
    idx = []
    for y in range(side - 1):
        for x in range(side - 1):
            idx += [y * side + x + 1, y * side + x, (y + 1) * side + x,
                    y * side + x + 1, (y + 1) * side + x, (y + 1) * side + x + 1]

    def lt(kind, position=(0.0, 0.0, 0.0), direction=(0.0, 0.0, 0.0), range_=0.0, falloff=0.0, att=(0.0, 0.0, 0.0),
           theta=0.0, phi=0.0):
        return {"index": 0, "type": kind, "diffuse": [0.0, 0.0, 0.0, 0.0], "specular": [1.0, 1.0, 1.0, 0.0],
                "ambient": [0.0, 0.0, 0.0, 0.0], "position": list(position), "direction": list(direction),
                "range": range_, "falloff": falloff, "attenuation": list(att), "theta": theta, "phi": phi}
    directional = lt(DIRECTIONAL, direction=(0.0, 0.0, 1.0))
    point = lt(POINT, range_=100.0, att=(0.0, 0.0, 1.0))
    spot = lt(SPOT, direction=(0.0, 0.0, 1.0), range_=100.0, falloff=1.0, att=(0.0, 0.0, 1.0),
              theta=math.pi / 12.0, phi=math.pi / 3.0)
    point_range = lt(POINT, range_=1.2, att=(0.0, 0.0, 1.0))
    point_side = lt(POINT, position=(-1.1, 0.0, 1.1), range_=100.0, att=(0.0, 0.0, 1.0))
    at = [(160, 120), (320, 120), (480, 120), (160, 240), (320, 240), (480, 240), (160, 360), (320, 360), (480, 360)]

    def ring(corner, edge, centre=0xFFFFFF):  # the nine probes' colours: corners, edges, centre
        return [corner, edge, corner, edge, centre, edge, corner, edge, corner]
    cases = (("directional", directional, 0, 30.0, [0xFFFFFF] * 9),
             ("directional_local", directional, 1, 30.0, ring(0x3C3C3C, 0x717171)),
             ("point", point, 0, 30.0, ring(0x282828, 0x5A5A5A)),
             ("point_local", point, 1, 30.0, ring(0x000000, 0x070707)),
             ("spot", spot, 0, 30.0, ring(0x000000, 0x141414)),
             ("spot_local", spot, 1, 30.0, ring(0x000000, 0x020202)),
             ("point_range", point_range, 0, 30.0, ring(0x000000, 0x5A5A5A)),
             ("point_side", point_side, 1, 0.0, [0x000000] * 9))
    out = []
    for i, (name, light_, local, power, colors) in enumerate(cases):
        mat = dict(ZERO_MATERIAL, specular=[1.0, 1.0, 1.0, 1.0], power=power)
        out.append(windows(f"specular_{name}", f"test_specular_lighting: case {i} ({name})",
                           [(x, y, c, 1) for (x, y), c in zip(at, colors)], verts, idx, fvf={"normal": True},
                           lights=[light_], material=mat, clear=0xFF00FF00,
                           states={"SPECULARENABLE": 1, "LOCALVIEWER": local}))
    return out


def windows_pixel_pipeline():
    out = []
    # texop_test: a full-screen quad, a 1x1 texture ARGB(0x99, 0x00, 0xff, 0x00), the
    # diffuse colour ARGB(0x55, 0xff, 0x00, 0x00), TEXTUREFACTOR ARGB(0xdd, 0x33, 0x33, 0x33);
    # COLORARG0 the diffuse colour, ARG1 the texture, ARG2 the factor; tolerance 3.
    quad = [{"p": [x, y, 0.1], "d": 0x55FF0000, "t": [x, y]} for x, y in FULL_SCREEN]
    texel = {"stage": 0, "size": [1, 1], "levels": [[0x9900FF00]]}
    for name, want in (("selectarg1", 0x00FF00), ("selectarg2", 0x333333), ("modulate", 0x003300),
                       ("modulate2x", 0x006600), ("modulate4x", 0x00CC00), ("add", 0x33FF33), ("addsigned", 0x00B200),
                       ("addsigned2x", 0x00FF00), ("subtract", 0x00CC00), ("addsmooth", 0x33FF33),
                       ("blenddiffusealpha", 0x227722), ("blendtexturealpha", 0x14AD14),
                       ("blendfactoralpha", 0x07E407), ("blendtexturealphapm", 0x14FF14),
                       ("blendcurrentalpha", 0x227722), ("modulatealpha_addcolor", 0x1FFF1F),
                       ("modulatecolor_addalpha", 0x99CC99), ("modulateinvalpha_addcolor", 0x14FF14),
                       ("modulateinvcolor_addalpha", 0xCC99CC), ("dotproduct3", 0x999999), ("multiplyadd", 0xFF3300),
                       ("lerp", 0x003333)):
        stage = {"COLOROP": TOP[name], "COLORARG0": TA_DIFFUSE, "COLORARG1": TA_TEXTURE, "COLORARG2": TA_TFACTOR}
        out.append(windows(f"texop_{name}", f"texop_test: D3DTOP_{name.upper()}", [(320, 240, want, 3)], quad,
                           primitive="trianglestrip", fvf={"normal": False, "diffuse": True, "tex": 1},
                           textures=[texel], stages=[stage], samplers=[{}], clear=0xFF000000,
                           states={"LIGHTING": 0, "TEXTUREFACTOR": 0xDD333333}))
    # alphatest_test: a quad of alpha 0x80 against ALPHAREF 0x90, 0x80 and 0x70 under each
    # ALPHAFUNC: green where the test passes, the red clear colour where it fails.
    passed, failed = 0x00FF00, 0xFF0000
    quad = [{"p": [x, y, 0.1], "d": 0x8000FF00} for x, y in ((-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0))]
    for name, results in (("never", (failed, failed, failed)), ("less", (passed, failed, failed)),
                          ("equal", (failed, passed, failed)), ("lessequal", (passed, passed, failed)),
                          ("greater", (failed, failed, passed)), ("notequal", (passed, failed, passed)),
                          ("greaterequal", (failed, passed, passed)), ("always", (passed, passed, passed))):
        for ref, want in zip((0x90, 0x80, 0x70), results):
            out.append(windows(f"alphatest_{name}_ref{ref:02x}", f"alphatest_test: D3DCMP_{name.upper()}, ALPHAREF 0x{ref:02x}",
                               [(320, 240, want, 1)], quad, primitive="trianglestrip",
                               fvf={"normal": False, "diffuse": True}, clear=0xFFFF0000,
                               states={"LIGHTING": 0, "ALPHATESTENABLE": 1, "ALPHAFUNC": CMP[name], "ALPHAREF": ref}))
    # maxmip_test: a 128 x 128 texture of three levels, red, green and blue, on a quarter of
    # the screen (magnified). Without mip filtering MAXMIPLEVEL is ignored and the texture's
    # LOD (SetLOD) alone picks the level; with point mip filtering the larger of the two does,
    # up to the last level.
    levels = [[color] * (n * n) for color, n in ((0xFFFF0000, 128), (0xFF00FF00, 64), (0xFF0000FF, 32))]
    quarters = [(LOWER_LEFT, (160, 360)), (LOWER_RIGHT, (480, 360)), (UPPER_RIGHT, (480, 120)), (UPPER_LEFT, (160, 120))]
    red, green, blue = 0xFF0000, 0x00FF00, 0x0000FF
    for i, (mip, maxmip, lod, want) in enumerate(((TEXF_NONE, 0, 0, red), (TEXF_NONE, 1, 0, red), (TEXF_NONE, 2, 0, red),
                                                  (TEXF_NONE, 3, 0, red), (TEXF_POINT, 0, 0, red),
                                                  (TEXF_POINT, 1, 0, green), (TEXF_POINT, 2, 0, blue),
                                                  (TEXF_POINT, 3, 0, blue), (TEXF_NONE, 0, 1, green),
                                                  (TEXF_POINT, 1, 2, blue), (TEXF_POINT, 2, 1, blue),
                                                  (TEXF_NONE, 2, 1, green))):
        corners, probe = quarters[i % 4]
        lo_x, lo_y = corners[0]
        # The test's strip: (x0, y0), (x0, y1), (x1, y0), (x1, y1), texture coordinates 0 to 1.
        verts = [{"p": [lo_x + dx, lo_y + dy, 0.0], "t": [dx, dy]} for dx, dy in ((0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (1.0, 1.0))]
        filt = "none" if mip == TEXF_NONE else "point"
        out.append(windows(f"maxmip_{filt}_maxmip{maxmip}_lod{lod}",
                           f"maxmip_test: MIPFILTER {filt.upper()}, MAXMIPLEVEL {maxmip}, SetLOD {lod}",
                           [(*probe, want, 0)], verts, primitive="trianglestrip", fvf={"normal": False, "tex": 1},
                           textures=[{"stage": 0, "size": [128, 128], "levels": levels, "lod": lod}], stages=[{}],
                           samplers=[{"MIPFILTER": mip, "MAXMIPLEVEL": maxmip}], states={"LIGHTING": 0}))
    # zenable_test: with ZENABLE off a pre-transformed quad whose z runs from -0.5 to 1.5 is
    # drawn whole (no depth clipping): green at 16 points across the screen.
    tquad = [{"p": [x, y, z, 1.0], "d": 0xFF00FF00} for x, y, z in ((0.0, 480.0, -0.5), (0.0, 0.0, -0.5),
                                                                  (640.0, 480.0, 1.5), (640.0, 0.0, 1.5))]
    out.append(windows("zenable_off_pretransformed", "zenable_test: ZENABLE FALSE, z from -0.5 to 1.5",
                       [(80 * (2 * j + 1), 60 * (2 * i + 1), 0x00FF00, 0) for i in range(4) for j in range(4)], tquad,
                       primitive="trianglestrip", fvf={"xyzrhw": True, "diffuse": True}, clear=0xFFFF0000,
                       states={"LIGHTING": 0, "ZENABLE": 0}))
    return out


def windows_texture_blending():
    """test_texture_blending: a full-screen quad of diffuse ARGB(0x80, 0xff, 0xff, 0x02) and no
    texture coordinates through up to four stages; every stage starts from the test's defaults
    (DISABLE, TEXTURE and CURRENT arguments, RESULTARG CURRENT, CONSTANT 0). Textures: a 1x1 V8U8
    bump map (du 0, dv -1) under BUMPENVMAT (1, 1, 0, 0), and a 1x1 ARGB(0x00, 0xff, 0x00, 0x00)
    red. Tolerance 1 at the centre. The cases pin what a BUMPENVMAP stage hands on: the current
    colour and alpha it was given (its alpha operation and RESULTARG are not applied)."""
    base = {"COLOROP": TOP_DISABLE, "COLORARG1": TA_TEXTURE, "COLORARG2": TA_CURRENT, "ALPHAOP": TOP_DISABLE,
            "ALPHAARG1": TA_TEXTURE, "ALPHAARG2": TA_CURRENT, "COLORARG0": TA_CURRENT, "ALPHAARG0": TA_CURRENT,
            "RESULTARG": TA_CURRENT, "CONSTANT": 0}
    bump = {"COLOROP": TOP_BUMPENVMAP, "BUMPENVMAT00": f32(1.0), "BUMPENVMAT01": f32(1.0), "BUMPENVMAT10": f32(0.0),
            "BUMPENVMAT11": f32(0.0)}
    textures = {"bump": {"format": "V8U8", "size": [1, 1], "levels": [[0xFF00]]},
                "red": {"size": [1, 1], "levels": [[0x00FF0000]]}}
    sel, mod, m2x = TOP["selectarg1"], TOP["modulate"], TOP["modulate2x"]
    const = {"COLOROP": sel, "COLORARG1": TA_CONSTANT, "ALPHAOP": sel, "ALPHAARG1": TA_CONSTANT, "CONSTANT": 0x01234567}
    red_selected = {"COLOROP": sel, "COLORARG1": TA_TEXTURE, "ALPHAOP": sel, "ALPHAARG1": TA_TEXTURE}
    red_modulated = {"COLOROP": mod, "COLORARG1": TA_TEXTURE, "COLORARG2": TA_CURRENT}
    cases = (
        (0x80FFFF02, [(None, {})]),
        (0x80FFFF02, [(None, {"COLOROP": sel, "COLORARG1": TA_CURRENT})]),
        (0x80FFFF02, [(None, {"COLOROP": sel, "COLORARG1": TA_CURRENT, "ALPHAOP": sel, "ALPHAARG1": TA_CURRENT})]),
        (0x80FFFF02, [(None, {"COLOROP": sel, "COLORARG1": TA_DIFFUSE, "ALPHAOP": sel, "ALPHAARG1": TA_DIFFUSE})]),
        (0x00000000, [(None, {"COLOROP": sel, "COLORARG1": TA_TEMP, "ALPHAOP": sel, "ALPHAARG1": TA_TEMP})]),
        (0x80F0F000, [(None, {"COLOROP": sel, "COLORARG1": TA_CURRENT}),
                      (None, {"COLOROP": TOP["subtract"], "COLORARG1": TA_CURRENT, "COLORARG2": TA_CONSTANT,
                              "CONSTANT": 0x0F0F0F0F})]),
        (0x71F0F000, [(None, {"COLOROP": sel, "COLORARG1": TA_CURRENT, "ALPHAOP": sel, "ALPHAARG1": TA_CURRENT}),
                      (None, {"COLOROP": TOP["subtract"], "COLORARG1": TA_CURRENT, "COLORARG2": TA_CONSTANT,
                              "ALPHAOP": TOP["subtract"], "ALPHAARG1": TA_CURRENT, "ALPHAARG2": TA_CONSTANT,
                              "CONSTANT": 0x0F0F0F0F})]),
        (0x80FF0000, [("bump", {"ALPHAOP": sel, "ALPHAARG1": TA_TEXTURE}), ("red", {"COLOROP": mod})]),
        (0x80FF0000, [("bump", {"ALPHAOP": sel, "ALPHAARG1": TA_DIFFUSE}), ("red", {"COLOROP": mod})]),
        (0x80FF0000, [("bump", {"ALPHAOP": sel, "ALPHAARG1": TA_TEMP}),
                      ("red", {"COLOROP": mod, "ALPHAOP": sel, "ALPHAARG1": TA_CURRENT})]),
        (0x00FF0000, [("bump", {"ALPHAOP": sel, "ALPHAARG1": TA_TEMP}),
                      ("red", dict(red_modulated, ALPHAOP=sel, ALPHAARG1=TA_TEMP))]),
        (0x80FF0000, [("bump", {"ALPHAOP": sel, "ALPHAARG1": TA_CURRENT}),
                      ("red", dict(red_modulated, ALPHAOP=sel, ALPHAARG1=TA_CURRENT))]),
        (0x80FF0000, [("bump", {"ALPHAOP": TOP["add"], "ALPHAARG1": TA_DIFFUSE, "ALPHAARG2": TA_CONSTANT,
                                "CONSTANT": 0x0FFFFFFF}),
                      ("red", dict(red_modulated, ALPHAOP=sel, ALPHAARG1=TA_CURRENT))]),
        (0x80FF0000, [("bump", {"ALPHAOP": m2x, "ALPHAARG1": TA_DIFFUSE, "ALPHAARG2": TA_CONSTANT, "CONSTANT": 0x01FFFFFF}),
                      ("red", dict(red_modulated, ALPHAOP=sel, ALPHAARG1=TA_CURRENT))]),
        (0x80FFFF00, [("bump", {"ALPHAOP": m2x, "ALPHAARG1": TA_CURRENT, "ALPHAARG2": TA_CONSTANT, "CONSTANT": 0x01FFFFFF}),
                      ("red", {"COLOROP": mod, "COLORARG1": TA_CURRENT, "COLORARG2": TA_CURRENT, "ALPHAOP": sel,
                               "ALPHAARG1": TA_CURRENT, "ALPHAARG2": TA_CONSTANT, "ALPHAARG0": TA_CONSTANT})]),
        (0x01234567, [(None, dict(const, RESULTARG=TA_TEMP)),
                      ("bump", {"ALPHAOP": sel, "ALPHAARG1": TA_TEMP, "RESULTARG": TA_TEMP}), ("red", red_selected),
                      (None, {"COLOROP": sel, "COLORARG1": TA_TEMP, "ALPHAOP": sel, "ALPHAARG1": TA_TEMP})]),
        (0x00234567, [(None, dict(const, RESULTARG=TA_TEMP)), ("bump", {"ALPHAOP": sel, "ALPHAARG1": TA_TEMP}),
                      ("red", red_selected), (None, {"COLOROP": sel, "COLORARG1": TA_TEMP})]),
        (0x01234567, [(None, dict(const, RESULTARG=TA_CURRENT)),
                      ("bump", {"ALPHAOP": sel, "ALPHAARG1": TA_TEMP, "RESULTARG": TA_TEMP}),
                      ("red", dict(red_selected, RESULTARG=TA_TEMP)),
                      (None, {"COLOROP": sel, "COLORARG1": TA_CURRENT, "ALPHAOP": sel, "ALPHAARG1": TA_CURRENT})]),
    )
    quad = full_screen_strip(d=0x80FFFF02)
    out = []
    for i, (want, stages) in enumerate(cases):
        states, textures_used = [], []
        for st, (tex, changes) in enumerate(stages):
            states.append(dict(base, **(bump if tex == "bump" else {}), **changes))
            if tex:
                textures_used.append(dict(textures[tex], stage=st))
        out.append(windows(f"texture_blending_{i}", f"test_texture_blending: case {i}", [(320, 240, want, 1)], quad,
                           primitive="trianglestrip", fvf={"normal": False, "diffuse": True}, textures=textures_used,
                           stages=states, samplers=[{}] * len(states), clear=0xFF00FF00, probe_alpha=True,
                           states={"LIGHTING": 0}))
    # texop_range_test: every stage's result is clamped to [0, 1] before the next stage reads it.
    white = full_screen_strip(d=0xFFFFFFFF)
    out.append(windows("texop_range_above_one", "texop_range_test: ADD of white and white, then SUBTRACT 0.5",
                       [(320, 240, 0x808080, 1)], white, primitive="trianglestrip", fvf={"normal": False, "diffuse": True},
                       stages=[{"COLOROP": TOP["add"], "COLORARG1": TA_DIFFUSE, "COLORARG2": TA_DIFFUSE},
                               {"COLOROP": TOP["subtract"], "COLORARG1": TA_CURRENT, "COLORARG2": TA_TFACTOR}],
                       clear=0x00000000, states={"LIGHTING": 0, "TEXTUREFACTOR": 0x80808080}))
    out.append(windows("texop_range_below_zero", "texop_range_test: SUBTRACT 0.5 from a black texel, then ADD white",
                       [(320, 240, 0xFFFFFF, 1)], full_screen_strip(d=0xFFFFFFFF, t=[0.0, 0.0]), primitive="trianglestrip",
                       fvf={"normal": False, "diffuse": True, "tex": 2},
                       textures=[{"stage": 0, "size": [1, 1], "levels": [[0x00000000]]}], samplers=[{}],
                       stages=[{"COLOROP": TOP["subtract"], "COLORARG1": TA_TEXTURE, "COLORARG2": TA_TFACTOR},
                               {"COLOROP": TOP["add"], "COLORARG1": TA_CURRENT, "COLORARG2": TA_DIFFUSE}],
                       clear=0x00000000, states={"LIGHTING": 0, "TEXTUREFACTOR": 0x80808080}))
    # alphareplicate_test and dp3_alpha_test: ALPHAREPLICATE of the diffuse alpha; DOTPRODUCT3
    # writes its result to alpha too, over the stage's own alpha operation.
    out.append(windows("alphareplicate", "alphareplicate_test: SELECTARG1 DIFFUSE | ALPHAREPLICATE",
                       [(320, 240, 0x808080, 1)], full_screen_strip(d=0x80FF00FF), primitive="trianglestrip",
                       fvf={"normal": False, "diffuse": True},
                       stages=[{"COLOROP": sel, "COLORARG1": TA_DIFFUSE | TA_ALPHAREPLICATE}], clear=0x00000000,
                       states={"LIGHTING": 0}))
    out.append(windows("dp3_alpha", "dp3_alpha_test: DOTPRODUCT3 into alpha, then CURRENT | ALPHAREPLICATE",
                       [(320, 240, 0x808080, 4)], full_screen_strip(d=0x408080C0), primitive="trianglestrip",
                       fvf={"normal": False, "diffuse": True},
                       stages=[{"COLOROP": TOP["dotproduct3"], "COLORARG1": TA_DIFFUSE, "COLORARG2": TA_TFACTOR,
                                "ALPHAOP": sel, "ALPHAARG1": TA_DIFFUSE},
                               {"COLOROP": sel, "COLORARG1": TA_CURRENT | TA_ALPHAREPLICATE, "ALPHAOP": TOP_DISABLE}],
                       clear=0x00000000, states={"LIGHTING": 0, "TEXTUREFACTOR": 0xFFFFFFFF}))
    # test_color_clamping, without shaders: ADD of the default diffuse (white) and specular
    # (black) in stage 0, then MODULATE by TEXTUREFACTOR 0x404040 in stage 1.
    out.append(windows("color_clamping_fixed_function", "test_color_clamping: no shaders", [(320, 240, 0x404040, 1)],
                       full_screen_strip(),
                       primitive="trianglestrip", fvf={"normal": False},
                       stages=[{"COLOROP": TOP["add"], "COLORARG1": TA_DIFFUSE, "COLORARG2": TA_SPECULAR},
                               {"COLOROP": mod, "COLORARG1": TA_TFACTOR, "COLORARG2": TA_CURRENT}],
                       states={"LIGHTING": 0, "TEXTUREFACTOR": 0xFF404040}))
    return out


def windows_texture_transforms():
    """texture_transform_flags_test: a quarter-screen quad a case, the texture point-sampled and
    clamped through stage 0's SELECTARG1 TEXTURE. The 2D texture is 1024 x 1024 with red y / h and
    green x / w (the test's X8R8G8B8 fill), the volume 32 x 32 x 32 with red, green and blue x, y and
    z over 31. Where drivers differ on COUNT1 (Nvidia: as DISABLE; ATI: as many as the texture
    needs) the first answer the test accepts is kept, Nvidia's; the other is in the source line."""
    out = []
    flat = {"stage": 0, "size": [1024, 1024], "pattern": "uv_gradient"}
    volume = {"stage": 0, "size": [32, 32, 32], "pattern": "xyz_gradient"}
    sampler = {"MAGFILTER": TEXF_POINT, "MINFILTER": TEXF_POINT, "MIPFILTER": TEXF_NONE, "ADDRESSU": ADDRESS["clamp"],
               "ADDRESSV": ADDRESS["clamp"], "ADDRESSW": ADDRESS["clamp"]}
    probes = {"lower_left": (160, 360), "upper_left": (160, 120), "upper_right": (480, 120), "lower_right": (480, 360)}
    corners = {"lower_left": (-1.0, -1.0), "upper_left": (-1.0, 0.0), "upper_right": (0.0, 0.0), "lower_right": (0.0, -1.0)}

    def matrix(*entries):  # (row, column, value) on zeros
        m = [0.0] * 16
        for r, c, v in entries:
            m[r * 4 + c] = v
        return m
    swap_vw = matrix((0, 0, 1), (1, 2, 1), (2, 1, 1), (3, 3, 1))
    rotate = matrix((0, 3, 1), (1, 0, 1), (2, 1, 1), (3, 2, 1))
    cases = (
        ("disabled_zero_matrix", flat, "lower_left", 0, matrix(), (1.0, 1.0), 0xFFFF00, 1, "TTFF DISABLE ignores the matrix"),
        ("count2_zero_matrix", flat, "upper_left", 2, matrix(), (1.0, 1.0), 0x000000, 0, "COUNT2, a zero matrix"),
        ("count4_padding", flat, "upper_right", 4, matrix((2, 0, 1), (3, 1, 1)), (0.5, 0.5), 0x00FF00, 1,
         "COUNT4 of two coordinates padded (u, v, 1, 0)"),
        ("padded_third_row", flat, "lower_left", 2, matrix((2, 1, 1)), (0.8, 0.2), 0xFF0000, 1,
         "the padding 1 in the third coordinate through COUNT2"),
        ("count1_as_disable", flat, "lower_right", 1, matrix((2, 1, 1)), (0.8, 0.2), 0x33CC00, 1,
         "COUNT1 as DISABLE (Nvidia; ATI draws 0xff0000)"),
        ("count2_zero_matrix_again", flat, "upper_left", 2, matrix(), (0.5, 1.0), 0x000000, 0, "COUNT2, a zero matrix"),
        ("count1_zero_matrix", flat, "upper_right", 1, matrix(), (0.5, 1.0), 0xFF8000, 1,
         "COUNT1 as DISABLE (Nvidia; ATI draws black)"),
        ("volume_count3_swap", volume, "lower_left", 3, swap_vw, (1.0, 1.0, 1.0), 0xFFFFFF, 0, "COUNT3, v and w swapped"),
        ("volume_count2_swap", volume, "upper_left", 2, swap_vw, (1.0, 1.0, 1.0), 0xFFFF00, 0,
         "COUNT2 drops the output's w (Nvidia; ATI draws 0xffffff)"),
        ("volume_two_coordinates", volume, "upper_right", 3, identity(), (0.0, 0.0), 0x0000FF, 0,
         "COUNT3 of two coordinates padded (u, v, 1)"),
        ("volume_count1_zero_matrix", volume, "lower_right", 1, matrix(), (1.0, 1.0, 1.0), 0xFFFFFF, 0,
         "COUNT1 as DISABLE (Nvidia; ATI draws 0x00ff00)"),
        ("volume_fourth_input", volume, "lower_left", 3, matrix((3, 1, 1)), (1.0, 1.0, 1.0), 0x00FF00, 0,
         "the padding 1 in the fourth input of three coordinates"),
        ("volume_no_coordinates", volume, "upper_left", 3, identity(), (), 0x000000, 0, "no coordinates in the vertex"),
        ("volume_one_coordinate", volume, "upper_right", 3, rotate, (1.0,), 0xFF0000, 0,
         "one coordinate padded (u, 1, 0, 0)"),
    )
    for name, texture, where, flags, m, coords, want, tolerance, note in cases:
        x0, y0 = corners[where]
        quad = [{"p": [x0 + dx, y0 + dy, 0.1], **({"t": list(coords)} if coords else {})}
                for dx, dy in ((0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (1.0, 1.0))]
        out.append(windows(f"texture_transform_{name}", f"texture_transform_flags_test: {note}",
                           [(*probes[where], want, tolerance)], quad, primitive="trianglestrip",
                           fvf={"normal": False, "tex": len(coords)}, textures=[texture],
                           stages=[{"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TEXTURE, "TEXTURETRANSFORMFLAGS": flags}],
                           samplers=[sampler], texture_matrix=m, clear=0xFF0000FF, states={"LIGHTING": 0}))
    # projected_textures_test, the case without shaders: PROJECTED alone on four coordinates
    # divides by the fourth (as COUNT4 | PROJECTED); a 4 x 4 L8 texture black but for texel (1, 1),
    # which lands on pixels 440-559 x 60-149. check_rect's 16 probes, one pixel in and out of it.
    # (The quad sits 1/32 pixel right of and below the test's, so that no pixel centre lies on a
    # texel's edge, where a rounding error picks the texel: the probes are a pixel away.)
    quad = [{"p": [x + 1.0 / 10240, y - 1.0 / 7680, 0.1], "t": [u, v, 4.0, 6.0]}
            for x, y, u, v in ((0.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 4.0), (1.0, 0.0, 4.0, 0.0), (1.0, 1.0, 4.0, 4.0))]
    left, top, right, bottom = 440, 60, 560, 150
    rect_probes = [(x, y, 0xFFFFFF if xi == 1 and yi == 1 else 0x000000, 0)
                   for x, xi in ((left - 1, 0), (left + 1, 1), (right + 1, 0), (right - 1, 1))
                   for y, yi in ((top - 1, 0), (top + 1, 1), (bottom + 1, 0), (bottom - 1, 1))]
    texels = [0] * 16
    texels[1 * 4 + 1] = 0xFF
    out.append(windows("texture_transform_projected_alone", "texture_transform_flags_test: projected_textures_test, "
                       "PROJECTED alone on four coordinates (like COUNT4 | PROJECTED)", rect_probes, quad,
                       primitive="trianglestrip", fvf={"normal": False, "tex": 4},
                       textures=[{"stage": 0, "format": "L8", "size": [4, 4], "levels": [texels]}], samplers=[sampler],
                       texture_matrix=identity(), clear=0xFF203040,
                       stages=[{"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TEXTURE, "TEXTURETRANSFORMFLAGS": 256}],
                       states={"LIGHTING": 0}))
    # Pre-transformed vertices: no texture transform, whatever the flags.
    quad = [{"p": [x, y, 0.1, 1.0], "t": [0.0, 1.0]} for x, y in ((320.0, 480.0), (320.0, 240.0), (640.0, 480.0), (640.0, 240.0))]
    out.append(windows("texture_transform_pretransformed", "texture_transform_flags_test: XYZRHW ignores COUNT2",
                       [(480, 360, 0xFF0000, 1)], quad, primitive="trianglestrip", fvf={"xyzrhw": True, "tex": 2},
                       textures=[flat], samplers=[sampler], texture_matrix=matrix(), clear=0xFF0000FF,
                       stages=[{"COLOROP": TOP["selectarg1"], "COLORARG1": TA_TEXTURE, "TEXTURETRANSFORMFLAGS": 2}],
                       states={"LIGHTING": 0}))
    return out


def extreme_coordinates():
    """Magnitudes from 1e-6 to 1e8, pre-transformed and transformed, and the CPU backend's guard
    band (the viewport and a 64-pixel margin) at and past its edges: each against the reference.
    The edges keep clear of pixel centres: a rasteriser that cuts a far triangle puts the cut
    vertex on its 1/256 grid, which may decide a tie on the way that the uncut one does not."""
    out = []
    colors = (0xFFFF4020, 0xFF20FF40, 0xFF4020FF)
    flat = {"CULLMODE": CULL_NONE, "LIGHTING": 0}
    for k in range(-6, 9):
        m = 10.0 ** k
        # A pre-transformed triangle from x = 8 reaching m pixels to the right.
        corners = ((8.0, 8.5), (8.0 + m, 32.3), (8.0, 56.5))
        out.append(scene(f"extreme_pretransformed_1e{k}", category="extreme", fvf={"xyzrhw": True, "diffuse": True},
                         vertices=[{"p": [x, y, 0.5, 1.0], "d": c} for (x, y), c in zip(corners, colors)], states=flat))
        # And from y = 56 reaching m pixels up, past the top edge.
        corners = ((8.5, 56.0), (32.3, 56.0 - m), (56.5, 56.0))
        out.append(scene(f"extreme_pretransformed_up_1e{k}", category="extreme", fvf={"xyzrhw": True, "diffuse": True},
                         vertices=[{"p": [x, y, 0.5, 1.0], "d": c} for (x, y), c in zip(corners, colors)], states=flat))
        # A line from the same corner, and one the same way along a falling diagonal.
        ends = ((8.2, 20.3), (8.2 + m, 40.1), (8.3, 59.6), (8.3 + m, 59.6 - 0.9 * m))
        out.append(scene(f"extreme_pretransformed_line_1e{k}", category="extreme", fvf={"xyzrhw": True, "diffuse": True},
                         vertices=[{"p": [x, y, 0.5, 1.0], "d": c} for (x, y), c in zip(ends, colors + colors[:1])],
                         primitive="linelist", states=flat))
        # The same reach in camera space, through the perspective projection: cut by the frustum,
        # its part on the screen drawn.
        corners = ((-1.5, 1.5), (-1.5 + m, 0.0), (-1.5, -1.5))
        out.append(scene(f"extreme_transformed_1e{k}", category="extreme", fvf={"normal": False, "diffuse": True},
                         vertices=[{"p": [x, y, 5.0], "d": c} for (x, y), c in zip(corners, colors)], view=identity(),
                         states=flat))
        # And a line from the left of the view reaching m units to the right, 5 to 6 units deep.
        ends = ((-1.43, 0.61, 5.0), (-1.43 + m, -0.37, 6.0))
        out.append(scene(f"extreme_transformed_line_1e{k}", category="extreme", fvf={"normal": False, "diffuse": True},
                         vertices=[{"p": list(p), "d": c} for p, c in zip(ends, colors)], view=identity(),
                         primitive="linelist", states=flat))
    # A triangle around the whole target, its corners 1e6 to 1e8 pixels away.
    for k in (6, 7, 8):
        r = 10.0 ** k
        corners = ((32.3 - r, 40.7 + r), (32.3, 40.7 - r), (32.3 + r, 40.7 + r))
        out.append(scene(f"extreme_around_1e{k}", category="extreme", fvf={"xyzrhw": True, "diffuse": True},
                         vertices=[{"p": [x, y, 0.5, 1.0], "d": c} for (x, y), c in zip(corners, colors)], states=flat))
    # A vertex on, inside and past the guard band's edges (x = -64 and 63 + 64 on a 64-pixel
    # target), and far past them.
    for x in (-63.5, -64.0, -64.5, -65.0, -200.0, 127.0, 127.5, 128.0, 129.0, 300.0):
        corners = ((x, 20.5), (32.25, 4.25), (32.25, 60.75))
        out.append(scene(f"extreme_guard_band_x{x:g}", category="extreme", fvf={"xyzrhw": True, "diffuse": True},
                         vertices=[{"p": [px, py, 0.5, 1.0], "d": c} for (px, py), c in zip(corners, colors)], states=flat))
    return out


def main():
    outdir = sys.argv[1]
    os.makedirs(outdir, exist_ok=True)
    for old in os.listdir(outdir):  # scenes renamed or removed since the last run
        if old.endswith(".json"):
            os.remove(os.path.join(outdir, old))
    scenes = (ffp_cross() + one_at_a_time() + raster() + stability() + series() + pixel_pipeline() + d3dx_shapes()
              + d3dx_text() + clip_planes() + cube_maps() + volume_maps() + vertex_blending() + points()
              + drawn_textures() + windows_lighting() + windows_specular() + windows_fog() + windows_fog_more()
              + windows_pixel_pipeline() + windows_texture_blending() + windows_texture_transforms()
              + extreme_coordinates())
    scenes += streams(scenes) + state_blocks(scenes)
    names = set()
    for s in scenes:
        assert s["name"] not in names, s["name"]
        names.add(s["name"])
        if s.get("indices") is None:
            s.pop("indices", None)
        with open(os.path.join(outdir, s["name"] + ".json"), "w") as f:
            json.dump(s, f, separators=(",", ":"))
    print(f"{len(scenes)} scenes in {outdir}")


if __name__ == "__main__":
    main()
