//! The networked cell's shared test set-up: `swath serve` + `swath robot-sim` on a real Mosquitto
//! or on serve's embedded broker, driven by the independent paho client (swath-testdata's
//! [`Cell`]); the acceptance sweep (a 60 mm `MoveLinear` from home during a capture, then an
//! export); and the distance of an exported cloud to the twin's true steel node (ground truth
//! from swath-simcell's scene, placed by cells/steel-node.toml — not from the code under test).

use std::net::{SocketAddr, TcpStream};
use std::path::Path;
use std::time::{Duration, Instant};

use serde_json::{json, Value};
use swath_testdata::background::Background;
use swath_testdata::cell::{Cell, CellSpec};
use swath_testdata::mosquitto::free_port;
use swath_testdata::{Mosquitto, MosquittoConfig, Paho};

/// Which broker a test cell runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Broker {
    /// A real Mosquitto of the test (no persistence), both devices joining it with `--broker`.
    Mosquitto,
    /// `swath serve`'s embedded broker on a free port; robot-sim joins it.
    Embedded,
}

impl Broker {
    /// A short name for device ids and messages.
    pub fn name(self) -> &'static str {
        match self {
            Broker::Mosquitto => "mosquitto",
            Broker::Embedded => "embedded",
        }
    }
}

/// A running cell and the Mosquitto it uses (none on the embedded broker). The cell is dropped
/// (both processes killed) before the broker.
pub struct TestCell {
    /// The two devices and their paho client.
    pub cell: Cell,
    /// The broker, when it is a Mosquitto of the test.
    pub mosquitto: Option<Mosquitto>,
}

/// `swath serve --scanner-id SCANNER --robot-id ROBOT --scene steel-node SERVE_ARGS…` (no
/// `--scene steel-node` when SERVE_ARGS name a `--scene` or `--replay`) and `swath robot-sim
/// --robot-id ROBOT` on `broker`, up (both states seen) within 60 s.
pub fn start_cell(broker: Broker, scanner: &str, robot: &str, serve_args: &[&str]) -> TestCell {
    let mut spec = CellSpec::new(env!("CARGO_BIN_EXE_swath"), scanner, robot);
    if serve_args.iter().any(|a| *a == "--scene" || *a == "--replay") {
        spec.serve_args.clear();
    }
    spec.serve_args.extend(serve_args.iter().map(|a| a.to_string()));
    match broker {
        Broker::Mosquitto => {
            let m = Mosquitto::start(MosquittoConfig::default()).unwrap_or_else(|e| panic!("{e}"));
            let cell = Cell::on_mosquitto(spec, &m).unwrap_or_else(|e| panic!("{e}"));
            TestCell { cell, mosquitto: Some(m) }
        }
        Broker::Embedded => TestCell { cell: Cell::embedded(spec).unwrap_or_else(|e| panic!("{e}")), mosquitto: None },
    }
}

/// A JSON number, failing the test otherwise.
pub fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The error code of a reply that must be an error.
pub fn code(reply: &Value) -> String {
    assert_eq!(reply["ok"], false, "expected an error reply: {reply}");
    reply["error"]["code"].as_str().unwrap_or_else(|| panic!("no error code: {reply}")).to_string()
}

/// The robot's home pose from its `Status` (the cell in force), a KUKA `{X…C}` object.
pub fn home(cell: &Cell) -> Value {
    let status = cell.robot_ok("Status", &json!({})).unwrap_or_else(|e| panic!("{e}"));
    let home = status["cell"]["frames"]["home_base_from_tcp"]["kuka"].clone();
    assert!(home["X"].is_number(), "no home pose in the robot's Status: {status}");
    home
}

/// `pose` moved by `dx_mm` along base X.
pub fn shifted(pose: &Value, dx_mm: f64) -> Value {
    let mut target = pose.clone();
    target["X"] = json!(f(&pose["X"]) + dx_mm);
    target
}

/// Waits (≤ 30 s) until the scanner's state shows the robot's pose stream (> 20 Hz).
pub fn wait_pose_stream(cell: &Cell) {
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let state = cell.scanner_state().unwrap_or_else(|e| panic!("{e}"));
        if state["pose_rate_hz"].as_f64().unwrap_or(0.0) > 20.0 {
            return;
        }
        assert!(Instant::now() < deadline, "no pose stream at {} within 30 s: {state}", cell.scanner_id());
        std::thread::sleep(Duration::from_millis(200));
    }
}

/// What the acceptance sweep gave: the stop reply's and the export's results, and how long the
/// `MoveLinear` took to reply (paho's publish → reply, ms).
#[derive(Debug)]
pub struct SweepResult {
    /// `CapturePointCloud stop`'s result.
    pub stopped: Value,
    /// `ExportPointCloud`'s result.
    pub exported: Value,
    /// `MoveLinear` publish → reply, ms.
    pub move_ms: f64,
}

