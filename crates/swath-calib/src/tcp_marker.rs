//! TCP from a reflective marker (the steel-node system's method).
//!
//! The TCP is the middle of the laser line at the reference distance: the sensor-frame point
//! `(0, 0, d_ref)` (380 mm for the LJ-X8400). A small high-reflectance disc (the marker) on a
//! dark plate is found by its luminance, and the robot "touches" it with the TCP from several
//! orientations; the classic 4-point TCP calibration then solves `B_i · t = p` for all i.
//!
//! ## Steps
//! 1. Per profile, the bright samples: intensity above a threshold (given, or half-way between
//!    the median of the pass — the dark plate — and its brightest sample). Their centroid
//!    `(x, z)` is the middle of the chord the laser cuts through the disc: the disc centre
//!    projected onto the laser line. ([`marker_chord`]; weights per [`MarkerWeighting`]: a
//!    binary mask by default, or intensity-weighted `I − threshold`, which the twin shows to
//!    be biased by the intensity gradient across the disc — 0.08 mm on the TCP.)
//! 2. A pass: a short straight move across the marker along the sensor Y (perpendicular to the
//!    line), profiles equally spaced in time. The chord weight `W_k` (≈ chord length) is
//!    symmetric about the profile through the disc centre, so the weighted mean profile index
//!    `k* = Σ W_k k / Σ W_k` is that crossing; the flange pose `B*` is interpolated there, and
//!    `d = (x̄, 0, z̄ − d_ref)` is how far the marker still lies from the TCP in the laser plane
//!    (x̄, z̄ the chord centroids averaged with weights `W_k`). ([`marker_crossing`])
//! 3. With `R_M` the NOMINAL mount rotation (only used to carry the small residual offset `d`
//!    into the flange; an error ε of it moves the result by ≈ `|d|·ε`):
//!    `R_i (t + R_M d_i) + T_i = p` for every pass i — linear least squares in `t` (and the
//!    marker position `p` when it is not given), solved by SVD. σ of `t` from
//!    `s² (AᵀA)⁻¹`, `s²` the residual variance (each pass is an independent measurement, so
//!    the Jacobian σ is the natural one), and a leave-one-pass-out jackknife σ beside it (it
//!    also sees per-orientation centroid biases). ([`calibrate_tcp_from_marker`])
//! 4. [`locate_marker_in_base`] gives the marker in base independently (a scan with a known
//!    mount: intensity-weighted centroid of all bright samples mapped into base).

use nalgebra::{DMatrix, DVector};
use swath_cloud::Profile;
use swath_geom::{Iso3, Point3, Vector3};

use crate::error::{Error, Result};
use crate::plausibility::{FitFigures, FitVerdict, LikelyCause, PlausibilityLimits};
use crate::report::median;
use crate::uncertainty::reported_sigma;

/// How bright samples are found.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MarkerOptions {
    /// Intensity threshold, counts; `None` = half-way between the pass's median and maximum.
    pub threshold_counts: Option<u16>,
    /// The TCP's distance along the sensor Z, mm.
    pub reference_distance_mm: f64,
    /// Fewest bright samples a profile needs to count.
    pub min_bright_samples: usize,
    /// How the bright samples are weighted in the centroids.
    pub weighting: MarkerWeighting,
    /// When the fit is judged implausible (the RMS is the RMS miss, the jackknife the largest
    /// leave-one-pass-out TCP shift).
    pub plausibility: PlausibilityLimits,
}

/// Weight of a bright sample in the centroids.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum MarkerWeighting {
    /// Every bright sample weighs 1 (a binary mask): unbiased whatever the intensity gradient.
    Mask,
    /// Weight `intensity − threshold`: less sensitive to the threshold at the disc rim, but an
    /// intensity gradient across the disc (range, incidence) shifts the centroid towards the
    /// brighter side by about `g·R²/4` (g the relative gradient per mm, R the disc radius).
    Intensity,
}

