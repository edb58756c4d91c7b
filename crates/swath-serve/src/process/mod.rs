//! The two processes: `swath serve` (the scanner device) and `swath robot-sim` (the simulated
//! robot). Each is a thin loop around its device's state machine: link events, profiles and a
//! clock in; replies, states and plans out.

mod connect;
mod options;
mod robot_sim;
mod serve;
mod source;

pub use connect::START_WAIT;
pub use options::{Announcement, BrokerChoice, Credentials, RobotSimOptions, ServeOptions, SourceChoice};
pub use robot_sim::{robot_sim, RESEND_DELAY};
pub use serve::serve;

/// Errors of the processes (a broker that cannot be reached, a bad cell or session file).
#[derive(Debug, thiserror::Error)]
pub enum ProcessError {
    /// The broker could not be reached or joined at start.
    #[error("cannot reach the broker at {url}: {reason}")]
    Broker {
        /// The broker's URL.
        url: String,
        /// Why.
        reason: String,
    },
    /// Anything else, with its reason.
    #[error("{0}")]
    Failed(String),
}
