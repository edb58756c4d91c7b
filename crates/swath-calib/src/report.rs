//! Per-pose residual table, robust outlier flags and a hand-written SVG plot of it.

use std::fmt::Write;

/// Residuals of one pose (profile) at the calibrated mount.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PoseResidual {
    /// Index of the pose / profile.
    pub index: usize,
    /// Valid points of the profile.
    pub points: usize,
    /// RMS of the point residuals, mm.
    pub rms_mm: f64,
    /// Mean signed residual (outside the target positive), mm: a per-pose offset.
    pub mean_mm: f64,
    /// Largest |residual|, mm.
    pub max_mm: f64,
    /// RMS of the profile's own fit (circle for a sphere, line for a plane), mm: sensor noise.
    pub circle_rms_mm: f64,
    /// True when the pose disagrees with the others (robust z-score of `rms_mm` above the limit).
    pub outlier: bool,
}

/// Residual statistics of the points of one pose: `(rms, mean, max |r|)`, mm.
pub fn residual_stats(residuals: &[f64]) -> (f64, f64, f64) {
    let n = residuals.len().max(1) as f64;
    let rms = (residuals.iter().map(|r| r * r).sum::<f64>() / n).sqrt();
    let mean = residuals.iter().sum::<f64>() / n;
    let max = residuals.iter().fold(0.0f64, |m, r| m.max(r.abs()));
    (rms, mean, max)
}

