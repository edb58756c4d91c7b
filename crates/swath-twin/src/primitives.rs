//! Closed, outward-oriented mesh building blocks for the built-in scenes (part frame, mm).
//!
//! Every solid here is a closed 2-manifold (each edge shared by exactly two triangles, in
//! opposite directions) with counter-clockwise triangles seen from outside, so its signed
//! volume is positive. Tessellation is parametrised (cell size, segment counts, chordal error).
//! Positions are computed in f64 and stored as f32.
//!
//! * [`box_mesh`] — axis-aligned box centred at the origin, faces gridded.
//! * [`cylinder`], [`tube`] — solid cylinder / hollow tube along +z from z = 0.
//! * [`leaning_tube`] — a tube leaning in the y–z plane, cut flat by z = 0 (a welded stub).
//! * [`rounded_rect_tube`] — a square/rectangular hollow section with rounded corners.
//! * [`extruded_polygon`] — any simple polygon (e.g. an I-section) extruded along +z.
//! * [`sphere`] — icosphere centred at the origin with a guaranteed chordal error.
//! * [`rectilinear_solid`] — a union of cells of a rectilinear grid (plates with pockets, slots).
//! * [`plane_patch`] — a one-sided gridded rectangle at z = 0 facing +z (not closed).

use crate::error::{Error, Result};
use std::collections::HashMap;
use std::f64::consts::TAU;
use swath_mesh::TriMesh;

/// Axis-aligned box of `size_mm` (x, y, z edge lengths) centred at the origin; each face is a
/// grid whose cells are at most `cell_mm` long (`f64::INFINITY` gives the minimal 12 triangles).
pub fn box_mesh(size_mm: [f64; 3], cell_mm: f64) -> Result<TriMesh> {
    for (k, s) in size_mm.iter().enumerate() {
        positive(&format!("box size[{k}] (mm)"), *s)?;
    }
    positive("box cell size (mm)", cell_mm)?;
    let cells = [grid_cells(size_mm[0], cell_mm)?, grid_cells(size_mm[1], cell_mm)?, grid_cells(size_mm[2], cell_mm)?];
    let [cx, cy, cz] = cells.map(|c| c as usize);
    check_triangle_budget(4 * (cx * cy + cy * cz + cz * cx))?;
    let coord = |axis: usize, i: u32| -0.5 * size_mm[axis] + size_mm[axis] * f64::from(i) / f64::from(cells[axis]);
    let mut mesh = TriMesh::default();
    for axis in 0..3 {
        for sign in [1.0, -1.0] {
            let (u, v) = if sign > 0.0 { ((axis + 1) % 3, (axis + 2) % 3) } else { ((axis + 2) % 3, (axis + 1) % 3) };
            let base = mesh.vertices.len() as u32;
            for j in 0..=cells[v] {
                for i in 0..=cells[u] {
                    let mut p = [0.0f64; 3];
                    p[axis] = sign * 0.5 * size_mm[axis];
                    p[u] = coord(u, i);
                    p[v] = coord(v, j);
                    mesh.vertices.push(p.map(|c| c as f32));
                }
            }
            push_grid_triangles(&mut mesh, base, cells[u], cells[v]);
        }
    }
    Ok(weld(&mesh))
}

/// Solid cylinder of `radius_mm` along +z from z = 0 to `height_mm`, `segments` around.
pub fn cylinder(radius_mm: f64, height_mm: f64, segments: u32) -> Result<TriMesh> {
    positive("cylinder radius (mm)", radius_mm)?;
    positive("cylinder height (mm)", height_mm)?;
    let ring = circle(radius_mm, segments)?;
    Ok(capped_prism(&lift(&ring, 0.0), &lift(&ring, height_mm)))
}

