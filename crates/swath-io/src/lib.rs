//! # swath-io — file formats
//!
//! Readers and writers for every format Swath speaks, each in its own module. Parsers work on
//! bytes in memory (sans-IO: the caller owns the file); the `*_file` helpers read or write a
//! path. Every malformed input gives an [`Error::Malformed`] naming the source, the line or
//! byte offset, and what was expected — never a panic.

pub mod error;

pub use error::{Error, Location, Result};
