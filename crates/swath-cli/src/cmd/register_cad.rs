//! `swath register cad SCAN REF [--init FILE.json] [--out ALIGNED.ply]`: scan-to-CAD best fit
//! (swath-register's `fit_to_cad`); also the reading of the reference and of `--init` that
//! `swath deviation` shares.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use nalgebra::{Isometry3, Matrix3, Matrix4, Point3, Rotation3, Translation3, UnitQuaternion};
use swath_cloud::PointCloud;
use swath_mesh::TriMesh;
use swath_register::{fit_to_cad, CadFit, CadFitOptions, PARAMETER_NAMES};

use crate::cmd::filter::write_cloud;
use crate::cmd::inputs::read_with_progress;
use crate::output::{count_bar, print_json, Table};

/// Arguments of `swath register cad`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scan: a cloud, or a mesh (its vertices are fitted).
    pub scan: PathBuf,
    /// The reference mesh (STL, OBJ or PLY with faces), in the CAD frame, mm.
    pub reference: PathBuf,
    /// Initial cad_from_scan: a JSON file holding a 4×4 matrix (rows; mm), bare or under
    /// "cad_from_scan" or "transform" (so a previous --json output can be given).
    #[arg(long)]
    pub init: Option<PathBuf>,
    /// Write the scan moved into the CAD frame (every attribute kept).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Correspondence gate of the first iteration, mm (how far off the start may be).
    #[arg(long, default_value_t = 5.0, allow_hyphen_values = true)]
    pub max_dist: f64,
    /// Write ASCII instead of binary PLY.
    #[arg(long)]
    pub ascii: bool,
}

/// Runs `swath register cad`.
pub fn run(args: &Args, json: bool) -> Result<()> {
    let started = Instant::now();
    let scan = read_with_progress(&args.scan, json)?.cloud;
    let reference = read_reference(&args.reference, json)?;
    let initial = read_init(args.init.as_deref())?;
    let options = CadFitOptions { max_distance_mm: args.max_dist, ..CadFitOptions::default() };
    let fitting = Instant::now();
    let fit = fit_with_spinner(&scan, &reference, &initial, &options, json)?;
    let fit_seconds = fitting.elapsed().as_secs_f64();
    if let Some(out) = &args.out {
        write_cloud(out, &moved(&scan, &fit.cad_from_scan), args.ascii, json)?;
    }
    let seconds = started.elapsed().as_secs_f64();
    if json {
        let mut value = fit_json(&fit);
        value["fit_seconds"] = fit_seconds.into();
        value["seconds"] = seconds.into();
        value["out"] = args.out.as_ref().map(|p| p.display().to_string()).into();
        print_json(&value);
    } else {
        let mut t = Table::new(&["register cad", "value"]);
        fit_rows(&mut t, &fit);
        t.row(&["fit (s)".to_string(), format!("{fit_seconds:.3}")]);
        t.row(&["total (s)".to_string(), format!("{seconds:.3}")]);
        if let Some(out) = &args.out {
            t.row(&["written".to_string(), out.display().to_string()]);
        }
        t.print();
    }
    Ok(())
}

/// Fits with a spinner on stderr (hidden with --json); the file names go into the error.
pub fn fit_with_spinner(
    scan: &PointCloud,
    reference: &TriMesh,
    initial: &Isometry3<f64>,
    options: &CadFitOptions,
    json: bool,
) -> Result<CadFit> {
    let bar = count_bar(0, "fitting", json);
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    let fit = fit_to_cad(scan, reference, initial, options);
    bar.finish_and_clear();
    fit.context("scan-to-CAD fit")
}

/// Reads the reference mesh; errors when the file has no triangles.
pub fn read_reference(path: &Path, json: bool) -> Result<TriMesh> {
    let loaded = read_with_progress(path, json)?;
    match loaded.mesh {
        Some(mesh) if !mesh.triangles.is_empty() => Ok(mesh),
        _ => bail!("the reference {} has no triangles (a mesh is needed: STL, OBJ or PLY with faces)", path.display()),
    }
}

/// The initial pose from `--init` (identity without one).
pub fn read_init(path: Option<&Path>) -> Result<Isometry3<f64>> {
    let Some(path) = path else { return Ok(Isometry3::identity()) };
    let text = std::fs::read_to_string(path).with_context(|| format!("--init {}", path.display()))?;
    parse_init(&text).with_context(|| format!("--init {}", path.display()))
}

