//! The block frame from RANSAC planes: floor (and ceiling) are the planes whose normals are
//! within 30° of the input's +z, walls those within 30° of horizontal. Block z = the floor
//! normal (up), y = the largest wall's normal made square to z and turned into the room,
//! x = y × z (along the walls); origin at the corner where the floor, that wall and the
//! lowest x of the floor's inliers (its 0.5 % quantile) meet, so the space is at x, y, z ≥ 0.
//! Only large planes enclose (≥ ¼ of the largest of their kind): the lowest and highest
//! horizontal ones are floor and ceiling, the largest vertical one and the parallel one
//! farthest into the room the walls; the faces of boxes and stiffeners stay in the data.

use swath_geom::{Iso3, Vector3};
use swath_shapes::{Params, Shape};

use crate::error::{Error, Result};

/// The block frame and the heights of the enclosing planes in it.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    /// `block_from_input`, mm.
    pub block_from_input: Iso3,
    /// Ceiling height above the floor in the block frame, mm (`None`: no ceiling seen).
    pub ceiling_z_mm: Option<f64>,
    /// Position of the far wall across the block (y), mm (`None`: not seen); the near wall is
    /// y = 0.
    pub far_wall_y_mm: Option<f64>,
    /// Indices (into the planes given) of floor, ceiling and walls.
    pub enclosing: Vec<usize>,
}

fn plane(shape: &Shape) -> Option<(Vector3, f64)> {
    match shape.params {
        Params::Plane { normal, d } => Some((normal, d)),
        _ => None,
    }
}

/// The block frame of `planes` (largest first) whose inliers are `points` (input frame, mm).
pub fn block_frame(planes: &[Shape], points: &[Vector3]) -> Result<Block> {
    let cos30 = 30f64.to_radians().cos();
    let up = Vector3::z();
    let horizontal: Vec<usize> = (0..planes.len()).filter(|&k| plane(&planes[k]).is_some_and(|(n, _)| n.dot(&up).abs() > cos30)).collect();
    let walls: Vec<usize> = (0..planes.len()).filter(|&k| plane(&planes[k]).is_some_and(|(n, _)| n.dot(&up).abs() < 0.5)).collect();
    // Heights along +z of the horizontal planes: floor the lowest, ceiling the highest.
    let height = |k: usize| {
        let (n, d) = plane(&planes[k]).unwrap_or((up, 0.0));
        let s = n.z.signum();
        (n * s, -d * s)
    };
    let largest = |ks: &[usize]| ks.iter().map(|&k| planes[k].inliers.len()).max().unwrap_or(0);
    // Only large planes enclose: at least a quarter of the largest of their kind.
    let big_h = largest(&horizontal);
    let horizontal: Vec<usize> = horizontal.into_iter().filter(|&k| 4 * planes[k].inliers.len() >= big_h).collect();
    let floor = *horizontal
        .iter()
        .min_by(|&&a, &&b| height(a).1.total_cmp(&height(b).1))
        .ok_or_else(|| Error::NoBlockFrame("no floor: no large plane within 30° of horizontal".into()))?;
    let wall = *walls.first().ok_or_else(|| Error::NoBlockFrame("no wall: no large vertical plane".into()))?;
    let (z, floor_offset) = height(floor);
    let (wn, wd) = plane(&planes[wall]).unwrap_or((Vector3::x(), 0.0));
    let floor_centroid = centroid(&planes[floor], points);
    // The wall's normal turned into the room (toward the floor's centroid).
    let s = if wn.dot(&floor_centroid) + wd >= 0.0 { 1.0 } else { -1.0 };
    let (wall_n, wall_offset) = (wn * s, -wd * s);
    let y = (wall_n - z * z.dot(&wall_n)).normalize();
    let x = y.cross(&z);
    let mut along: Vec<f64> = planes[floor].inliers.iter().map(|&i| x.dot(&points[i])).collect();
    along.sort_by(f64::total_cmp);
    let x_min = along[(along.len() as f64 * 0.005) as usize];
    let a = nalgebra::Matrix3::from_rows(&[z.transpose(), wall_n.transpose(), x.transpose()]);
    let corner = a
        .try_inverse()
        .map(|inv| inv * Vector3::new(floor_offset, wall_offset, x_min))
        .ok_or_else(|| Error::NoBlockFrame("floor and wall are parallel".into()))?;
    let rotation = nalgebra::Rotation3::from_basis_unchecked(&[x, y, z]);
    let input_from_block = Iso3::from_parts(corner.into(), nalgebra::UnitQuaternion::from_rotation_matrix(&rotation));
    let block_from_input = input_from_block.inverse();
    let ceiling = horizontal.iter().copied().filter(|&k| k != floor).max_by(|&a, &b| height(a).1.total_cmp(&height(b).1));
    let ceiling_z_mm = ceiling.map(|k| {
        let c = centroid(&planes[k], points);
        (block_from_input * nalgebra::Point3::from(c)).z
    });
    let mut enclosing = vec![floor];
    enclosing.extend(ceiling);
    enclosing.push(wall);
    // The far wall: the parallel large plane farthest into the room.
    let big_w = planes[wall].inliers.len();
    let far = walls
        .iter()
        .copied()
        .filter(|&k| k != wall && 4 * planes[k].inliers.len() >= big_w)
        .filter(|&k| plane(&planes[k]).is_some_and(|(n, _)| n.dot(&wall_n).abs() > cos30))
        .max_by(|&a, &b| wall_n.dot(&centroid(&planes[a], points)).total_cmp(&wall_n.dot(&centroid(&planes[b], points))));
    enclosing.extend(far);
    let far_wall_y_mm = far.map(|k| (block_from_input * nalgebra::Point3::from(centroid(&planes[k], points))).y);
    Ok(Block { block_from_input, ceiling_z_mm, far_wall_y_mm, enclosing })
}

fn centroid(shape: &Shape, points: &[Vector3]) -> Vector3 {
    shape.inliers.iter().fold(Vector3::zeros(), |a, &i| a + points[i]) / shape.inliers.len().max(1) as f64
}
