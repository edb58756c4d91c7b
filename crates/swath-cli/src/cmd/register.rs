//! `swath register …`: bringing scans into one frame. `cad` fits a scan to a reference mesh
//! (`register_cad.rs`); pairwise and multiway registration join this group.

use anyhow::Result;

/// The registration methods.
#[derive(Debug, clap::Subcommand)]
pub enum RegisterCommand {
    /// Best-fit a scan (cloud or mesh vertices) to a reference mesh (STL/OBJ/PLY) by ICP against
    /// its triangles; prints `cad_from_scan`, RMS, σ of the six parameters and the inlier share.
    Cad(crate::cmd::register_cad::Args),
}

/// Runs `swath register …`.
pub fn run(command: &RegisterCommand, json: bool) -> Result<()> {
    match command {
        RegisterCommand::Cad(args) => crate::cmd::register_cad::run(args, json),
    }
}