impl Default for MarkerOptions {
    fn default() -> Self {
        Self {
            threshold_counts: None,
            reference_distance_mm: 380.0,
            min_bright_samples: 2,
            weighting: MarkerWeighting::Mask,
            plausibility: PlausibilityLimits::default(),
        }
    }
}

/// The bright chord of one profile: intensity-weighted centroid in the laser plane.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MarkerChord {
    /// Centroid X, sensor frame, mm.
    pub x_mm: f64,
    /// Centroid Z, sensor frame, mm.
    pub z_mm: f64,
    /// Sum of `intensity − threshold` over the bright samples, counts.
    pub weight: f64,
    /// Bright samples used.
    pub samples: usize,
}

/// One pass across the marker: profiles and the flange pose of each (interpolated from the
/// robot stream at the profile stamps), equally spaced in time.
#[derive(Debug, Clone, Default)]
pub struct MarkerPass {
    /// Profiles with intensity.
    pub profiles: Vec<Profile>,
    /// `base_from_flange` of every profile, mm.
    pub base_from_flange: Vec<Iso3>,
}

/// Where a pass crossed the marker.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MarkerCrossing {
    /// Flange pose at the crossing, mm (serialised as 4×4 rows).
    #[serde(serialize_with = "crate::report::serialize_rows")]
    pub base_from_flange: Iso3,
    /// Marker minus TCP in the sensor frame at the crossing, mm (y is 0 by construction).
    pub offset_in_sensor_mm: [f64; 3],
    /// Fractional profile index of the crossing.
    pub crossing_index: f64,
    /// Profiles that saw the marker.
    pub profiles: usize,
}

/// The TCP found from marker touches.
#[derive(Debug, Clone, serde::Serialize)]
pub struct TcpCalibration {
    /// TCP position in the flange frame, mm.
    pub tcp_in_flange_mm: [f64; 3],
    /// The TCP as a frame: that position with the nominal sensor orientation (mm, 4×4 rows).
    #[serde(serialize_with = "crate::report::serialize_rows")]
    pub flange_from_tcp: Iso3,
    /// Marker centre in base, mm (given, or estimated with the TCP).
    pub marker_in_base_mm: [f64; 3],
    /// True when the marker position was estimated.
    pub marker_estimated: bool,
    /// The σ of the TCP position per flange axis this calibration reports (CLI, cell file,
    /// coverage), mm: the larger of the Jacobian and the jackknife σ (the Jacobian alone misses
    /// the per-view centroid biases).
    pub sigma_mm: [f64; 3],
    /// σ of the TCP position per flange axis from the least-squares Jacobian, mm.
    pub jacobian_sigma_mm: [f64; 3],
    /// σ per flange axis from the leave-one-pass-out jackknife (`(n−1)/n · Σ(tᵢ − t̄)²`), mm;
    /// `None` with too few passes to leave one out.
    pub jackknife_sigma_mm: Option<[f64; 3]>,
    /// Whether the fit is plausible (see [`crate::plausibility`]).
    pub verdict: FitVerdict,
    /// |residual| per pass, mm: how far each touch misses the common point.
    pub residuals_mm: Vec<f64>,
    /// RMS of the residual vectors, mm.
    pub rms_mm: f64,
    /// The crossings used.
    pub crossings: Vec<MarkerCrossing>,
    /// Findings in plain language.
    pub notes: Vec<String>,
}

/// The automatic threshold of a pass: half-way between the median and the maximum intensity of
/// its valid samples; `None` when it has none or the pass is uniform.
pub fn pass_threshold(profiles: &[Profile]) -> Option<f64> {
    let values: Vec<f64> = profiles
        .iter()
        .filter_map(|p| p.intensity.as_ref().map(|i| (p, i)))
        .flat_map(|(p, i)| (0..p.len().min(i.len())).filter(move |&k| p.is_valid(k)).map(move |k| f64::from(i[k])))
        .collect();
    let peak = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let background = median(&values);
    (peak > background).then_some(0.5 * (background + peak))
}

