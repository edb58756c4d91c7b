//! Input helpers shared by commands: globs of profile files in natural order, pose files.

use std::cmp::Ordering;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use swath_cloud::Profile;
use swath_geom::pose::{iso_from_values, Convention};
use swath_geom::Iso3;

/// Expands each argument as a glob (a plain path is its own glob) and sorts the files in
/// natural order (`line_2` before `line_10`). Errors when nothing matches.
pub fn expand_files(patterns: &[String]) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for pattern in patterns {
        let matches: Vec<PathBuf> = glob::glob(pattern)
            .with_context(|| format!("bad glob pattern '{pattern}'"))?
            .filter_map(std::result::Result::ok)
            .filter(|p| p.is_file())
            .collect();
        if matches.is_empty() {
            bail!("no file matches '{pattern}'");
        }
        files.extend(matches);
    }
    files.sort_by(|a, b| natural_cmp(&a.to_string_lossy(), &b.to_string_lossy()));
    files.dedup();
    Ok(files)
}

/// Natural order: digit runs compare as numbers, everything else as text.
pub fn natural_cmp(a: &str, b: &str) -> Ordering {
    let (mut a, mut b) = (a, b);
    loop {
        match (a.chars().next(), b.chars().next()) {
            (None, None) => return Ordering::Equal,
            (None, Some(_)) => return Ordering::Less,
            (Some(_), None) => return Ordering::Greater,
            (Some(x), Some(y)) if x.is_ascii_digit() && y.is_ascii_digit() => {
                let (na, ra) = split_digits(a);
                let (nb, rb) = split_digits(b);
                let by_value = na
                    .trim_start_matches('0')
                    .len()
                    .cmp(&nb.trim_start_matches('0').len())
                    .then_with(|| na.trim_start_matches('0').cmp(nb.trim_start_matches('0')));
                if by_value != Ordering::Equal {
                    return by_value;
                }
                (a, b) = (ra, rb);
            }
            (Some(x), Some(y)) => {
                if x != y {
                    return x.cmp(&y);
                }
                (a, b) = (&a[x.len_utf8()..], &b[y.len_utf8()..]);
            }
        }
    }
}

fn split_digits(s: &str) -> (&str, &str) {
    let end = s.find(|c: char| !c.is_ascii_digit()).unwrap_or(s.len());
    s.split_at(end)
}

/// Reads one profile per YAML scan-line file, numbered by position (seq = index, stamp = 0).
pub fn read_scan_lines(files: &[PathBuf]) -> Result<Vec<Profile>> {
    files
        .iter()
        .enumerate()
        .map(|(i, path)| {
            let mut p = swath_io::scan_yaml::read_scan_line_yaml_file(path)?;
            p.seq = i as u64;
            Ok(p)
        })
        .collect()
}

/// Reads a pose text file (one pose per row) in `convention`.
pub fn read_pose_rows(path: &Path, convention: Convention) -> Result<Vec<Iso3>> {
    Ok(swath_io::pose_text::read_pose_text_file_with(path, convention.value_count(), |v| iso_from_values(convention, v))?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn natural_order_puts_2_before_10() {
        let mut v = vec!["line_10.yml", "line_2.yml", "line_1.yml", "line_02b.yml"];
        v.sort_by(|a, b| natural_cmp(a, b));
        assert_eq!(v, vec!["line_1.yml", "line_2.yml", "line_02b.yml", "line_10.yml"]);
    }
}
