//! The independent MQTT client: `tests/mqtt/paho_client.py` (paho-mqtt 2.x, no Swath code), run
//! by the Python named by `SWATH_PYTHON`, its one line of JSON parsed.
//!
//! ```no_run
//! # use swath_testdata::paho::Paho;
//! let paho = Paho::new(1883);
//! let reply = paho.command("scanner-1", "Status", &serde_json::json!({})).expect("a reply");
//! assert_eq!(reply["ok"], true);
//! ```

use std::path::PathBuf;
use std::process::Command;
use std::time::Duration;

use serde_json::Value;

use crate::SupportError;

/// The pip command that installs the client's one dependency.
pub const PIP_HINT: &str = "$SWATH_PYTHON -m pip install paho-mqtt==2.1.0 (./scripts/test installs it)";

/// `tests/mqtt/paho_client.py` in the workspace.
pub fn script() -> PathBuf {
    crate::workspace_root().join("tests/mqtt/paho_client.py")
}

/// The Python named by `SWATH_PYTHON`.
///
/// # Errors
/// When it is unset: the message says how to get it.
pub fn python() -> Result<String, SupportError> {
    match std::env::var("SWATH_PYTHON") {
        Ok(p) if !p.is_empty() => Ok(p),
        _ => Err(SupportError::new(format!(
            "SWATH_PYTHON is not set: the MQTT tests drive Swath with paho-mqtt, an independent client; run ./scripts/test \
             or set SWATH_PYTHON to a python with paho-mqtt 2.x ({PIP_HINT})"
        ))),
    }
}

/// A paho client's connection settings; each call is one run of the script.
#[derive(Debug, Clone)]
pub struct Paho {
    /// Broker host (default 127.0.0.1; `localhost` for TLS brokers).
    pub host: String,
    /// Broker port.
    pub port: u16,
    /// Username and password, if the broker wants them.
    pub login: Option<(String, String)>,
    /// CA file: connect with TLS, verifying the broker against it.
    pub ca: Option<PathBuf>,
    /// MQTT 5 instead of 3.1.1 (reason codes on PUBACK).
    pub mqtt5: bool,
    /// The time one exchange may take.
    pub timeout: Duration,
    /// A persistent session's client id (clean session off): the broker keeps its subscriptions
    /// and queues QoS 1 messages for it between runs.
    pub session: Option<String>,
}

/// What `raw`, `sub` and `pub` report (the JSON the script printed).
pub type Output = Value;

impl Paho {
    /// An anonymous plain-TCP client of 127.0.0.1:`port`, 10 s per exchange.
    pub fn new(port: u16) -> Paho {
        Paho { host: "127.0.0.1".into(), port, login: None, ca: None, mqtt5: false, timeout: Duration::from_secs(10), session: None }
    }

    /// The same client logging in as `user` with `password`.
    pub fn login(mut self, user: &str, password: &str) -> Paho {
        self.login = Some((user.into(), password.into()));
        self
    }

    /// The same client over TLS to `localhost`, trusting `ca`.
    pub fn tls(mut self, ca: PathBuf) -> Paho {
        self.host = "localhost".into();
        self.ca = Some(ca);
        self
    }

    /// The same client with the persistent session `name` (MQTT 3.1.1, clean session off).
    pub fn session(mut self, name: &str) -> Paho {
        self.session = Some(name.into());
        self
    }

    /// The same client speaking MQTT 5.
    pub fn mqtt5(mut self) -> Paho {
        self.mqtt5 = true;
        self
    }

    /// The same client with another time limit per exchange.
    pub fn timeout(mut self, timeout: Duration) -> Paho {
        self.timeout = timeout;
        self
    }

    /// Publishes `{"command": name, "id": …, "args": args}` on `<prefix>/cmd` and returns the
    /// reply with that id from `<prefix>/reply`.
    ///
    /// # Errors
    /// No reply in time, a refused connection, or the script failing.
    pub fn command(&self, prefix: &str, name: &str, args: &Value) -> Result<Value, SupportError> {
        self.ok(&["command", "--topic-prefix", prefix, "--command", name, "--args", &args.to_string()])
    }

    /// `n` commands one after the other on one connection, each timed by the client from just
    /// before its publish to its reply: `{"replies": [...], "latency_ms": {"min", "median", "p95",
    /// "max", "mean"}}`. The time limit is for all `n`.
    ///
    /// # Errors
    /// As [`Paho::command`].
    pub fn command_repeat(&self, prefix: &str, name: &str, args: &Value, n: usize) -> Result<Value, SupportError> {
        let n = n.to_string();
        self.ok(&["command", "--topic-prefix", prefix, "--command", name, "--args", &args.to_string(), "--repeat", &n])
    }

