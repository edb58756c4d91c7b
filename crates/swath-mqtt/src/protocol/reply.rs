//! `<device>/reply`: `{"id": …, "ok": true, "result": {…}}` or
//! `{"id": …, "ok": false, "error": {"code": …, "message": …}}`.

use super::json_object;
use crate::error::{json_type, PayloadError};
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

/// Why a command failed (`error.code` on the wire, snake_case).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorCode {
    /// The command payload is not a JSON object with a string `"id"` and `"command"`; the reply's
    /// `id` is `null` when no id could be read.
    BadJson,
    /// The device has no command of that name.
    UnknownCommand,
    /// The arguments are missing, of the wrong type or out of range; the message names the field.
    BadArgs,
    /// The command is not allowed in the device's present state (stop before start, a motion
    /// while moving).
    WrongState,
    /// The command exists but this device cannot do it (yet).
    NotAvailable,
    /// The device failed while doing it (I/O, disk cap, …); the message says what happened.
    Internal,
}

impl ErrorCode {
    /// Every code.
    pub const ALL: [ErrorCode; 6] = [
        ErrorCode::BadJson,
        ErrorCode::UnknownCommand,
        ErrorCode::BadArgs,
        ErrorCode::WrongState,
        ErrorCode::NotAvailable,
        ErrorCode::Internal,
    ];

    /// The wire name (`"bad_json"`, …).
    pub fn as_str(self) -> &'static str {
        match self {
            ErrorCode::BadJson => "bad_json",
            ErrorCode::UnknownCommand => "unknown_command",
            ErrorCode::BadArgs => "bad_args",
            ErrorCode::WrongState => "wrong_state",
            ErrorCode::NotAvailable => "not_available",
            ErrorCode::Internal => "internal",
        }
    }
}

impl std::fmt::Display for ErrorCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The `"error"` object of a failed reply.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ReplyError {
    /// Why it failed.
    pub code: ErrorCode,
    /// A sentence for a person (names the field for `bad_args`).
    pub message: String,
}

/// The reply to one command; sent when the command has finished (a motion: when it ends or fails).
#[derive(Debug, Clone, PartialEq)]
pub struct Reply {
    /// The command's `id`; `None` (`null` on the wire) when the command's id could not be read.
    pub id: Option<String>,
    /// `Ok(result)` (`"ok": true`) or the error (`"ok": false`).
    pub outcome: Result<Value, ReplyError>,
}

impl Reply {
    /// A success with its result (usually an object; `{}` when there is nothing to say).
    pub fn ok(id: impl Into<String>, result: Value) -> Reply {
        Reply { id: Some(id.into()), outcome: Ok(result) }
    }

    /// A failure.
    pub fn error(id: Option<String>, code: ErrorCode, message: impl Into<String>) -> Reply {
        Reply { id, outcome: Err(ReplyError { code, message: message.into() }) }
    }

    /// True for `"ok": true`.
    pub fn is_ok(&self) -> bool {
        self.outcome.is_ok()
    }

    /// The error code of a failure, `None` for a success.
    pub fn code(&self) -> Option<ErrorCode> {
        self.outcome.as_ref().err().map(|e| e.code)
    }

    /// The JSON payload.
    pub fn to_json(&self) -> Vec<u8> {
        let mut map = Map::new();
        map.insert("id".into(), self.id.clone().map_or(Value::Null, Value::String));
        match &self.outcome {
            Ok(result) => {
                map.insert("ok".into(), Value::Bool(true));
                map.insert("result".into(), result.clone());
            }
            Err(e) => {
                map.insert("ok".into(), Value::Bool(false));
                let error = serde_json::json!({ "code": e.code.as_str(), "message": e.message });
                map.insert("error".into(), error);
            }
        }
        Value::Object(map).to_string().into_bytes()
    }

    /// Reads a reply (for clients: tests, a robot driver).
    ///
    /// # Errors
    /// [`PayloadError`] when the payload is not a reply: no boolean `ok`, an `id` neither string
    /// nor null, a failure without a well-formed `error` (an unknown code is an error too).
    pub fn parse(payload: &[u8]) -> Result<Reply, PayloadError> {
        let map = json_object(payload)?;
        let id = match map.get("id") {
            None => return Err(PayloadError::MissingKey("id".into())),
            Some(Value::Null) => None,
            Some(Value::String(s)) => Some(s.clone()),
            Some(other) => return Err(wrong("id", "a string or null", other)),
        };
        let ok = match map.get("ok") {
            None => return Err(PayloadError::MissingKey("ok".into())),
            Some(Value::Bool(b)) => *b,
            Some(other) => return Err(wrong("ok", "a boolean", other)),
        };
        let outcome = if ok {
            Ok(map.get("result").cloned().unwrap_or(Value::Null))
        } else {
            let error = map.get("error").ok_or_else(|| PayloadError::MissingKey("error".into()))?;
            Err(serde_json::from_value::<ReplyError>(error.clone()).map_err(|e| PayloadError::Json(format!("\"error\": {e}")))?)
        };
        Ok(Reply { id, outcome })
    }
}

fn wrong(key: &str, expected: &'static str, found: &Value) -> PayloadError {
    PayloadError::WrongType { key: key.into(), expected, found: json_type(found).into() }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn success_and_failure_have_the_documented_shape() {
        let ok: Value = serde_json::from_slice(&Reply::ok("7", json!({"points": 3})).to_json()).unwrap();
        assert_eq!(ok, json!({"id": "7", "ok": true, "result": {"points": 3}}));
        let bad: Value = serde_json::from_slice(&Reply::error(None, ErrorCode::BadJson, "nope").to_json()).unwrap();
        assert_eq!(bad, json!({"id": null, "ok": false, "error": {"code": "bad_json", "message": "nope"}}));
    }

    #[test]
    fn codes_have_their_wire_names() {
        let names: Vec<_> = ErrorCode::ALL.iter().map(|c| c.as_str()).collect();
        assert_eq!(names, ["bad_json", "unknown_command", "bad_args", "wrong_state", "not_available", "internal"]);
        for code in ErrorCode::ALL {
            assert_eq!(serde_json::to_value(code).unwrap(), json!(code.as_str()));
        }
    }

    #[test]
    fn parse_round_trips_and_refuses_non_replies() {
        for reply in [Reply::ok("a", json!({})), Reply::error(Some("b".into()), ErrorCode::WrongState, "stop before start")] {
            assert_eq!(Reply::parse(&reply.to_json()).unwrap(), reply);
        }
        assert!(matches!(Reply::parse(br#"{"ok":true}"#), Err(PayloadError::MissingKey(k)) if k == "id"));
        assert!(matches!(Reply::parse(br#"{"id":1,"ok":true}"#), Err(PayloadError::WrongType { .. })));
        assert!(matches!(Reply::parse(br#"{"id":"1","ok":"yes"}"#), Err(PayloadError::WrongType { .. })));
        assert!(matches!(Reply::parse(br#"{"id":"1","ok":false}"#), Err(PayloadError::MissingKey(k)) if k == "error"));
        let unknown = br#"{"id":"1","ok":false,"error":{"code":"oops","message":"m"}}"#;
        assert!(matches!(Reply::parse(unknown), Err(PayloadError::Json(_))));
        assert_eq!(Reply::parse(b""), Err(PayloadError::Empty));
    }
}
