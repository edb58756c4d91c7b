//! `swath register …`: bringing clouds into one frame. This branch holds only `multiway`
//! (cmd/register_multiway.rs); `icp` and `cad` join the group from their own files.

use anyhow::Result;

use crate::cmd::register_multiway::{run_multiway, MultiwayArgs};

/// The registration methods.
#[derive(Debug, clap::Subcommand)]
pub enum RegisterCommand {
    /// Register N scans into the frame of the first: pairwise point-to-plane ICP of the
    /// overlapping pairs, a pose graph with pruning of disagreeing loops, a refinement pass.
    Multiway(MultiwayArgs),
}

/// Runs `swath register …`.
pub fn run(command: &RegisterCommand, json: bool) -> Result<()> {
    match command {
        RegisterCommand::Multiway(args) => run_multiway(args, json),
    }
}
