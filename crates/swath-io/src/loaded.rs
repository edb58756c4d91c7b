//! What a file holds once read ([`Loaded`]), and what writing it in some format would lose
//! ([`Loss`]): the one place that decides whether a conversion is lossless.

use std::fmt;

use swath_cloud::{Grid, PointCloud};
use swath_geom::Iso3;
use swath_mesh::TriMesh;

use crate::format::Format;

/// Everything read from a file, for `swath info` and `swath convert`.
#[derive(Debug, Clone, PartialEq)]
pub struct Loaded {
    /// The points (a mesh file gives its vertices) with every attribute, mm.
    pub cloud: PointCloud,
    /// The triangles over the cloud's points (same vertices), when the file has any.
    pub mesh: Option<TriMesh>,
    /// The format read.
    pub format: Format,
    /// Format details, e.g. `binary_little_endian 1.0`.
    pub detail: String,
    /// The model file's metadata entries (empty for other formats).
    pub metadata: Vec<(String, String)>,
    /// The model file's sensor trajectory: `world_from_sensor` by time stamp (ns), translation
    /// mm (empty for other formats).
    pub trajectory: Vec<(i64, Iso3)>,
    /// A PCD file's `VIEWPOINT` (sensor pose in the cloud's frame, mm) when not the identity.
    pub viewpoint: Option<Iso3>,
}

/// One thing a format cannot hold, named for the user.
#[derive(Debug, Clone, PartialEq)]
pub enum Loss {
    /// A per-point attribute, named as [`PointCloud::attribute_names`] names it.
    Attribute(String),
    /// The triangles (their count).
    Triangles(usize),
    /// The organised grid.
    Grid(Grid),
    /// Points no triangle uses (their count).
    LoosePoints(usize),
    /// The sensor trajectory (its pose count).
    Trajectory(usize),
    /// The metadata entries (their count).
    Metadata(usize),
    /// The acquisition viewpoint.
    Viewpoint,
}

impl fmt::Display for Loss {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Loss::Attribute(name) => write!(f, "attribute '{name}'"),
            Loss::Triangles(n) => write!(f, "{n} triangles"),
            Loss::Grid(g) => write!(f, "the organised grid ({} rows × {} cols)", g.rows, g.cols),
            Loss::LoosePoints(n) => write!(f, "{n} points used by no triangle"),
            Loss::Trajectory(n) => write!(f, "the trajectory ({n} poses)"),
            Loss::Metadata(n) => write!(f, "the metadata ({n} entries)"),
            Loss::Viewpoint => write!(f, "the viewpoint"),
        }
    }
}

/// `losses` as one phrase: `attribute 'row', attribute 'col' and 12 triangles`.
pub fn describe_losses(losses: &[Loss]) -> String {
    let text: Vec<String> = losses.iter().map(Loss::to_string).collect();
    match text.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} and {last}", rest.join(", ")),
        _ => text.concat(),
    }
}

/// Borrowed parts of what is about to be written: the writers' view of a [`Loaded`], or of a
/// bare cloud or mesh.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Parts<'a> {
    /// The points with every attribute.
    pub(crate) cloud: &'a PointCloud,
    /// Triangles over `cloud`'s points (may be empty).
    pub(crate) triangles: &'a [[u32; 3]],
    /// Model-file metadata.
    pub(crate) metadata: &'a [(String, String)],
    /// Model-file trajectory.
    pub(crate) trajectory: &'a [(i64, Iso3)],
    /// PCD viewpoint.
    pub(crate) viewpoint: Option<&'a Iso3>,
}

impl<'a> Parts<'a> {
    /// A cloud (and its triangles) with nothing else.
    pub(crate) fn of(cloud: &'a PointCloud, triangles: &'a [[u32; 3]]) -> Self {
        Parts { cloud, triangles, metadata: &[], trajectory: &[], viewpoint: None }
    }

    /// Everything in `loaded`.
    pub(crate) fn of_loaded(loaded: &'a Loaded) -> Self {
        Parts {
            cloud: &loaded.cloud,
            triangles: loaded.mesh.as_ref().map_or(&[], |m| &m.triangles),
            metadata: &loaded.metadata,
            trajectory: &loaded.trajectory,
            viewpoint: loaded.viewpoint.as_ref(),
        }
    }

    /// What writing these parts as `format` would lose, in file order.
    pub(crate) fn losses(&self, format: Format) -> Vec<Loss> {
        let mut lost: Vec<Loss> =
            self.cloud.attribute_names().into_iter().filter(|n| !format.holds_attribute(n)).map(Loss::Attribute).collect();
        if let Some(g) = self.cloud.grid.filter(|_| !format.holds_grid()) {
            lost.push(Loss::Grid(g));
        }
        if !self.triangles.is_empty() && !format.holds_meshes() {
            lost.push(Loss::Triangles(self.triangles.len()));
        }
        if !self.triangles.is_empty() && !format.holds_loose_points() {
            let loose = loose_points(self.cloud.len(), self.triangles);
            if loose > 0 {
                lost.push(Loss::LoosePoints(loose));
            }
        }
        if !format.holds_trajectory_and_metadata() {
            if !self.trajectory.is_empty() {
                lost.push(Loss::Trajectory(self.trajectory.len()));
            }
            if !self.metadata.is_empty() {
                lost.push(Loss::Metadata(self.metadata.len()));
            }
        }
        if self.viewpoint.is_some() && !format.holds_viewpoint() {
            lost.push(Loss::Viewpoint);
        }
        lost
    }
}

/// Number of the `n` points that no triangle uses.
fn loose_points(n: usize, triangles: &[[u32; 3]]) -> usize {
    let mut used = vec![false; n];
    for &v in triangles.iter().flatten() {
        if let Some(u) = used.get_mut(v as usize) {
            *u = true;
        }
    }
    used.iter().filter(|&&u| !u).count()
}

impl Loaded {
    /// What writing everything read as `format` would lose (empty: a lossless conversion).
    pub fn losses(&self, format: Format) -> Vec<Loss> {
        Parts::of_loaded(self).losses(format)
    }

    /// Drops what `format` cannot hold and returns what was dropped (loose points are left:
    /// the STL writer leaves them out itself).
    pub fn drop_unheld(&mut self, format: Format) -> Vec<Loss> {
        let lost = self.losses(format);
        for loss in &lost {
            match loss {
                Loss::Attribute(name) => self.drop_attribute(name),
                Loss::Grid(_) => self.cloud.grid = None,
                Loss::Triangles(_) => self.mesh = None,
                Loss::LoosePoints(_) => {}
                Loss::Trajectory(_) => self.trajectory.clear(),
                Loss::Metadata(_) => self.metadata.clear(),
                Loss::Viewpoint => self.viewpoint = None,
            }
        }
        lost
    }

    fn drop_attribute(&mut self, name: &str) {
        let c = &mut self.cloud;
        match name {
            "normal" => {
                c.normals = None;
                if let Some(m) = self.mesh.as_mut() {
                    m.vertex_normals = None;
                }
            }
            "intensity" => c.intensity = None,
            "width" => c.width = None,
            "scan_id" => c.scan_id = None,
            "row" => c.row = None,
            "col" => c.col = None,
            "sensor_position" => c.sensor_position = None,
            scalar => c.scalars.retain(|s| s.name != scalar),
        }
    }
}
