//! swath-simcell: see Cargo.toml description. (Skeleton: filled in by issue 9.)
