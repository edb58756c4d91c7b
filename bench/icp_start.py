#!/usr/bin/env python3
"""Write a perturbed start pose for pairwise ICP: a 4×4 `target_from_source` (nested rows, mm)
that rotates by --deg about an axis through the target's centroid and shifts by --mm, so that a
pair whose true relative pose is about the identity starts that far off (issue 8: 1.0 mm / 0.5°).

    python bench/icp_start.py TARGET.ply [--mm 1.0] [--deg 0.5] > start.json

Both sides read the same file: `swath register icp SRC TGT --init start.json` and
`peers.py icp --lib o3d SRC TGT --init start.json`. Axis and shift directions are fixed
(oblique, so that every axis is disturbed).
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from peers import read_xyz_numpy  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("target")
    ap.add_argument("--mm", type=float, default=1.0, help="shift, mm")
    ap.add_argument("--deg", type=float, default=0.5, help="rotation about the target's centroid, degrees")
    a = ap.parse_args()
    c = read_xyz_numpy(a.target).mean(axis=0)
    axis = np.array([1.0, -2.0, 3.0]) / np.sqrt(14.0)
    shift = np.array([2.0, 1.0, -2.0]) / 3.0 * a.mm
    angle = np.radians(a.deg)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    r = np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k
    m = np.eye(4)
    m[:3, :3] = r
    m[:3, 3] = c - r @ c + shift
    print(json.dumps({"transform": m.tolist(), "centroid_mm": c.tolist(), "shift_mm": a.mm, "rotation_deg": a.deg}))


if __name__ == "__main__":
    main()
