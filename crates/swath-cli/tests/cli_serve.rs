//! The networked cell end to end: `swath serve` (embedded broker) and `swath robot-sim` as
//! child processes of the built binary, driven by an independent MQTT client (rumqttc, not
//! Swath's link). Ground truth: the twin's steel-node mesh, placed by cells/steel-node.toml.
//! Every wait has a timeout; the children are killed when a test ends, pass or fail.
#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

mod common;

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{channel, Receiver};
use std::time::{Duration, Instant};

static CLIENTS: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);

use rumqttc::{Client, Event, MqttOptions, Packet, QoS};
use serde_json::{json, Value};

use common::{s, swath};

/// A child process killed on drop.
struct Proc(Child);

impl Drop for Proc {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Starts `swath --json ARGS…` and waits (≤ 60 s) for its start-up line; (process, that line).
fn start(args: &[&str]) -> (Proc, Value) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_swath"))
        .arg("--json")
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("start swath");
    let stdout = child.stdout.take().expect("stdout");
    let (tx, rx) = channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            let _ = tx.send(line);
        }
    });
    let proc = Proc(child);
    let line = rx.recv_timeout(Duration::from_secs(60)).unwrap_or_else(|_| panic!("{args:?}: no start-up line in 60 s"));
    (proc, serde_json::from_str(&line).unwrap_or_else(|e| panic!("{args:?}: start-up line not JSON ({e}): {line}")))
}

/// The cell on one machine: serve with its embedded broker on a free port, robot-sim on it.
struct Cell {
    _serve: Proc,
    _robot: Proc,
    url: String,
}

fn cell(scanner: &str, robot: &str, serve_extra: &[&str]) -> Cell {
    let mut args = vec!["serve", "--listen", "127.0.0.1:0", "--scanner-id", scanner, "--robot-id", robot, "--scene", "steel-node"];
    args.extend_from_slice(serve_extra);
    let (serve, line) = start(&args);
    assert_eq!(line["embedded"], true, "{line}");
    let url = line["broker"].as_str().expect("broker URL").to_string();
    let (robot_proc, _) = start(&["robot-sim", "--broker", &url, "--robot-id", robot]);
    Cell { _serve: serve, _robot: robot_proc, url }
}

/// An independent MQTT client: every message on the subscribed topics, as (topic, payload).
struct TestClient {
    client: Client,
    rx: Receiver<(String, Vec<u8>)>,
    backlog: std::cell::RefCell<std::collections::VecDeque<(String, Vec<u8>)>>,
    next_id: u32,
}

impl TestClient {
    /// Connects and subscribes to `topics` (again after every reconnect: the broker may keep no
    /// session); returns once the first subscription is acknowledged (≤ 20 s).
    fn connect(url: &str, topics: &[String]) -> TestClient {
        let authority = url.trim_start_matches("mqtt://");
        let (host, port) = authority.rsplit_once(':').expect("host:port");
        let id = format!("test-client-{}-{}", std::process::id(), CLIENTS.fetch_add(1, std::sync::atomic::Ordering::Relaxed));
        let mut options = MqttOptions::new(id, host, port.parse().expect("port"));
        options.set_keep_alive(Duration::from_secs(5));
        options.set_max_packet_size(4 << 20, 4 << 20);
        let (client, mut connection) = Client::new(options, 1000);
        let mut network = rumqttc::NetworkOptions::new();
        network.set_tcp_nodelay(true);
        connection.eventloop.set_network_options(network);
        let (tx, rx) = channel();
        let (ready_tx, ready) = channel();
        let (subscriber, topics) = (client.clone(), topics.to_vec());
        std::thread::spawn(move || {
            for event in connection.iter() {
                match event {
                    Ok(Event::Incoming(Packet::ConnAck(_))) => {
                        for t in &topics {
                            let _ = subscriber.try_subscribe(t, QoS::AtLeastOnce);
                        }
                    }
                    Ok(Event::Incoming(Packet::SubAck(_))) => {
                        let _ = ready_tx.send(());
                    }
                    Ok(Event::Incoming(Packet::Publish(p))) => {
                        if tx.send((p.topic.clone(), p.payload.to_vec())).is_err() {
                            return;
                        }
                    }
                    Ok(_) => {}
                    Err(_) => std::thread::sleep(Duration::from_millis(100)),
                }
            }
        });
        ready.recv_timeout(Duration::from_secs(20)).expect("the test client did not subscribe within 20 s");
        TestClient { client, rx, backlog: Default::default(), next_id: 0 }
    }

    fn send_raw(&self, topic: &str, payload: &[u8]) {
        self.client.publish(topic, QoS::AtLeastOnce, false, payload.to_vec()).expect("publish");
    }

    /// Sends a command to `device` and returns its reply (≤ `timeout`).
    fn call(&mut self, device: &str, command: &str, args: Value, timeout: Duration) -> Value {
        self.next_id += 1;
        let id = format!("t{}", self.next_id);
        let payload = json!({"command": command, "id": id, "args": args});
        self.send_raw(&format!("{device}/cmd"), payload.to_string().as_bytes());
        self.wait_reply(device, &json!(id), timeout)
    }

