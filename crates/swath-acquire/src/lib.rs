//! swath-acquire (being written).
