//! swath-twin (being written).
