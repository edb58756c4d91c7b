//! Time-indexed pose buffer (placeholder; being written).
/// Configuration of a [`PoseBuffer`].
#[derive(Debug, Clone)]
pub struct PoseBufferConfig;
/// Time-indexed poses.
#[derive(Debug, Clone)]
pub struct PoseBuffer;
