//! Topic names and their QoS / retain choices (docs/mqtt.md, "Topics"), so every device and
//! client spells them the same way. A device id is one topic level: not empty, no `/`, `+`, `#`
//! or NUL.

use crate::error::{Error, Result};
use rumqttc::QoS;

/// How a topic is published.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Delivery {
    /// QoS of the publisher.
    pub qos: QoS,
    /// Retained by the broker.
    pub retain: bool,
}

/// `<robot>/state`: QoS 1 (queued across an outage), not retained (a stale pose misleads).
pub const ROBOT_STATE: Delivery = Delivery { qos: QoS::AtLeastOnce, retain: false };
/// `<device>/cmd` and `<device>/reply`: QoS 1, never retained (a command must not run again).
pub const COMMAND: Delivery = Delivery { qos: QoS::AtLeastOnce, retain: false };
/// `<scanner>/state`: QoS 1, retained (a late client sees the state at once).
pub const DEVICE_STATE: Delivery = Delivery { qos: QoS::AtLeastOnce, retain: true };
/// `<robot>/sim/motion`: QoS 1, retained (a simulated profiler learns the motion when it starts).
pub const SIM_MOTION: Delivery = Delivery { qos: QoS::AtLeastOnce, retain: true };

/// Checks that `id` can be a device id (one topic level).
///
/// # Errors
/// [`Error::BadConfig`] naming the problem.
pub fn check_device_id(id: &str) -> Result<()> {
    if id.is_empty() {
        return Err(Error::BadConfig("a device id must not be empty".into()));
    }
    if let Some(c) = id.chars().find(|c| matches!(c, '/' | '+' | '#' | '\0')) {
        return Err(Error::BadConfig(format!("device id \"{id}\" must not contain '{}'", c.escape_default())));
    }
    Ok(())
}

/// `<device>/state`.
pub fn state(device: &str) -> String {
    format!("{device}/state")
}

/// `<device>/cmd`.
pub fn cmd(device: &str) -> String {
    format!("{device}/cmd")
}

/// `<device>/reply`.
pub fn reply(device: &str) -> String {
    format!("{device}/reply")
}

/// `<robot>/sim/motion` (simulation only).
pub fn sim_motion(robot: &str) -> String {
    format!("{robot}/sim/motion")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_ids() {
        assert_eq!(
            (state("r1"), cmd("s1"), reply("s1"), sim_motion("r1")),
            ("r1/state".into(), "s1/cmd".into(), "s1/reply".into(), "r1/sim/motion".into())
        );
        assert!(check_device_id("scanner-1").is_ok());
        for bad in ["", "a/b", "a+", "#", "a\0"] {
            assert!(check_device_id(bad).is_err(), "{bad:?}");
        }
        const { assert!(DEVICE_STATE.retain && !ROBOT_STATE.retain && !COMMAND.retain && SIM_MOTION.retain) };
    }
}
