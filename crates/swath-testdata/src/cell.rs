//! A networked cell under test: `swath serve` and `swath robot-sim` started in the background on
//! one broker (a [`Mosquitto`] of the test, or serve's embedded broker), driven by the independent
//! paho client, both killed when the [`Cell`] is dropped.
//!
//! ```no_run
//! # use swath_testdata::{cell::{Cell, CellSpec}, Mosquitto, MosquittoConfig};
//! let m = Mosquitto::start(MosquittoConfig::default()).expect("mosquitto");
//! // in crates/swath-cli/tests: env!("CARGO_BIN_EXE_swath")
//! let cell = Cell::on_mosquitto(CellSpec::new("swath", "scanner-1", "robot-1"), &m).expect("cell up");
//! let status = cell.scanner_ok("Status", &serde_json::json!({})).expect("Status");
//! ```
//!
//! The cell counts as up when the scanner's retained `<scanner>/state` and a `<robot>/state`
//! message have been seen; a process that exits before fails the start at once, with both logs.

use std::ffi::OsString;
use std::net::{SocketAddr, TcpStream};
use std::time::{Duration, Instant};

use serde_json::Value;

use crate::background::Background;
use crate::mosquitto::free_port;
use crate::{Mosquitto, Paho, SupportError};

/// How to start the two processes.
#[derive(Debug, Clone)]
pub struct CellSpec {
    /// The command that runs Swath's CLI (usually one element, `env!("CARGO_BIN_EXE_swath")`).
    pub swath: Vec<OsString>,
    /// `--scanner-id` of swath serve.
    pub scanner_id: String,
    /// `--robot-id` of both.
    pub robot_id: String,
    /// More arguments of `swath serve` (default `--scene steel-node`; add `--username`, `--ca`,
    /// `--record`, … here).
    pub serve_args: Vec<String>,
    /// More arguments of `swath robot-sim`.
    pub robot_args: Vec<String>,
    /// The URL robot-sim joins instead of the cell's broker (a [`CutProxy`](crate::proxy::CutProxy)
    /// in front of it, to drop the robot's connection); `None`: the cell's broker.
    pub robot_broker: Option<String>,
    /// How long both may take to come up.
    pub ready_timeout: Duration,
}

impl CellSpec {
    /// `swath serve --scanner-id SCANNER --robot-id ROBOT --scene steel-node` and
    /// `swath robot-sim --robot-id ROBOT`, up within 60 s.
    pub fn new(swath: impl Into<OsString>, scanner_id: &str, robot_id: &str) -> CellSpec {
        CellSpec {
            swath: vec![swath.into()],
            scanner_id: scanner_id.into(),
            robot_id: robot_id.into(),
            serve_args: vec!["--scene".into(), "steel-node".into()],
            robot_args: Vec::new(),
            robot_broker: None,
            ready_timeout: Duration::from_secs(60),
        }
    }
}

/// Where the cell's broker is.
#[derive(Debug, Clone)]
pub enum CellBroker {
    /// An external broker both processes join with `--broker URL`.
    External {
        /// `mqtt://…` or `mqtts://…`.
        url: String,
    },
    /// swath serve's embedded broker, `--listen 127.0.0.1:PORT`; robot-sim joins it.
    Embedded {
        /// The port on 127.0.0.1.
        port: u16,
    },
}

/// A running cell: swath serve, swath robot-sim and the paho client that drives them.
#[derive(Debug)]
pub struct Cell {
    spec: CellSpec,
    client: Paho,
    /// The `swath serve` process (started first).
    pub serve: Background,
    /// The `swath robot-sim` process.
    pub robot: Background,
}

impl Cell {
    /// Both processes on an anonymous [`Mosquitto`] of the test, an anonymous paho to drive them.
    ///
    /// # Errors
    /// As [`Cell::start`].
    pub fn on_mosquitto(spec: CellSpec, broker: &Mosquitto) -> Result<Cell, SupportError> {
        Cell::start(spec, CellBroker::External { url: broker.url() }, Paho::new(broker.port()))
    }

