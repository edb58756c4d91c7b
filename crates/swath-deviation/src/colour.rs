//! A colour per signed distance on a tolerance scale, and a cloud carrying it as
//! `red green blue` (0 … 255) plus `deviation_mm`.

use swath_cloud::{PointCloud, Scalar};

use crate::error::{Error, Result};

/// Colour of a point with no distance (non-finite), RGB.
pub const NO_DISTANCE: [u8; 3] = [128, 128, 128];
/// Colour within tolerance, RGB.
pub const GREEN: [u8; 3] = [0, 200, 0];
/// Colour just beyond tolerance, RGB.
pub const YELLOW: [u8; 3] = [255, 230, 0];
/// Colour at and beyond `red_from` × tolerance, RGB.
pub const RED: [u8; 3] = [220, 0, 0];

/// Green for |d| ≤ tolerance; from yellow at the tolerance to red at `red_factor` × tolerance
/// (linear in |d|); red beyond; grey for no distance. One scale for inside and outside (the
/// signed value stays in the `deviation_mm` column).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColourScale {
    /// Tolerance, mm (> 0).
    pub tolerance_mm: f64,
    /// |d| / tolerance at which the colour is fully red (> 1).
    pub red_factor: f64,
}

impl ColourScale {
    /// The scale for `tolerance_mm`, fully red at twice the tolerance.
    pub fn new(tolerance_mm: f64) -> Self {
        Self { tolerance_mm, red_factor: 2.0 }
    }

    /// The colour of signed distance `d` (mm).
    pub fn colour(&self, d: f64) -> [u8; 3] {
        if !d.is_finite() {
            return NO_DISTANCE;
        }
        let t = d.abs() / self.tolerance_mm;
        if t <= 1.0 {
            return GREEN;
        }
        let f = ((t - 1.0) / (self.red_factor - 1.0)).min(1.0);
        [0, 1, 2].map(|k| (f64::from(YELLOW[k]) + f * (f64::from(RED[k]) - f64::from(YELLOW[k]))).round() as u8)
    }

    /// The legend: (range of |d| in words, colour), in scale order.
    pub fn legend(&self) -> Vec<(String, [u8; 3])> {
        let (tol, red) = (self.tolerance_mm, self.tolerance_mm * self.red_factor);
        vec![
            (format!("|d| ≤ {tol} mm (within tolerance)"), GREEN),
            (format!("|d| = {tol} mm … {red} mm"), YELLOW),
            (format!("|d| ≥ {red} mm"), RED),
            ("no distance (NaN point)".to_string(), NO_DISTANCE),
        ]
    }
}

/// `cloud` with scalars `deviation_mm` (signed, mm) and `red`, `green`, `blue` (0 … 255) added
/// (replacing columns of those names), every other attribute kept.
pub fn colour_cloud(cloud: &PointCloud, distances: &[f32], scale: &ColourScale) -> Result<PointCloud> {
    if distances.len() != cloud.len() {
        return Err(Error::LengthMismatch { distances: distances.len(), points: cloud.len() });
    }
    let mut out = cloud.clone();
    out.scalars.retain(|s| !["deviation_mm", "red", "green", "blue"].contains(&s.name.as_str()));
    let colours: Vec<[u8; 3]> = distances.iter().map(|&d| scale.colour(f64::from(d))).collect();
    out.scalars.push(Scalar { name: "deviation_mm".into(), values: distances.to_vec() });
    for (k, name) in ["red", "green", "blue"].into_iter().enumerate() {
        out.scalars.push(Scalar { name: name.into(), values: colours.iter().map(|c| f32::from(c[k])).collect() });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_goes_green_yellow_red() {
        let s = ColourScale::new(0.1);
        assert_eq!(s.colour(0.05), GREEN);
        assert_eq!(s.colour(-0.1), GREEN);
        assert_eq!(s.colour(0.1000001), YELLOW);
        assert_eq!(s.colour(-0.2), RED);
        assert_eq!(s.colour(5.0), RED);
        assert_eq!(s.colour(f64::NAN), NO_DISTANCE);
        let mid = s.colour(0.15);
        assert!(mid[1] < YELLOW[1] && mid[1] > RED[1], "{mid:?}");
        assert_eq!(s.legend().len(), 4);
    }

    #[test]
    fn coloured_cloud_keeps_its_attributes() {
        let mut cloud = PointCloud::from_positions(vec![[0.0; 3], [1.0; 3]]);
        cloud.intensity = Some(vec![7, 8]);
        let out = colour_cloud(&cloud, &[0.0, 1.0], &ColourScale::new(0.1)).expect("coloured");
        assert_eq!(out.intensity, cloud.intensity);
        let names: Vec<&str> = out.scalars.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names, ["deviation_mm", "red", "green", "blue"]);
        assert_eq!(out.scalars[1].values, [0.0, 220.0]);
        assert!(colour_cloud(&cloud, &[0.0], &ColourScale::new(0.1)).is_err());
    }
}
