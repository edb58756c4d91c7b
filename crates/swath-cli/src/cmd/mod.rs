//! One module per subcommand.

pub mod build;
pub mod calibrate;
pub mod cell;
pub mod convert;
pub mod demo;
pub mod inputs;
pub mod simulate;
pub mod info;
pub mod pose;
pub mod render;
