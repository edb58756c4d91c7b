#!/usr/bin/env python3
"""Time the peers (Open3D 0.20, small_gicp) on Swath's files: one JSON line per operation.

    python bench/peers.py OP --lib LIB FILE... [parameters]

OP / LIB:
    voxel     o3d | sg     voxel downsampling, --size mm
    normals   o3d | sg     o3d: hybrid search (--radius, --max-nn) or --k for k nearest; sg: --k
    icp       o3d          point-to-plane ICP of FILE[0] onto FILE[1] (--max-dist; target normals
                           estimated before timing, hybrid --radius / --max-nn, their time in
                           normals_s; start --init FILE, a 4×4 as `bench/icp_start.py` writes it)
    gicp      sg           small_gicp's whole GICP call (downsampling --size, --k, --max-dist)
    multiway  o3d          pose graph of all FILEs (voxel --size, pairwise point-to-plane ICP, LM)
    poisson   o3d          screened Poisson, --depth (normals estimated before timing if absent)
    pipeline  o3d          the whole steel-node job on the sweep FILEs: read, voxel, normals,
                           multiway, merge, Poisson, Taubin, write --stl (one run, all timed)

Every line: op, lib, n_in, n_out, read_s (reading the files), op_s (median of --runs runs, the
operation alone), runs, peak_rss_mb (the process's peak resident set), read_cpu_s / op_cpu_s
(Open3D's read, any timed operation: CPU seconds of all threads, for loaded machines where wall
times mostly measure waiting), plus op-specific fields.
Compare Swath's whole process (`/usr/bin/time` or its `--json` "seconds") with read_s + op_s.
Threads: every peer uses all cores (Open3D's OpenMP default; small_gicp num_threads = cores).
"""
import argparse
import json
import os
import resource
import statistics
import sys
import time

import numpy as np

CORES = os.cpu_count() or 1


def peak_rss_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


CPU_S = {}  # process CPU seconds (all threads) of the last median_time / read, by what was timed


def median_time(fn, runs, what="op_cpu_s"):
    out, times, cpu = None, [], []
    for _ in range(runs):
        start, start_cpu = time.perf_counter(), time.process_time()
        out = fn()
        times.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
    CPU_S[what] = statistics.median(cpu)
    return out, statistics.median(times)


# ---- reading -----------------------------------------------------------------------------

PLY_TYPES = {"char": "i1", "uchar": "u1", "short": "i2", "ushort": "u2", "int": "i4", "uint": "u4",
             "float": "f4", "double": "f8", "int8": "i1", "uint8": "u1", "int16": "i2", "uint16": "u2",
             "int32": "i4", "uint32": "u4", "float32": "f4", "float64": "f8"}


def read_xyz_numpy(path):
    """x, y, z (float64, N×3) of a binary little-endian PLY's vertices, read with numpy (the
    fastest way to hand small_gicp a file; its own read_ply is for xyz-only test files)."""
    with open(path, "rb") as f:
        header, fields, count = [], [], 0
        while True:
            line = f.readline()
            if not line:
                sys.exit(f"{path}: no end_header")
            words = line.decode("ascii", "replace").split()
            header.append(words)
            if words[:2] == ["element", "vertex"]:
                count = int(words[2])
            elif words[:1] == ["element"] and fields:
                break
            elif words[:1] == ["property"] and count and len(header) and words[1] != "list":
                fields.append((words[2], "<" + PLY_TYPES[words[1]]))
            if words[:1] == ["end_header"]:
                break
        if ["format", "binary_little_endian", "1.0"] not in header:
            sys.exit(f"{path}: only binary_little_endian PLY is read for small_gicp")
        body = np.fromfile(f, dtype=np.dtype(fields), count=count)
    xyz = np.empty((count, 3))
    for k, name in enumerate("xyz"):
        xyz[:, k] = body[name]
    return xyz[np.isfinite(xyz).all(axis=1)]


def read_o3d(paths):
    import open3d as o3d
    start, start_cpu = time.perf_counter(), time.process_time()
    clouds = [o3d.io.read_point_cloud(p) for p in paths]
    CPU_S["read_cpu_s"] = time.process_time() - start_cpu
    return clouds, time.perf_counter() - start


def read_sg(paths):
    import small_gicp
    start = time.perf_counter()
    points = np.concatenate([read_xyz_numpy(p) for p in paths])
    cloud = small_gicp.PointCloud(points)
    return cloud, points, time.perf_counter() - start


def read_init(path):
    """The start pose: the identity, or a JSON 4×4 (nested rows, or an object with "transform")."""
    if not path:
        return np.identity(4)
    with open(path) as f:
        value = json.load(f)
    m = np.asarray(value["transform"] if isinstance(value, dict) else value, dtype=np.float64)
    if m.shape != (4, 4):
        sys.exit(f"--init {path}: expected a 4×4")
    return m


