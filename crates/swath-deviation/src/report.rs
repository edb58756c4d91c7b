//! A short markdown report of a deviation: the statistics and the colour legend.

use crate::colour::ColourScale;
use crate::stats::DeviationStats;

/// A markdown report titled `title`: a table of the statistics (mm) and the colour legend.
/// `fit` is an optional line on the alignment used (e.g. the best fit's RMS and σ).
pub fn report_markdown(title: &str, stats: &DeviationStats, scale: &ColourScale, fit: Option<&str>) -> String {
    let mut s = format!("# {title}\n\n");
    if let Some(fit) = fit {
        s += &format!("Alignment: {fit}\n\n");
    }
    s += "| statistic | value |\n|---|---|\n";
    let rows = [
        ("points", stats.count.to_string()),
        ("mean (signed)", format!("{:+.4} mm", stats.mean_mm)),
        ("RMS", format!("{:.4} mm", stats.rms_mm)),
        ("P95 of abs(d)", format!("{:.4} mm", stats.p95_abs_mm)),
        ("max of abs(d)", format!("{:.4} mm", stats.max_abs_mm)),
        ("most inside / most outside", format!("{:+.4} / {:+.4} mm", stats.min_signed_mm, stats.max_signed_mm)),
        ("within tolerance", format!("{:.2} % (abs(d) ≤ {} mm)", 100.0 * stats.within_tolerance_share, stats.tolerance_mm)),
    ];
    for (name, value) in rows {
        s += &format!("| {name} | {value} |\n");
    }
    s += "\nSigned distance d: positive outside the reference (along its outward normal), negative inside.\n\n";
    s += "| colour | range |\n|---|---|\n";
    for (range, [r, g, b]) in scale.legend() {
        s += &format!("| rgb({r}, {g}, {b}) | {range} |\n");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::deviation_stats;

    #[test]
    fn report_names_every_figure() {
        let stats = deviation_stats(&[0.01, -0.02, 0.3], 0.1).expect("stats");
        let text = report_markdown("Deviation", &stats, &ColourScale::new(0.1), Some("best fit, RMS 0.02 mm"));
        for needle in ["| RMS |", "| P95 of abs(d) |", "| max of abs(d) | 0.3000 mm |", "66.67 %", "rgb(0, 200, 0)", "best fit"] {
            assert!(text.contains(needle), "{needle} missing in\n{text}");
        }
    }
}