    /// Both processes on swath serve's embedded broker, on a free port of 127.0.0.1.
    ///
    /// # Errors
    /// As [`Cell::start`].
    pub fn embedded(spec: CellSpec) -> Result<Cell, SupportError> {
        let port = free_port()?;
        Cell::start(spec, CellBroker::Embedded { port }, Paho::new(port))
    }

    /// Starts swath serve, then swath robot-sim, and waits until both publish their state (seen
    /// through `client`, which must be able to read `<scanner>/state` and `<robot>/state`).
    ///
    /// # Errors
    /// A process that cannot start or exits early, or no state within `ready_timeout` — with both
    /// processes' logs.
    pub fn start(spec: CellSpec, broker: CellBroker, client: Paho) -> Result<Cell, SupportError> {
        crate::paho::python()?; // no paho, no cell: say so now, not as "no state within 60 s"
        let deadline = Instant::now() + spec.ready_timeout;
        let (serve_broker, robot_url) = match &broker {
            CellBroker::External { url } => (vec!["--broker".to_string(), url.clone()], url.clone()),
            CellBroker::Embedded { port } => {
                (vec!["--listen".to_string(), format!("127.0.0.1:{port}")], format!("mqtt://127.0.0.1:{port}"))
            }
        };
        let serve_argv = argv(
            &spec.swath,
            &[
                &["serve".to_string()][..],
                &serve_broker,
                &["--scanner-id".into(), spec.scanner_id.clone(), "--robot-id".into(), spec.robot_id.clone()],
                &spec.serve_args,
            ]
            .concat(),
        );
        let serve = Background::spawn(&format!("swath serve {}", spec.scanner_id), &serve_argv)?;
        let robot_url = spec.robot_broker.clone().unwrap_or(robot_url);
        let robot_argv = argv(
            &spec.swath,
            &[&["robot-sim".to_string(), "--broker".into(), robot_url, "--robot-id".into(), spec.robot_id.clone()][..], &spec.robot_args]
                .concat(),
        );
        let mut serve = serve;
        if let CellBroker::Embedded { port } = broker {
            wait_port(&mut serve, port, deadline)?;
        }
        let robot = Background::spawn(&format!("swath robot-sim {}", spec.robot_id), &robot_argv)?;
        let mut cell = Cell { spec, client, serve, robot };
        cell.wait_ready(deadline)?;
        Ok(cell)
    }

    /// The scanner's id.
    pub fn scanner_id(&self) -> &str {
        &self.spec.scanner_id
    }

    /// The robot's id.
    pub fn robot_id(&self) -> &str {
        &self.spec.robot_id
    }

    /// The paho client driving the cell (clone it to change its timeout or login).
    pub fn client(&self) -> &Paho {
        &self.client
    }

    /// A scanner command; the whole reply (`ok` true or false).
    ///
    /// # Errors
    /// No reply (with both logs).
    pub fn scanner(&self, name: &str, args: &Value) -> Result<Value, SupportError> {
        let reply = self.client.command(&self.spec.scanner_id, name, args);
        self.with_logs(reply)
    }

    /// A scanner command that must succeed; its `result`.
    ///
    /// # Errors
    /// No reply, or `"ok": false` (with the reply and both logs).
    pub fn scanner_ok(&self, name: &str, args: &Value) -> Result<Value, SupportError> {
        let reply = self.scanner(name, args)?;
        self.result_of(name, reply)
    }

    /// A robot command; the whole reply.
    ///
    /// # Errors
    /// No reply (with both logs).
    pub fn robot(&self, name: &str, args: &Value) -> Result<Value, SupportError> {
        let reply = self.client.command(&self.spec.robot_id, name, args);
        self.with_logs(reply)
    }

