//! # swath-register — bringing scans into one frame
//!
//! Every result names its frames: [`Registration::target_from_source`] maps source coordinates
//! (mm) into the target's frame. Positions are f32 mm as the clouds hold them; transforms,
//! residuals and information matrices are f64.

pub mod cad;
pub mod cad_error;
pub mod error;
pub mod registration;
pub mod step;

pub use cad::{fit_to_cad, pose_error, CadFit, CadFitOptions, PARAMETER_NAMES};
pub use cad_error::{CadError, CadResult};
pub use error::{Error, Result};
pub use registration::Registration;
pub use step::{isometry_from_twist, NormalEquations};
