//! ascan (being written).
