#!/usr/bin/env python3
"""Generate independent robot-pose test vectors for swath-geom with SciPy.

Run once (the output is checked in):

    python3 -m venv /tmp/vecenv && /tmp/vecenv/bin/pip install scipy numpy
    /tmp/vecenv/bin/python testdata/poses/generate_vectors.py

Writes testdata/poses/vectors.json next to this script. Nothing here uses Swath code.

Conventions (translation first, then rotation):
  kuka   x y z [mm], A B C [deg]       R = Rz(A) Ry(B) Rx(C)  == scipy from_euler('ZYX', [A, B, C]) (intrinsic)
  fanuc  x y z [mm], W P R [deg]       R = Rz(R) Ry(P) Rx(W)  == scipy from_euler('xyz', [W, P, R]) (extrinsic)
  abb    x y z [mm], q1 q2 q3 q4       scalar-first unit quaternion (w, x, y, z)
  ur     x y z [m],  rx ry rz [rad]    rotation vector (axis * angle)
  urdf   x y z [m],  roll pitch yaw [rad]  fixed axes X, Y, Z: R = Rz(yaw) Ry(pitch) Rx(roll)
  matrix 16 values, row-major 4x4 homogeneous, translation in mm

Both conventions' scipy formulations are checked here against explicit products of
elementary rotation matrices before anything is written.
"""

import json
import math
import pathlib
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

SEED = 20261212
OUT = pathlib.Path(__file__).with_name("vectors.json")


def rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def rotation_from(source, values):
    """scipy Rotation and translation (mm) from one convention's values."""
    v = list(values)
    if source == "kuka":
        return Rotation.from_euler("ZYX", v[3:6], degrees=True), np.array(v[0:3])
    if source == "fanuc":
        return Rotation.from_euler("xyz", v[3:6], degrees=True), np.array(v[0:3])
    if source == "abb":
        return Rotation.from_quat(v[3:7], scalar_first=True), np.array(v[0:3])
    if source == "ur":
        return Rotation.from_rotvec(v[3:6]), np.array(v[0:3]) * 1000.0
    if source == "urdf":
        return Rotation.from_euler("xyz", v[3:6]), np.array(v[0:3]) * 1000.0
    if source == "matrix":
        m = np.array(v).reshape(4, 4)
        return Rotation.from_matrix(m[0:3, 0:3]), m[0:3, 3].copy()
    raise ValueError(source)


def check_conventions_independently(rng):
    """scipy's Euler strings must equal the documented products of elementary rotations."""
    for _ in range(200):
        a, b, c = rng.uniform(-180, 180), rng.uniform(-90, 90), rng.uniform(-180, 180)
        ar, br, cr = map(math.radians, (a, b, c))
        explicit = rz(ar) @ ry(br) @ rx(cr)
        kuka = Rotation.from_euler("ZYX", [a, b, c], degrees=True).as_matrix()
        fanuc = Rotation.from_euler("xyz", [c, b, a], degrees=True).as_matrix()
        urdf = Rotation.from_euler("xyz", [cr, br, ar]).as_matrix()
        for m in (kuka, fanuc, urdf):
            assert np.abs(m - explicit).max() < 1e-14, "scipy Euler convention mismatch"
        # Rodrigues for the rotation vector, quaternion formula for ABB.
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        theta = rng.uniform(0, math.pi)
        k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        rodrigues = np.eye(3) + math.sin(theta) * k + (1 - math.cos(theta)) * (k @ k)
        assert np.abs(Rotation.from_rotvec(axis * theta).as_matrix() - rodrigues).max() < 1e-14
        w, x, y, z = math.cos(theta / 2), *(axis * math.sin(theta / 2))
        quat = np.array([
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ])
        assert np.abs(Rotation.from_quat([w, x, y, z], scalar_first=True).as_matrix() - quat).max() < 1e-14