/// Median of a non-empty slice (0 for an empty one).
pub fn median(values: &[f64]) -> f64 {
    let mut v: Vec<f64> = values.to_vec();
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => 0.0,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

/// Marks poses whose RMS has a modified z-score `0.6745·(x − median)/MAD` above `limit`
/// (Iglewicz & Hoaglin, "How to detect and handle outliers", 1993; they suggest 3.5).
pub fn flag_outliers(per_pose: &mut [PoseResidual], limit: f64) {
    let rms: Vec<f64> = per_pose.iter().map(|p| p.rms_mm).collect();
    let med = median(&rms);
    let mad = median(&rms.iter().map(|r| (r - med).abs()).collect::<Vec<_>>());
    for p in per_pose.iter_mut() {
        p.outlier = mad > 0.0 && 0.6745 * (p.rms_mm - med) / mad > limit;
    }
}

/// Indices of the poses flagged as outliers.
pub fn outlier_indices(per_pose: &[PoseResidual]) -> Vec<usize> {
    per_pose.iter().filter(|p| p.outlier).map(|p| p.index).collect()
}

/// An SVG bar chart of the per-pose residuals: RMS (blue, red when flagged), mean signed offset
/// (orange) and the profile's own fit RMS (green), in mm, one group per pose.
pub fn residual_svg(per_pose: &[PoseResidual]) -> String {
    let (width, height, left, top, bottom) = (80.0 + 40.0 * per_pose.len().max(1) as f64, 320.0, 60.0, 30.0, 40.0);
    let plot_h = height - top - bottom;
    let top_mm = per_pose.iter().map(|p| p.rms_mm.max(p.mean_mm.abs()).max(p.circle_rms_mm)).fold(0.0f64, f64::max).max(1e-6) * 1.1;
    let low_mm = per_pose.iter().map(|p| p.mean_mm).fold(0.0f64, f64::min) * 1.1;
    let span = top_mm - low_mm;
    let y_of = |mm: f64| top + plot_h * (top_mm - mm) / span;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(
        s,
        r#"<text x="{left}" y="18">Residual per pose (mm): RMS (blue, red = outlier), mean offset (orange), own fit RMS (green)</text>"#
    );
    for k in 0..=4 {
        let mm = low_mm + span * k as f64 / 4.0;
        let y = y_of(mm);
        let _ = writeln!(
            s,
            r##"<line x1="{left}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#ddd"/><text x="4" y="{:.1}">{mm:.3}</text>"##,
            width - 10.0,
            y + 4.0
        );
    }
    let zero = y_of(0.0);
    let _ = writeln!(s, r##"<line x1="{left}" y1="{zero:.1}" x2="{:.1}" y2="{zero:.1}" stroke="#000"/>"##, width - 10.0);
    for (slot, p) in per_pose.iter().enumerate() {
        let x = left + 10.0 + 40.0 * slot as f64;
        let rms_color = if p.outlier { "#d62728" } else { "#1f77b4" };
        for (dx, value, color) in [(0.0, p.rms_mm, rms_color), (10.0, p.mean_mm, "#ff7f0e"), (20.0, p.circle_rms_mm, "#2ca02c")] {
            let (y0, y1) = (y_of(value.max(0.0)), y_of(value.min(0.0)));
            let _ = writeln!(
                s,
                r#"<rect x="{:.1}" y="{y0:.1}" width="9" height="{:.1}" fill="{color}"><title>pose {}: {value:.4} mm</title></rect>"#,
                x + dx,
                (y1 - y0).max(0.5),
                p.index
            );
        }
        let _ = writeln!(s, r#"<text x="{:.1}" y="{:.1}">{}</text>"#, x + 6.0, height - bottom + 16.0, p.index);
    }
    let _ = writeln!(s, r#"<text x="{left}" y="{:.1}">pose index (0-based)</text>"#, height - 6.0);
    s.push_str("</svg>\n");
    s
}

/// The per-pose table as aligned plain text (mm), one row per pose, outliers marked `*`.
pub fn residual_table(per_pose: &[PoseResidual]) -> String {
    let mut s = String::from("pose  points   rms_mm   mean_mm    max_mm  own_fit_mm\n");
    for p in per_pose {
        let mark = if p.outlier { " *" } else { "" };
        let _ = writeln!(
            s,
            "{:>4} {:>7} {:>8.4} {:>+9.4} {:>9.4} {:>11.4}{mark}",
            p.index, p.points, p.rms_mm, p.mean_mm, p.max_mm, p.circle_rms_mm
        );
    }
    s
}

/// Serialises an [`swath_geom::Iso3`] as the nested 4×4 rows of [`swath_geom::matrix_rows`].
pub fn serialize_rows<S: serde::Serializer>(iso: &swath_geom::Iso3, serializer: S) -> Result<S::Ok, S::Error> {
    serde::Serialize::serialize(&swath_geom::matrix_rows(iso), serializer)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose(index: usize, rms_mm: f64) -> PoseResidual {
        PoseResidual { index, points: 10, rms_mm, mean_mm: -rms_mm / 2.0, max_mm: 2.0 * rms_mm, circle_rms_mm: 0.01, outlier: false }
    }

    #[test]
    fn one_pose_far_from_the_rest_is_flagged() {
        let mut table: Vec<PoseResidual> = [0.10, 0.11, 0.09, 0.12, 0.10, 0.95].iter().enumerate().map(|(i, &r)| pose(i, r)).collect();
        flag_outliers(&mut table, 3.5);
        assert_eq!(outlier_indices(&table), vec![5]);
    }

    #[test]
    fn table_has_a_header_and_one_marked_row_per_pose() {
        let mut table: Vec<PoseResidual> = (0..3).map(|i| pose(i, 0.25)).collect();
        table[1].outlier = true;
        let text = residual_table(&table);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 4);
        assert!(lines[2].ends_with(" *") && !lines[1].ends_with('*'));
        assert!(lines[1].contains("0.2500") && lines[1].contains("-0.1250") && lines[1].contains("0.5000"));
    }

    #[test]
    fn stats_of_known_residuals() {
        let (rms, mean, max) = residual_stats(&[3.0, -4.0]);
        assert!((rms - (12.5f64).sqrt()).abs() < 1e-15 && mean == -0.5 && max == 4.0);
    }

    #[test]
    fn svg_has_one_bar_triple_per_pose_and_marks_outliers_red() {
        let mut table: Vec<PoseResidual> = (0..4).map(|i| pose(i, 0.1)).collect();
        table[2].outlier = true;
        let svg = residual_svg(&table);
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(svg.matches("<rect").count(), 12);
        assert_eq!(svg.matches("#d62728").count(), 1);
        assert!(svg.contains("pose 3: 0.1000 mm"));
    }
}