    /// As [`TestClient::call`], sent again (with a new id) every 2 s until a reply comes
    /// (≤ 30 s): after a broker restart a command may reach a device that has not re-subscribed.
    fn call_until_replied(&mut self, device: &str, command: &str, args: Value) -> Value {
        let deadline = Instant::now() + Duration::from_secs(30);
        loop {
            self.next_id += 1;
            let id = format!("t{}", self.next_id);
            let payload = json!({"command": command, "id": id, "args": args});
            self.send_raw(&format!("{device}/cmd"), payload.to_string().as_bytes());
            let topic = format!("{device}/reply");
            if let Some(reply) = self.wait(&topic, Duration::from_secs(2), |v| v["id"] == json!(id)) {
                return reply;
            }
            assert!(Instant::now() < deadline, "no reply to {command} on {topic} within 30 s");
        }
    }

    /// The next reply on `<device>/reply` whose id is `id` (JSON, null for bad_json).
    fn wait_reply(&self, device: &str, id: &Value, timeout: Duration) -> Value {
        let topic = format!("{device}/reply");
        self.wait(&topic, timeout, |v| v["id"] == *id).unwrap_or_else(|| panic!("no reply {id} on {topic} within {timeout:?}"))
    }

    /// The next message on `topic` that `pred` accepts; messages it passes over are kept for
    /// later waits (replies of several devices may come in any order).
    fn wait(&self, topic: &str, timeout: Duration, pred: impl Fn(&Value) -> bool) -> Option<Value> {
        let parse =
            |t: &str, payload: &[u8]| -> Value { serde_json::from_slice(payload).unwrap_or_else(|e| panic!("{t}: not JSON ({e})")) };
        let mut backlog = self.backlog.borrow_mut();
        if let Some(i) = backlog.iter().position(|(t, p)| t == topic && pred(&parse(t, p))) {
            let (t, p) = backlog.remove(i).expect("index from position");
            return Some(parse(&t, &p));
        }
        let deadline = Instant::now() + timeout;
        loop {
            let left = deadline.checked_duration_since(Instant::now())?;
            let (t, payload) = self.rx.recv_timeout(left).ok()?;
            if t == topic && pred(&parse(&t, &payload)) {
                return Some(parse(&t, &payload));
            }
            if backlog.len() == 10_000 {
                backlog.pop_front();
            }
            backlog.push_back((t, payload));
        }
    }
}

/// A Mosquitto broker of the test on a free port of 127.0.0.1, without persistence (a restart
/// forgets every session and subscription: the hard case). Killed on drop.
/// (swath-testdata's harness replaces this once it is in main.)
struct TestMosquitto {
    port: u16,
    conf: tempfile::NamedTempFile,
    child: Option<Proc>,
}

impl TestMosquitto {
    fn start() -> TestMosquitto {
        let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
        let conf = tempfile::NamedTempFile::new().unwrap();
        std::fs::write(conf.path(), format!("listener {port} 127.0.0.1\nallow_anonymous true\npersistence false\nset_tcp_nodelay true\n"))
            .unwrap();
        let mut m = TestMosquitto { port, conf, child: None };
        m.resume();
        m
    }

    fn url(&self) -> String {
        format!("mqtt://127.0.0.1:{}", self.port)
    }

    /// Kills the broker (sessions, subscriptions and retained messages are lost).
    fn stop(&mut self) {
        self.child = None;
    }

