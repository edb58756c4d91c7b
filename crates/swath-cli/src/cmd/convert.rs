//! `swath convert IN OUT`: formats chosen by extension, every attribute carried along.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use swath_io::{Format, Loaded, WriteOptions};

use crate::output::{bytes_bar, print_json, Table};

/// Arguments of `swath convert`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Input file (.ply .pcd .xyz .txt .csv .stl .obj .xml).
    input: PathBuf,
    /// Output file; its extension picks the format.
    output: PathBuf,
    /// Write ASCII instead of binary where the format has both (PLY, PCD, STL).
    #[arg(long)]
    ascii: bool,
}

/// Runs `swath convert`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    let started = Instant::now();
    let out_format = Format::from_path(&args.output)?;
    let loaded = crate::cmd::inputs::read_with_progress(&args.input, json)?;
    let options = WriteOptions { ascii: args.ascii };
    let bar = bytes_bar(0, "writing", json);
    let mut progress = |done: u64, total: u64| {
        bar.set_length(total);
        bar.set_position(done);
    };
    let wrote_mesh = match (&loaded.mesh, out_format) {
        (Some(mesh), Format::Ply | Format::Stl | Format::Obj) => {
            swath_io::write_mesh_file_with_progress(&args.output, mesh, &options, &mut progress)
                .with_context(|| format!("writing {}", args.output.display()))?;
            true
        }
        (_, Format::Stl) => anyhow::bail!("{} holds no triangles: STL needs a mesh", args.input.display()),
        _ => {
            swath_io::write_cloud_file_with_progress(&args.output, &loaded.cloud, &options, &mut progress)
                .with_context(|| format!("writing {}", args.output.display()))?;
            false
        }
    };
    bar.finish_and_clear();
    report(args, &loaded, wrote_mesh, started.elapsed().as_secs_f64(), json);
    Ok(())
}

fn report(args: &Args, loaded: &Loaded, wrote_mesh: bool, seconds: f64, json: bool) {
    let triangles = loaded.mesh.as_ref().map_or(0, |m| m.triangle_count());
    if json {
        print_json(&serde_json::json!({
            "input": args.input.display().to_string(),
            "output": args.output.display().to_string(),
            "points": loaded.cloud.len(),
            "triangles": if wrote_mesh { triangles } else { 0 },
            "attributes": loaded.cloud.attribute_names(),
            "seconds": seconds,
        }));
    } else {
        let mut t = Table::new(&["", "value"]);
        t.row(&["input".to_string(), args.input.display().to_string()]);
        t.row(&["output".to_string(), args.output.display().to_string()]);
        t.row(&["points".to_string(), loaded.cloud.len().to_string()]);
        if wrote_mesh {
            t.row(&["triangles".to_string(), triangles.to_string()]);
        }
        t.row(&["seconds".to_string(), format!("{seconds:.3}")]);
        t.print();
    }
}
