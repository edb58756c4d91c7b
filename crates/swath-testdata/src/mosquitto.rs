//! A real Mosquitto broker for one test: a child `mosquitto -c <generated conf>` on 127.0.0.1, on
//! a port the OS chose, killed when the [`Mosquitto`] is dropped.
//!
//! Never the system service: each test starts its own broker with its own configuration
//! (anonymous, or a password file and an ACL file, optionally TLS), so tests run in parallel
//! without sharing state. [`Mosquitto::restart`] kills the broker (SIGKILL, no persistence: every
//! session is lost, as after a crash) and starts it again on the same port.

use std::fmt::Write as _;
use std::fs;
use std::io::Read as _;
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::tls::TestCa;
use crate::SupportError;

/// How long [`Mosquitto::start`] waits for the port to accept connections.
const START_TIMEOUT: Duration = Duration::from_secs(10);

/// The apt command that installs what this module runs.
pub const APT_HINT: &str = "apt-get install -y mosquitto mosquitto-clients";

/// TLS on the broker's listener: a CA and a server certificate for `localhost` / 127.0.0.1.
#[derive(Debug, Clone)]
pub struct MosquittoTls {
    /// The test CA (its `ca.crt` is what clients verify the broker against).
    pub ca: TestCa,
}

/// What the broker is started with. `Default` is an anonymous plain-TCP broker on a free port.
#[derive(Debug, Clone, Default)]
pub struct MosquittoConfig {
    /// The TCP port on 127.0.0.1; `None` asks the OS for a free one.
    pub port: Option<u16>,
    /// A Mosquitto ACL file (`acl_file`), used as it is.
    pub acl: Option<PathBuf>,
    /// Users and passwords: written to a `password_file` with `mosquitto_passwd -b`; anonymous
    /// clients are then refused.
    pub passwords: Option<Vec<(String, String)>>,
    /// TLS on the listener (the only listener: plain TCP is then off).
    pub tls: Option<MosquittoTls>,
    /// Extra lines appended to the generated configuration (e.g. `max_queued_messages 5000`).
    pub extra: Vec<String>,
    /// Keep sessions (subscriptions and queued QoS 1 messages of clients that connected with a
    /// clean session off) in `mosquitto.db`, written by [`Mosquitto::save`] and read at every
    /// start. Off by default: a restart then loses everything, as a broker that keeps no session.
    pub persistence: bool,
    /// A complete configuration file to run as it is instead of the generated one (`port` must be
    /// set to the port it listens on; `acl`, `passwords`, `tls`, `extra` are then ignored).
    pub conf_file: Option<PathBuf>,
    /// The `mosquitto` binary; `None` looks it up ([`mosquitto_binary`]).
    pub binary: Option<PathBuf>,
}

/// A running Mosquitto broker owned by one test.
#[derive(Debug)]
pub struct Mosquitto {
    config: MosquittoConfig,
    port: u16,
    dir: tempfile::TempDir,
    child: Option<Child>,
    starts: u32,
}

/// Asks the OS for a free TCP port on 127.0.0.1 (bind port 0, read it, release it).
///
/// # Errors
/// When 127.0.0.1 cannot be bound.
pub fn free_port() -> Result<u16, SupportError> {
    let listener =
        TcpListener::bind("127.0.0.1:0").map_err(|e| SupportError::new(format!("cannot bind 127.0.0.1:0 for a free port: {e}")))?;
    let port = listener.local_addr().map_err(|e| SupportError::new(format!("no local address: {e}")))?.port();
    Ok(port)
}

/// The `mosquitto` binary: `$SWATH_MOSQUITTO` when set, else the first of `mosquitto` on `PATH`,
/// `/usr/sbin/mosquitto` (Debian puts it in sbin, which a non-root `PATH` may miss).
///
/// # Errors
/// When none is found: the message carries the apt command.
pub fn mosquitto_binary() -> Result<PathBuf, SupportError> {
    if let Some(p) = std::env::var_os("SWATH_MOSQUITTO").filter(|p| !p.is_empty()) {
        return Ok(PathBuf::from(p));
    }
    find_program("mosquitto", &["/usr/sbin/mosquitto", "/usr/local/sbin/mosquitto"]).ok_or_else(|| {
        SupportError::new(format!(
            "the mosquitto broker is not installed: these tests run against a real Mosquitto ({APT_HINT}; ./scripts/test checks it)"
        ))
    })
}