    /// Starts it again on the same port; returns once the port accepts connections (≤ 10 s).
    fn resume(&mut self) {
        let binary = ["/usr/sbin/mosquitto", "/usr/bin/mosquitto"].into_iter().find(|p| std::path::Path::new(p).exists());
        let binary = binary.expect("mosquitto is not installed (apt-get install mosquitto)");
        let child = Command::new(binary).arg("-c").arg(self.conf.path()).stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
        self.child = Some(Proc(child));
        let deadline = Instant::now() + Duration::from_secs(10);
        while std::net::TcpStream::connect(("127.0.0.1", self.port)).is_err() {
            assert!(Instant::now() < deadline, "mosquitto did not listen on {} within 10 s", self.port);
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

fn ok(reply: &Value) -> &Value {
    assert_eq!(reply["ok"], true, "{reply}");
    &reply["result"]
}

fn code(reply: &Value) -> &str {
    assert_eq!(reply["ok"], false, "{reply}");
    reply["error"]["code"].as_str().expect("error code")
}

const T: Duration = Duration::from_secs(20);

fn topics(scanner: &str, robot: &str) -> Vec<String> {
    vec![format!("{scanner}/reply"), format!("{robot}/reply"), format!("{scanner}/state")]
}

/// The robot's home pose from its Status (the cell in force), as a KUKA object.
fn home(client: &mut TestClient, robot: &str) -> Value {
    let status = client.call(robot, "Status", json!({}), T);
    ok(&status)["cell"]["frames"]["home_base_from_tcp"]["kuka"].clone()
}

#[test]
fn capture_a_sweep_export_it_and_rebuild_the_recorded_session() {
    let out = tempfile::tempdir().unwrap();
    let record = out.path().join("sessions");
    let (scanner, robot) = ("scan-e2e", "robot-e2e");
    let cell = cell(scanner, robot, &["--record", s(&record)]);
    let mut c = TestClient::connect(&cell.url, &topics(scanner, robot));
    let home = home(&mut c, robot);
    // The scanner sees the robot's states before the capture starts.
    c.wait(&format!("{scanner}/state"), T, |v| v["pose_rate_hz"].as_f64().unwrap_or(0.0) > 20.0).expect("pose stream in the state");

    ok(&c.call(scanner, "CapturePointCloud", json!({"action": "start"}), T));
    let mut target = home.clone();
    target["X"] = json!(home["X"].as_f64().unwrap() + 60.0);
    let moved = c.call(robot, "MoveLinear", json!({"target": target, "speed_mm_s": 60.0}), T);
    let moved = ok(&moved);
    assert!((moved["pose"]["X"].as_f64().unwrap() - target["X"].as_f64().unwrap()).abs() < 1e-6, "{moved}");
    let stopped = c.call(scanner, "CapturePointCloud", json!({"action": "stop"}), T);
    let stopped = ok(&stopped).clone();
    assert_eq!(stopped["last_profile_posed"], true, "{stopped}");
    let session = stopped["session"].as_str().expect("--record saved the capture").to_string();

    let dir = out.path().join("export");
    let exported = c.call(scanner, "ExportPointCloud", json!({"dir": dir, "formats": ["ply", "pcd", "txt", "stl"]}), T);
    let exported = ok(&exported).clone();
    for f in ["cloud.ply", "cloud.pcd", "cloud.txt", "mesh.stl"] {
        assert!(dir.join(f).is_file(), "{f} missing: {exported}");
    }
    let profiles = exported["profiles"].as_u64().unwrap();
    assert!(profiles > 100, "{exported}");
    assert_eq!(exported["unposed_profiles"], 0, "{exported}");
    assert_eq!(exported["seq_gaps"], 0, "{exported}");

    // Ground truth: every point on the steel node's true surface, placed by the cell file.
    let truth = swath_simcell::steel_node_scene(&swath_simcell::steel_node_cell().unwrap()).unwrap();
    let cloud = swath_io::read_cloud_file(&dir.join("cloud.ply")).unwrap();
    let points: Vec<[f32; 3]> = cloud.positions.iter().copied().filter(|p| p.iter().all(|v| v.is_finite())).collect();
    assert!(points.len() > 20_000, "{} points", points.len());
    let d = swath_mesh::distance::distances_to_mesh(&truth.mesh, &points).unwrap();
    let stats = swath_mesh::distance::stats(&d);
    eprintln!(
        "e2e capture: {profiles} profiles, {} points, RMS {:.4} mm, P99 {:.4} mm to the true surface",
        points.len(),
        stats.rms_mm,
        stats.p99_mm
    );
    assert!(stats.rms_mm < 0.2 && stats.p99_mm < 0.5, "{stats:?}");

    // The recorded session, rebuilt by `swath build`, is the exported cloud.
    let rebuilt = out.path().join("rebuilt.ply");
    let (built, _, stderr) = swath(&["build", &session, "--organised", "--out", s(&rebuilt)]);
    assert!(built, "{stderr}");
    let same = std::fs::read(&rebuilt).unwrap() == std::fs::read(dir.join("cloud.ply")).unwrap();
    assert!(same, "the rebuilt session differs from the export, byte for byte");
}

#[test]
fn every_error_path_gets_its_reply_and_the_devices_go_on() {
    let (scanner, robot) = ("scan-err", "robot-err");
    let cell = cell(scanner, robot, &[]);
    let mut c = TestClient::connect(&cell.url, &topics(scanner, robot));
    let home = home(&mut c, robot);
    for device in [scanner, robot] {
        c.send_raw(&format!("{device}/cmd"), b"{\"command\": \"Status\", ");
        let r = c.wait_reply(device, &Value::Null, T);
        assert_eq!(code(&r), "bad_json", "{r}");
        assert_eq!(code(&c.call(device, "Teleport", json!({}), T)), "unknown_command");
    }
    assert_eq!(code(&c.call(scanner, "CapturePointCloud", json!({"action": "go"}), T)), "bad_args");
    assert_eq!(code(&c.call(scanner, "CapturePointCloud", json!({"action": "stop"}), T)), "wrong_state");
    assert_eq!(code(&c.call(scanner, "ExportPointCloud", json!({"dir": "/tmp", "formats": ["obj"]}), T)), "bad_args");
    assert_eq!(code(&c.call(scanner, "ExportPointCloud", json!({"dir": "/tmp"}), T)), "wrong_state");
    assert_eq!(code(&c.call(scanner, "DetectEdge", json!({}), T)), "wrong_state", "nothing captured");
    let r = c.call(robot, "MoveLinear", json!({"target": home, "speed_mm_s": "fast"}), T);
    assert_eq!(code(&r), "bad_args");
    assert!(r["error"]["message"].as_str().unwrap().contains("speed_mm_s"), "{r}");
    assert_eq!(code(&c.call(robot, "MoveLinear", json!({"target": home, "speed_mm_s": 1e9}), T)), "bad_args");
    let mut far = home.clone();
    far["X"] = json!(home["X"].as_f64().unwrap() + 30.0);
    c.send_raw(
        &format!("{robot}/cmd"),
        json!({"command": "MoveLinear", "id": "m1", "args": {"target": far, "speed_mm_s": 30.0}}).to_string().as_bytes(),
    );
    std::thread::sleep(Duration::from_millis(200));
    assert_eq!(code(&c.call(robot, "MoveLinear", json!({"target": home, "speed_mm_s": 30.0}), T)), "wrong_state");
    ok(&c.wait_reply(robot, &json!("m1"), T));
    // A line from the profiler, posed by the robot's state.
    let line = c.call(scanner, "CaptureSingleLine", json!({}), T);
    assert!(ok(&line)["count"].as_u64().unwrap() > 100, "{line}");
    let status = c.call(scanner, "Status", json!({}), T);
    assert_eq!(ok(&status)["state"]["mode"], "idle");
    assert_eq!(ok(&status)["cell"]["name"], "steel-node (simulated)");
    ok(&c.call(robot, "Status", json!({}), T));
}

#[test]
fn an_unreachable_broker_stops_the_process_with_its_url() {
    // A port nothing listens on: bind one, learn it, close it.
    let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
    let url = format!("mqtt://127.0.0.1:{port}");
    let started = Instant::now();
    let (ok, _, stderr) = swath(&["robot-sim", "--broker", &url]);
    assert!(!ok);
    assert!(stderr.contains(&url), "{stderr}");
    assert!(started.elapsed() < Duration::from_secs(15));
    let (ok, _, stderr) = swath(&["serve", "--broker", &url]);
    assert!(!ok && stderr.contains(&url), "{stderr}");
}

#[test]
fn a_broker_restart_mid_capture_loses_no_profile_and_no_pose() {
    let mut broker = TestMosquitto::start();
    let url = broker.url();
    let (scanner, robot) = ("scan-restart", "robot-restart");
    let (_serve, _) = start(&["serve", "--broker", &url, "--scanner-id", scanner, "--robot-id", robot, "--scene", "steel-node"]);
    let (_robot, _) = start(&["robot-sim", "--broker", &url, "--robot-id", robot]);
    let mut c = TestClient::connect(&url, &topics(scanner, robot));
    let home = home(&mut c, robot);
    c.wait(&format!("{scanner}/state"), T, |v| v["pose_rate_hz"].as_f64().unwrap_or(0.0) > 20.0).expect("pose stream");
    ok(&c.call(scanner, "CapturePointCloud", json!({"action": "start"}), T));
    let mut target = home.clone();
    target["X"] = json!(home["X"].as_f64().unwrap() + 60.0);
    // 60 mm at 20 mm/s: 3 s of motion; the broker is away for 1.5 s of it.
    ok(&c.call(robot, "Status", json!({}), T));
    c.send_raw(
        &format!("{robot}/cmd"),
        json!({"command": "MoveLinear", "id": "sweep", "args": {"target": target, "speed_mm_s": 20.0}}).to_string().as_bytes(),
    );
    std::thread::sleep(Duration::from_millis(800));
    broker.stop();
    std::thread::sleep(Duration::from_millis(1500));
    broker.resume();
    // Wait for the motion's end (the reply itself may have gone out before this client
    // re-subscribed), then for the robot's resend of the outage.
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let status = c.call_until_replied(robot, "Status", json!({}));
        if ok(&status)["busy"] == false {
            break;
        }
        assert!(Instant::now() < deadline, "the robot is still moving: {status}");
        std::thread::sleep(Duration::from_millis(200));
    }
    std::thread::sleep(Duration::from_secs(3));
    ok(&c.call_until_replied(scanner, "Status", json!({})));
    let stopped = c.call(scanner, "CapturePointCloud", json!({"action": "stop"}), T);
    ok(&stopped);
    let out = tempfile::tempdir().unwrap();
    let exported = c.call(scanner, "ExportPointCloud", json!({"dir": out.path(), "formats": ["ply"]}), T);
    let exported = ok(&exported).clone();
    eprintln!("broker restart: {exported}");
    assert!(exported["profiles"].as_u64().unwrap() > 400, "{exported}");
    assert_eq!(exported["unposed_profiles"], 0, "{exported}");
    assert_eq!(exported["seq_gaps"], 0, "{exported}");
    let status = c.call(scanner, "Status", json!({}), T);
    assert!(ok(&status)["state"]["reconnects"].as_u64().unwrap() >= 1, "{status}");
    let truth = swath_simcell::steel_node_scene(&swath_simcell::steel_node_cell().unwrap()).unwrap();
    let cloud = swath_io::read_cloud_file(&out.path().join("cloud.ply")).unwrap();
    let points: Vec<[f32; 3]> = cloud.positions.iter().copied().filter(|p| p.iter().all(|v| v.is_finite())).collect();
    let stats = swath_mesh::distance::stats(&swath_mesh::distance::distances_to_mesh(&truth.mesh, &points).unwrap());
    eprintln!("broker restart: {} points, RMS {:.4} mm, P99 {:.4} mm", points.len(), stats.rms_mm, stats.p99_mm);
    assert!(stats.rms_mm < 0.2 && stats.p99_mm < 0.5, "{stats:?}");
}

/// Resident memory of a child process, MB (Linux /proc).
fn rss_mb(proc: &Proc) -> f64 {
    let status = std::fs::read_to_string(format!("/proc/{}/status", proc.0.id())).expect("/proc status");
    let kb: f64 = status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .expect("VmRSS");
    kb / 1024.0
}

/// 16 kHz × 3200-sample synthetic profiles with capture off: memory stays flat for `secs`.
fn memory_stays_bounded_with_capture_off(secs: u64) {
    let (serve, line) = start(&[
        "serve",
        "--listen",
        "127.0.0.1:0",
        "--scanner-id",
        "scan-mem",
        "--robot-id",
        "robot-mem",
        "--scene",
        "synthetic",
        "--profile-rate",
        "16000",
        "--samples",
        "3200",
    ]);
    let url = line["broker"].as_str().unwrap().to_string();
    let c = TestClient::connect(&url, &["scan-mem/state".to_string()]);
    std::thread::sleep(Duration::from_secs(3));
    let start_mb = rss_mb(&serve);
    let mut peak = start_mb;
    let began = Instant::now();
    while began.elapsed() < Duration::from_secs(secs) {
        std::thread::sleep(Duration::from_millis(500));
        peak = peak.max(rss_mb(&serve));
    }
    // The newest states (older ones wait in the channel): the rate the device reports now.
    let mut state = c.wait("scan-mem/state", T, |_| true).expect("state");
    while let Some(newer) = c.wait("scan-mem/state", Duration::from_millis(50), |_| true) {
        state = newer;
    }
    let rate = state["profile_rate_hz"].as_f64().unwrap();
    eprintln!("capture off, 16 kHz x 3200 for {secs} s: RSS {start_mb:.0} MB after 3 s, peak {peak:.0} MB; state: {rate:.0} profiles/s, {} dropped", state["dropped_profiles"]);
    assert!(peak - start_mb < 64.0 && peak < 400.0, "memory grew: {start_mb:.0} → {peak:.0} MB");
    assert!(rate > 1000.0, "{state}");
}

#[test]
fn memory_stays_bounded_at_16_khz_with_capture_off_10_s() {
    memory_stays_bounded_with_capture_off(10);
}

#[test]
#[ignore = "60 s: cargo test --release -p swath-cli --test cli_serve -- --ignored memory_stays_bounded_at_16_khz_with_capture_off_60_s"]
fn memory_stays_bounded_at_16_khz_with_capture_off_60_s() {
    memory_stays_bounded_with_capture_off(60);
}

#[test]
fn a_capture_spills_to_disk_and_stops_at_the_cap_keeping_what_it_holds() {
    let spill = tempfile::tempdir().unwrap();
    let (serve, line) = start(&[
        "serve",
        "--listen",
        "127.0.0.1:0",
        "--scanner-id",
        "scan-cap",
        "--robot-id",
        "robot-cap",
        "--scene",
        "synthetic",
        "--profile-rate",
        "2000",
        "--samples",
        "3200",
        "--spill-dir",
        s(spill.path()),
        "--disk-cap-gb",
        "0.5",
    ]);
    let url = line["broker"].as_str().unwrap().to_string();
    let (_robot, _) = start(&["robot-sim", "--broker", &url, "--robot-id", "robot-cap"]);
    let mut c = TestClient::connect(&url, &topics("scan-cap", "robot-cap"));
    ok(&c.call("scan-cap", "CapturePointCloud", json!({"action": "start"}), T));
    let began = Instant::now();
    let capped =
        c.wait("scan-cap/state", Duration::from_secs(60), |v| v["mode"] == "error").expect("the disk cap stops the capture within 60 s");
    let peak = rss_mb(&serve);
    eprintln!(
        "capture on, 2 kHz x 3200, cap 0.5 GB (memory 256 MiB, then spilled): stopped after {:.1} s, RSS {peak:.0} MB: {capped}",
        began.elapsed().as_secs_f64()
    );
    assert!(capped["last_error"].as_str().unwrap().contains("disk cap"), "{capped}");
    assert!(capped["spill_bytes"].as_u64().unwrap() > 200_000_000, "{capped}");
    assert!(peak < 700.0, "RSS {peak:.0} MB");
    let r = c.call("scan-cap", "CapturePointCloud", json!({"action": "stop"}), T);
    assert_eq!(code(&r), "wrong_state");
    assert!(r["error"]["message"].as_str().unwrap().contains("disk cap"), "{r}");
    let held = c.call("scan-cap", "Status", json!({}), T);
    assert!(ok(&held)["state"]["profiles"].as_u64().unwrap() > 5000, "{held}");
    let cleared = c.call("scan-cap", "ClearPointCloud", json!({}), T);
    ok(&cleared);
    let state = c.wait("scan-cap/state", T, |v| v["mode"] == "idle").expect("idle after clear");
    assert_eq!(state["spill_bytes"], 0, "{state}");
}

#[test]
fn a_recorded_session_is_served_in_place_of_the_simulated_profiler() {
    let out = tempfile::tempdir().unwrap();
    let session = out.path().join("sweep.mcap");
    let (ok_sim, _, stderr) = swath(&["simulate", "--out", s(&session), "--sweeps", "0", "--samples", "200", "--spacing-mm", "2"]);
    assert!(ok_sim, "{stderr}");
    let (scanner, robot) = ("scan-replay", "robot-replay");
    let (_serve, line) =
        start(&["serve", "--listen", "127.0.0.1:0", "--scanner-id", scanner, "--robot-id", robot, "--replay", s(&session)]);
    let url = line["broker"].as_str().unwrap().to_string();
    let (_robot, _) = start(&["robot-sim", "--broker", &url, "--robot-id", robot]);
    let mut c = TestClient::connect(&url, &topics(scanner, robot));
    let status = c.call(scanner, "Status", json!({}), T);
    assert_eq!(ok(&status)["source"]["kind"], "replay", "{status}");
    c.wait(&format!("{scanner}/state"), T, |v| v["pose_rate_hz"].as_f64().unwrap_or(0.0) > 20.0).expect("pose stream");
    ok(&c.call(scanner, "CapturePointCloud", json!({"action": "start"}), T));
    std::thread::sleep(Duration::from_millis(1500));
    let stopped = c.call(scanner, "CapturePointCloud", json!({"action": "stop"}), T);
    let held = ok(&stopped)["profiles"].as_u64().unwrap();
    // The session's profiles come at their recorded pace (100 mm/s, 2 mm apart: 50 a second).
    assert!((50..=110).contains(&held), "{stopped}");
    assert_eq!(ok(&stopped)["unposed_profiles"], 0, "{stopped}");
}

/// Eight robots and eight scanners on one Mosquitto, every pair capturing at once.
fn eight_cells(profile_rate: &str, samples: &str) {
    let broker = TestMosquitto::start();
    let url = broker.url();
    let ids: Vec<(String, String)> = (1..=8).map(|k| (format!("scanner{k}"), format!("robot{k}"))).collect();
    let mut procs = Vec::new();
    for (scanner, robot) in &ids {
        let args = [
            "serve",
            "--broker",
            &url,
            "--scanner-id",
            scanner,
            "--robot-id",
            robot,
            "--scene",
            "steel-node",
            "--profile-rate",
            profile_rate,
            "--samples",
            samples,
        ];
        procs.push(start(&args).0);
        procs.push(start(&["robot-sim", "--broker", &url, "--robot-id", robot]).0);
    }
    let topics: Vec<String> = ids.iter().flat_map(|(s, r)| topics(s, r)).collect();
    let mut c = TestClient::connect(&url, &topics);
    // Command latency: a Status round trip to each device.
    let mut latencies_ms = Vec::new();
    for (scanner, robot) in &ids {
        for device in [scanner, robot] {
            let t0 = Instant::now();
            ok(&c.call(device, "Status", json!({}), T));
            latencies_ms.push(t0.elapsed().as_secs_f64() * 1e3);
        }
    }
    let home = home(&mut c, &ids[0].1);
    for (scanner, _) in &ids {
        ok(&c.call(scanner, "CapturePointCloud", json!({"action": "start"}), T));
    }
    let mut target = home.clone();
    target["X"] = json!(home["X"].as_f64().unwrap() + 60.0);
    let began = Instant::now();
    for (k, (_, robot)) in ids.iter().enumerate() {
        let payload = json!({"command": "MoveLinear", "id": format!("sweep{k}"), "args": {"target": target, "speed_mm_s": 60.0}});
        c.send_raw(&format!("{robot}/cmd"), payload.to_string().as_bytes());
    }
    for (k, (_, robot)) in ids.iter().enumerate() {
        ok(&c.wait_reply(robot, &json!(format!("sweep{k}")), T));
    }
    let sweep_s = began.elapsed().as_secs_f64();
    let out = tempfile::tempdir().unwrap();
    let mut total_profiles = 0;
    for (scanner, _) in &ids {
        let stopped = c.call(scanner, "CapturePointCloud", json!({"action": "stop"}), T);
        ok(&stopped);
        let dir = out.path().join(scanner);
        let exported = c.call(scanner, "ExportPointCloud", json!({"dir": dir, "formats": ["ply"]}), T);
        let e = ok(&exported);
        assert!(e["profiles"].as_u64().unwrap() > 0, "{scanner}: {exported}");
        assert_eq!(e["unposed_profiles"], 0, "{scanner}: {exported}");
        assert_eq!(e["seq_gaps"], 0, "{scanner}: {exported}");
        total_profiles += e["profiles"].as_u64().unwrap();
    }
    latencies_ms.sort_by(f64::total_cmp);
    let median = latencies_ms[latencies_ms.len() / 2];
    let max = latencies_ms[latencies_ms.len() - 1];
    eprintln!(
        "eight cells on one Mosquitto: Status round trip median {median:.1} ms, max {max:.1} ms (16 devices); \
         8 sweeps at once in {sweep_s:.2} s, {total_profiles} profiles captured, 8 x 50 robot states/s, 0 unposed, 0 seq gaps"
    );
    drop(procs);
}

#[test]
fn eight_cells_capture_at_once_on_one_broker_light() {
    eight_cells("50", "200");
}

#[test]
#[ignore = "16 processes ray casting 200 Hz x 800 on one machine: cargo test --release -p swath-cli --test cli_serve -- --ignored eight_cells_capture_at_once_on_one_broker_full"]
fn eight_cells_capture_at_once_on_one_broker_full() {
    eight_cells("200", "800");
}

/// DetectEdge end to end: the 60 mm sweep from home over the steel node and four tilted
/// passes, then the seams
/// of the capture, judged against the node's true junctions (swath-twin's `seam_truth`; the cell
/// file puts the part where the twin builds it) where the exported cloud saw both surfaces.
#[test]
fn detect_edge_finds_the_seams_a_sweep_over_the_node_saw() {
    let out = tempfile::tempdir().unwrap();
    let (scanner, robot) = ("scan-seams", "robot-seams");
    let cell = cell(scanner, robot, &[]);
    let mut c = TestClient::connect(&cell.url, &topics(scanner, robot));
    let home = home(&mut c, robot);
    c.wait(&format!("{scanner}/state"), T, |v| v["pose_rate_hz"].as_f64().unwrap_or(0.0) > 20.0).expect("pose stream in the state");
    assert_eq!(code(&c.call(scanner, "DetectEdge", json!({}), T)), "wrong_state", "nothing captured yet");
    assert_eq!(code(&c.call(scanner, "DetectEdge", json!({"voxel": "fine"}), T)), "bad_args");

    ok(&c.call(scanner, "CapturePointCloud", json!({"action": "start"}), T));
    let mut target = home.clone();
    target["X"] = json!(home["X"].as_f64().unwrap() + 60.0);
    ok(&c.call(robot, "MoveLinear", json!({"target": target, "speed_mm_s": 60.0}), T));
    // Then four tilted passes, so the walls facing ±x and ±y are seen too: the home pose turned
    // 25° about base Y and about base X through the point the laser aims at (380 mm below the
    // sensor, 100 mm below the flange: the flange top at home), each swept 60 mm in +X.
    let home_iso = swath_geom::pose::iso_from_kuka(["X", "Y", "Z", "A", "B", "C"].map(|k| home[k].as_f64().unwrap()));
    let aim = home_iso * swath_geom::Point3::new(0.0, 0.0, 480.0);
    let kuka = |pose: &swath_geom::Iso3| {
        let v = swath_geom::pose::kuka_from_iso(pose);
        json!({"X": v[0], "Y": v[1], "Z": v[2], "A": v[3], "B": v[4], "C": v[5]})
    };
    let mut targets = Vec::new();
    for (axis, degrees) in [
        (swath_geom::Vector3::y(), 25.0),
        (swath_geom::Vector3::y(), -25.0),
        (swath_geom::Vector3::x(), 25.0),
        (swath_geom::Vector3::x(), -25.0),
    ] {
        let turn = swath_geom::Iso3::translation(aim.x, aim.y, aim.z)
            * swath_geom::Iso3::rotation(axis * f64::to_radians(degrees))
            * swath_geom::Iso3::translation(-aim.x, -aim.y, -aim.z);
        let start = turn * home_iso;
        targets.push(kuka(&start));
        targets.push(kuka(&(swath_geom::Iso3::translation(60.0, 0.0, 0.0) * start)));
    }
    ok(&c.call(robot, "RunPath", json!({"targets": targets, "speed_mm_s": 60.0}), Duration::from_secs(60)));
    ok(&c.call(scanner, "CapturePointCloud", json!({"action": "stop"}), T));
    let dir = out.path().join("seams");
    let started = Instant::now();
    let reply = c.call(scanner, "DetectEdge", json!({"voxel": 0.5, "dir": dir}), Duration::from_secs(60));
    let detect_s = started.elapsed().as_secs_f64();
    let found = ok(&reply).clone();
    ok(&c.call(scanner, "ExportPointCloud", json!({"dir": out.path(), "formats": ["ply"]}), T));

    // The reply is `swath seams --json`'s shape; seams.json holds the same seams.
    let seams = found["seams"].as_array().expect("seams");
    let written: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("seams.json")).unwrap()).unwrap();
    assert_eq!(written["seams"], found["seams"]);
    assert!(dir.join("seams.ply").is_file());
    let points: Vec<Vec<[f64; 3]>> = seams.iter().map(|s| serde_json::from_value(s["points"].clone()).expect("points")).collect();
    let paths: Vec<swath_twin::seam_truth::ReportedPath> = seams
        .iter()
        .zip(&points)
        .map(|(s, p)| swath_twin::seam_truth::ReportedPath { points: p, closed: s["closed"].as_bool().expect("closed") })
        .collect();
    let cloud = swath_io::read_cloud_file(&out.path().join("cloud.ply")).unwrap();
    let voxelled = swath_filter::voxel_downsample(&cloud, 0.5).unwrap();
    let score = swath_twin::seam_truth::score_seams(&voxelled.positions, &paths, &swath_twin::scenes::steel_node::weld_junctions());
    eprintln!(
        "DetectEdge: {} seams, {:.1} mm, {} voxelled points, {detect_s:.2} s (reply), {score:?}",
        seams.len(),
        score.reported_mm,
        found["points"]
    );
    // Measured over three runs (the profiler runs in real time, so runs differ a little): SHS foot
    // 92.6–94.3 % of 70 mm seen, RO foot 96.3–97.9 % of 144 mm, 95.1–96.6 % over both, false
    // 0 mm, 140 k voxelled points, the reply 0.6–0.9 s after the command (debug build).
    let shs_recall = score.of("shs outer").expect("shs");
    let ro_recall = score.of("ro outer").expect("ro");
    let (shs_seen, shs, ro_seen, ro) = (shs_recall.seen_mm, shs_recall.recall, ro_recall.seen_mm, ro_recall.recall);
    assert!(shs_seen > 50.0 && ro_seen > 120.0, "seen {shs_seen} / {ro_seen} mm of the two welds");
    assert!(shs >= 0.85 && ro >= 0.92, "recall SHS {shs}, RO {ro}");
    let recall = score.overall_recall;
    assert!(recall >= 0.92, "recall {recall} where both surfaces were seen (target ≥ 0.90): {score:?}");
    assert!(score.false_mm <= 3.0, "false seams {} mm (target ≤ 20)", score.false_mm);
    assert!(seams.iter().all(|s| s["kind"] == "concave"));
}

