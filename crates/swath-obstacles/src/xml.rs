//! The obstacle list as XML: `<obstacles units="mm" frame="block">` with the 4 × 4
//! `block_from_input` (row-major) and one `<obstacle>` per box (axis-aligned min/max, point
//! count, oriented centre/axes/half extents).

use crate::detect::ObstacleReport;

fn triple(v: &[f64; 3]) -> String {
    format!("{:.3} {:.3} {:.3}", v[0], v[1], v[2])
}

/// The XML text of `report`.
pub fn to_xml(report: &ObstacleReport) -> String {
    let m = report.block_from_input.to_homogeneous();
    let rows: Vec<String> = (0..4).map(|r| (0..4).map(|c| format!("{:.9}", m[(r, c)])).collect::<Vec<_>>().join(" ")).collect();
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<obstacles units=\"mm\" frame=\"block\">\n");
    s += &format!("  <block_from_input>{}</block_from_input>\n", rows.join("; "));
    for (k, o) in report.obstacles.iter().enumerate() {
        let b = &o.oriented;
        s += &format!(
            "  <obstacle id=\"{k}\" points=\"{}\">\n    <min>{}</min>\n    <max>{}</max>\n    <oriented center=\"{}\" x_axis=\"{}\" y_axis=\"{}\" half_extents=\"{}\"/>\n  </obstacle>\n",
            o.points,
            triple(&o.min),
            triple(&o.max),
            triple(&b.center),
            triple(&b.axes[0]),
            triple(&b.axes[1]),
            triple(&b.half_extents)
        );
    }
    s += "</obstacles>\n";
    s
}