    /// Listens to `topics` for `listen` and counts: `{"seconds", "count", "rate_hz", "topics":
    /// {topic: {"count", "bytes", "rate_hz"}}, "granted"}` (retained messages included).
    ///
    /// # Errors
    /// As [`Paho::command`].
    pub fn summary(&self, topics: &[&str], listen: Duration) -> Result<Value, SupportError> {
        let listen = format!("{:.3}", listen.as_secs_f64());
        let mut args = vec!["sub", "--summary", "--count", "1000000000", "--listen", &listen];
        for t in topics {
            args.extend(["--topic", t]);
        }
        self.ok(&args)
    }

    /// The retained `<prefix>/state` (the first message there).
    ///
    /// # Errors
    /// As [`Paho::command`].
    pub fn state(&self, prefix: &str) -> Result<Value, SupportError> {
        self.ok(&["state", "--topic-prefix", prefix])
    }

    /// Publishes `payload` as it is on `topic`; with `wait_topic`, returns the first message there
    /// (subscribed before publishing) — parsed JSON, or `{"topic", "payload"}` when not JSON.
    ///
    /// # Errors
    /// As [`Paho::command`].
    pub fn raw(&self, topic: &str, payload: &str, wait_topic: Option<&str>) -> Result<Value, SupportError> {
        let mut args = vec!["raw", "--topic", topic, "--payload", payload];
        if let Some(w) = wait_topic {
            args.extend(["--wait-topic", w]);
        }
        self.ok(&args)
    }

    /// Subscribes to `topics` (QoS 1), listens until `count` messages or `listen` passed:
    /// `{"granted": [reason codes, 128 = refused], "messages": [{"topic","payload","retain"}]}`.
    ///
    /// # Errors
    /// As [`Paho::command`].
    pub fn subscribe(&self, topics: &[&str], count: usize, listen: Duration) -> Result<Value, SupportError> {
        let count = count.to_string();
        let listen = format!("{:.3}", listen.as_secs_f64());
        let mut args = vec!["sub", "--count", &count, "--listen", &listen];
        for t in topics {
            args.extend(["--topic", t]);
        }
        self.ok(&args)
    }

    /// Publishes at QoS 1: `{"published": true, "reason_code": n}` (n from the PUBACK, MQTT 5
    /// only: 0 accepted, 16 accepted with no subscriber, 135 not authorised; 0 in 3.1.1).
    ///
    /// # Errors
    /// As [`Paho::command`].
    pub fn publish(&self, topic: &str, payload: &str, retain: bool) -> Result<Value, SupportError> {
        self.publish_all(&[topic], payload, retain)
    }

    /// Publishes the same payload on each topic in turn (one connection); the reason code is the
    /// last PUBACK's.
    ///
    /// # Errors
    /// As [`Paho::command`].
    pub fn publish_all(&self, topics: &[&str], payload: &str, retain: bool) -> Result<Value, SupportError> {
        let mut args = vec!["pub", "--payload", payload];
        for t in topics {
            args.extend(["--topic", t]);
        }
        if retain {
            args.push("--retain");
        }
        self.ok(&args)
    }

    /// Runs the script; Ok(its JSON) when it exited 0, else Err with what it printed.
    fn ok(&self, action: &[&str]) -> Result<Value, SupportError> {
        let (code, out) = self.run(action)?;
        if code == 0 {
            Ok(out)
        } else {
            Err(SupportError::new(format!("paho_client.py {} failed: {out}", action.join(" "))))
        }
    }

    /// Runs the script with the connection options and `action`; returns its exit code and JSON
    /// (exit 2 = refused or timed out, with `{"error", "detail"}`).
    ///
    /// # Errors
    /// No Python, no paho-mqtt, or output that is not one line of JSON.
    pub fn run(&self, action: &[&str]) -> Result<(i32, Value), SupportError> {
        let python = python()?;
        let mut cmd = Command::new(&python);
        cmd.arg(script())
            .args(["--host", &self.host, "--port", &self.port.to_string()])
            .args(["--timeout", &format!("{:.3}", self.timeout.as_secs_f64())]);
        if let Some((user, password)) = &self.login {
            cmd.args(["--username", user, "--password", password]);
        }
        if let Some(ca) = &self.ca {
            cmd.arg("--ca").arg(ca);
        }
        if let Some(name) = &self.session {
            cmd.args(["--session", name]);
        }
        if self.mqtt5 {
            cmd.args(["--protocol", "5"]);
        }
        let out = cmd.args(action).output().map_err(|e| SupportError::new(format!("cannot run {python}: {e}")))?;
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        if stderr.contains("No module named 'paho'") {
            return Err(SupportError::new(format!("paho-mqtt is not installed in {python}: {PIP_HINT}")));
        }
        let code = out.status.code().unwrap_or(-1);
        let value: Value = serde_json::from_str(stdout.trim()).map_err(|e| {
            SupportError::new(format!(
                "paho_client.py {} printed no JSON ({e}; exit {code}); stdout: {stdout}; stderr: {stderr}",
                action.join(" ")
            ))
        })?;
        Ok((code, value))
    }
}
