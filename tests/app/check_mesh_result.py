#!/usr/bin/python3
"""Checks a `mesofrac mesh` result file against the identities a meso-structure must satisfy and
against regression values.

usage: check_mesh_result.py RESULT.h5 [--gold GOLD.json] [--write-gold GOLD.json]
"""
import argparse
import json

import h5py
import numpy as np
from result_checks import check, check_xdmf_references, compare_with_gold, failures, report

def main():
    p = argparse.ArgumentParser()
    p.add_argument("result")
    p.add_argument("--gold")
    p.add_argument("--write-gold")
    a = p.parse_args()
    with h5py.File(a.result, "r") as f:
        box = f["/specimen/discrete_box"][...]
        lo, hi = box[:3], box[3:]
        volume = np.prod(hi - lo)
        x = f["/generators/positions"][...]
        r = f["/generators/radii"][...]
        kind = f["/generators/kind"][...]
        cell = f["/generators/cell_volume"][...]
        check(abs(cell.sum() / volume - 1) < 1e-9, "cell volumes sum to the region volume (%.15g)" % (cell.sum() / volume))
        check(np.all(cell > 0), "every cell has a positive volume")
        pairs = f["/facets/pairs"][...]
        d = x[pairs[:, 1]] - x[pairs[:, 0]]
        length = np.linalg.norm(d, axis=1)
        normal = f["/facets/normal"][...]
        check(np.allclose(length, f["/facets/length"][...], rtol=1e-14), "contact lengths")
        check(np.abs(np.cross(normal, d / length[:, None])).max() < 1e-10, "normals parallel to the contacts")
        area = f["/facets/area"][...]
        check(np.all(area > 0), "positive facet areas")
        vertices = f["/facets/polygon_vertices"][...]
        offsets = f["/facets/polygon_offsets"][...]
        h = f["/facets/first_distance"][...]
        worst = 0.0
        for k in range(len(pairs)):
            poly = vertices[offsets[k]:offsets[k + 1]]
            off = (poly - x[pairs[k, 0]]) @ normal[k] - h[k]
            worst = max(worst, np.abs(off).max() / length[k])
        check(worst < 1e-12, "polygons lie in their radical planes (%.3g)" % worst)
        grains = kind == 0
        check(np.all(x[grains] - r[grains, None] >= lo) and np.all(x[grains] + r[grains, None] <= hi), "grains inside")
        sizes = f["/specimen/sizes"][...]
        a0 = sizes[5]
        if a0 > 0:
            cross = (np.sign(x[pairs[:, 0], 0]) != np.sign(x[pairs[:, 1], 0]))
            t = -x[pairs[:, 0], 0] / np.where(cross, d[:, 0], 1.0)
            y = x[pairs[:, 0], 1] + t * d[:, 1]
            check(not np.any(cross & (y < a0)), "no contact crosses the notch")
            slot = (np.abs(x[:, 0]) < max(sizes[6] / 2, 0)) & (x[:, 1] < a0)
            check(not np.any(slot), "no generator inside the notch slot")
        both_interface = (kind[pairs[:, 0]] == 2) & (kind[pairs[:, 1]] == 2)
        check(not np.any(both_interface), "no interface-interface contacts")
        check_xdmf_references(f, a.result, check)
        gold = {"generators": int(len(x)), "grains": int(grains.sum()), "contacts": int(len(pairs)),
                "total contact area": float(area.sum()), "first areas": [float(v) for v in area[:5]]}
    if a.write_gold:
        json.dump(gold, open(a.write_gold, "w"), indent=1)
    if a.gold:
        compare_with_gold(gold, json.load(open(a.gold)), check)
    report(failures, a.result)


if __name__ == "__main__":
    main()
