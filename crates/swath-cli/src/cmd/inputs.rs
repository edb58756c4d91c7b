//! Input helpers shared by commands: globs of profile files in natural order, pose files and
//! the one rule for their convention, cells, scenes, `X,Y,Z` points, clouds read with progress,
//! and the refusals of a file of the wrong kind (a mesh where a cloud is needed, a cloud without
//! sensor positions where rays are needed, something else where a session is needed).

use std::cmp::Ordering;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use swath_cell::CellConfig;
use swath_cloud::Profile;
use swath_geom::pose::{iso_from_values, Convention};
use swath_geom::{Iso3, Point3};
use swath_io::Loaded;
use swath_twin::scene::{builtin_scene, builtin_scene_names, Scene};

use crate::output::bytes_bar;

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

/// The convention of plain-text poses, by the one rule every command follows: `--pose-format`
/// when given, else the `robot_convention` the cell file named by `--cell` states. With
/// neither (or a cell file that does not state one) the poses are refused: a guess would turn
/// a sphere into a cloud hundreds of mm across without a word. The built-in cell's default
/// never applies here.
pub fn pose_convention(pose_format: Option<&str>, cell: Option<&Path>) -> Result<Convention> {
    if let Some(name) = pose_format {
        return name.parse().context("--pose-format");
    }
    let Some(path) = cell else {
        bail!(
            "the poses are plain numbers: say which robot convention they are in with --pose-format (one of {}), \
             or name a cell file that states its robot_convention with --cell",
            Convention::list()
        );
    };
    let stated = stated_robot_convention(path)?;
    stated.with_context(|| {
        format!(
            "{} does not state robot_convention, so the convention of the poses is unknown: add `robot_convention = \"…\"` \
             to it or give --pose-format (one of {})",
            path.display(),
            Convention::list()
        )
    })
}

/// The `robot_convention` a cell file states itself (not the built-in default it would take).
fn stated_robot_convention(path: &Path) -> Result<Option<Convention>> {
    let cell = CellConfig::load(path)?;
    let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let table: toml::Table = toml::from_str(&text).with_context(|| format!("{}: not TOML", path.display()))?;
    Ok(table.contains_key("robot_convention").then_some(cell.robot_convention))
}

/// The cell from `path`, or the built-in simulated cell.
pub fn load_cell(path: Option<&Path>) -> Result<CellConfig> {
    Ok(match path {
        Some(p) => CellConfig::load(p)?,
        None => CellConfig::default(),
    })
}

/// A built-in scene by name, or a mesh file in robot-base coordinates (mm).
pub fn load_scene(spec: &str) -> Result<Scene> {
    if builtin_scene_names().contains(&spec) {
        return Ok(builtin_scene(spec)?);
    }
    let path = Path::new(spec);
    if !path.exists() {
        bail!("'{spec}' is neither a built-in scene ({}) nor a mesh file", builtin_scene_names().join(", "));
    }
    let mesh = swath_io::read_mesh_file(path).with_context(|| {
        format!("--scene {spec}: a mesh file (STL, OBJ, or PLY with faces) in robot-base coordinates is needed, or a built-in scene")
    })?;
    let name = path.file_stem().map_or_else(|| spec.to_string(), |s| s.to_string_lossy().into_owned());
    Ok(Scene::from_mesh(name, mesh, Iso3::identity()))
}

/// Parses the value of `flag`, "X,Y,Z" (mm), three finite numbers in any f64 syntax.
pub fn parse_xyz(text: &str, flag: &str) -> Result<Point3> {
    let values: Vec<f64> = text
        .split(',')
        .map(|v| v.trim().parse::<f64>().with_context(|| format!("{flag}: '{v}' is not a number (expected X,Y,Z in mm)")))
        .collect::<Result<_>>()?;
    match values[..] {
        [x, y, z] if values.iter().all(|v| v.is_finite()) => Ok(Point3::new(x, y, z)),
        _ => bail!("{flag} takes three finite numbers X,Y,Z in mm, got '{text}'"),
    }
}

/// Reads any supported cloud or mesh file with a progress bar on stderr.
pub fn read_with_progress(path: &Path, json: bool) -> Result<Loaded> {
    let bar = bytes_bar(0, "reading", json);
    let loaded = swath_io::read_any_file_with_progress(path, &mut |done, total| {
        bar.set_length(total);
        bar.set_position(done);
    });
    bar.finish_and_clear();
    Ok(loaded?)
}

/// Reads a point cloud with a progress bar; a mesh file (one with triangles) is refused with
/// `needs`, what the command takes instead (e.g. "TSDF fusion needs point clouds …").
pub fn read_cloud(path: &Path, json: bool, needs: &str) -> Result<swath_cloud::PointCloud> {
    let loaded = read_with_progress(path, json)?;
    if let Some(mesh) = &loaded.mesh {
        bail!("{} is a mesh ({} triangles), not a point cloud: {needs}", path.display(), mesh.triangles.len());
    }
    Ok(loaded.cloud)
}

/// Refuses a cloud read from `path` without sensor positions (`sensor_x/y/z`), with `needs`.
pub fn require_sensor_positions(path: &Path, cloud: &swath_cloud::PointCloud, needs: &str) -> Result<()> {
    if cloud.sensor_position.is_none() {
        bail!("{} has no sensor positions (sensor_x/y/z): {needs}", path.display());
    }
    Ok(())
}

/// What the commands that need sensor positions say: where such clouds come from.
pub const SWEEPS_WITH_SENSOR: &str =
    "sweeps as `swath demo` and `swath build` write them (voxelled by `swath filter voxel` if wanted) keep each point's sensor position";

/// The first bytes of every MCAP file.
const MCAP_MAGIC: &[u8] = b"\x89MCAP0\r\n";

/// Reads an MCAP session; a file that is not one (a cloud, a mesh, text) is refused by name
/// before its contents are parsed.
pub fn read_session_file(path: &Path) -> Result<swath_acquire::session::Session> {
    let mut head = [0u8; 8];
    let n = std::fs::File::open(path)
        .and_then(|mut f| std::io::Read::read(&mut f, &mut head))
        .with_context(|| format!("reading session {}", path.display()))?;
    if &head[..n] != MCAP_MAGIC {
        let looks = match (swath_io::Format::from_path(path), path.extension()) {
            (Ok(_), Some(ext)) => format!(" but a .{} cloud or mesh file", ext.to_string_lossy()),
            _ => String::new(),
        };
        bail!(
            "{} is not an MCAP session{looks}: sessions are recorded by `swath simulate` (`swath build` also takes \
             plain-text recordings with --profiles or --lines)",
            path.display()
        );
    }
    swath_acquire::session::read_session(path).with_context(|| format!("reading session {}", path.display()))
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

    #[test]
    fn xyz_takes_scientific_notation_and_refuses_two_numbers() {
        assert_eq!(parse_xyz("-1e-3, 2E2,-1.5e-3", "--center").expect("parses"), Point3::new(-0.001, 200.0, -0.0015));
        let err = parse_xyz("1,2", "--marker").expect_err("two numbers");
        assert!(err.to_string().starts_with("--marker takes three finite numbers"), "{err}");
    }
}
