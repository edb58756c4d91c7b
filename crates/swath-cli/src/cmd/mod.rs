//! One module per subcommand.

pub mod build;
pub mod calibrate;
pub mod cell;
pub mod convert;
pub mod demo;
pub mod deviation;
pub mod filter;
pub mod info;
pub mod inputs;
pub mod measure;
pub mod mesh;
pub mod mesh_delaunay;
pub mod mesh_tsdf;
pub mod normals;
pub mod obstacles;
pub mod pose;
pub mod register;
pub mod register_cad;
pub mod register_multiway;
pub mod render;
pub mod shapes;
pub mod seams;
pub mod simulate;
pub mod smooth;
pub mod thickness;
pub mod thickness_map;
