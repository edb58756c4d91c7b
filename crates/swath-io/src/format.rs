//! The file formats: which one a path names, and what each can hold.

use std::path::Path;

use crate::error::{Error, Result};
/// The file formats Swath reads and writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Stanford PLY (`.ply`).
    Ply,
    /// PCL point cloud data (`.pcd`).
    Pcd,
    /// Text columns (`.xyz`, `.txt`, `.csv`, `.pts`).
    Xyz,
    /// Stereolithography triangles (`.stl`).
    Stl,
    /// Wavefront OBJ (`.obj`).
    Obj,
    /// The modelling system's XML model file (`.xml`, `.swm`).
    Model,
}

/// Extensions known to [`Format::from_path`].
const KNOWN: &str = ".ply .pcd .xyz .txt .csv .pts .stl .obj .xml .swm";

impl Format {
    /// The format named by `path`'s extension (case-insensitive); [`Error::UnknownFormat`]
    /// for any other extension.
    pub fn from_path(path: &Path) -> Result<Format> {
        let extension = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
        Ok(match extension.as_str() {
            "ply" => Format::Ply,
            "pcd" => Format::Pcd,
            "xyz" | "txt" | "csv" | "pts" => Format::Xyz,
            "stl" => Format::Stl,
            "obj" => Format::Obj,
            "xml" | "swm" => Format::Model,
            _ => return Err(Error::UnknownFormat { extension, known: KNOWN, path: path.display().to_string() }),
        })
    }

    /// The format's name for messages (`PLY`, `OBJ`, `the model file` …).
    pub fn name(self) -> &'static str {
        match self {
            Format::Ply => "PLY",
            Format::Pcd => "PCD",
            Format::Xyz => "XYZ text",
            Format::Stl => "STL",
            Format::Obj => "OBJ",
            Format::Model => "the model file",
        }
    }

    /// True when the format can hold triangles.
    pub fn holds_meshes(self) -> bool {
        matches!(self, Format::Ply | Format::Stl | Format::Obj | Format::Model)
    }

    /// True when the format can hold the per-point attribute `name` (as
    /// [`PointCloud::attribute_names`](swath_cloud::PointCloud::attribute_names) names it).
    /// OBJ holds normals only (`vn`), STL no per-vertex attribute at all.
    pub fn holds_attribute(self, name: &str) -> bool {
        match self {
            Format::Ply | Format::Pcd | Format::Xyz | Format::Model => true,
            Format::Obj => name == "normal",
            Format::Stl => false,
        }
    }

    /// True when the format can keep an organised cloud's rows × columns grid.
    pub fn holds_grid(self) -> bool {
        matches!(self, Format::Ply | Format::Pcd | Format::Xyz | Format::Model)
    }

    /// True when the format can hold points that no triangle uses (STL holds triangles only).
    pub fn holds_loose_points(self) -> bool {
        self != Format::Stl
    }

    /// True when the format can hold a sensor trajectory and metadata entries (the model file).
    pub fn holds_trajectory_and_metadata(self) -> bool {
        self == Format::Model
    }

    /// True when the format can hold an acquisition viewpoint (PCD's `VIEWPOINT`).
    pub fn holds_viewpoint(self) -> bool {
        self == Format::Pcd
    }
}