/// `mosquitto_passwd`, on `PATH` or in `/usr/bin`.
fn mosquitto_passwd() -> Result<PathBuf, SupportError> {
    find_program("mosquitto_passwd", &["/usr/bin/mosquitto_passwd"]).ok_or_else(|| {
        SupportError::new(format!(
            "mosquitto_passwd is not installed: password files are made with it (it comes with the mosquitto package: {APT_HINT})"
        ))
    })
}

/// A program by name on `PATH`, else the first existing fallback.
pub(crate) fn find_program(name: &str, fallbacks: &[&str]) -> Option<PathBuf> {
    let on_path = std::env::var_os("PATH").map(|p| std::env::split_paths(&p).map(|d| d.join(name)).collect::<Vec<_>>()).unwrap_or_default();
    on_path.into_iter().chain(fallbacks.iter().map(PathBuf::from)).find(|p| p.is_file())
}

impl Mosquitto {
    /// Writes the configuration (and the password file), starts the broker and waits until its
    /// port accepts TCP connections.
    ///
    /// # Errors
    /// The binary missing (with the apt command), a configuration Mosquitto rejects, or a port that
    /// never accepts within 10 s — each with the broker's log.
    pub fn start(config: MosquittoConfig) -> Result<Mosquitto, SupportError> {
        let dir = tempfile::Builder::new()
            .prefix("swath-mosquitto-")
            .tempdir()
            .map_err(|e| SupportError::new(format!("no temp dir for mosquitto: {e}")))?;
        let port = match (config.port, &config.conf_file) {
            (Some(p), _) => p,
            (None, None) => free_port()?,
            (None, Some(f)) => {
                return Err(SupportError::new(format!(
                    "MosquittoConfig.conf_file {} needs the port it listens on in MosquittoConfig.port",
                    f.display()
                )))
            }
        };
        let chosen_by_os = broker_port_is_free_to_change(&config);
        let mut broker = Mosquitto { config, port, dir, child: None, starts: 0 };
        broker.write_files()?;
        // A port the OS handed out can be taken again before the broker binds it (by a parallel
        // test's client); then try another.
        for _ in 0..3 {
            match broker.spawn() {
                Err(e) if chosen_by_os && e.message().contains("Address already in use") => {
                    broker.port = free_port()?;
                    broker.write_files()?;
                }
                other => return other.map(|()| broker),
            }
        }
        broker.spawn().map(|()| broker)
    }

    /// The TCP port on 127.0.0.1.
    pub fn port(&self) -> u16 {
        self.port
    }

    /// The broker's address, 127.0.0.1:port.
    pub fn addr(&self) -> SocketAddr {
        SocketAddr::from(([127, 0, 0, 1], self.port))
    }

    /// The URL a Swath client takes: `mqtt://127.0.0.1:PORT`, or `mqtts://localhost:PORT` with
    /// TLS (the server certificate names both localhost and 127.0.0.1).
    pub fn url(&self) -> String {
        if self.config.tls.is_some() {
            format!("mqtts://localhost:{}", self.port)
        } else {
            format!("mqtt://127.0.0.1:{}", self.port)
        }
    }

    /// The CA file clients verify the broker against (TLS brokers only).
    pub fn ca_file(&self) -> Option<PathBuf> {
        self.config.tls.as_ref().map(|t| t.ca.ca_cert.clone())
    }

    /// The configuration file the broker runs.
    pub fn conf_path(&self) -> PathBuf {
        match &self.config.conf_file {
            Some(f) => f.clone(),
            None => self.dir.path().join("mosquitto.conf"),
        }
    }

    /// Everything the broker logged so far (all starts), for failure messages.
    pub fn log(&self) -> String {
        let mut text = String::new();
        if let Ok(mut f) = fs::File::open(self.log_path()) {
            let _ = f.read_to_string(&mut text);
        }
        text
    }

    /// How many times the broker came up (1 after [`Mosquitto::start`], 2 after a restart).
    pub fn starts(&self) -> u32 {
        self.starts
    }

