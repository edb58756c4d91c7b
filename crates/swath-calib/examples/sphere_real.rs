//! Calibrates the mount from the real 40 mm sphere capture and prints the result as JSON.
//!
//! ```text
//! cargo run -p swath-calib --example sphere_real -- <dir> [residuals.svg]
//! ```
//! `<dir>` holds `line_01.yml … line_15.yml` and `poses_xyzwpr.txt` (FANUC, mm / deg), e.g.
//! `../shared/data/real/sphere-r40-15poses`; the optional SVG receives the per-pose plot.

use std::path::PathBuf;
use std::process::ExitCode;

use swath_calib::{calibrate_sphere, residual_svg, CenterSide, SphereOptions, SphereProblem};
use swath_geom::pose::Convention;

fn run(dir: PathBuf, svg: Option<PathBuf>) -> Result<(), String> {
    let mut profiles = Vec::new();
    for n in 1..=15 {
        let path = dir.join(format!("line_{n:02}.yml"));
        profiles.push(swath_io::scan_yaml::read_scan_line_yaml_file(&path).map_err(|e| e.to_string())?);
    }
    let poses = swath_io::pose_text::read_pose_text_file(&dir.join("poses_xyzwpr.txt"), Convention::Fanuc).map_err(|e| e.to_string())?;
    let problem = SphereProblem { profiles, base_from_flange: poses, radius_mm: Some(40.0), center_side: CenterSide::NegativeY };
    let calibration = calibrate_sphere(&problem, &SphereOptions::default()).map_err(|e| e.to_string())?;
    eprint!("{}", swath_calib::residual_table(&calibration.mount.per_pose));
    println!("{}", serde_json::to_string_pretty(&calibration).map_err(|e| e.to_string())?);
    if let Some(svg) = svg {
        std::fs::write(&svg, residual_svg(&calibration.mount.per_pose)).map_err(|e| format!("cannot write {}: {e}", svg.display()))?;
    }
    Ok(())
}

fn main() -> ExitCode {
    let mut args = std::env::args_os().skip(1);
    let Some(dir) = args.next() else {
        eprintln!("usage: sphere_real <capture dir> [residuals.svg]");
        return ExitCode::from(2);
    };
    match run(PathBuf::from(dir), args.next().map(PathBuf::from)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
