//! The arguments of `DetectEdge` (docs/mqtt.md): `voxel` (mm, default 0.5), `all_edges` (bool,
//! default false), `dir` (where to write `seams.json` and `seams.ply`, optional). Wrong types,
//! unknown keys and a voxel that is not a finite length > 0 are `bad_args`.

use std::path::PathBuf;

use serde::Deserialize;
use swath_seams::SeamOptions;

use crate::wire::{args, Command, ErrorCode, Reply};

/// Voxel size of `DetectEdge` when not given, mm (the steel-node system's).
pub const DEFAULT_VOXEL_MM: f64 = 0.5;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct DetectArgs {
    #[serde(default)]
    voxel: Option<f64>,
    #[serde(default)]
    all_edges: Option<bool>,
    #[serde(default)]
    dir: Option<String>,
}

/// The seam options (`SeamOptions::for_voxel`, convex edges too with `all_edges`) and the output
/// directory, or the `bad_args` reply.
pub(crate) fn parse(command: &Command) -> Result<(SeamOptions, Option<PathBuf>), Reply> {
    let a: DetectArgs = args(command)?;
    let voxel = a.voxel.unwrap_or(DEFAULT_VOXEL_MM);
    let options = SeamOptions { all_edges: a.all_edges.unwrap_or(false), ..SeamOptions::for_voxel(voxel) };
    options.validate().map_err(|e| command.reply_error(ErrorCode::BadArgs, format!("DetectEdge: args.voxel {voxel}: {e}")))?;
    Ok((options, a.dir.map(PathBuf::from)))
}