/// The bright chord of `profile` above `threshold` counts, or `None` when fewer than
/// `min_bright_samples` samples are bright (or the profile has no intensity).
pub fn marker_chord(profile: &Profile, threshold: f64, min_bright_samples: usize, weighting: MarkerWeighting) -> Option<MarkerChord> {
    let intensity = profile.intensity.as_ref()?;
    let (mut w, mut wx, mut wz, mut n) = (0.0, 0.0, 0.0, 0);
    for k in (0..profile.len().min(intensity.len())).filter(|&k| profile.is_valid(k)) {
        let excess = sample_weight(f64::from(intensity[k]) - threshold, weighting);
        if excess > 0.0 {
            w += excess;
            wx += excess * f64::from(profile.x_mm[k]);
            wz += excess * f64::from(profile.z_mm[k]);
            n += 1;
        }
    }
    (n >= min_bright_samples.max(1) && w > 0.0).then(|| MarkerChord { x_mm: wx / w, z_mm: wz / w, weight: w, samples: n })
}

/// The weight of a sample `excess` counts above the threshold (0 when not above it).
fn sample_weight(excess: f64, weighting: MarkerWeighting) -> f64 {
    match weighting {
        _ if excess <= 0.0 => 0.0,
        MarkerWeighting::Mask => 1.0,
        MarkerWeighting::Intensity => excess,
    }
}

fn threshold_of(profiles: &[Profile], options: &MarkerOptions, index: usize) -> Result<f64> {
    match options.threshold_counts {
        Some(t) => Ok(f64::from(t)),
        None => pass_threshold(profiles).ok_or(Error::TooFewSamples { index, valid: 0, needed: options.min_bright_samples }),
    }
}

/// Where pass `pass` (number `index`, for errors) crossed the marker (module doc, step 2).
///
/// Errors: profiles and poses do not pair up, no profile saw the marker.
pub fn marker_crossing(pass: &MarkerPass, index: usize, options: &MarkerOptions) -> Result<MarkerCrossing> {
    if pass.profiles.len() != pass.base_from_flange.len() {
        return Err(Error::CountMismatch { profiles: pass.profiles.len(), poses: pass.base_from_flange.len() });
    }
    let threshold = threshold_of(&pass.profiles, options, index)?;
    let chords: Vec<(usize, MarkerChord)> = pass
        .profiles
        .iter()
        .enumerate()
        .filter_map(|(k, p)| marker_chord(p, threshold, options.min_bright_samples, options.weighting).map(|c| (k, c)))
        .collect();
    let total: f64 = chords.iter().map(|(_, c)| c.weight).sum();
    if chords.is_empty() || total <= 0.0 {
        return Err(Error::TooFewSamples { index, valid: 0, needed: options.min_bright_samples });
    }
    let mean = |f: &dyn Fn(usize, &MarkerChord) -> f64| chords.iter().map(|(k, c)| c.weight * f(*k, c)).sum::<f64>() / total;
    let crossing_index = mean(&|k, _| k as f64);
    let (x, z) = (mean(&|_, c| c.x_mm), mean(&|_, c| c.z_mm));
    let lower = (crossing_index.floor() as usize).min(pass.base_from_flange.len().saturating_sub(2));
    let upper = (lower + 1).min(pass.base_from_flange.len() - 1);
    let base_from_flange =
        swath_geom::interpolate::interpolate(&pass.base_from_flange[lower], &pass.base_from_flange[upper], crossing_index - lower as f64);
    Ok(MarkerCrossing {
        base_from_flange,
        offset_in_sensor_mm: [x, 0.0, z - options.reference_distance_mm],
        crossing_index,
        profiles: chords.len(),
    })
}

