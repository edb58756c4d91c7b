"""Independent forward kinematics for the robots of swath-plan's robot table.

Not Swath's code and not rs-opw's: the KUKA KR 30-3 and the ABB IRB 2400/10 as products of
exponentials (screw axes read off each robot's own zero pose from the datasheet lengths), the
UR5e as UR's standard DH table. Reads {"robot": NAME, "joints": [[q1..q6 rad], ...]} on stdin,
prints [[4x4 rows of base_from_flange, mm], ...] on stdout. numpy only.
"""
import json
import sys

import numpy as np


def rot(axis, angle):
    """Rotation matrix about a unit axis (Rodrigues)."""
    a = np.asarray(axis, float)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def screw(axis, point, angle):
    """4x4 rotation by angle about the line through point along axis."""
    t = np.eye(4)
    r = rot(axis, angle)
    p = np.asarray(point, float)
    t[:3, :3] = r
    t[:3, 3] = p - r @ p
    return t


def poe(axes, q, home):
    t = np.eye(4)
    for (w, p), angle in zip(axes, q):
        t = t @ screw(w, p, angle)
    return t @ home


def flange_home(x, z):
    """Flange at (x, 0, z) pointing along +x: z_flange = +x_base, x_flange = -z_base."""
    m = np.eye(4)
    m[:3, :3] = rot([0, 1, 0], np.pi / 2)
    m[:3, 3] = [x, 0, z]
    return m


# KUKA KR 30-3 at A1..A6 = 0: upper arm horizontal forward, forearm in line with it 145 mm above
# the A3 axis. KUKA's A1, A4, A6 turn clockwise about +z / +x (so about -z, -x).
KR30 = (
    [([0, 0, -1], [0, 0, 0]), ([0, 1, 0], [350, 0, 815]), ([0, 1, 0], [1200, 0, 815]),
     ([-1, 0, 0], [1200, 0, 960]), ([0, 1, 0], [2020, 0, 960]), ([-1, 0, 0], [2020, 0, 960])],
    flange_home(2190, 960),
)
# ABB IRB 2400/10 at axes 1..6 = 0: upper arm up, forearm horizontal 135 mm above the axis 3.
IRB2400 = (
    [([0, 0, 1], [0, 0, 0]), ([0, 1, 0], [100, 0, 615]), ([0, 1, 0], [100, 0, 1320]),
     ([1, 0, 0], [100, 0, 1455]), ([0, 1, 0], [855, 0, 1455]), ([1, 0, 0], [855, 0, 1455])],
    flange_home(940, 1455),
)


def ur5e(q):
    d = [162.5, 0, 0, 133.3, 99.7, 99.6]
    a = [0, -425.0, -392.2, 0, 0, 0]
    alpha = [np.pi / 2, 0, 0, np.pi / 2, -np.pi / 2, 0]
    t = np.eye(4)
    for i in range(6):
        ct, st = np.cos(q[i]), np.sin(q[i])
        ca, sa = np.cos(alpha[i]), np.sin(alpha[i])
        t = t @ np.array([[ct, -st * ca, st * sa, a[i] * ct], [st, ct * ca, -ct * sa, a[i] * st],
                          [0, sa, ca, d[i]], [0, 0, 0, 1]])
    return t


def main():
    request = json.load(sys.stdin)
    robot = request["robot"]
    out = []
    for q in request["joints"]:
        if robot == "kr30-3":
            t = poe(KR30[0], q, KR30[1])
        elif robot == "irb2400-10":
            t = poe(IRB2400[0], q, IRB2400[1])
        elif robot == "ur5e":
            t = ur5e(q)
        else:
            sys.exit(f"unknown robot {robot}")
        out.append(t.tolist())
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