/// An export runs off the device's loop: a 2 kHz × 3200 capture of 1.5 s (≈ 10 M samples, a
/// PLY of ≈ 250 MB) takes seconds to write, and meanwhile Status answers (mode `exporting`,
/// profiles still arriving), the published state says `exporting` and ClearPointCloud is refused;
/// the file is byte for byte the one an export made when idle writes.
#[test]
fn status_answers_during_an_export_and_clear_is_refused() {
    let out = tempfile::tempdir().unwrap();
    let (scanner, robot) = ("scan-busy", "robot-busy");
    let synthetic = ["--scene", "synthetic", "--profile-rate", "2000", "--samples", "3200", "--spill-dir", s(out.path())];
    let mut args = vec!["serve", "--listen", "127.0.0.1:0", "--scanner-id", scanner, "--robot-id", robot];
    args.extend_from_slice(&synthetic);
    let (_serve, line) = start(&args);
    let url = line["broker"].as_str().unwrap().to_string();
    let (_robot, _) = start(&["robot-sim", "--broker", &url, "--robot-id", robot]);
    let mut c = TestClient::connect(&url, &topics(scanner, robot));
    c.wait(&format!("{scanner}/state"), T, |v| v["pose_rate_hz"].as_f64().unwrap_or(0.0) > 20.0).expect("pose stream in the state");
    ok(&c.call(scanner, "CapturePointCloud", json!({"action": "start"}), T));
    std::thread::sleep(Duration::from_millis(1500));
    let stopped = c.call(scanner, "CapturePointCloud", json!({"action": "stop"}), T);
    let profiles = ok(&stopped)["profiles"].as_u64().unwrap();
    assert!(profiles > 1500, "{stopped}");

    let (busy, idle) = (out.path().join("busy"), out.path().join("idle"));
    let export = json!({"command": "ExportPointCloud", "id": "slow", "args": {"dir": busy, "formats": ["ply"]}});
    let started = Instant::now();
    c.send_raw(&format!("{scanner}/cmd"), export.to_string().as_bytes());
    let status = c.call(scanner, "Status", json!({}), T);
    let status_s = started.elapsed().as_secs_f64();
    let status = ok(&status).clone();
    let cleared = c.call(scanner, "ClearPointCloud", json!({}), T);
    let exported = c.wait_reply(scanner, &json!("slow"), Duration::from_secs(120));
    let export_s = started.elapsed().as_secs_f64();
    eprintln!("export of {profiles} profiles × 3200: {export_s:.2} s; Status answered after {status_s:.3} s: {}", status["state"]);
    assert_eq!(status["mode"], "exporting", "{status}");
    assert_eq!(status["state"]["mode"], "exporting");
    assert_eq!(status["job"]["command_id"], "slow");
    assert!(status["state"]["profile_rate_hz"].as_f64().unwrap() > 1000.0, "profiles keep arriving: {}", status["state"]);
    assert!(status_s < export_s, "Status answered before the export finished");
    assert_eq!(code(&cleared), "wrong_state");
    assert!(cleared["error"]["message"].as_str().unwrap().contains("\"slow\""), "{cleared}");
    assert_eq!(ok(&exported)["profiles"], profiles);
    c.wait(&format!("{scanner}/state"), T, |v| v["mode"] == "exporting").expect("the published state said exporting");

    ok(&c.call(scanner, "ExportPointCloud", json!({"dir": idle, "formats": ["ply"]}), Duration::from_secs(120)));
    let (a, b) = (std::fs::read(busy.join("cloud.ply")).unwrap(), std::fs::read(idle.join("cloud.ply")).unwrap());
    assert!(a.len() > 100_000_000 && a == b, "busy export {} bytes, idle export {} bytes", a.len(), b.len());
}
