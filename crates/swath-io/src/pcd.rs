//! pcd (being written).
