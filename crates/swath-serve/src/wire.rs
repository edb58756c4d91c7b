//! The command / reply envelope of the devices (docs/mqtt.md): swath-mqtt's `protocol` types,
//! and two accessors the devices' tests and clients use.

use serde_json::Value;

pub use swath_mqtt::protocol::{args, parse_command, Command, ErrorCode, Reply, ReplyError};

/// The result of a successful reply (`null` for an error reply).
pub fn result(reply: &Reply) -> Value {
    reply.outcome.as_ref().ok().cloned().unwrap_or(Value::Null)
}

/// The message of an error reply (empty for a success).
pub fn message(reply: &Reply) -> String {
    reply.outcome.as_ref().err().map(|e| e.message.clone()).unwrap_or_default()
}