def all_values(rot, t_mm):
    """Every convention's values for one pose, as scipy computes them."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy warns at gimbal lock and sets the third angle to 0
        a, b, c = rot.as_euler("ZYX", degrees=True)
        w_, p_, r_ = rot.as_euler("xyz", degrees=True)
        roll, pitch, yaw = rot.as_euler("xyz")
    q = rot.as_quat(canonical=True, scalar_first=True)
    m = np.eye(4)
    m[0:3, 0:3] = rot.as_matrix()
    m[0:3, 3] = t_mm
    t = [float(x) for x in t_mm]
    t_m = [float(x) / 1000.0 for x in t_mm]
    return m, {
        "kuka": t + [float(a), float(b), float(c)],
        "fanuc": t + [float(w_), float(p_), float(r_)],
        "abb": t + [float(x) for x in q],
        "ur": t_m + [float(x) for x in rot.as_rotvec()],
        "urdf": t_m + [float(roll), float(pitch), float(yaw)],
        "matrix": [float(x) for x in m.reshape(16)],
    }


def case(name, source, values):
    rot, t_mm = rotation_from(source, values)
    m, values_by_convention = all_values(rot, t_mm)
    # Every convention's values must reproduce the matrix in scipy itself.
    for conv, vals in values_by_convention.items():
        r2, t2 = rotation_from(conv, vals)
        assert np.abs(r2.as_matrix() - m[0:3, 0:3]).max() < 1e-12, (name, conv)
        assert np.abs(t2 - m[0:3, 3]).max() < 1e-9, (name, conv)
    return {
        "name": name,
        "source": source,
        "source_values": [float(x) for x in values],
        "matrix": [[float(x) for x in row] for row in m],
        "values": values_by_convention,
    }


def edge_cases():
    pi = math.pi
    s3 = 1.0 / math.sqrt(3.0)
    return [
        case("identity", "kuka", [0, 0, 0, 0, 0, 0]),
        case("kuka_a90", "kuka", [100, 200, 300, 90, 0, 0]),
        case("kuka_b90_lock", "kuka", [10, -20, 30, 30, 90, 20]),
        case("kuka_bminus90_lock", "kuka", [-5, 15, 800, -45, -90, 60]),
        case("kuka_b89.9999", "kuka", [1, 2, 3, 10, 89.9999, -170]),
        case("kuka_bminus89.9999", "kuka", [4, 5, 6, 170, -89.9999, 5]),
        case("kuka_a180_c180", "kuka", [0, 0, 0, 180, 0, 180]),
        case("kuka_aminus180_cminus180", "kuka", [0, 0, 0, -180, 0, -180]),
        case("kuka_a180_b30_cminus180", "kuka", [700, -300, 1200, 180, 30, -180]),
        case("kuka_c180", "kuka", [0, 0, 0, 0, 0, 180]),
        case("fanuc_p90_lock", "fanuc", [250, 0, 400, 15, 90, -30]),
        case("fanuc_pminus90_lock", "fanuc", [250, 0, 400, -120, -90, 45]),
        case("ur_pi_about_x", "ur", [0.1, 0.2, 0.3, pi, 0, 0]),
        case("ur_pi_about_minus_y", "ur", [0.1, -0.2, 0.3, 0, -pi, 0]),
        case("ur_pi_about_111", "ur", [-0.4, 0.5, 0.6, pi * s3, pi * s3, pi * s3]),
        case("ur_pi_minus_1e-9", "ur", [0.5, 0.5, 0.5, (pi - 1e-9) * 0.6, 0.0, (pi - 1e-9) * -0.8]),
        case("ur_tiny_1e-12", "ur", [0, 0, 0, 1e-12, -2e-12, 0.5e-12]),
        case("abb_w_negative", "abb", [10, 20, 30, -0.5, 0.5, 0.5, 0.5]),
        case("abb_w_zero_x", "abb", [0, 0, 0, 0, 1, 0, 0]),
        case("abb_w_zero_yz", "abb", [0, 0, 0, 0, 0, -0.6, 0.8]),
        case("abb_not_normalised", "abb", [1, 1, 1, 3 * 0.7, 3 * 0.1, 3 * -0.7, 3 * 0.1]),
        case("urdf_pitch_half_pi", "urdf", [0.01, 0.02, 0.03, 0.3, pi / 2, -0.7]),
        case("urdf_general", "urdf", [1.2, -0.4, 0.8, -2.5, 0.4, 3.0]),
    ]


def random_cases(rng):
    cases = []
    rots = Rotation.random(40, rng=np.random.default_rng(SEED))
    for i in range(40):
        m = np.eye(4)
        m[0:3, 0:3] = rots[i].as_matrix()
        m[0:3, 3] = rng.uniform(-1500, 1500, size=3)
        cases.append(case(f"random_matrix_{i}", "matrix", m.reshape(16)))
    for i in range(8):
        t = list(rng.uniform(-1500, 1500, size=3))
        a, c = rng.uniform(-180, 180, size=2)
        b = rng.uniform(-90, 90)
        cases.append(case(f"random_kuka_{i}", "kuka", t + [a, b, c]))
        cases.append(case(f"random_fanuc_{i}", "fanuc", t + [c, b, a]))
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        cases.append(case(f"random_abb_{i}", "abb", t + list(q)))
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        cases.append(case(f"random_ur_{i}", "ur", [x / 1000 for x in t] + list(axis * rng.uniform(0, math.pi))))
        rpy = [rng.uniform(-math.pi, math.pi), rng.uniform(-math.pi / 2, math.pi / 2), rng.uniform(-math.pi, math.pi)]
        cases.append(case(f"random_urdf_{i}", "urdf", [x / 1000 for x in t] + rpy))
    return cases


def main():
    rng = np.random.default_rng(SEED)
    check_conventions_independently(rng)
    doc = {
        "generator": f"testdata/poses/generate_vectors.py, scipy {scipy.__version__}, numpy {np.__version__}, seed {SEED}",
        "conventions": {
            "kuka": "x y z mm, A B C deg, R = Rz(A) Ry(B) Rx(C); scipy from_euler('ZYX')",
            "fanuc": "x y z mm, W P R deg, R = Rz(R) Ry(P) Rx(W); scipy from_euler('xyz')",
            "abb": "x y z mm, q1..q4 = w x y z; scipy as_quat(canonical=True, scalar_first=True)",
            "ur": "x y z m, rotation vector rad; scipy as_rotvec",
            "urdf": "x y z m, roll pitch yaw rad, R = Rz(yaw) Ry(pitch) Rx(roll); scipy from_euler('xyz')",
            "matrix": "16 values row-major, translation mm",
        },
        "note": "At gimbal lock scipy sets the third angle to zero; compare rotations, not angle triples, there.",
        "cases": edge_cases() + random_cases(rng),
    }
    OUT.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {len(doc['cases'])} cases to {OUT}")


if __name__ == "__main__":
    main()
