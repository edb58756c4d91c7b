//! The two processes: `swath serve` (the scanner device) and `swath robot-sim` (the simulated
//! robot). Each is a thin loop around its device's state machine: link events, profiles and a
//! clock in; replies, states and plans out.

mod options;

pub use options::{Announcement, BrokerChoice, Credentials, RobotSimOptions, ServeOptions, SourceChoice};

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

/// Runs the scanner device until the process is stopped; `announce` gets the start-up line
/// once the device is on the broker.
pub fn serve(options: &ServeOptions, announce: &mut dyn FnMut(&Announcement)) -> Result<(), ProcessError> {
    let _ = (options, announce);
    Err(ProcessError::Failed("swath serve: not wired yet".to_string()))
}

/// Runs the simulated robot until the process is stopped.
pub fn robot_sim(options: &RobotSimOptions, announce: &mut dyn FnMut(&Announcement)) -> Result<(), ProcessError> {
    let _ = (options, announce);
    Err(ProcessError::Failed("swath robot-sim: not wired yet".to_string()))
}
