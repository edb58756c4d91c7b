//! swath-calib (being written).