    /// Kills the broker (SIGKILL: no clean disconnect, no saved session) and reaps it, so its port
    /// is closed; the broker stays down until [`Mosquitto::resume`].
    ///
    /// # Errors
    /// When the process cannot be killed or reaped.
    pub fn stop(&mut self) -> Result<(), SupportError> {
        if let Some(mut child) = self.child.take() {
            let _ = child.kill();
            child.wait().map_err(|e| SupportError::new(format!("mosquitto would not die: {e}")))?;
        }
        Ok(())
    }

    /// Starts the stopped broker again on the same port, with the same configuration.
    ///
    /// # Errors
    /// As [`Mosquitto::start`].
    pub fn resume(&mut self) -> Result<(), SupportError> {
        if self.child.is_some() {
            return Ok(());
        }
        self.spawn()
    }

    /// [`Mosquitto::stop`] then [`Mosquitto::resume`]: the broker-restart test. Every client is
    /// disconnected and every session and retained message is lost.
    ///
    /// # Errors
    /// As [`Mosquitto::start`].
    pub fn restart(&mut self) -> Result<(), SupportError> {
        self.stop()?;
        self.resume()
    }

    /// Writes the broker's in-memory database to `mosquitto.db` now (SIGUSR1 to this broker's
    /// process) and waits until the file is there, so a following [`Mosquitto::restart`] (SIGKILL)
    /// keeps the sessions saved. Needs `persistence`.
    ///
    /// # Errors
    /// Persistence off, the broker down, or no database written within 5 s.
    pub fn save(&mut self) -> Result<(), SupportError> {
        if !self.config.persistence || self.config.conf_file.is_some() {
            return Err(SupportError::new("Mosquitto::save needs MosquittoConfig.persistence"));
        }
        let pid = self.child.as_ref().map(Child::id).ok_or_else(|| SupportError::new("the broker is down"))?;
        let db = self.dir.path().join("mosquitto.db");
        let _ = fs::remove_file(&db);
        let status = Command::new("kill")
            .args(["-USR1", &pid.to_string()])
            .status()
            .map_err(|e| SupportError::new(format!("cannot run kill -USR1 {pid}: {e}")))?;
        if !status.success() {
            return Err(SupportError::new(format!("kill -USR1 {pid} failed: {status}")));
        }
        let start = Instant::now();
        // Mosquitto writes mosquitto.db.new and renames it: the name appears complete.
        while !db.is_file() {
            if start.elapsed() > Duration::from_secs(5) {
                return Err(SupportError::new(format!("no {} within 5 s; log:\n{}", db.display(), self.log())));
            }
            std::thread::sleep(Duration::from_millis(10));
        }
        Ok(())
    }

    fn log_path(&self) -> PathBuf {
        self.dir.path().join("mosquitto.log")
    }

    fn write_files(&self) -> Result<(), SupportError> {
        if self.config.conf_file.is_some() {
            return Ok(());
        }
        let d = self.dir.path();
        let mut conf = String::new();
        // Root (a CI container) would drop to the `mosquitto` user, who cannot read a private
        // temp dir; for any other user this line has no effect.
        conf.push_str("user root\n");
        let _ = writeln!(conf, "listener {} 127.0.0.1", self.port);
        conf.push_str("per_listener_settings false\nlog_dest stderr\n");
        if self.config.persistence {
            let _ =
                writeln!(conf, "persistence true\npersistence_location {}/\nautosave_interval 0\nmax_queued_messages 100000", d.display());
        } else {
            conf.push_str("persistence false\n");
        }
        conf.push_str("log_type error\nlog_type warning\nlog_type notice\nlog_type information\n");
        conf.push_str("connection_messages true\nlog_timestamp_format %H:%M:%S\n");
        if let Some(users) = &self.config.passwords {
            let file = d.join("passwords");
            write_password_file(&file, users)?;
            let _ = writeln!(conf, "allow_anonymous false\npassword_file {}", file.display());
        } else {
            conf.push_str("allow_anonymous true\n");
        }
        if let Some(acl) = &self.config.acl {
            if !acl.is_file() {
                return Err(SupportError::new(format!("ACL file {} is missing", acl.display())));
            }
            let _ = writeln!(conf, "acl_file {}", acl.display());
        }
        if let Some(tls) = &self.config.tls {
            let _ = writeln!(
                conf,
                "cafile {}\ncertfile {}\nkeyfile {}\ntls_version tlsv1.2",
                tls.ca.ca_cert.display(),
                tls.ca.server_cert.display(),
                tls.ca.server_key.display()
            );
        }
        for line in &self.config.extra {
            let _ = writeln!(conf, "{line}");
        }
        fs::write(self.conf_path(), conf).map_err(|e| SupportError::new(format!("cannot write the mosquitto conf: {e}")))
    }

