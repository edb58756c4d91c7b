//! xyz (being written).
