//! The JSON payloads of the networked cell (docs/mqtt.md has every topic, key, unit and code).
//!
//! * [`RobotState`] — `<robot>/state`: the KUKA pose of the active tool in base, mm and degrees,
//!   with the source time `t` (Unix-epoch ns) and `seq` when the source has them.
//! * [`Command`] — `<device>/cmd`: `{"command": NAME, "id": STRING, "args": {…}}`.
//! * [`Reply`] / [`ErrorCode`] — `<device>/reply`: `{"id", "ok": true, "result"}` or
//!   `{"id", "ok": false, "error": {"code", "message"}}`.
//! * [`DeviceState`] — `<scanner>/state`: what the scanner device is doing, retained.
//!
//! Every parser takes raw bytes and never panics: empty, huge, non-UTF-8, malformed JSON, a
//! non-object, missing keys, wrong types and non-finite numbers are errors that name the key.
//! Unknown keys are ignored (a bridge may add its own).

pub mod command;
pub mod reply;
pub mod robot_state;
pub mod state;

pub use command::{args, parse_command, Command};
pub use reply::{ErrorCode, Reply, ReplyError};
pub use robot_state::RobotState;
pub use state::{DeviceMode, DeviceState, SyncSource, SyncState};

use crate::error::{json_type, PayloadError};
use serde_json::{Map, Value};

/// The largest payload the parsers accept, bytes (1 MiB; a robot state is ~150 bytes, a motion
/// plan or a status reply a few kB). Larger payloads are refused before parsing.
pub const MAX_PAYLOAD_BYTES: usize = 1 << 20;

/// The payload as a JSON object, or why not.
pub(crate) fn json_object(payload: &[u8]) -> Result<Map<String, Value>, PayloadError> {
    if payload.iter().all(u8::is_ascii_whitespace) {
        return Err(PayloadError::Empty);
    }
    if payload.len() > MAX_PAYLOAD_BYTES {
        return Err(PayloadError::TooLarge { bytes: payload.len(), max: MAX_PAYLOAD_BYTES });
    }
    match serde_json::from_slice::<Value>(payload) {
        Ok(Value::Object(map)) => Ok(map),
        Ok(other) => Err(PayloadError::NotObject(json_type(&other))),
        Err(e) => Err(PayloadError::Json(e.to_string())),
    }
}
