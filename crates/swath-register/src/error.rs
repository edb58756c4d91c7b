//! Errors of registration: clouds without what a method needs, bad parameters, and starts too
//! far off or overlaps too small to give a trustworthy pose.

/// Why a registration could not be computed, or was refused as untrustworthy.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A cloud has no finite point.
    #[error("the {which} cloud has no finite point")]
    EmptyCloud {
        /// Which cloud ("source", "target", "scan 3", …).
        which: String,
    },
    /// A parameter is outside its range.
    #[error("{what} = {value}: {why}")]
    BadParameter {
        /// Which parameter.
        what: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range.
        why: String,
    },
    /// A pose-graph edge is unusable (an index out of range, a self-loop, a non-finite pose or
    /// an information matrix that is not symmetric positive semi-definite).
    #[error("pose-graph edge {edge}: {why}")]
    BadEdge {
        /// Index of the edge in the graph.
        edge: usize,
        /// What is wrong with it.
        why: String,
    },
    /// Some scans are linked to the reference (scan 0) by no edge, so their poses are undefined.
    #[error("the pose graph is not connected: scan(s) {unreached:?} are linked to scan 0 by no edge{note}")]
    Disconnected {
        /// The scans no path of edges reaches from scan 0.
        unreached: Vec<usize>,
        /// What was tried (e.g. the overlap figures), empty when nothing more is known.
        note: String,
    },
    /// Normals or features of a cloud could not be computed.
    #[error(transparent)]
    Filter(#[from] swath_filter::Error),
}

/// Result with the registration [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
