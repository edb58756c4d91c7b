//! The networked cell end to end: `swath serve` (embedded broker) and `swath robot-sim` as
//! child processes of the built binary, driven by an independent MQTT client (rumqttc, not
//! Swath's link). Ground truth: the twin's steel-node mesh, placed by cells/steel-node.toml.
//! Every wait has a timeout; the children are killed when a test ends, pass or fail.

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
        TestClient { client, rx, next_id: 0 }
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

    /// The next reply on `<device>/reply` whose id is `id` (JSON, null for bad_json).
    fn wait_reply(&self, device: &str, id: &Value, timeout: Duration) -> Value {
        let topic = format!("{device}/reply");
        self.wait(&topic, timeout, |v| v["id"] == *id).unwrap_or_else(|| panic!("no reply {id} on {topic} within {timeout:?}"))
    }

    /// The next message on `topic` that `pred` accepts.
    fn wait(&self, topic: &str, timeout: Duration, pred: impl Fn(&Value) -> bool) -> Option<Value> {
        let deadline = Instant::now() + timeout;
        loop {
            let left = deadline.checked_duration_since(Instant::now())?;
            let (t, payload) = self.rx.recv_timeout(left).ok()?;
            if t == topic {
                let v: Value = serde_json::from_slice(&payload).unwrap_or_else(|e| panic!("{t}: not JSON ({e})"));
                if pred(&v) {
                    return Some(v);
                }
            }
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
    let (built, _, stderr) = swath(&["build", &session, "--out", s(&rebuilt)]);
    assert!(built, "{stderr}");
    let again = swath_io::read_cloud_file(&rebuilt).unwrap();
    assert_eq!(again.positions.len(), cloud.positions.len());
    let same = again
        .positions
        .iter()
        .zip(&cloud.positions)
        .all(|(a, b)| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan())));
    assert!(same, "the rebuilt session differs from the export");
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
    assert_eq!(code(&c.call(scanner, "DetectEdge", json!({}), T)), "not_available");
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