/// Hollow round tube (outer and inner radius, mm) along +z from z = 0 to `height_mm`, with flat
/// annular ends, `segments` around.
pub fn tube(outer_radius_mm: f64, inner_radius_mm: f64, height_mm: f64, segments: u32) -> Result<TriMesh> {
    check_wall(outer_radius_mm, inner_radius_mm)?;
    positive("tube height (mm)", height_mm)?;
    let (outer, inner) = (circle(outer_radius_mm, segments)?, circle(inner_radius_mm, segments)?);
    Ok(ring_tube(&lift(&outer, 0.0), &lift(&outer, height_mm), &lift(&inner, 0.0), &lift(&inner, height_mm)))
}

/// Round tube whose axis passes through the origin and leans by `lean_rad` from +z towards +y;
/// its lower end is cut by the plane z = 0 (an elliptical annulus lying on that plane, as a
/// tube welded onto a flat face), its upper end is square to the axis at `axis_length_mm` from
/// the origin. The solid volume is exactly π(R² − r²)·`axis_length_mm` for the exact surface.
pub fn leaning_tube(outer_radius_mm: f64, inner_radius_mm: f64, axis_length_mm: f64, lean_rad: f64, segments: u32) -> Result<TriMesh> {
    check_wall(outer_radius_mm, inner_radius_mm)?;
    if !(0.0..1.4).contains(&lean_rad) {
        return Err(bad("tube lean (rad)", lean_rad, "must lie in [0, 1.4)"));
    }
    if !greater(axis_length_mm, outer_radius_mm * lean_rad.tan()) {
        return Err(bad("tube axis length (mm)", axis_length_mm, "the top end must clear the cut plane"));
    }
    let axis = [0.0, lean_rad.sin(), lean_rad.cos()];
    let side = [0.0, lean_rad.cos(), -lean_rad.sin()];
    let ring = |radius: f64, top: bool| -> Result<Vec<[f64; 3]>> {
        Ok(circle(radius, segments)?
            .iter()
            .map(|&[c, s]| {
                let radial = [c, s * side[1], s * side[2]];
                // Bottom: slide along the axis until z = 0; top: axis_length along the axis.
                let along = if top { axis_length_mm } else { -radial[2] / axis[2] };
                [0, 1, 2].map(|k| radial[k] + along * axis[k])
            })
            .collect())
    };
    Ok(ring_tube(
        &ring(outer_radius_mm, false)?,
        &ring(outer_radius_mm, true)?,
        &ring(inner_radius_mm, false)?,
        &ring(inner_radius_mm, true)?,
    ))
}

/// Rectangular hollow section along +z from z = 0 to `height_mm`: outer size `width_mm` ×
/// `depth_mm` centred at the origin, wall `thickness_mm`, outer corner radius `outer_corner_mm`
/// (> wall) and inner corner radius `outer_corner_mm − thickness_mm` (concentric, as EN 10219),
/// each corner with `corner_segments` segments; open ends are closed by flat annular rings.
pub fn rounded_rect_tube(
    width_mm: f64,
    depth_mm: f64,
    thickness_mm: f64,
    outer_corner_mm: f64,
    height_mm: f64,
    corner_segments: u32,
) -> Result<TriMesh> {
    positive("hollow section height (mm)", height_mm)?;
    positive("hollow section wall (mm)", thickness_mm)?;
    if !(outer_corner_mm > thickness_mm && 2.0 * outer_corner_mm < width_mm.min(depth_mm)) {
        return Err(bad("outer corner radius (mm)", outer_corner_mm, "must lie in (wall, half the smaller side)"));
    }
    let outer = rounded_rect(0.5 * width_mm, 0.5 * depth_mm, outer_corner_mm, corner_segments)?;
    let inner =
        rounded_rect(0.5 * width_mm - thickness_mm, 0.5 * depth_mm - thickness_mm, outer_corner_mm - thickness_mm, corner_segments)?;
    Ok(ring_tube(&lift(&outer, 0.0), &lift(&outer, height_mm), &lift(&inner, 0.0), &lift(&inner, height_mm)))
}

