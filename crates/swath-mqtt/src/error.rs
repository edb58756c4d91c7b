//! Errors of the MQTT layer: payloads that cannot be read, broker URLs, the link and the broker.

use std::path::PathBuf;

/// A payload that cannot be read: the message names the key and what was wrong with it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PayloadError {
    /// The payload has no bytes at all.
    #[error("empty payload")]
    Empty,
    /// The payload is larger than [`crate::protocol::MAX_PAYLOAD_BYTES`].
    #[error("payload of {bytes} bytes is larger than the limit of {max} bytes")]
    TooLarge {
        /// Size of the payload, bytes.
        bytes: usize,
        /// The limit, bytes.
        max: usize,
    },
    /// Not JSON (or not UTF-8, or a number out of range such as `1e999`).
    #[error("malformed JSON: {0}")]
    Json(String),
    /// Valid JSON, but not an object (`{…}`).
    #[error("the payload must be a JSON object, found {0}")]
    NotObject(&'static str),
    /// A required key is missing.
    #[error("missing key \"{0}\"")]
    MissingKey(String),
    /// A key holds the wrong JSON type.
    #[error("key \"{key}\" must be {expected}, found {found}")]
    WrongType {
        /// The key.
        key: String,
        /// What it must be (e.g. "a number").
        expected: &'static str,
        /// What it is (e.g. "a string").
        found: String,
    },
    /// A number is not finite (sent as `null` by serialisers that meet NaN or ±∞).
    #[error("key \"{0}\" is not a finite number")]
    NotFinite(String),
}

/// The name of a JSON value's type, for error messages.
pub(crate) fn json_type(value: &serde_json::Value) -> &'static str {
    match value {
        serde_json::Value::Null => "null",
        serde_json::Value::Bool(_) => "a boolean",
        serde_json::Value::Number(_) => "a number",
        serde_json::Value::String(_) => "a string",
        serde_json::Value::Array(_) => "an array",
        serde_json::Value::Object(_) => "an object",
    }
}

/// An error of a broker URL, of the link, or of the embedded broker.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A broker URL that cannot be used; the message says why.
    #[error("bad broker URL \"{url}\": {reason}")]
    BadUrl {
        /// The URL as given.
        url: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A link configuration that cannot be used (empty client id, zero capacity, …).
    #[error("bad link configuration: {0}")]
    BadConfig(String),
    /// The CA file (PEM) could not be read or holds no certificate.
    #[error("CA file {path}: {reason}")]
    CaFile {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        reason: String,
    },
    /// TLS could not be set up.
    #[error("TLS: {0}")]
    Tls(String),
    /// A publish was refused because the outgoing queue is full (the message is dropped and counted).
    #[error("outgoing queue full ({capacity} messages): publish to \"{topic}\" dropped")]
    QueueFull {
        /// The topic of the dropped message.
        topic: String,
        /// The queue capacity, messages.
        capacity: usize,
    },
    /// The link's driving thread has stopped (the link was closed).
    #[error("the link is closed")]
    Closed,
    /// The embedded broker could not start.
    #[error("embedded broker on {addr}: {reason}")]
    Broker {
        /// The address it was asked to listen on.
        addr: std::net::SocketAddr,
        /// What went wrong.
        reason: String,
    },
    /// An I/O error (starting a thread, binding a port).
    #[error("I/O: {0}")]
    Io(#[from] std::io::Error),
}

/// Result with [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
