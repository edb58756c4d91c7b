//! The trajectory script (docs/trajectory.md): one command per line, `#` comments, words
//! separated by white space, values of one pose or position joined by commas. Read by
//! [`crate::expand::plan_from_script`].

pub mod clauses;
pub mod lex;
pub mod range;
pub mod values;