/// A simple polygon (x, y in mm, either winding, no self-intersections) extruded along +z from
/// z = 0 to `height_mm`; caps by ear clipping.
pub fn extruded_polygon(polygon_mm: &[[f64; 2]], height_mm: f64) -> Result<TriMesh> {
    positive("extrusion height (mm)", height_mm)?;
    if polygon_mm.len() < 3 {
        return Err(bad("polygon vertex count", polygon_mm.len() as f64, "needs at least 3"));
    }
    let mut ring = polygon_mm.to_vec();
    let area = polygon_area(&ring);
    if !greater(area.abs(), 0.0) {
        return Err(bad("polygon area (mm²)", area, "must be non-zero"));
    }
    if area < 0.0 {
        ring.reverse();
    }
    let caps = ear_clip(&ring)?;
    let n = ring.len() as u32;
    let mut mesh = TriMesh::default();
    mesh.vertices.extend(lift(&ring, 0.0).iter().chain(lift(&ring, height_mm).iter()).map(|p| p.map(|c| c as f32)));
    for i in 0..n {
        let j = (i + 1) % n;
        push_quad(&mut mesh, [i, j, n + j, n + i]);
    }
    for [a, b, c] in caps {
        mesh.triangles.push([c, b, a]);
        mesh.triangles.push([n + a, n + b, n + c]);
    }
    Ok(mesh)
}

/// Icosphere of `radius_mm` centred at the origin, subdivided until the largest distance
/// between a flat triangle and the true sphere (chordal error R − distance of the triangle's
/// plane from the centre) is ≤ `max_chordal_error_mm`. R = 40 mm at 0.005 mm gives 6
/// subdivisions: 81 920 triangles, 40 962 vertices.
pub fn sphere(radius_mm: f64, max_chordal_error_mm: f64) -> Result<TriMesh> {
    positive("sphere radius (mm)", radius_mm)?;
    positive("sphere chordal error (mm)", max_chordal_error_mm)?;
    let (mut points, mut triangles) = icosahedron();
    for _ in 0..MAX_SPHERE_SUBDIVISIONS {
        if max_chordal_error(&points, &triangles, radius_mm) <= max_chordal_error_mm {
            break;
        }
        (points, triangles) = subdivide_on_unit_sphere(&points, &triangles);
    }
    let error = max_chordal_error(&points, &triangles, radius_mm);
    if error > max_chordal_error_mm {
        return Err(bad("sphere chordal error (mm)", max_chordal_error_mm, "needs more than MAX_SPHERE_SUBDIVISIONS (8: 1.3 M triangles)"));
    }
    let vertices = points.iter().map(|p| p.map(|c| (c * radius_mm) as f32)).collect();
    Ok(TriMesh { vertices, triangles, vertex_normals: None })
}

/// One-sided rectangle `size_x_mm` × `size_y_mm` centred at the origin in the plane z = 0,
/// facing +z, gridded with cells at most `cell_mm` long. Open (its rim edges are used once).
pub fn plane_patch(size_x_mm: f64, size_y_mm: f64, cell_mm: f64) -> Result<TriMesh> {
    positive("patch size x (mm)", size_x_mm)?;
    positive("patch size y (mm)", size_y_mm)?;
    positive("patch cell (mm)", cell_mm)?;
    let (nx, ny) = (grid_cells(size_x_mm, cell_mm)?, grid_cells(size_y_mm, cell_mm)?);
    check_triangle_budget(2 * nx as usize * ny as usize)?;
    let mut mesh = TriMesh::default();
    for j in 0..=ny {
        for i in 0..=nx {
            let x = -0.5 * size_x_mm + size_x_mm * f64::from(i) / f64::from(nx);
            let y = -0.5 * size_y_mm + size_y_mm * f64::from(j) / f64::from(ny);
            mesh.vertices.push([x as f32, y as f32, 0.0]);
        }
    }
    push_grid_triangles(&mut mesh, 0, nx, ny);
    Ok(mesh)
}

