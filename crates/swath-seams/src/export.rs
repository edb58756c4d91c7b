//! The paths as CSV text and as a point cloud (for PLY and the other cloud writers).

use std::fmt::Write;

use swath_cloud::{PointCloud, Scalar};

use crate::seam::{EdgeKind, Seam, Seams};

/// Every path of `seams` (seams, then edges) in order: numbered from 0 in that order.
fn all_paths(seams: &Seams) -> impl Iterator<Item = (usize, &Seam)> {
    seams.seams.iter().chain(&seams.edges).enumerate()
}

/// CSV, one row per path point: `path,kind,index,x,y,z,tx,ty,tz,n1x,n1y,n1z,n2x,n2y,n2z,extrapolated`
/// (mm; unit tangent and normals; kind `concave` or `convex`; extrapolated 0/1).
pub fn seams_csv(seams: &Seams) -> String {
    let mut text = String::from("path,kind,index,x,y,z,tx,ty,tz,n1x,n1y,n1z,n2x,n2y,n2z,extrapolated\n");
    for (path, seam) in all_paths(seams) {
        let kind = match seam.kind {
            EdgeKind::Concave => "concave",
            EdgeKind::Convex => "convex",
        };
        for (index, p) in seam.points.iter().enumerate() {
            let [x, y, z] = p.position;
            let [tx, ty, tz] = p.tangent;
            let [[ax, ay, az], [bx, by, bz]] = p.normals;
            let e = u8::from(p.extrapolated);
            // Writing to a String cannot fail.
            let _ = writeln!(
                text,
                "{path},{kind},{index},{x:.4},{y:.4},{z:.4},{tx:.6},{ty:.6},{tz:.6},{ax:.6},{ay:.6},{az:.6},{bx:.6},{by:.6},{bz:.6},{e}"
            );
        }
    }
    text
}

/// The path points as a cloud: positions (mm), normals = the first surface normal, `scan_id` =
/// the path number (seams first), and the scalars `n2x/n2y/n2z` (second normal),
/// `tx/ty/tz` (tangent), `concave` (1/0) and `extrapolated` (1/0).
pub fn seams_cloud(seams: &Seams) -> PointCloud {
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let mut ids = Vec::new();
    let names = ["n2x", "n2y", "n2z", "tx", "ty", "tz", "concave", "extrapolated"];
    let mut columns: Vec<Vec<f32>> = vec![Vec::new(); names.len()];
    for (path, seam) in all_paths(seams) {
        for p in &seam.points {
            positions.push(p.position.map(|v| v as f32));
            normals.push(p.normals[0].map(|v| v as f32));
            ids.push(u16::try_from(path).unwrap_or(u16::MAX));
            let row = [
                p.normals[1][0],
                p.normals[1][1],
                p.normals[1][2],
                p.tangent[0],
                p.tangent[1],
                p.tangent[2],
                f64::from(u8::from(seam.kind == EdgeKind::Concave)),
                f64::from(u8::from(p.extrapolated)),
            ];
            for (column, v) in columns.iter_mut().zip(row) {
                column.push(v as f32);
            }
        }
    }
    let mut cloud = PointCloud::from_positions(positions);
    cloud.normals = Some(normals);
    cloud.scan_id = Some(ids);
    cloud.scalars = names.iter().zip(columns).map(|(name, values)| Scalar { name: (*name).to_string(), values }).collect();
    cloud
}
