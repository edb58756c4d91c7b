//! A board and the objects on it, measured above a support plane fitted by the data
//! ([`crate::surface`]), so a tilted scanner measures the same as one looking straight down.
//!
//! 1. the support plane (the board: the highest large plane), its frame (z = height);
//! 2. heights optionally replaced by their grid neighbourhood's median ([`crate::median`]);
//!    points more than `window_below_mm` below it (a far floor) are left out;
//! 3. the board: the points within `board_tolerance_mm` of the support are "on", the rest
//!    "off"; the largest "on" part, its holes filled, is the board (the objects on it and their
//!    shadows are its holes). Its height is the support's height above the plane under it, when one was
//!    seen (the belt), else NaN;
//! 4. the objects: the parts rising `threshold_mm` above the support ([`crate::part`]) whose
//!    centre lies on the board and whose area is at least `min_object_share` of the board's, each with its height above the board.
//!
//! Everything is in the support frame (mm): x, y in the plane, z height.

use swath_cloud::PointCloud;

use crate::error::{Error, Result};
use crate::heightmap::HeightMap;
use crate::median::median_heights;
use crate::part::{measure_parts, MeasureOptions, PartMeasurement};
use crate::surface::{fit_support, Surface, SurfaceOptions};

/// Options of [`measure_scene`].
#[derive(Debug, Clone, PartialEq)]
pub struct SceneOptions {
    /// The support plane's fit.
    pub surface: SurfaceOptions,
    /// Threshold, cell and part size of the objects (cell `None`: the board's own spacing).
    pub part: MeasureOptions,
    /// Points this far below the support still count as the board, mm.
    pub board_tolerance_mm: f64,
    /// Points further below the support are left out, mm.
    pub window_below_mm: f64,
    /// Objects smaller than this share of the board's area are noise (edge artefacts).
    pub min_object_share: f64,
    /// Heights are the median over (2 · this + 1)² grid neighbours ([`crate::median`]) when
    /// the cloud knows its rows and columns; 0: raw heights.
    pub median_half: usize,
}

impl Default for SceneOptions {
    fn default() -> Self {
        Self {
            surface: SurfaceOptions::default(),
            part: MeasureOptions::default(),
            board_tolerance_mm: 5.0,
            window_below_mm: 400.0,
            min_object_share: 0.005,
            median_half: 0,
        }
    }
}

/// The board and its objects.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneMeasurement {
    /// The support plane and its frame.
    pub surface: Surface,
    /// The height-map cell used, mm.
    pub cell_mm: f64,
    /// The board (its heights: above the plane under it, NaN when none was seen).
    pub board: PartMeasurement,
    /// The objects on the board, largest first (heights above the board).
    pub objects: Vec<PartMeasurement>,
}

/// Measures the board and the objects on it (module doc).
pub fn measure_scene(cloud: &PointCloud, options: &SceneOptions) -> Result<SceneMeasurement> {
    if !(options.board_tolerance_mm >= 0.0 && options.window_below_mm > options.board_tolerance_mm) {
        return Err(Error::BadParameter(format!(
            "board tolerance {} mm and window below {} mm: need 0 ≤ tolerance < window",
            options.board_tolerance_mm, options.window_below_mm
        )));
    }
    if cloud.valid_count() < 3 {
        return Err(Error::BadCloud(format!("{} finite points; at least 3 are needed", cloud.valid_count())));
    }
    let surface = fit_support(cloud, &options.surface)?;
    let below = -options.window_below_mm as f32;
    let mut in_surface = surface.to_surface(&cloud.positions);
    if let (Some(rows), Some(cols), true) = (&cloud.row, &cloud.col, options.median_half > 0) {
        let z: Vec<f32> = in_surface.iter().map(|p| p[2]).collect();
        for (p, m) in in_surface.iter_mut().zip(median_heights(&z, rows, cols, options.median_half)) {
            p[2] = m;
        }
    }
    let points: Vec<[f32; 3]> = in_surface.into_iter().filter(|p| p.iter().all(|v| v.is_finite()) && p[2] >= below).collect();
    let tolerance = options.board_tolerance_mm as f32;
    let on_board: Vec<[f32; 3]> = points.iter().copied().filter(|p| p[2].abs() <= tolerance).collect();
    let cell_mm = match options.part.cell_mm {
        Some(c) => c,
        None => HeightMap::own_spacing(&on_board)?,
    };
    let up_down: Vec<[f32; 3]> = points.iter().map(|p| [p[0], p[1], if p[2].abs() <= tolerance { 1.0 } else { -1.0 }]).collect();
    let board_options = MeasureOptions { threshold_mm: 0.0, cell_mm: Some(cell_mm), ..options.part.clone() };
    let mut board =
        measure_parts(&up_down, &board_options)?.into_iter().next().ok_or_else(|| Error::NoPart("no board on the support plane".into()))?;
    let board_height = surface.height_above_below_mm.unwrap_or(f64::NAN);
    board.border_height_mm = board_height;
    board.top_height_mm = board_height;
    let object_options = MeasureOptions { cell_mm: Some(cell_mm), ..options.part.clone() };
    let objects = match measure_parts(&points, &object_options) {
        Ok(parts) => parts
            .into_iter()
            .filter(|p| {
                p.area_mm2 < 0.5 * board.area_mm2
                    && p.area_mm2 >= options.min_object_share * board.area_mm2
                    && inside(&board.border, p.center)
            })
            .collect(),
        Err(Error::NoPart(_)) => Vec::new(),
        Err(e) => return Err(e),
    };
    Ok(SceneMeasurement { surface, cell_mm, board, objects })
}

/// Whether `p` lies inside the polygon `poly` (even–odd rule).
pub fn inside(poly: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut odd = false;
    for (i, a) in poly.iter().enumerate() {
        let b = poly[(i + 1) % poly.len()];
        if (a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]) {
            odd = !odd;
        }
    }
    odd
}
