//! The command / reply envelope of the devices (docs/mqtt.md): `{"command", "id", "args"}` in,
//! `{"id", "ok", "result" | "error": {"code", "message"}}` out.
//!
//! Compatibility shim: the shape is the one swath-mqtt's `protocol` module defines; the device
//! logic uses only `Command`, `Reply::ok`, `Reply::error`, `ErrorCode`, `parse_command` and
//! `args`, so it can switch to swath-mqtt's types without change.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// The error codes of a reply.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorCode {
    /// The payload is not a JSON object (the reply's `id` is null).
    BadJson,
    /// The command name is not one the device knows.
    UnknownCommand,
    /// An argument is missing, of the wrong type or out of range.
    BadArgs,
    /// The command is not allowed in the device's current mode (e.g. stop before start).
    WrongState,
    /// The command exists but this device cannot do it (yet).
    NotAvailable,
    /// The device failed doing a valid command.
    Internal,
}

/// One command: `{"command": NAME, "id": STRING, "args": {…}}`.
#[derive(Debug, Clone, PartialEq)]
pub struct Command {
    /// The command name, e.g. `CapturePointCloud`.
    pub name: String,
    /// The client's id, echoed in the reply.
    pub id: String,
    /// The arguments (an object; `{}` when absent).
    pub args: Value,
}

/// The error part of a failed reply.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReplyError {
    /// Machine-readable code.
    pub code: ErrorCode,
    /// Human message naming the value at fault.
    pub message: String,
}

/// A reply to one command.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reply {
    /// The command's id; `None` (JSON null) when the command could not be read.
    pub id: Option<String>,
    /// True when the command succeeded.
    pub ok: bool,
    /// The result of a successful command.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub result: Option<Value>,
    /// Why the command failed.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub error: Option<ReplyError>,
}

impl Reply {
    /// A successful reply.
    pub fn ok(id: impl Into<String>, result: Value) -> Self {
        Reply { id: Some(id.into()), ok: true, result: Some(result), error: None }
    }

    /// A failed reply.
    pub fn error(id: Option<String>, code: ErrorCode, message: impl Into<String>) -> Self {
        Reply { id, ok: false, result: None, error: Some(ReplyError { code, message: message.into() }) }
    }

    /// The reply as JSON bytes.
    pub fn to_json(&self) -> Vec<u8> {
        serde_json::to_vec(self).unwrap_or_else(|_| b"{\"id\":null,\"ok\":false}".to_vec())
    }

    /// True for a successful reply.
    pub fn is_ok(&self) -> bool {
        self.ok
    }

    /// The error code, when the reply is an error.
    pub fn code(&self) -> Option<ErrorCode> {
        self.error.as_ref().map(|e| e.code)
    }
}

/// The result of a successful reply (`null` for an error reply).
pub fn result(reply: &Reply) -> Value {
    reply.result.clone().unwrap_or(Value::Null)
}

/// The message of an error reply (empty for a success).
pub fn message(reply: &Reply) -> String {
    reply.error.as_ref().map(|e| e.message.clone()).unwrap_or_default()
}

/// Reads a command. The `Err` is the ready error reply: `bad_json` with a null id for anything
/// that is not a JSON object, `bad_args` for a missing or non-string `command` or `id` or an
/// `args` that is not an object.
pub fn parse_command(payload: &[u8]) -> Result<Command, Reply> {
    let value: Value =
        serde_json::from_slice(payload).map_err(|e| Reply::error(None, ErrorCode::BadJson, format!("the command is not JSON: {e}")))?;
    let Value::Object(mut map) = value else {
        return Err(Reply::error(None, ErrorCode::BadJson, "the command is not a JSON object"));
    };
    let id = match map.remove("id") {
        Some(Value::String(id)) => id,
        Some(other) => return Err(Reply::error(None, ErrorCode::BadArgs, format!("\"id\" must be a string, got {other}"))),
        None => return Err(Reply::error(None, ErrorCode::BadArgs, "the command has no \"id\"")),
    };
    let name = match map.remove("command") {
        Some(Value::String(name)) => name,
        Some(other) => return Err(Reply::error(Some(id), ErrorCode::BadArgs, format!("\"command\" must be a string, got {other}"))),
        None => return Err(Reply::error(Some(id), ErrorCode::BadArgs, "the command has no \"command\" name")),
    };
    let args = match map.remove("args") {
        None | Some(Value::Null) => Value::Object(Default::default()),
        Some(args @ Value::Object(_)) => args,
        Some(other) => return Err(Reply::error(Some(id), ErrorCode::BadArgs, format!("\"args\" must be an object, got {other}"))),
    };
    Ok(Command { name, id, args })
}

/// The command's arguments as `T`; a wrong or missing field is a `bad_args` reply naming it.
pub fn args<T: DeserializeOwned>(command: &Command) -> Result<T, Reply> {
    serde_json::from_value(command.args.clone())
        .map_err(|e| Reply::error(Some(command.id.clone()), ErrorCode::BadArgs, format!("{}: {e}", command.name)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_are_read_and_bad_ones_get_their_reply() {
        let c = parse_command(br#"{"command":"Status","id":"7"}"#).unwrap();
        assert_eq!((c.name.as_str(), c.id.as_str()), ("Status", "7"));
        assert!(c.args.as_object().unwrap().is_empty());
        let r = parse_command(b"{nope").unwrap_err();
        assert_eq!((r.id.clone(), r.code()), (None, Some(ErrorCode::BadJson)));
        assert_eq!(parse_command(b"[1]").unwrap_err().code(), Some(ErrorCode::BadJson));
        let r = parse_command(br#"{"id":"a","command":3}"#).unwrap_err();
        assert_eq!((r.id.as_deref(), r.code()), (Some("a"), Some(ErrorCode::BadArgs)));
        assert_eq!(parse_command(br#"{"id":"a","command":"X","args":1}"#).unwrap_err().code(), Some(ErrorCode::BadArgs));
        let json: Value = serde_json::from_slice(&Reply::error(None, ErrorCode::WrongState, "m").to_json()).unwrap();
        assert_eq!(json, serde_json::json!({"id": null, "ok": false, "error": {"code": "wrong_state", "message": "m"}}));
    }
}