# ---- Open3D ------------------------------------------------------------------------------

def o3d_hybrid(a):
    import open3d as o3d
    if a.k:
        return o3d.geometry.KDTreeSearchParamKNN(knn=a.k)
    return o3d.geometry.KDTreeSearchParamHybrid(radius=a.radius, max_nn=a.max_nn)


def o3d_merged(clouds):
    merged = clouds[0]
    for c in clouds[1:]:
        merged += c
    return merged


def o3d_multiway(clouds, size, radius, max_nn):
    """Open3D's multiway registration recipe: voxel, normals, pairwise ICP (coarse then fine)
    for every pair, odometry edges certain and loop edges uncertain, LM global optimisation."""
    import open3d as o3d
    reg = o3d.pipelines.registration
    downs = []
    for c in clouds:
        d = c.voxel_down_sample(size)
        d.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=radius, max_nn=max_nn))
        downs.append(d)
    coarse, fine = 15 * size, 1.5 * size
    graph = reg.PoseGraph()
    odometry = np.identity(4)
    graph.nodes.append(reg.PoseGraphNode(odometry))
    plane = reg.TransformationEstimationPointToPlane()
    for i in range(len(downs)):
        for j in range(i + 1, len(downs)):
            first = reg.registration_icp(downs[i], downs[j], coarse, np.identity(4), plane)
            second = reg.registration_icp(downs[i], downs[j], fine, first.transformation, plane)
            info = reg.get_information_matrix_from_point_clouds(downs[i], downs[j], fine, second.transformation)
            loop = j != i + 1
            if not loop:
                odometry = second.transformation @ odometry
                graph.nodes.append(reg.PoseGraphNode(np.linalg.inv(odometry)))
            graph.edges.append(reg.PoseGraphEdge(i, j, second.transformation, info, uncertain=loop))
    option = reg.GlobalOptimizationOption(max_correspondence_distance=fine, edge_prune_threshold=0.25, reference_node=0)
    reg.global_optimization(graph, reg.GlobalOptimizationLevenbergMarquardt(),
                            reg.GlobalOptimizationConvergenceCriteria(), option)
    return graph, downs


def run_o3d(a):
    import open3d as o3d
    if a.op == "pipeline":
        return o3d_pipeline(a)
    clouds, read_s = read_o3d(a.files)
    n_in = sum(len(c.points) for c in clouds)
    extra = {}
    if a.op == "voxel":
        pc = o3d_merged(clouds)
        out, op_s = median_time(lambda: pc.voxel_down_sample(a.size), a.runs)
        n_out = len(out.points)
    elif a.op == "normals":
        pc = o3d_merged(clouds)
        param = o3d_hybrid(a)
        _, op_s = median_time(lambda: pc.estimate_normals(param), a.runs)
        n_out = len(pc.normals)
        extra = {"k": a.k} if a.k else {"radius": a.radius, "max_nn": a.max_nn}
    elif a.op == "icp":
        source, target = clouds[0], clouds[1]
        t = time.perf_counter()
        target.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=a.radius, max_nn=a.max_nn))
        extra["normals_s"] = round(time.perf_counter() - t, 4)
        plane = o3d.pipelines.registration.TransformationEstimationPointToPlane()
        start = read_init(a.init)
        run = lambda: o3d.pipelines.registration.registration_icp(source, target, a.max_dist, start, plane)
        out, op_s = median_time(run, a.runs)
        n_out = len(out.correspondence_set)
        extra.update(fitness=out.fitness, rmse=out.inlier_rmse, target_from_source=np.asarray(out.transformation).tolist())
    elif a.op == "multiway":
        (graph, _), op_s = median_time(lambda: o3d_multiway(clouds, a.size, a.radius, a.max_nn), a.runs)
        n_out = len(graph.nodes)
        extra = {"world_from_scan": [np.asarray(n.pose).tolist() for n in graph.nodes]}
    elif a.op == "poisson":
        pc = o3d_merged(clouds)
        if not pc.has_normals():
            pc.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=a.radius, max_nn=a.max_nn))
        run = lambda: o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(pc, depth=a.depth)
        (mesh, _), op_s = median_time(run, a.runs)
        n_out = len(mesh.triangles)
        extra = {"depth": a.depth, "vertices": len(mesh.vertices)}
    else:
        sys.exit(f"op {a.op} is not timed for o3d")
    return dict(n_in=n_in, n_out=n_out, read_s=read_s, op_s=op_s, **extra)