/// Union of cells of a rectilinear grid: `breaks_mm[axis]` are the increasing cell boundaries
/// along x, y, z (mm) and `filled([i, j, k])` says whether cell (i, j, k) is solid. Emits the
/// boundary quads between solid and empty cells, all on the shared grid, so there are no
/// T-junctions (e.g. a plate with a milled pocket). Cells touching only along an edge make a
/// non-manifold edge; avoid such layouts.
pub fn rectilinear_solid(breaks_mm: [&[f64]; 3], filled: impl Fn([usize; 3]) -> bool) -> Result<TriMesh> {
    for (axis, b) in breaks_mm.iter().enumerate() {
        if b.len() < 2 || b.windows(2).any(|w| !greater(w[1], w[0])) {
            return Err(bad(&format!("grid breaks along axis {axis} (count)"), b.len() as f64, "need ≥ 2 strictly increasing values"));
        }
    }
    let cells = breaks_mm.map(|b| b.len() - 1);
    let solid = |c: [isize; 3]| (0..3).all(|k| c[k] >= 0 && (c[k] as usize) < cells[k]) && filled(c.map(|x| x as usize));
    let mut mesh = TriMesh::default();
    for i in 0..cells[0] {
        for j in 0..cells[1] {
            for k in 0..cells[2] {
                let cell = [i as isize, j as isize, k as isize];
                if !solid(cell) {
                    continue;
                }
                for axis in 0..3 {
                    for sign in [1isize, -1] {
                        let mut neighbour = cell;
                        neighbour[axis] += sign;
                        if !solid(neighbour) {
                            push_cell_face(&mut mesh, breaks_mm, [i, j, k], axis, sign > 0);
                        }
                    }
                }
            }
        }
    }
    Ok(weld(&mesh))
}

/// The face of cell `cell` on side `positive` of `axis`, counter-clockwise seen from outside.
fn push_cell_face(mesh: &mut TriMesh, breaks_mm: [&[f64]; 3], cell: [usize; 3], axis: usize, positive: bool) {
    let (u, v) = if positive { ((axis + 1) % 3, (axis + 2) % 3) } else { ((axis + 2) % 3, (axis + 1) % 3) };
    let base = mesh.vertices.len() as u32;
    for (du, dv) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
        let mut p = [0.0f64; 3];
        p[axis] = breaks_mm[axis][cell[axis] + usize::from(positive)];
        p[u] = breaks_mm[u][cell[u] + du];
        p[v] = breaks_mm[v][cell[v] + dv];
        mesh.vertices.push(p.map(|c| c as f32));
    }
    push_quad(mesh, [base, base + 1, base + 2, base + 3]);
}

/// Counter-clockwise circle of `segments` points (mm); at least 3 segments.
pub fn circle(radius_mm: f64, segments: u32) -> Result<Vec<[f64; 2]>> {
    if !(3..=1_000_000).contains(&segments) {
        return Err(bad("circle segments", f64::from(segments), "must lie in 3..=1 000 000"));
    }
    Ok((0..segments)
        .map(|i| {
            let a = TAU * f64::from(i) / f64::from(segments);
            [radius_mm * a.cos(), radius_mm * a.sin()]
        })
        .collect())
}

