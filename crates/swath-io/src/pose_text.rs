//! pose_text (being written).