def o3d_pipeline(a):
    """The steel-node job as an Open3D user writes it, every step timed, one run."""
    import open3d as o3d
    steps, start = {}, time.perf_counter()
    clouds, steps["read_s"] = read_o3d(a.files)
    n_in = sum(len(c.points) for c in clouds)
    t = time.perf_counter()
    graph, downs = o3d_multiway(clouds, a.size, a.radius, a.max_nn)
    steps["voxel_normals_multiway_s"] = time.perf_counter() - t
    t = time.perf_counter()
    merged = o3d.geometry.PointCloud()
    for d, node in zip(downs, graph.nodes):
        merged += d.transform(node.pose)
    merged = merged.voxel_down_sample(a.size)
    merged.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=a.radius, max_nn=a.max_nn))
    merged.orient_normals_consistent_tangent_plane(a.max_nn)
    steps["merge_s"] = time.perf_counter() - t
    t = time.perf_counter()
    mesh, _ = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(merged, depth=a.depth)
    steps["poisson_s"] = time.perf_counter() - t
    t = time.perf_counter()
    mesh = mesh.filter_smooth_taubin(number_of_iterations=10)
    mesh.compute_triangle_normals()
    steps["taubin_s"] = time.perf_counter() - t
    t = time.perf_counter()
    o3d.io.write_triangle_mesh(a.stl, mesh)
    steps["write_s"] = time.perf_counter() - t
    total = time.perf_counter() - start
    read_s = steps.pop("read_s")
    return dict(n_in=n_in, n_out=len(mesh.triangles), read_s=read_s, op_s=total - read_s, total_s=total, stl=a.stl,
                **{k: round(v, 3) for k, v in steps.items()})


# ---- small_gicp --------------------------------------------------------------------------

def run_sg(a):
    import small_gicp
    cloud, points, read_s = read_sg(a.files[:1] if a.op == "gicp" else a.files)
    extra = {"threads": CORES}
    if a.op == "voxel":
        out, op_s = median_time(lambda: small_gicp.voxelgrid_sampling(cloud, a.size, CORES), a.runs)
        n_out = out.size()
    elif a.op == "normals":
        k = a.k or 20

        def run():
            tree = small_gicp.KdTree(cloud, CORES)
            small_gicp.estimate_normals(cloud, tree, k, CORES)
        _, op_s = median_time(run, a.runs)
        n_out = cloud.size()
        extra["k"] = k
    elif a.op == "gicp":
        _, target, t = read_sg(a.files[1:2])
        read_s += t
        extra["n_target"] = len(target)
        run = lambda: small_gicp.align(target, points, registration_type="GICP", downsampling_resolution=a.size,
                                       max_correspondence_distance=a.max_dist, num_threads=CORES)
        out, op_s = median_time(run, a.runs)
        n_out = out.num_inliers
        extra.update(converged=out.converged, iterations=out.iterations, target_from_source=np.asarray(out.T_target_source).tolist())
    else:
        sys.exit(f"op {a.op} is not timed for sg")
    return dict(n_in=len(points), n_out=n_out, read_s=read_s, op_s=op_s, **extra)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("op", choices=["voxel", "normals", "icp", "gicp", "multiway", "poisson", "pipeline"])
    ap.add_argument("files", nargs="+")
    ap.add_argument("--lib", choices=["o3d", "sg"], default="o3d")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--size", type=float, default=0.5, help="voxel edge, mm")
    ap.add_argument("--radius", type=float, default=1.5, help="normals search radius, mm")
    ap.add_argument("--max-nn", type=int, default=30)
    ap.add_argument("--k", type=int, default=0, help="k nearest neighbours (normals, gicp)")
    ap.add_argument("--max-dist", type=float, default=1.0, help="ICP correspondence distance, mm")
    ap.add_argument("--init", help="icp: start pose, a JSON 4×4 (bench/icp_start.py)")
    ap.add_argument("--depth", type=int, default=9, help="Poisson octree depth")
    ap.add_argument("--stl", default="/tmp/peers_pipeline.stl", help="pipeline output")
    a = ap.parse_args()
    if a.op in ("multiway", "pipeline"):
        a.runs = 1 if a.op == "pipeline" else min(a.runs, 2)
    result = run_o3d(a) if a.lib == "o3d" else run_sg(a)
    line = {"op": a.op, "lib": a.lib, **result, "runs": a.runs, "peak_rss_mb": round(peak_rss_mb(), 1),
            **{k: round(v, 4) for k, v in CPU_S.items()}}
    for key in ("read_s", "op_s", "total_s"):
        if key in line:
            line[key] = round(line[key], 4)
    print(json.dumps(line))


if __name__ == "__main__":
    main()