/// Counter-clockwise rounded rectangle with half sizes `half_x_mm`, `half_y_mm` and corner
/// radius `corner_mm` (0 gives sharp corners, emitted as `corner_segments + 1` coincident points
/// so outer and inner rings of a hollow section pair up), centred at the origin.
pub fn rounded_rect(half_x_mm: f64, half_y_mm: f64, corner_mm: f64, corner_segments: u32) -> Result<Vec<[f64; 2]>> {
    if !(1..=100_000).contains(&corner_segments) {
        return Err(bad("corner segments", f64::from(corner_segments), "must lie in 1..=100 000"));
    }
    let centres = [
        [half_x_mm - corner_mm, half_y_mm - corner_mm],
        [-half_x_mm + corner_mm, half_y_mm - corner_mm],
        [-half_x_mm + corner_mm, -half_y_mm + corner_mm],
        [half_x_mm - corner_mm, -half_y_mm + corner_mm],
    ];
    let mut ring = Vec::new();
    for (q, c) in centres.iter().enumerate() {
        for s in 0..=corner_segments {
            let a = (q as f64 + f64::from(s) / f64::from(corner_segments)) * 0.25 * TAU;
            ring.push([c[0] + corner_mm * a.cos(), c[1] + corner_mm * a.sin()]);
        }
    }
    if corner_mm == 0.0 {
        // Drop the coincident copies: a sharp rectangle of four corners.
        ring.dedup_by(|a, b| a == b);
    }
    Ok(ring)
}