/// The marker centre in base from a scan with a known mount: intensity-weighted centroid of the
/// bright samples of every profile mapped by its `base_from_sensor` (mm).
///
/// Errors: profiles and poses do not pair up, no bright samples.
pub fn locate_marker_in_base(profiles: &[Profile], base_from_sensor: &[Iso3], options: &MarkerOptions) -> Result<Point3> {
    if profiles.len() != base_from_sensor.len() {
        return Err(Error::CountMismatch { profiles: profiles.len(), poses: base_from_sensor.len() });
    }
    let threshold = threshold_of(profiles, options, 0)?;
    let (mut w, mut sum) = (0.0, Vector3::zeros());
    for (profile, pose) in profiles.iter().zip(base_from_sensor) {
        let Some(intensity) = profile.intensity.as_ref() else { continue };
        for k in (0..profile.len().min(intensity.len())).filter(|&k| profile.is_valid(k)) {
            let excess = sample_weight(f64::from(intensity[k]) - threshold, options.weighting);
            if excess > 0.0 {
                let p = pose * Point3::new(f64::from(profile.x_mm[k]), 0.0, f64::from(profile.z_mm[k]));
                w += excess;
                sum += p.coords * excess;
            }
        }
    }
    if w <= 0.0 {
        return Err(Error::TooFewSamples { index: 0, valid: 0, needed: options.min_bright_samples });
    }
    Ok(Point3::from(sum / w))
}

/// The TCP in the flange from passes over a fixed marker (module doc, step 3).
///
/// `nominal_flange_from_sensor` supplies the sensor orientation that carries each pass's small
/// residual offset into the flange (and the TCP frame's orientation); `marker_in_base` fixes
/// the marker when known (e.g. from [`locate_marker_in_base`]), else it is estimated too.
///
/// Errors: too few passes (3 with the marker unknown, 1 with it known), passes that never saw
/// the marker, orientations too alike to separate TCP and marker.
pub fn calibrate_tcp_from_marker(
    passes: &[MarkerPass],
    nominal_flange_from_sensor: &Iso3,
    marker_in_base: Option<Point3>,
    options: &MarkerOptions,
) -> Result<TcpCalibration> {
    let needed = if marker_in_base.is_some() { 1 } else { 3 };
    if passes.len() < needed {
        return Err(Error::TooFewPoses { method: "tcp-marker", needed, got: passes.len() });
    }
    let crossings = passes.iter().enumerate().map(|(i, p)| marker_crossing(p, i, options)).collect::<Result<Vec<_>>>()?;
    let r_mount = nominal_flange_from_sensor.rotation;
    let unknowns = if marker_in_base.is_some() { 3 } else { 6 };
    let rows = 3 * crossings.len();
    let mut a = DMatrix::<f64>::zeros(rows, unknowns);
    let mut b = DVector::<f64>::zeros(rows);
    for (i, c) in crossings.iter().enumerate() {
        let r = c.base_from_flange.rotation.to_rotation_matrix();
        let offset_in_flange = r_mount * Vector3::from(c.offset_in_sensor_mm);
        let rhs = -(c.base_from_flange.translation.vector + r * offset_in_flange) + marker_in_base.map_or(Vector3::zeros(), |p| p.coords);
        for row in 0..3 {
            for col in 0..3 {
                a[(3 * i + row, col)] = r[(row, col)];
            }
            if marker_in_base.is_none() {
                a[(3 * i + row, 3 + row)] = -1.0;
            }
            b[3 * i + row] = rhs[row];
        }
    }
    let svd = a.clone().svd(true, true);
    let (largest, smallest) = (svd.singular_values.max(), svd.singular_values.min());
    if smallest <= 1e-6 * largest {
        return Err(Error::Singular {
            stage: "tcp-marker least squares",
            detail: format!(
                "singular values {largest:.3e} … {smallest:.3e}: the pass orientations are too alike; tilt by ≥ 15° about two axes"
            ),
        });
    }
    let x = svd.solve(&b, 1e-12 * largest).map_err(|e| Error::Singular { stage: "tcp-marker least squares", detail: e.to_string() })?;
    let e = &a * &x - &b;
    let residuals_mm: Vec<f64> = (0..crossings.len()).map(|i| Vector3::new(e[3 * i], e[3 * i + 1], e[3 * i + 2]).norm()).collect();
    let dof = rows.saturating_sub(unknowns).max(1) as f64;
    let s2 = e.norm_squared() / dof;
    let cov = (a.transpose() * &a).try_inverse().map(|m| m * s2);
    let jacobian_sigma_mm = [0, 1, 2].map(|k| cov.as_ref().map_or(f64::NAN, |c| c[(k, k)].max(0.0).sqrt()));
    let t = Vector3::new(x[0], x[1], x[2]);
    let jackknife = leave_one_pass_out(&a, &b, crossings.len(), needed, &t);
    let jackknife_sigma_mm = jackknife.map(|j| j.0);
    let sigma_mm = [0, 1, 2].map(|k| reported_sigma(jacobian_sigma_mm[k], jackknife_sigma_mm.map(|j| j[k])));
    let marker = marker_in_base.map_or_else(|| Vector3::new(x[3], x[4], x[5]), |p| p.coords);
    let rms_mm = (e.norm_squared() / crossings.len() as f64).sqrt();
    let figures =
        FitFigures { rms_mm, measured_sensor_mm: None, jackknife_translation_mm: jackknife.map(|j| j.1), jackknife_rotation_deg: None };
    let verdict = FitVerdict::judge(&figures, &options.plausibility, vec![LikelyCause::PoseConvention, LikelyCause::TargetType]);
    let mut notes = tcp_notes(&crossings, &residuals_mm, rms_mm, &sigma_mm, marker_in_base.is_none());
    if !verdict.plausible {
        notes.insert(0, verdict.message());
    }
    Ok(TcpCalibration {
        tcp_in_flange_mm: [t.x, t.y, t.z],
        flange_from_tcp: Iso3::from_parts(t.into(), r_mount),
        marker_in_base_mm: [marker.x, marker.y, marker.z],
        marker_estimated: marker_in_base.is_none(),
        sigma_mm,
        jacobian_sigma_mm,
        jackknife_sigma_mm,
        verdict,
        residuals_mm,
        rms_mm,
        crossings,
        notes,
    })
}

