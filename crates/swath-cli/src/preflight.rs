//! Before any work: every output the command line names can be written. A scan or a
//! calibration that runs for minutes must not fail at its last step on a typo in `--out`.
//!
//! One rule for every command, read from the parsed command line itself: the arguments named
//! `out`, `report`, `svg`, `png`, `cloud_out` (files; `swath demo`'s, `register icp`'s and `plan export`'s `--out` are folders) and `output` (`swath
//! convert`'s second file) are outputs.

use std::fs::OpenOptions;
use std::path::Path;

use anyhow::{bail, Context, Result};
use clap::ArgMatches;

/// Argument ids that name a file the command writes.
const OUTPUT_FILES: [&str; 6] = ["out", "svg", "cloud_out", "output", "report", "png"];

/// Commands whose `--out` is a folder.
const OUTPUT_FOLDERS: [&str; 3] = ["demo", "icp", "export"];

/// Checks every output of the (sub)command in `matches`, innermost subcommand first.
pub fn check_outputs(matches: &ArgMatches) -> Result<()> {
    let mut level = matches;
    while let Some((name, sub)) = level.subcommand() {
        for id in OUTPUT_FILES {
            let Ok(Some(values)) = sub.try_get_raw(id) else { continue };
            for value in values {
                let path = Path::new(value);
                let flag = if id == "output" { "OUTPUT".to_string() } else { format!("--{}", id.replace('_', "-")) };
                let checked = if id == "out" && OUTPUT_FOLDERS.contains(&name) { check_folder(path) } else { check_file(path) };
                checked.with_context(|| format!("{flag} {}", path.display()))?;
            }
        }
        level = sub;
    }
    Ok(())
}

/// `path` can be written as a file: it is writable, or its folder exists and takes a new file
/// (created and removed again, so nothing is left behind).
pub fn check_file(path: &Path) -> Result<()> {
    if path.is_dir() {
        bail!("is a folder; a file name is expected");
    }
    if path.exists() {
        OpenOptions::new().append(true).open(path).context("the file cannot be written")?;
        return Ok(());
    }
    let folder = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if !folder.is_dir() {
        bail!("the folder {} does not exist", folder.display());
    }
    OpenOptions::new().write(true).create_new(true).open(path).with_context(|| format!("cannot create a file in {}", folder.display()))?;
    std::fs::remove_file(path).context("cannot remove the test file again")
}

/// `path` is (or is created as) a folder that takes new files.
pub fn check_folder(path: &Path) -> Result<()> {
    if path.exists() && !path.is_dir() {
        bail!("is a file; a folder is expected");
    }
    std::fs::create_dir_all(path).context("cannot create the folder")?;
    check_file(&path.join(".swath-write-check"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_folder_and_folder_as_file_are_refused_and_nothing_is_left_behind() {
        let dir = tempfile::tempdir().expect("tempdir");
        let missing = check_file(&dir.path().join("no/such/cloud.ply")).expect_err("missing folder");
        assert!(format!("{missing:#}").contains("does not exist"), "{missing:#}");
        let folder = check_file(dir.path()).expect_err("a folder is not a file");
        assert!(folder.to_string().contains("is a folder"), "{folder}");
        check_file(&dir.path().join("new.ply")).expect("a new file in an existing folder");
        check_folder(&dir.path().join("out")).expect("a new folder");
        let left: Vec<_> = std::fs::read_dir(dir.path()).expect("list").map(|e| e.expect("entry").file_name()).collect();
        assert_eq!(left, vec![std::ffi::OsString::from("out")], "only the folder the demo would create stays");
        assert_eq!(std::fs::read_dir(dir.path().join("out")).expect("list").count(), 0, "the probe file is removed");
    }
}
