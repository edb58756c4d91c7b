//! Per-vertex colours: 8-bit RGB carried as the cloud scalars `red`, `green` and `blue`
//! (values 0 … 255), which the PLY writer stores as `uchar` properties — what Open3D, MeshLab
//! and CloudCompare read as vertex colours — and the PLY reader gives back as the same scalars.

use swath_cloud::{PointCloud, Scalar};

use crate::error::{Error, Result};

/// Names of the colour scalars, in RGB order.
pub const COLOUR_SCALARS: [&str; 3] = ["red", "green", "blue"];

/// Sets `cloud`'s colours (one RGB triple per point), replacing any it had.
pub fn set_vertex_colours(cloud: &mut PointCloud, colours: &[[u8; 3]]) -> Result<()> {
    if colours.len() != cloud.len() {
        return Err(Error::Cloud(swath_cloud::Error::AttributeLength {
            attribute: "colour".into(),
            expected: cloud.len(),
            got: colours.len(),
        }));
    }
    cloud.scalars.retain(|s| !COLOUR_SCALARS.contains(&s.name.as_str()));
    for (k, name) in COLOUR_SCALARS.iter().enumerate() {
        cloud.scalars.push(Scalar { name: (*name).to_string(), values: colours.iter().map(|c| f32::from(c[k])).collect() });
    }
    Ok(())
}

/// `cloud`'s colours, when it has all three colour scalars with whole values 0 … 255.
pub fn vertex_colours(cloud: &PointCloud) -> Option<Vec<[u8; 3]>> {
    let channel = |name: &str| cloud.scalars.iter().find(|s| s.name == name).map(|s| &s.values);
    let [r, g, b] = COLOUR_SCALARS.map(channel);
    let (r, g, b) = (r?, g?, b?);
    let byte = |v: f32| (v.fract() == 0.0 && (0.0..=255.0).contains(&v)).then_some(v as u8);
    (0..cloud.len()).map(|i| Some([byte(r[i])?, byte(g[i])?, byte(b[i])?])).collect()
}
