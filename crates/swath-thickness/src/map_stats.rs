//! What a thickness map says against its nominal thickness: the spread of the readings and
//! how many are abnormal, and each reading's colour on the map's scale ([`crate::colour`]:
//! blue at the nominal thickness, red at a deviation of the tolerance or more, either way).

use crate::error::{Error, Result};
use crate::map::{colour, ThicknessMap};

/// The expected thickness and how far from it a reading may be before it is abnormal, mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nominal {
    /// The expected (design) thickness, mm.
    pub thickness_mm: f64,
    /// A reading `tolerance_mm` or more off `thickness_mm` (thinner or thicker) is abnormal
    /// and red on the map, mm (> 0).
    pub tolerance_mm: f64,
}

impl Nominal {
    /// Checks both are finite and the tolerance is positive.
    pub fn new(thickness_mm: f64, tolerance_mm: f64) -> Result<Self> {
        if !(thickness_mm.is_finite() && tolerance_mm.is_finite() && tolerance_mm > 0.0) {
            return Err(Error::BadParameter(format!(
                "a nominal thickness needs a finite thickness and a tolerance > 0 mm, got {thickness_mm} ± {tolerance_mm}"
            )));
        }
        Ok(Self { thickness_mm, tolerance_mm })
    }

    /// The median of `map`'s readings as the nominal thickness (most of a plate is sound),
    /// with `tolerance_mm`.
    pub fn median_of(map: &ThicknessMap, tolerance_mm: f64) -> Result<Self> {
        let mut d: Vec<f64> = map.points.iter().map(|p| p.thickness_mm).collect();
        if d.is_empty() {
            return Err(Error::BadParameter("an empty map has no median thickness".into()));
        }
        d.sort_by(f64::total_cmp);
        let n = d.len();
        let median = if n % 2 == 1 { d[n / 2] } else { 0.5 * (d[n / 2 - 1] + d[n / 2]) };
        Self::new(median, tolerance_mm)
    }
}

/// The readings' figures, mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapStats {
    /// Number of readings.
    pub readings: usize,
    /// Thinnest reading, mm.
    pub min_mm: f64,
    /// Thickest reading, mm.
    pub max_mm: f64,
    /// Mean reading, mm.
    pub mean_mm: f64,
    /// Standard deviation of the readings, mm.
    pub std_mm: f64,
    /// Readings `tolerance_mm` or more off the nominal thickness (the red ones).
    pub abnormal: usize,
}

/// The figures of `map` against `nominal`.
pub fn map_stats(map: &ThicknessMap, nominal: &Nominal) -> MapStats {
    let d: Vec<f64> = map.points.iter().map(|p| p.thickness_mm).collect();
    let n = d.len().max(1) as f64;
    let mean_mm = d.iter().sum::<f64>() / n;
    let std_mm = (d.iter().map(|v| (v - mean_mm).powi(2)).sum::<f64>() / n).sqrt();
    let (min_mm, max_mm) = d.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    let abnormal = d.iter().filter(|v| (*v - nominal.thickness_mm).abs() >= nominal.tolerance_mm).count();
    MapStats { readings: d.len(), min_mm, max_mm, mean_mm, std_mm, abnormal }
}

/// The colour of every reading of `map` (order of [`ThicknessMap::points`]), 8-bit RGB.
pub fn map_colours(map: &ThicknessMap, nominal: &Nominal) -> Vec<[u8; 3]> {
    map.points.iter().map(|p| colour(p.thickness_mm, nominal.thickness_mm, nominal.tolerance_mm)).collect()
}