/// Jackknife σ of the first three unknowns (the TCP) over passes (3 rows each): each pass
/// left out in turn, the rest solved by least squares; needs `needed + 1` passes. Also the
/// largest distance of a leave-one-out TCP from `full`, mm.
fn leave_one_pass_out(a: &DMatrix<f64>, b: &DVector<f64>, passes: usize, needed: usize, full: &Vector3) -> Option<([f64; 3], f64)> {
    if passes < needed + 1 || passes < 2 {
        return None;
    }
    let solutions: Vec<Vector3> = (0..passes)
        .filter_map(|left_out| {
            let keep: Vec<usize> = (0..a.nrows()).filter(|r| r / 3 != left_out).collect();
            let sub_a = a.select_rows(keep.iter());
            let sub_b = b.select_rows(keep.iter());
            let svd = sub_a.svd(true, true);
            let x = svd.solve(&sub_b, 1e-9 * svd.singular_values.max()).ok()?;
            Some(Vector3::new(x[0], x[1], x[2]))
        })
        .collect();
    if solutions.len() < 2 {
        return None;
    }
    let n = solutions.len() as f64;
    let mean = solutions.iter().fold(Vector3::zeros(), |acc, v| acc + v) / n;
    let spread = solutions.iter().fold(Vector3::zeros(), |acc, v| acc + (v - mean).component_mul(&(v - mean)));
    let var = spread * ((n - 1.0) / n);
    let largest_shift = solutions.iter().map(|v| (v - full).norm()).fold(0.0f64, f64::max);
    Some(([var.x.sqrt(), var.y.sqrt(), var.z.sqrt()], largest_shift))
}

