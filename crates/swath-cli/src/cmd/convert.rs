//! `swath convert IN OUT`: formats chosen by extension, everything the output format can hold
//! carried along; what it cannot hold is refused by name unless `--drop-attributes` confirms.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{bail, Result};
use swath_io::{describe_losses, Format, Loaded, Loss, WriteOptions};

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
    /// Drop what the output format cannot hold (attributes, triangles, the organised grid,
    /// trajectory …) instead of refusing; what was dropped is printed.
    #[arg(long)]
    drop_attributes: bool,
}

/// Runs `swath convert`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    let started = Instant::now();
    let out_format = Format::from_path(&args.output)?;
    let mut loaded = crate::cmd::inputs::read_with_progress(&args.input, json)?;
    let lost = loaded.losses(out_format);
    if !lost.is_empty() && !args.drop_attributes {
        bail!(
            "{} cannot hold {} of {}; pass --drop-attributes to convert without them",
            out_format.name(),
            describe_losses(&lost),
            args.input.display()
        );
    }
    let dropped = loaded.drop_unheld(out_format);
    let bar = bytes_bar(0, "writing", json);
    let mut progress = |done: u64, total: u64| {
        bar.set_length(total);
        bar.set_position(done);
    };
    swath_io::write_loaded_file_with_progress(&args.output, &loaded, &WriteOptions { ascii: args.ascii }, &mut progress)?;
    bar.finish_and_clear();
    if !dropped.is_empty() && !json {
        eprintln!("dropped (--drop-attributes): {}", describe_losses(&dropped));
    }
    report(args, &loaded, &dropped, started.elapsed().as_secs_f64(), json);
    Ok(())
}

fn report(args: &Args, loaded: &Loaded, dropped: &[Loss], seconds: f64, json: bool) {
    let triangles = loaded.mesh.as_ref().map_or(0, |m| m.triangle_count());
    if json {
        print_json(&serde_json::json!({
            "input": args.input.display().to_string(),
            "output": args.output.display().to_string(),
            "points": loaded.cloud.len(),
            "triangles": triangles,
            "attributes": loaded.cloud.attribute_names(),
            "dropped": dropped.iter().map(Loss::to_string).collect::<Vec<_>>(),
            "seconds": seconds,
        }));
    } else {
        let mut t = Table::new(&["", "value"]);
        t.row(&["input".to_string(), args.input.display().to_string()]);
        t.row(&["output".to_string(), args.output.display().to_string()]);
        t.row(&["points".to_string(), loaded.cloud.len().to_string()]);
        if triangles > 0 {
            t.row(&["triangles".to_string(), triangles.to_string()]);
        }
        t.row(&["seconds".to_string(), format!("{seconds:.3}")]);
        t.print();
    }
}
