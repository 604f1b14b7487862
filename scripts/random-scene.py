#!/usr/bin/env python3
"""Seeded random scenes for rg1 calibrate's held-out set (issue #7): random built-in meshes and
transforms, 0-3 lights of random kinds, fog (mode, per vertex or pixel), AA, colour and depth
formats, culling and viewport. The same seed writes the same file, byte for byte.

usage: random-scene.py SEED OUT.json [--mesh OBJ]...   (--mesh adds OBJ files to the mesh pool)
"""
import json
import random
import sys


def rnd3(r, lo, hi):
    return [round(r.uniform(lo, hi), 3) for _ in range(3)]


def scene(seed, objs):
    r = random.Random(seed)
    aa = r.choice(["none", "none", "grid2x2", "rotated4", "quincunx"])
    # Sample buffers must fit the 4 MiB board: AA scenes are 320x240.
    w, h = (320, 240) if aa != "none" else r.choice([(640, 480), (320, 240), (512, 384)])
    meshes = [
        {"name": "sphere", "builtin": "sphere", "segments": r.randint(6, 48), "rings": r.randint(3, 24)},
        {"name": "cube", "builtin": "cube"},
        {"name": "plane", "builtin": "plane", "subdivisions": r.randint(1, 24)},
    ]
    for i, o in enumerate(objs):
        meshes.append({"name": f"obj{i}", "obj": o})
    objects = []
    for i in range(r.randint(1, 8)):
        m = r.choice(meshes)["name"]
        objects.append({
            "name": f"o{i}", "mesh": m,
            "transform": {"translate": rnd3(r, -2.5, 2.5), "rotate_deg": rnd3(r, 0, 360),
                          "scale": round(r.uniform(0.2, 2.0), 3)},
            "material": {"ambient": rnd3(r, 0, 1), "diffuse": rnd3(r, 0, 1),
                         "specular": rnd3(r, 0, 1) if r.random() < 0.5 else [0, 0, 0],
                         "shininess": r.randint(1, 128)},
        })
    lights = []
    for _ in range(r.randint(0, 3)):
        kind = r.choice(["directional", "point", "spot"])
        l = {"type": kind, "diffuse": rnd3(r, 0.2, 1), "specular": rnd3(r, 0, 1)}
        if kind == "directional":
            l["direction"] = rnd3(r, -1, 1)
        else:
            l["position"] = rnd3(r, -4, 4)
            l["attenuation"] = [1.0, round(r.uniform(0, 0.3), 3), round(r.uniform(0, 0.1), 3)]
        if kind == "spot":
            l["direction"] = rnd3(r, -1, 1)
            l["spot_falloff"] = r.randint(0, 30)
        lights.append(l)
    s = {
        "_comment": f"random-scene.py seed {seed}",
        "viewport": {"width": w, "height": h},
        "camera": {"eye": [round(r.uniform(-3, 3), 3), round(r.uniform(1, 5), 3), round(r.uniform(5, 9), 3)],
                   "target": [0, 0, 0], "fov_y_deg": r.randint(30, 70), "near": 0.5, "far": 40},
        "meshes": meshes,
        "objects": objects,
        "lights": lights,
        "state": {"cull": r.choice(["back", "back", "none", "front"]),
                  "shading": r.choice(["gouraud", "flat"]),
                  "depth_format": r.choice(["z16", "z24"]),
                  "color_format": r.choice(["rgba8888", "rgb565"]),
                  "aa": aa},
    }
    fog = r.choice(["off", "linear", "exp", "exp2"])
    if fog != "off":
        s["fog"] = {"mode": fog, "start": 2.0, "end": round(r.uniform(6, 30), 3), "density": round(r.uniform(0.02, 0.3), 3),
                    "color": rnd3(r, 0, 1), "per_pixel": r.random() < 0.5, "radial": r.random() < 0.5}
    return s


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    seed, out = int(sys.argv[1]), sys.argv[2]
    objs = [sys.argv[i + 1] for i, a in enumerate(sys.argv) if a == "--mesh" and i + 1 < len(sys.argv)]
    with open(out, "w") as f:
        json.dump(scene(seed, objs), f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