fn tcp_notes(crossings: &[MarkerCrossing], residuals_mm: &[f64], rms_mm: f64, sigma_mm: &[f64; 3], estimated: bool) -> Vec<String> {
    let worst = residuals_mm.iter().enumerate().fold((0, 0.0f64), |acc, (i, &r)| if r > acc.1 { (i, r) } else { acc });
    let largest_offset = crossings.iter().map(|c| Vector3::from(c.offset_in_sensor_mm).norm()).fold(0.0f64, f64::max);
    let mut notes = vec![
        format!(
            "{} touches of the marker ({}): RMS miss {rms_mm:.4} mm, worst pass {} ({:.4} mm); σ of the TCP (flange x, y, z) {:.4}, {:.4}, {:.4} mm.",
            crossings.len(),
            if estimated { "position estimated" } else { "position given" },
            worst.0,
            worst.1,
            sigma_mm[0],
            sigma_mm[1],
            sigma_mm[2]
        ),
        format!("The largest residual offset of the marker from the TCP in a pass was {largest_offset:.3} mm (carried into the flange with the nominal mount rotation)."),
    ];
    if crossings.iter().any(|c| c.profiles < 5) {
        notes.push("Some passes saw the marker in fewer than 5 profiles: slow down or pass closer to its centre.".to_string());
    }
    notes
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profile(x: &[f32], z: f32, intensity: &[u16]) -> Profile {
        Profile { x_mm: x.to_vec(), z_mm: vec![z; x.len()], intensity: Some(intensity.to_vec()), ..Profile::default() }
    }

    #[test]
    fn chord_centroid_is_the_weighted_mean_of_the_bright_samples() {
        // Threshold 100: weights 100 (x = 1) and 300 (x = 2) → x = (100 + 600) / 400 = 1.75.
        let p = profile(&[0.0, 1.0, 2.0, 3.0], 380.0, &[50, 200, 400, 90]);
        let c = marker_chord(&p, 100.0, 2, MarkerWeighting::Intensity).unwrap();
        assert!((c.x_mm - 1.75).abs() < 1e-12 && (c.z_mm - 380.0).abs() < 1e-4);
        assert_eq!(c.samples, 2);
        assert!(marker_chord(&p, 100.0, 3, MarkerWeighting::Intensity).is_none());
        // A binary mask: the plain mean of x = 1 and x = 2.
        let m = marker_chord(&p, 100.0, 2, MarkerWeighting::Mask).unwrap();
        assert!((m.x_mm - 1.5).abs() < 1e-12 && m.weight == 2.0);
    }

    #[test]
    fn four_point_tcp_of_exact_touches_is_exact() {
        // Touch poses B_i with B_i · t = p for a known t; offsets zero.
        let t = Vector3::new(12.0, -7.0, 380.0);
        let p = Vector3::new(800.0, 10.0, 5.0);
        let rotations =
            [Vector3::new(0.0, 0.0, 0.0), Vector3::new(0.4, 0.0, 0.0), Vector3::new(0.0, -0.4, 0.3), Vector3::new(0.3, 0.3, -1.0)];
        let crossings: Vec<Iso3> = rotations
            .iter()
            .map(|r| {
                let rot = nalgebra::UnitQuaternion::from_scaled_axis(*r);
                Iso3::from_parts((p - rot * t).into(), rot)
            })
            .collect();
        // One bright sample at (0, 380) in the middle profile of each 3-profile pass.
        let passes: Vec<MarkerPass> = crossings
            .iter()
            .map(|b| MarkerPass {
                profiles: vec![
                    profile(&[0.0, 1.0], 380.0, &[10, 10]),
                    profile(&[-1.0, 0.0, 1.0], 380.0, &[10, 900, 10]),
                    profile(&[0.0], 380.0, &[10]),
                ],
                base_from_flange: vec![*b; 3],
            })
            .collect();
        let options = MarkerOptions { threshold_counts: Some(100), min_bright_samples: 1, ..MarkerOptions::default() };
        let cal = calibrate_tcp_from_marker(&passes, &Iso3::identity(), None, &options).unwrap();
        let got = Vector3::from(cal.tcp_in_flange_mm);
        assert!((got - t).norm() < 1e-9, "{got:?}");
        assert!((Vector3::from(cal.marker_in_base_mm) - p).norm() < 1e-9);
        let too_few = calibrate_tcp_from_marker(&passes[..2], &Iso3::identity(), None, &options);
        assert!(too_few.is_err());
    }
}
