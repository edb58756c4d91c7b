#!/usr/bin/env python3
"""Independent check of files written by Swath: read them with Open3D and compare with the
expected values in a JSON sidecar written by the Rust test (swath-io/tests/interop_open3d.rs).

Usage: check_open3d.py SIDECAR.json
       check_open3d.py --write DIR   (the other direction: Open3D writes PLY/PCD/STL/OBJ files of
                                      a known cloud and mesh into DIR, plus DIR/open3d_written.json
                                      with the values for Swath to compare against)
Sidecar: {"files": [{"path": str, "kind": "cloud" | "mesh", "points": int,
                     "positions": [[index, x, y, z], ...], "normals": [[index, nx, ny, nz], ...],
                     "triangles": int, "corners": [[triangle, [[x, y, z] * 3]], ...],
                     "colours": [[vertex, r, g, b], ...]}, ...]}   (colours: meshes, 0-255, optional)
Positions are mm; tolerance is relative 1e-6 (f32 written, f64 read); colours must match exactly.
Exits 0 when every file matches, 1 with one line per mismatch otherwise.
Install: apt-get install -y libusb-1.0-0 libgomp1
         python3 -m venv /work/o3d-venv && /work/o3d-venv/bin/pip install open3d==0.20.0 numpy
"""
import json
import sys

import numpy as np
import open3d as o3d


def close(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and np.allclose(a, b, rtol=1e-6, atol=1e-9)


def check_cloud(spec, errors):
    name = spec["path"]
    pc = o3d.io.read_point_cloud(name)
    pts = np.asarray(pc.points)
    if len(pts) != spec["points"]:
        errors.append(f"{name}: {len(pts)} points, expected {spec['points']}")
        return
    for i, *xyz in spec.get("positions", []):
        if not close(pts[i], xyz):
            errors.append(f"{name}: point {i} is {pts[i].tolist()}, expected {xyz}")
    if spec.get("normals"):
        if not pc.has_normals():
            errors.append(f"{name}: Open3D found no normals")
            return
        nrm = np.asarray(pc.normals)
        for i, *n in spec["normals"]:
            if not close(nrm[i], n):
                errors.append(f"{name}: normal {i} is {nrm[i].tolist()}, expected {n}")


def check_mesh(spec, errors):
    name = spec["path"]
    mesh = o3d.io.read_triangle_mesh(name)
    tris = np.asarray(mesh.triangles)
    verts = np.asarray(mesh.vertices)
    if len(tris) != spec["triangles"]:
        errors.append(f"{name}: {len(tris)} triangles, expected {spec['triangles']}")
        return
    if "points" in spec and len(verts) != spec["points"]:
        errors.append(f"{name}: {len(verts)} vertices, expected {spec['points']}")
    for t, corners in spec.get("corners", []):
        got = verts[tris[t]]
        if not close(got, corners):
            errors.append(f"{name}: triangle {t} corners {got.tolist()}, expected {corners}")
    if spec.get("colours"):
        if not mesh.has_vertex_colors():
            errors.append(f"{name}: Open3D found no vertex colours")
            return
        rgb = np.rint(np.asarray(mesh.vertex_colors) * 255.0).astype(int)
        for v, *c in spec["colours"]:
            if rgb[v].tolist() != c:
                errors.append(f"{name}: vertex {v} colour {rgb[v].tolist()}, expected {c}")


def write_files(out_dir):
    """Open3D writes a known cloud (xyz + normals) and mesh; the JSON says what they hold."""
    import os
    rng = np.random.default_rng(7)
    pts = rng.uniform(-500.0, 500.0, size=(300, 3)).astype(np.float32).astype(np.float64)
    nrm = rng.normal(size=(300, 3))
    nrm = (nrm / np.linalg.norm(nrm, axis=1, keepdims=True)).astype(np.float32).astype(np.float64)
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
    pc.normals = o3d.utility.Vector3dVector(nrm)
    verts = np.array([[0, 0, 0], [10, 0, 0], [0, 10, 0], [0, 0, 10], [10, 10, 5]], dtype=np.float64)
    tris = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3], [1, 4, 2]], dtype=np.int32)
    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(verts), o3d.utility.Vector3iVector(tris))
    rgb = np.array([[0, 0, 255], [255, 0, 0], [0, 255, 0], [255, 255, 0], [12, 34, 56]], dtype=np.float64)
    mesh.vertex_colors = o3d.utility.Vector3dVector(rgb / 255.0)
    files = []
    for name, ascii in [("o3d_ascii.ply", True), ("o3d_bin.ply", False), ("o3d_ascii.pcd", True), ("o3d_bin.pcd", False), ("o3d.xyz", True)]:
        path = os.path.join(out_dir, name)
        if not o3d.io.write_point_cloud(path, pc, write_ascii=ascii):
            sys.exit(f"Open3D failed to write {path}")
        files.append({"path": path, "kind": "cloud", "normals": not name.endswith(".xyz")})
    mesh.compute_triangle_normals()
    for name, ascii in [("o3d_mesh_ascii.ply", True), ("o3d_mesh_bin.ply", False), ("o3d_mesh_bin.stl", False), ("o3d_mesh.obj", True)]:
        path = os.path.join(out_dir, name)
        if not o3d.io.write_triangle_mesh(path, mesh, write_ascii=ascii, write_vertex_normals=False):
            sys.exit(f"Open3D failed to write {path}")
        files.append({"path": path, "kind": "mesh"})
    expected = {"files": files, "positions": pts.tolist(), "normals": nrm.tolist(),
                "vertices": verts.tolist(), "triangles": tris.tolist(), "colours": rgb.astype(int).tolist()}
    with open(os.path.join(out_dir, "open3d_written.json"), "w") as f:
        json.dump(expected, f)
    print(f"open3d {o3d.__version__}: wrote {len(files)} files")


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--write":
        write_files(sys.argv[2])
        return
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        sidecar = json.load(f)
    errors = []
    for spec in sidecar["files"]:
        (check_mesh if spec["kind"] == "mesh" else check_cloud)(spec, errors)
    for e in errors:
        print("MISMATCH", e)
    print(f"open3d {o3d.__version__}: checked {len(sidecar['files'])} files, {len(errors)} mismatches")
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
