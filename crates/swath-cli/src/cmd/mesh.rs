//! `swath mesh …`: surfaces from clouds. `swath mesh grid SWEEP --out MESH.ply|.stl` meshes one
//! profiler sweep in profile order (swath-reconstruct's grid mesher); `swath mesh tsdf IN… --out
//! MESH` fuses every input along its sensor rays into one surface; `swath mesh delaunay IN --out
//! MESH` triangulates a height field (2.5D Delaunay).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use swath_io::WriteOptions;
use swath_reconstruct::{mesh_grid, GridMesh, GridMeshOptions};

use crate::cmd::inputs::read_cloud;
use crate::output::{bytes_bar, print_json, Table};

/// The meshing methods.
#[derive(Debug, clap::Subcommand)]
pub enum MeshCommand {
    /// Mesh one sweep in profile order: two triangles per grid cell of valid neighbours, not
    /// across depth jumps (edge limit) or at grazing view (angle limit, needs sensor positions).
    Grid(GridArgs),
    /// Fuse one or more clouds with sensor positions (sweeps, raw or voxelled) into one surface:
    /// a sparse TSDF along each point's ray from its sensor, then marching tetrahedra (welded,
    /// edge-manifold, facing the sensors, open only where no sweep saw).
    Tsdf(crate::cmd::mesh_tsdf::TsdfArgs),
    /// Triangulate a height field seen from one direction (2.5D Delaunay, spade): the points
    /// projected across the sensor direction, triangles longer than an edge limit dropped so
    /// gaps are not bridged.
    Delaunay(crate::cmd::mesh_delaunay::DelaunayArgs),
}

/// Arguments of `swath mesh grid`.
#[derive(Debug, clap::Args)]
pub struct GridArgs {
    /// One sweep: an organised cloud, or an unorganised one with row/col attributes.
    sweep: PathBuf,
    /// The mesh to write: .ply (binary, shared vertex indices, every valid sample a vertex), .stl
    /// (triangles only: samples no triangle uses are left out) or .obj.
    #[arg(long)]
    out: PathBuf,
    /// Longest triangle edge kept, mm (default: 4 × the sweep's larger median point spacing).
    #[arg(long, allow_hyphen_values = true)]
    max_edge: Option<f32>,
    /// Largest angle between a triangle's normal and its ray to the sensor, degrees (0, 90].
    #[arg(long, default_value_t = 80.0, allow_hyphen_values = true)]
    max_angle_deg: f64,
    /// Write ASCII instead of binary (PLY, STL).
    #[arg(long)]
    ascii: bool,
}

/// Runs `swath mesh …`.
pub fn run(command: &MeshCommand, json: bool) -> Result<()> {
    match command {
        MeshCommand::Grid(args) => grid(args, json),
        MeshCommand::Tsdf(args) => crate::cmd::mesh_tsdf::run(args, json),
        MeshCommand::Delaunay(args) => crate::cmd::mesh_delaunay::run(args, json),
    }
}

fn grid(args: &GridArgs, json: bool) -> Result<()> {
    let started = Instant::now();
    let needs =
        "grid meshing needs one sweep as the profiler wrote it (organised, or with row/col), as `swath demo` and `swath build` write them";
    let cloud = read_cloud(&args.sweep, json, needs)?;
    let options =
        GridMeshOptions { max_edge_mm: args.max_edge, max_view_angle_deg: Some(args.max_angle_deg), ..GridMeshOptions::default() };
    let meshing = Instant::now();
    let meshed = mesh_grid(&cloud, &options).with_context(|| format!("meshing {}", args.sweep.display()))?;
    let mesh_seconds = meshing.elapsed().as_secs_f64();
    write_mesh(&args.out, &meshed.mesh, args.ascii, json)?;
    report(args, &meshed, mesh_seconds, started.elapsed().as_secs_f64(), json);
    Ok(())
}

/// Writes `mesh` with a byte progress bar; to a format that holds triangles only (STL) without
/// the vertices no triangle uses.
pub fn write_mesh(path: &std::path::Path, mesh: &swath_mesh::TriMesh, ascii: bool, json: bool) -> Result<()> {
    let compact;
    let mesh = if swath_io::Format::from_path(path)?.holds_loose_points() {
        mesh
    } else {
        compact = mesh.without_unused_vertices().0;
        &compact
    };
    let bar = bytes_bar(0, "writing", json);
    let mut progress = |done: u64, total: u64| {
        bar.set_length(total);
        bar.set_position(done);
    };
    swath_io::write_mesh_file_with_progress(path, mesh, &WriteOptions { ascii }, &mut progress)?;
    bar.finish_and_clear();
    Ok(())
}

fn report(args: &GridArgs, g: &GridMesh, mesh_seconds: f64, seconds: f64, json: bool) {
    let spacing = g.spacing.map(|s| (s.along_row_mm, s.across_rows_mm));
    if json {
        print_json(&serde_json::json!({
            "out": args.out.display().to_string(),
            "grid": [g.grid.0, g.grid.1],
            "vertices": g.mesh.vertices.len(),
            "triangles": g.mesh.triangles.len(),
            "max_edge_mm": g.max_edge_mm,
            "spacing_mm": spacing.map(|(a, b)| serde_json::json!({ "along_row": a, "across_rows": b })),
            "view_angle_checked": g.view_angle_checked,
            "dropped": { "long_edge": g.dropped_long_edge, "view_angle": g.dropped_view_angle, "degenerate": g.dropped_degenerate },
            "mesh_seconds": mesh_seconds,
            "seconds": seconds,
        }));
        return;
    }
    let mut t = Table::new(&["mesh grid", "value"]);
    t.row(&["grid (rows × cols)".to_string(), format!("{} × {}", g.grid.0, g.grid.1)]);
    t.row(&["vertices".to_string(), g.mesh.vertices.len().to_string()]);
    t.row(&["triangles".to_string(), g.mesh.triangles.len().to_string()]);
    if let Some((a, b)) = spacing {
        t.row(&["median spacing along / across (mm)".to_string(), format!("{a:.4} / {b:.4}")]);
    }
    t.row(&["max edge (mm)".to_string(), format!("{:.4}", g.max_edge_mm)]);
    let angle = if g.view_angle_checked { format!("{} °", args.max_angle_deg) } else { "not applied (no sensor positions)".into() };
    t.row(&["max view angle".to_string(), angle]);
    t.row(&[
        "dropped: long edge / view angle / degenerate".to_string(),
        format!("{} / {} / {}", g.dropped_long_edge, g.dropped_view_angle, g.dropped_degenerate),
    ]);
    t.row(&["meshing (s)".to_string(), format!("{mesh_seconds:.3}")]);
    t.row(&["total (s)".to_string(), format!("{seconds:.3}")]);
    t.row(&["written".to_string(), args.out.display().to_string()]);
    t.print();
}