/// The acceptance sweep: capture start, `MoveLinear` +60 mm in X from home at 60 mm/s (the line
/// sweeps the part), capture stop, `ExportPointCloud` of `formats` into `dir`. Every step must
/// succeed; the exported files must be there.
pub fn sweep(cell: &Cell, dir: &Path, formats: &[&str]) -> SweepResult {
    let long = cell.client().clone().timeout(Duration::from_secs(60));
    let home = home(cell);
    wait_pose_stream(cell);
    cell.scanner_ok("CapturePointCloud", &json!({"action": "start"})).unwrap_or_else(|e| panic!("{e}"));
    let target = shifted(&home, 60.0);
    let t0 = Instant::now();
    let moved = long.command(cell.robot_id(), "MoveLinear", &json!({"target": target, "speed_mm_s": 60.0})).expect("MoveLinear");
    let move_ms = t0.elapsed().as_secs_f64() * 1e3;
    assert_eq!(moved["ok"], true, "{moved}");
    assert!((f(&moved["result"]["pose"]["X"]) - f(&target["X"])).abs() < 1e-6, "{moved}");
    let stopped = ok_result(long.command(cell.scanner_id(), "CapturePointCloud", &json!({"action": "stop"})));
    let exported = ok_result(long.command(cell.scanner_id(), "ExportPointCloud", &json!({"dir": dir, "formats": formats})));
    for format in formats {
        let file = if *format == "stl" { "mesh.stl".to_string() } else { format!("cloud.{format}") };
        assert!(dir.join(&file).is_file(), "{}: {file} missing: {exported}", cell.scanner_id());
    }
    SweepResult { stopped, exported, move_ms }
}

/// The `result` of a reply that must succeed.
pub fn ok_result(reply: Result<Value, swath_testdata::SupportError>) -> Value {
    let reply = reply.unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(reply["ok"], true, "{reply}");
    reply["result"].clone()
}

/// Sends `name` to `device` again and again (a fresh paho connection each time, 3 s each) until
/// it replies, ≤ 30 s: after a broker restart a device may not have re-subscribed yet.
pub fn command_until_replied(paho: &Paho, device: &str, name: &str, args: &Value) -> Value {
    let quick = paho.clone().timeout(Duration::from_secs(3));
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        match quick.command(device, name, args) {
            Ok(reply) => return reply,
            Err(e) => assert!(Instant::now() < deadline, "no reply to {name} from {device} within 30 s: {e}"),
        }
    }
}

/// An exported cloud against the twin's true steel-node surface.
#[derive(Debug, Clone, Copy)]
pub struct Truth {
    /// Points with a finite position.
    pub points: usize,
    /// RMS distance to the true surface, mm.
    pub rms_mm: f64,
    /// 99th percentile of the distance, mm.
    pub p99_mm: f64,
}

/// Distances of every finite point of `cloud` (PLY/PCD/TXT, world frame, mm) to the steel node
/// where cells/steel-node.toml puts it.
pub fn truth_of(cloud: &Path) -> Truth {
    let truth = swath_simcell::steel_node_scene(&swath_simcell::steel_node_cell().expect("cell")).expect("scene");
    let cloud = swath_io::read_cloud_file(cloud).unwrap_or_else(|e| panic!("{}: {e}", cloud.display()));
    let points: Vec<[f32; 3]> = cloud.positions.iter().copied().filter(|p| p.iter().all(|v| v.is_finite())).collect();
    assert!(!points.is_empty(), "no finite point in the export");
    let d = swath_mesh::distance::distances_to_mesh(&truth.mesh, &points).expect("distances");
    let stats = swath_mesh::distance::stats(&d);
    Truth { points: points.len(), rms_mm: stats.rms_mm, p99_mm: stats.p99_mm }
}

/// `swath serve --listen 127.0.0.1:PORT --scanner-id SCANNER ARGS…` alone (no robot), on a free
/// port; returns once its embedded broker accepts connections (≤ 30 s), with a paho client of it.
pub fn serve_alone(scanner: &str, args: &[&str]) -> (Background, Paho) {
    let port = free_port().unwrap_or_else(|e| panic!("{e}"));
    let listen = format!("127.0.0.1:{port}");
    let mut argv = vec![env!("CARGO_BIN_EXE_swath"), "serve", "--listen", &listen, "--scanner-id", scanner];
    argv.extend_from_slice(args);
    let mut serve = Background::spawn(&format!("swath serve {scanner}"), &argv).unwrap_or_else(|e| panic!("{e}"));
    let deadline = Instant::now() + Duration::from_secs(30);
    while TcpStream::connect_timeout(&SocketAddr::from(([127, 0, 0, 1], port)), Duration::from_millis(200)).is_err() {
        assert!(serve.exited().is_none() && Instant::now() < deadline, "serve did not listen: {}", serve.report());
        std::thread::sleep(Duration::from_millis(50));
    }
    (serve, Paho::new(port))
}

/// Resident memory of process `pid`, MB (Linux /proc).
pub fn rss_mb(pid: u32) -> f64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).expect("/proc status");
    let kb: f64 = status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .expect("VmRSS");
    kb / 1024.0
}
