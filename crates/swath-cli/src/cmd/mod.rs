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
pub mod mesh;
pub mod mesh_tsdf;
pub mod normals;
pub mod pose;
pub mod register;
pub mod register_cad;
pub mod register_multiway;
pub mod render;
pub mod robot_sim;
pub mod serve;
pub mod simulate;
pub mod smooth;