    fn spawn(&mut self) -> Result<(), SupportError> {
        let binary = match &self.config.binary {
            Some(b) if b.is_file() => b.clone(),
            Some(b) => {
                return Err(SupportError::new(format!(
                    "the mosquitto broker {} is not there: these tests run against a real Mosquitto ({APT_HINT})",
                    b.display()
                )))
            }
            None => mosquitto_binary()?,
        };
        let log = fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(self.log_path())
            .map_err(|e| SupportError::new(format!("cannot open the mosquitto log: {e}")))?;
        let log_err = log.try_clone().map_err(|e| SupportError::new(format!("cannot share the mosquitto log: {e}")))?;
        let child = Command::new(&binary)
            .arg("-c")
            .arg(self.conf_path())
            .stdin(Stdio::null())
            .stdout(log)
            .stderr(log_err)
            .spawn()
            .map_err(|e| SupportError::new(format!("cannot run {} ({e}): {APT_HINT}", binary.display())))?;
        self.child = Some(child);
        self.wait_accepting()?;
        self.starts += 1;
        Ok(())
    }

    /// How many times the log says a broker came up (`mosquitto version … running`).
    fn running_lines(&self) -> u32 {
        let n = self.log().lines().filter(|l| l.contains("mosquitto version") && l.ends_with(" running")).count();
        u32::try_from(n).unwrap_or(u32::MAX)
    }

    /// Polls until the broker logs that it runs and its port accepts a TCP connect; fails early
    /// when the broker exits.
    fn wait_accepting(&mut self) -> Result<(), SupportError> {
        let start = Instant::now();
        loop {
            if let Some(child) = self.child.as_mut() {
                if let Ok(Some(status)) = child.try_wait() {
                    self.child = None;
                    return Err(SupportError::new(format!(
                        "mosquitto exited at start ({status}) on port {}; its log:\n{}",
                        self.port,
                        self.log()
                    )));
                }
            }
            // "running" is logged once the listeners are open; a bare TCP connect could reach
            // whatever else holds the port while this broker is failing to bind it.
            if self.running_lines() > self.starts && TcpStream::connect_timeout(&self.addr(), Duration::from_millis(200)).is_ok() {
                return Ok(());
            }
            if start.elapsed() > START_TIMEOUT {
                let _ = self.stop();
                return Err(SupportError::new(format!(
                    "mosquitto did not accept on port {} within {START_TIMEOUT:?}; its log:\n{}",
                    self.port,
                    self.log()
                )));
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

impl Drop for Mosquitto {
    fn drop(&mut self) {
        let _ = self.stop();
    }
}

/// Whether [`Mosquitto::start`] picked the port itself (and so may pick another).
fn broker_port_is_free_to_change(config: &MosquittoConfig) -> bool {
    config.port.is_none() && config.conf_file.is_none()
}

/// Writes a Mosquitto password file (hashed entries) with `mosquitto_passwd -b`.
///
/// # Errors
/// `mosquitto_passwd` missing or failing.
pub fn write_password_file(file: &Path, users: &[(String, String)]) -> Result<(), SupportError> {
    let tool = mosquitto_passwd()?;
    fs::write(file, "").map_err(|e| SupportError::new(format!("cannot create {}: {e}", file.display())))?;
    for (user, password) in users {
        let out = Command::new(&tool)
            .arg("-b")
            .arg(file)
            .arg(user)
            .arg(password)
            .output()
            .map_err(|e| SupportError::new(format!("cannot run {}: {e}", tool.display())))?;
        if !out.status.success() {
            return Err(SupportError::new(format!(
                "mosquitto_passwd -b {} {user} failed: {}",
                file.display(),
                String::from_utf8_lossy(&out.stderr)
            )));
        }
    }
    Ok(())
}
