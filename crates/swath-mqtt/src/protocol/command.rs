//! `<device>/cmd`: `{"command": NAME, "id": STRING, "args": {…}}`.

use super::json_object;
use super::reply::{ErrorCode, Reply};
use crate::error::{json_type, PayloadError};
use serde::de::DeserializeOwned;
use serde_json::{Map, Value};

/// One command to a device.
#[derive(Debug, Clone, PartialEq)]
pub struct Command {
    /// The command's name (`"CapturePointCloud"`, `"MoveLinear"`, …); matched exactly.
    pub name: String,
    /// The client's id, echoed in the reply.
    pub id: String,
    /// The arguments: a JSON object (`{}` when the command had none or `null`).
    pub args: Value,
}

impl Command {
    /// A command (for clients).
    pub fn new(name: impl Into<String>, id: impl Into<String>, args: Value) -> Command {
        Command { name: name.into(), id: id.into(), args }
    }

    /// The JSON payload.
    pub fn to_json(&self) -> Vec<u8> {
        serde_json::json!({ "command": self.name, "id": self.id, "args": self.args }).to_string().into_bytes()
    }

    /// The `unknown_command` reply to this command.
    pub fn unknown(&self) -> Reply {
        Reply::error(Some(self.id.clone()), ErrorCode::UnknownCommand, format!("unknown command \"{}\"", self.name))
    }

    /// A success reply to this command.
    pub fn reply_ok(&self, result: Value) -> Reply {
        Reply::ok(self.id.clone(), result)
    }

    /// A failure reply to this command.
    pub fn reply_error(&self, code: ErrorCode, message: impl Into<String>) -> Reply {
        Reply::error(Some(self.id.clone()), code, message)
    }
}

/// Reads a command payload. The `Err` is the reply to send back, ready:
/// * `bad_json` with `"id": null` — empty, oversized or malformed payload, not an object, or a
///   missing / non-string `"id"`;
/// * `bad_json` with the id — a missing or non-string `"command"`;
/// * `bad_args` with the id — `"args"` present but neither an object nor `null`.
///
/// Unknown command names are the device's to refuse ([`Command::unknown`]).
pub fn parse_command(payload: &[u8]) -> Result<Command, Reply> {
    let map = json_object(payload).map_err(|e| Reply::error(None, ErrorCode::BadJson, e.to_string()))?;
    let id = string(&map, "id").map_err(|e| Reply::error(None, ErrorCode::BadJson, e.to_string()))?;
    let name = string(&map, "command").map_err(|e| Reply::error(Some(id.clone()), ErrorCode::BadJson, e.to_string()))?;
    let args = match map.get("args") {
        None | Some(Value::Null) => Value::Object(Map::new()),
        Some(Value::Object(args)) => Value::Object(args.clone()),
        Some(other) => {
            let message = format!("\"args\" must be an object, found {}", json_type(other));
            return Err(Reply::error(Some(id), ErrorCode::BadArgs, message));
        }
    };
    Ok(Command { name, id, args })
}

fn string(map: &Map<String, Value>, key: &str) -> Result<String, PayloadError> {
    match map.get(key) {
        None => Err(PayloadError::MissingKey(key.into())),
        Some(Value::String(s)) => Ok(s.clone()),
        Some(other) => Err(PayloadError::WrongType { key: key.into(), expected: "a string", found: json_type(other).into() }),
    }
}

/// The command's arguments as `T`; the `Err` is the `bad_args` reply naming the field
/// (`"args.target.X: invalid type: string \"a\", expected f64"`, `"args: missing field \`speed_mm_s\`"`).
pub fn args<T: DeserializeOwned>(command: &Command) -> Result<T, Reply> {
    serde_path_to_error::deserialize::<_, T>(&command.args).map_err(|e| {
        let path = e.path().to_string();
        let at = if path == "." { "args".to_string() } else { format!("args.{path}") };
        command.reply_error(ErrorCode::BadArgs, format!("{at}: {}", e.inner()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;
    use serde_json::json;

    #[test]
    fn reads_a_command_with_and_without_args() {
        let c = parse_command(br#"{"command":"CapturePointCloud","id":"c1","args":{"action":"start"}}"#).unwrap();
        assert_eq!(c, Command::new("CapturePointCloud", "c1", json!({"action": "start"})));
        for payload in [&br#"{"command":"Status","id":"2"}"#[..], br#"{"command":"Status","id":"2","args":null}"#] {
            assert_eq!(parse_command(payload).unwrap().args, json!({}));
        }
        assert_eq!(parse_command(&c.to_json()).unwrap(), c);
    }

    fn refused(payload: &[u8]) -> Reply {
        parse_command(payload).unwrap_err()
    }

    #[test]
    fn bad_envelopes_get_ready_replies() {
        for payload in [&b""[..], b"{", b"\"Status\"", b"[]", b"\xc3\x28", br#"{"command":"Status"}"#, br#"{"command":"Status","id":5}"#] {
            let r = refused(payload);
            assert_eq!((r.id.as_deref(), r.code()), (None, Some(ErrorCode::BadJson)), "{:?}", String::from_utf8_lossy(payload));
        }
        let r = refused(br#"{"id":"x"}"#);
        assert_eq!((r.id.as_deref(), r.code()), (Some("x"), Some(ErrorCode::BadJson)));
        assert!(r.outcome.unwrap_err().message.contains("\"command\""));
        let r = refused(br#"{"id":"x","command":["Status"]}"#);
        assert_eq!(r.code(), Some(ErrorCode::BadJson));
        let r = refused(br#"{"id":"x","command":"Status","args":[1]}"#);
        assert_eq!((r.id.as_deref(), r.code()), (Some("x"), Some(ErrorCode::BadArgs)));
        let huge = format!(r#"{{"id":"x","command":"Status","args":{{"pad":"{}"}}}}"#, "a".repeat(crate::protocol::MAX_PAYLOAD_BYTES));
        assert_eq!(refused(huge.as_bytes()).code(), Some(ErrorCode::BadJson));
    }

    #[test]
    fn unknown_command_reply_names_it() {
        let c = parse_command(br#"{"command":"Fly","id":"9"}"#).unwrap();
        let r = c.unknown();
        assert_eq!((r.id.as_deref(), r.code()), (Some("9"), Some(ErrorCode::UnknownCommand)));
        assert!(r.outcome.unwrap_err().message.contains("Fly"));
    }

    #[derive(Debug, Deserialize, PartialEq)]
    struct Pose {
        #[serde(rename = "X")]
        x: f64,
    }
    #[derive(Debug, Deserialize, PartialEq)]
    struct Move {
        target: Pose,
        speed_mm_s: f64,
    }

    #[test]
    fn typed_args_name_the_field() {
        let ok = Command::new("MoveLinear", "1", json!({"target": {"X": 2.0}, "speed_mm_s": 50}));
        assert_eq!(args::<Move>(&ok).unwrap(), Move { target: Pose { x: 2.0 }, speed_mm_s: 50.0 });
        let wrong = Command::new("MoveLinear", "1", json!({"target": {"X": "far"}, "speed_mm_s": 50}));
        let message = args::<Move>(&wrong).unwrap_err().outcome.unwrap_err().message;
        assert!(message.starts_with("args.target.X: invalid type: string"), "{message}");
        let missing = Command::new("MoveLinear", "1", json!({"target": {"X": 1}}));
        let reply = args::<Move>(&missing).unwrap_err();
        assert_eq!(reply.code(), Some(ErrorCode::BadArgs));
        let message = reply.outcome.unwrap_err().message;
        assert!(message.contains("speed_mm_s"), "{message}");
    }
}
