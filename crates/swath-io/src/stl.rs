//! stl (being written).