/// Signed area of a 2D polygon (mm²), positive when counter-clockwise (shoelace formula).
pub fn polygon_area(polygon: &[[f64; 2]]) -> f64 {
    let n = polygon.len();
    0.5 * (0..n)
        .map(|i| {
            let (a, b) = (polygon[i], polygon[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
}

/// Side walls + flat caps between two rings of equal length (counter-clockwise seen from +z).
fn ring_tube(outer_bottom: &[[f64; 3]], outer_top: &[[f64; 3]], inner_bottom: &[[f64; 3]], inner_top: &[[f64; 3]]) -> TriMesh {
    let n = outer_bottom.len() as u32;
    let mut mesh = TriMesh::default();
    for ring in [outer_bottom, outer_top, inner_bottom, inner_top] {
        mesh.vertices.extend(ring.iter().map(|p| p.map(|c| c as f32)));
    }
    let (ob, ot, ib, it) = (0, n, 2 * n, 3 * n);
    for i in 0..n {
        let j = (i + 1) % n;
        push_quad(&mut mesh, [ob + i, ob + j, ot + j, ot + i]);
        push_quad(&mut mesh, [ib + i, it + i, it + j, ib + j]);
        push_quad(&mut mesh, [ot + i, ot + j, it + j, it + i]);
        push_quad(&mut mesh, [ob + i, ib + i, ib + j, ob + j]);
    }
    mesh
}

/// Side wall + fan caps between two convex rings of equal length (counter-clockwise from +z).
fn capped_prism(bottom: &[[f64; 3]], top: &[[f64; 3]]) -> TriMesh {
    let n = bottom.len() as u32;
    let mut mesh = TriMesh::default();
    mesh.vertices.extend(bottom.iter().chain(top.iter()).map(|p| p.map(|c| c as f32)));
    mesh.vertices.push(centroid(bottom).map(|c| c as f32));
    mesh.vertices.push(centroid(top).map(|c| c as f32));
    let (cb, ct) = (2 * n, 2 * n + 1);
    for i in 0..n {
        let j = (i + 1) % n;
        push_quad(&mut mesh, [i, j, n + j, n + i]);
        mesh.triangles.push([cb, j, i]);
        mesh.triangles.push([ct, n + i, n + j]);
    }
    mesh
}

fn centroid(points: &[[f64; 3]]) -> [f64; 3] {
    let n = points.len().max(1) as f64;
    [0, 1, 2].map(|k| points.iter().map(|p| p[k]).sum::<f64>() / n)
}

fn lift(ring: &[[f64; 2]], z: f64) -> Vec<[f64; 3]> {
    ring.iter().map(|&[x, y]| [x, y, z]).collect()
}

/// Quad a-b-c-d (counter-clockwise from outside) as two triangles.
fn push_quad(mesh: &mut TriMesh, [a, b, c, d]: [u32; 4]) {
    mesh.triangles.push([a, b, c]);
    mesh.triangles.push([a, c, d]);
}

/// Triangles of a (nu+1)×(nv+1) vertex grid starting at `base`, row-major in u, facing u × v.
fn push_grid_triangles(mesh: &mut TriMesh, base: u32, nu: u32, nv: u32) {
    let row = nu + 1;
    for j in 0..nv {
        for i in 0..nu {
            let v = base + j * row + i;
            push_quad(mesh, [v, v + 1, v + row + 1, v + row]);
        }
    }
}

/// Merges vertices with bit-identical coordinates (shared face-grid rims become shared).
fn weld(mesh: &TriMesh) -> TriMesh {
    let mut index_of: HashMap<[u32; 3], u32> = HashMap::new();
    let mut vertices = Vec::new();
    let remap: Vec<u32> = mesh
        .vertices
        .iter()
        .map(|v| {
            *index_of.entry(v.map(f32::to_bits)).or_insert_with(|| {
                vertices.push(*v);
                (vertices.len() - 1) as u32
            })
        })
        .collect();
    let triangles = mesh.triangles.iter().map(|t| t.map(|i| remap[i as usize])).collect();
    TriMesh { vertices, triangles, vertex_normals: None }
}

/// Ear-clipping triangulation of a counter-clockwise simple polygon (indices into it).
fn ear_clip(polygon: &[[f64; 2]]) -> Result<Vec<[u32; 3]>> {
    let mut remaining: Vec<usize> = (0..polygon.len()).collect();
    let mut triangles = Vec::with_capacity(polygon.len().saturating_sub(2));
    while remaining.len() > 3 {
        let m = remaining.len();
        let ear = (0..m).find(|&i| is_ear(polygon, &remaining, i));
        let Some(i) = ear else {
            return Err(bad("polygon", polygon.len() as f64, "is not simple: no ear found while triangulating"));
        };
        let (a, b, c) = (remaining[(i + m - 1) % m], remaining[i], remaining[(i + 1) % m]);
        triangles.push([a as u32, b as u32, c as u32]);
        remaining.remove(i);
    }
    triangles.push([remaining[0] as u32, remaining[1] as u32, remaining[2] as u32]);
    Ok(triangles)
}

fn is_ear(polygon: &[[f64; 2]], remaining: &[usize], i: usize) -> bool {
    let m = remaining.len();
    let (ia, ib, ic) = (remaining[(i + m - 1) % m], remaining[i], remaining[(i + 1) % m]);
    let (a, b, c) = (polygon[ia], polygon[ib], polygon[ic]);
    if cross2(a, b, c) <= 0.0 {
        return false;
    }
    remaining.iter().filter(|&&k| k != ia && k != ib && k != ic).all(|&k| {
        let p = polygon[k];
        !(cross2(a, b, p) >= 0.0 && cross2(b, c, p) >= 0.0 && cross2(c, a, p) >= 0.0)
    })
}

/// z of (b − a) × (c − a) in 2D.
fn cross2(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Unit-radius icosahedron, counter-clockwise from outside.
fn icosahedron() -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let t = (1.0 + 5.0f64.sqrt()) / 2.0;
    let raw = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ];
    let points = raw.iter().map(|p| unit(*p)).collect();
    let triangles = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    (points, triangles)
}

/// Splits every triangle into four, projecting the shared edge midpoints onto the unit sphere.
fn subdivide_on_unit_sphere(points: &[[f64; 3]], triangles: &[[u32; 3]]) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let mut points = points.to_vec();
    let mut midpoint_of: HashMap<(u32, u32), u32> = HashMap::new();
    let mut midpoint = |a: u32, b: u32, points: &mut Vec<[f64; 3]>| {
        *midpoint_of.entry((a.min(b), a.max(b))).or_insert_with(|| {
            let (pa, pb) = (points[a as usize], points[b as usize]);
            points.push(unit([0, 1, 2].map(|k| pa[k] + pb[k])));
            (points.len() - 1) as u32
        })
    };
    let mut out = Vec::with_capacity(triangles.len() * 4);
    for &[a, b, c] in triangles {
        let (ab, bc, ca) = (midpoint(a, b, &mut points), midpoint(b, c, &mut points), midpoint(c, a, &mut points));
        out.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
    }
    (points, out)
}

/// Largest R − (distance of a triangle's plane from the centre) over the triangles, mm.
fn max_chordal_error(points: &[[f64; 3]], triangles: &[[u32; 3]], radius_mm: f64) -> f64 {
    triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| points[i as usize]);
            let n = unit(cross3(sub3(b, a), sub3(c, a)));
            radius_mm * (1.0 - (n[0] * a[0] + n[1] * a[1] + n[2] * a[2]).abs())
        })
        .fold(0.0, f64::max)
}

