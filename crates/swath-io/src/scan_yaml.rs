//! scan_yaml (being written).