/// A rigid 4×4 (rows, mm) from JSON: bare, or under "cad_from_scan" or "transform".
pub fn parse_init(text: &str) -> Result<Isometry3<f64>> {
    let value: serde_json::Value = serde_json::from_str(text).context("not JSON")?;
    let matrix = value.get("cad_from_scan").or_else(|| value.get("transform")).unwrap_or(&value);
    let rows: Vec<Vec<f64>> = serde_json::from_value(matrix.clone()).context("expected a 4×4 matrix as 4 rows of 4 numbers")?;
    if rows.len() != 4 || rows.iter().any(|r| r.len() != 4) {
        bail!("expected a 4×4 matrix as 4 rows of 4 numbers, got {} rows", rows.len());
    }
    let m = Matrix4::from_fn(|i, j| rows[i][j]);
    if m.iter().any(|x| !x.is_finite()) {
        bail!("the matrix has a non-finite entry");
    }
    let bottom = [m[(3, 0)], m[(3, 1)], m[(3, 2)], m[(3, 3)]];
    if bottom != [0.0, 0.0, 0.0, 1.0] {
        bail!("the last row must be 0 0 0 1, got {bottom:?}");
    }
    let r: Matrix3<f64> = m.fixed_view::<3, 3>(0, 0).into();
    let off = (r.transpose() * r - Matrix3::identity()).abs().max();
    if off > 1e-6 || r.determinant() < 0.0 {
        bail!("the upper-left 3×3 is not a rotation (|RᵀR − I| = {off:.2e}, det {:.6})", r.determinant());
    }
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    Ok(Isometry3::from_parts(Translation3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]), rotation))
}

/// A pose as nested 4×4 rows.
pub fn matrix_rows(pose: &Isometry3<f64>) -> Vec<Vec<f64>> {
    let m = pose.to_homogeneous();
    (0..4).map(|i| (0..4).map(|j| m[(i, j)]).collect()).collect()
}

/// The fit as JSON: cad_from_scan, rms_mm, sigma (named), inlier share, iterations.
pub fn fit_json(fit: &CadFit) -> serde_json::Value {
    let sigma: serde_json::Map<String, serde_json::Value> =
        PARAMETER_NAMES.iter().zip(fit.sigma).map(|(name, s)| ((*name).to_string(), s.into())).collect();
    serde_json::json!({
        "cad_from_scan": matrix_rows(&fit.cad_from_scan),
        "rms_mm": fit.rms_mm,
        "sigma": sigma,
        "sigma_about_mm": [fit.centroid_mm.x, fit.centroid_mm.y, fit.centroid_mm.z],
        "inlier_share": fit.inlier_share,
        "correspondences": fit.correspondences,
        "gate_mm": fit.gate_mm,
        "iterations": fit.iterations,
    })
}

/// The fit's rows of a summary table.
pub fn fit_rows(t: &mut Table, fit: &CadFit) {
    let tr = fit.cad_from_scan.translation.vector;
    let (rx, ry, rz) = fit.cad_from_scan.rotation.euler_angles();
    t.row(&["cad_from_scan translation (mm)".to_string(), format!("{:.4} {:.4} {:.4}", tr.x, tr.y, tr.z)]);
    t.row(&[
        "cad_from_scan rotation, XYZ Euler (°)".to_string(),
        format!("{:.5} {:.5} {:.5}", rx.to_degrees(), ry.to_degrees(), rz.to_degrees()),
    ]);
    t.row(&["RMS point-to-plane (mm)".to_string(), format!("{:.4}", fit.rms_mm)]);
    let [sx, sy, sz, st0, st1, st2] = fit.sigma;
    t.row(&[
        "σ rotation about the scan centroid (°)".to_string(),
        format!("{:.2e} {:.2e} {:.2e}", sx.to_degrees(), sy.to_degrees(), sz.to_degrees()),
    ]);
    t.row(&["σ centroid position (mm)".to_string(), format!("{st0:.2e} {st1:.2e} {st2:.2e}")]);
    t.row(&["inliers".to_string(), format!("{} ({:.2} %, gate {:.3} mm)", fit.correspondences, 100.0 * fit.inlier_share, fit.gate_mm)]);
    t.row(&["iterations".to_string(), fit.iterations.to_string()]);
}

/// `cloud` mapped by `to_from_cloud`: positions, sensor positions and normals.
pub fn moved(cloud: &PointCloud, to_from_cloud: &Isometry3<f64>) -> PointCloud {
    let mut out = cloud.clone();
    let map = |p: &mut [f32; 3]| {
        let q = to_from_cloud * Point3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2]));
        *p = [q.x as f32, q.y as f32, q.z as f32];
    };
    out.positions.iter_mut().for_each(map);
    if let Some(s) = &mut out.sensor_position {
        s.iter_mut().for_each(map);
    }
    if let Some(n) = &mut out.normals {
        for v in n.iter_mut() {
            let r = to_from_cloud.rotation * nalgebra::Vector3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2]));
            *v = [r.x as f32, r.y as f32, r.z as f32];
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn init_accepts_bare_and_named_matrices_and_refuses_bad_ones() {
        let bare = "[[1,0,0,5],[0,1,0,0],[0,0,1,-2],[0,0,0,1]]";
        assert_eq!(parse_init(bare).expect("bare").translation.vector.x, 5.0);
        let named = format!("{{\"cad_from_scan\": {bare}, \"rms_mm\": 0.1}}");
        assert_eq!(parse_init(&named).expect("named").translation.vector.z, -2.0);
        for bad in
            ["[[1,0,0],[0,1,0],[0,0,1]]", "[[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]", "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[1,0,0,1]]", "nope"]
        {
            assert!(parse_init(bad).is_err(), "{bad}");
        }
    }
}