    /// A robot command that must succeed; its `result`.
    ///
    /// # Errors
    /// No reply, or `"ok": false`.
    pub fn robot_ok(&self, name: &str, args: &Value) -> Result<Value, SupportError> {
        let reply = self.robot(name, args)?;
        self.result_of(name, reply)
    }

    /// The scanner's retained device state.
    ///
    /// # Errors
    /// None retained in time.
    pub fn scanner_state(&self) -> Result<Value, SupportError> {
        let state = self.client.state(&self.spec.scanner_id);
        self.with_logs(state)
    }

    /// Both processes' logs, for failure messages.
    pub fn report(&mut self) -> String {
        format!("{}\n{}", self.serve.report(), self.robot.report())
    }

    fn result_of(&self, name: &str, reply: Value) -> Result<Value, SupportError> {
        if reply["ok"] == Value::Bool(true) {
            Ok(reply["result"].clone())
        } else {
            Err(SupportError::new(format!(
                "{name} failed: {reply}\n--- serve ---\n{}\n--- robot-sim ---\n{}",
                self.serve.log(),
                self.robot.log()
            )))
        }
    }

    fn with_logs(&self, r: Result<Value, SupportError>) -> Result<Value, SupportError> {
        r.map_err(|e| SupportError::new(format!("{e}\n--- serve ---\n{}\n--- robot-sim ---\n{}", self.serve.log(), self.robot.log())))
    }

    fn fail(&mut self, what: String) -> SupportError {
        SupportError::new(format!("{what}\n{}", self.report()))
    }

    fn check_alive(&mut self) -> Result<(), SupportError> {
        let exited = [&mut self.serve, &mut self.robot]
            .into_iter()
            .find_map(|bg| bg.exited().map(|status| format!("{} exited while the cell was starting ({status})", bg.name())));
        match exited {
            Some(what) => Err(self.fail(what)),
            None => Ok(()),
        }
    }

    fn wait_ready(&mut self, deadline: Instant) -> Result<(), SupportError> {
        let probe = self.client.clone().timeout(Duration::from_secs(2));
        let scanner_state = format!("{}/state", self.spec.scanner_id);
        let robot_state = format!("{}/state", self.spec.robot_id);
        let mut seen_scanner = false;
        let mut seen_robot = false;
        loop {
            self.check_alive()?;
            if !seen_scanner {
                seen_scanner = probe.state(&self.spec.scanner_id).is_ok();
            }
            if !seen_robot {
                let got = probe.subscribe(&[robot_state.as_str()], 1, Duration::from_secs(2));
                seen_robot = got.is_ok_and(|g| g["messages"].as_array().is_some_and(|m| !m.is_empty()));
            }
            if seen_scanner && seen_robot {
                return Ok(());
            }
            if Instant::now() > deadline {
                let missing = [(!seen_scanner).then_some(scanner_state.as_str()), (!seen_robot).then_some(robot_state.as_str())];
                let missing: Vec<&str> = missing.into_iter().flatten().collect();
                return Err(self.fail(format!(
                    "the cell was not up within {:?}: nothing on {}",
                    self.spec.ready_timeout,
                    missing.join(", ")
                )));
            }
        }
    }
}

/// Waits until serve's embedded broker accepts on 127.0.0.1:`port`.
fn wait_port(serve: &mut Background, port: u16, deadline: Instant) -> Result<(), SupportError> {
    let addr = SocketAddr::from(([127, 0, 0, 1], port));
    while TcpStream::connect_timeout(&addr, Duration::from_millis(200)).is_err() {
        if let Some(status) = serve.exited() {
            return Err(SupportError::new(format!("swath serve exited before its broker listened ({status})\n{}", serve.report())));
        }
        if Instant::now() > deadline {
            return Err(SupportError::new(format!("the embedded broker never listened on {addr}\n{}", serve.report())));
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    Ok(())
}

fn argv(prefix: &[OsString], args: &[String]) -> Vec<OsString> {
    prefix.iter().cloned().chain(args.iter().map(OsString::from)).collect()
}