fn sub3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn unit(p: [f64; 3]) -> [f64; 3] {
    let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    p.map(|c| c / n)
}

/// Most icosphere subdivisions [`sphere`] tries (8 gives 1 310 720 triangles).
pub const MAX_SPHERE_SUBDIVISIONS: usize = 8;

/// Most triangles one primitive may have (a guard against a mistyped cell size).
pub const MAX_TRIANGLES: usize = 50_000_000;

/// Cells of at most `cell_mm` along an edge of `size_mm` (at least 1).
fn grid_cells(size_mm: f64, cell_mm: f64) -> Result<u32> {
    let cells = (size_mm / cell_mm).ceil().max(1.0);
    if cells > f64::from(u32::MAX / 2) {
        return Err(bad("cell size (mm)", cell_mm, &format!("gives {cells} cells along {size_mm} mm")));
    }
    Ok(cells as u32)
}

fn check_triangle_budget(triangles: usize) -> Result<()> {
    if triangles > MAX_TRIANGLES {
        return Err(bad(
            "triangle count",
            triangles as f64,
            &format!("exceeds the {MAX_TRIANGLES} triangle limit; use a larger cell size"),
        ));
    }
    Ok(())
}

fn check_wall(outer_radius_mm: f64, inner_radius_mm: f64) -> Result<()> {
    positive("tube inner radius (mm)", inner_radius_mm)?;
    if !greater(outer_radius_mm, inner_radius_mm) {
        return Err(bad("tube outer radius (mm)", outer_radius_mm, "must exceed the inner radius"));
    }
    Ok(())
}

/// `a > b`, false when either is NaN.
fn greater(a: f64, b: f64) -> bool {
    a.partial_cmp(&b) == Some(std::cmp::Ordering::Greater)
}

fn positive(what: &str, value: f64) -> Result<()> {
    if value > 0.0 && !value.is_nan() {
        Ok(())
    } else {
        Err(bad(what, value, "must be positive"))
    }
}

fn bad(what: &str, value: f64, why: &str) -> Error {
    Error::BadParameter { what: what.into(), value, why: why.into() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ear_clipping_an_l_shape_keeps_its_area() {
        let l = [[0.0, 0.0], [3.0, 0.0], [3.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]];
        let tris = ear_clip(&l).expect("simple polygon");
        assert_eq!(tris.len(), 4);
        let area: f64 = tris.iter().map(|t| 0.5 * cross2(l[t[0] as usize], l[t[1] as usize], l[t[2] as usize])).sum();
        assert!((area - 4.0).abs() < 1e-12, "L of 3×1 + 1×1 has area 4 mm², got {area}");
    }

    #[test]
    fn non_positive_sizes_are_errors() {
        assert!(box_mesh([1.0, 0.0, 1.0], 1.0).is_err());
        assert!(tube(5.0, 6.0, 1.0, 8).is_err());
        assert!(circle(1.0, 2).is_err());
        assert!(sphere(f64::NAN, 0.01).is_err());
    }
}
