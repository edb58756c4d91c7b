//! swath-obstacles: see Cargo.toml description. (Skeleton: filled in by issue 10.)
