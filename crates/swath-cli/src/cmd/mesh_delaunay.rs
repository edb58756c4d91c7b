//! `swath mesh delaunay IN --out MESH.ply|.stl [--max-edge MM] [--up X,Y,Z]`: a height field
//! triangulated in 2.5D (swath-reconstruct's [`mesh_delaunay`]), with a summary table or `--json`.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use swath_reconstruct::{mesh_delaunay, DelaunayMesh, DelaunayOptions};

use crate::cmd::inputs::{parse_xyz, read_cloud};
use crate::cmd::mesh::write_mesh;
use crate::output::{print_json, Table};

/// Arguments of `swath mesh delaunay`.
#[derive(Debug, clap::Args)]
pub struct DelaunayArgs {
    /// A cloud that is a height field seen from one direction (a sweep, raw or voxelled, or
    /// several sweeps from about the same side).
    input: PathBuf,
    /// The mesh to write: .ply (binary, shared vertex indices), .stl or .obj.
    #[arg(long)]
    out: PathBuf,
    /// Longest triangle edge kept, mm (default: 3 × the median edge of the triangulation).
    #[arg(long, allow_hyphen_values = true)]
    max_edge: Option<f32>,
    /// Direction the height field is seen from, "X,Y,Z" (default: the mean direction from the
    /// points to their sensor positions, or +z without them).
    #[arg(long, allow_hyphen_values = true)]
    up: Option<String>,
    /// Write ASCII instead of binary (PLY, STL).
    #[arg(long)]
    ascii: bool,
}

/// Runs `swath mesh delaunay`.
pub fn run(args: &DelaunayArgs, json: bool) -> Result<()> {
    let started = Instant::now();
    let up = match &args.up {
        Some(text) => Some(parse_xyz(text, "--up")?.coords.map(|x| x as f32).into()),
        None => None,
    };
    let cloud = read_cloud(&args.input, json, "Delaunay meshing triangulates the points of a cloud (a mesh is already triangulated)")?;
    let meshing = Instant::now();
    let options = DelaunayOptions { max_edge_mm: args.max_edge, up };
    let m = mesh_delaunay(&cloud, &options).with_context(|| format!("meshing {}", args.input.display()))?;
    let mesh_seconds = meshing.elapsed().as_secs_f64();
    write_mesh(&args.out, &m.mesh, args.ascii, json)?;
    report(args, &m, mesh_seconds, started.elapsed().as_secs_f64(), json);
    Ok(())
}

fn report(args: &DelaunayArgs, m: &DelaunayMesh, mesh_seconds: f64, seconds: f64, json: bool) {
    if json {
        print_json(&serde_json::json!({
            "out": args.out.display().to_string(),
            "vertices": m.mesh.vertices.len(),
            "triangles": m.mesh.triangles.len(),
            "max_edge_mm": m.max_edge_mm,
            "up": m.up,
            "dropped": { "long_edge": m.dropped_long_edge, "degenerate": m.dropped_degenerate, "duplicate_points": m.duplicates },
            "mesh_seconds": mesh_seconds,
            "seconds": seconds,
        }));
        return;
    }
    let mut t = Table::new(&["mesh delaunay", "value"]);
    t.row(&["vertices".to_string(), m.mesh.vertices.len().to_string()]);
    t.row(&["triangles".to_string(), m.mesh.triangles.len().to_string()]);
    t.row(&["max edge (mm)".to_string(), format!("{:.4}", m.max_edge_mm)]);
    t.row(&["seen from (up)".to_string(), format!("{:.3}, {:.3}, {:.3}", m.up[0], m.up[1], m.up[2])]);
    t.row(&[
        "dropped: long edge / degenerate / duplicate points".to_string(),
        format!("{} / {} / {}", m.dropped_long_edge, m.dropped_degenerate, m.duplicates),
    ]);
    t.row(&["meshing (s)".to_string(), format!("{mesh_seconds:.3}")]);
    t.row(&["total (s)".to_string(), format!("{seconds:.3}")]);
    t.row(&["written".to_string(), args.out.display().to_string()]);
    t.print();
}
