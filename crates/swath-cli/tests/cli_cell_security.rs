//! Security end to end (issue 9, item 6): `swath serve` and `swath robot-sim` join a real
//! Mosquitto over `mqtts://` (TLS 1.2, a throw-away CA) with username and password, confined by
//! the documented ACL (docs/mosquitto/acl, used as it is), and a cell controller (paho, user
//! `operator`) captures and exports through it. A wrong password and an untrusted CA each stop
//! the process at once with exit code 1 and a message naming the broker and the cause — never a
//! hang. Needs `SWATH_PYTHON` (paho-mqtt 2.1.0), Mosquitto and openssl (`./scripts/test`).

mod common;

use std::path::Path;
use std::time::{Duration, Instant};

use serde_json::json;
use swath_testdata::cell::{Cell, CellBroker, CellSpec};
use swath_testdata::{workspace_root, Mosquitto, MosquittoConfig, MosquittoTls, Paho, TestCa};

use common::cell::{f, sweep, truth_of};
use common::{s, swath_code};

const USERS: [(&str, &str); 3] = [("scanner-1", "scan-pw-7f3a"), ("robot-1", "robot-pw-91c2"), ("operator", "op-pw-55d0")];

/// A TLS Mosquitto with the three users and the documented ACL.
fn secured_broker(ca: &TestCa) -> Mosquitto {
    let acl = workspace_root().join("docs/mosquitto/acl");
    let config = MosquittoConfig {
        acl: Some(acl),
        passwords: Some(USERS.iter().map(|(u, p)| (u.to_string(), p.to_string())).collect()),
        tls: Some(MosquittoTls { ca: ca.clone() }),
        ..MosquittoConfig::default()
    };
    Mosquitto::start(config).unwrap_or_else(|e| panic!("{e}"))
}

fn login(user: &str, password: &str, ca: &Path) -> Vec<String> {
    ["--username", user, "--password", password, "--ca", s(ca)].map(String::from).to_vec()
}

#[test]
fn a_cell_captures_and_exports_over_tls_with_passwords_and_the_documented_acl() {
    let dir = tempfile::tempdir().expect("tempdir");
    let ca = TestCa::generate(dir.path()).unwrap_or_else(|e| panic!("{e}"));
    let m = secured_broker(&ca);
    assert!(m.url().starts_with("mqtts://localhost:"), "{}", m.url());
    let mut spec = CellSpec::new(env!("CARGO_BIN_EXE_swath"), "scanner-1", "robot-1");
    spec.serve_args.extend(login(USERS[0].0, USERS[0].1, &ca.ca_cert));
    spec.robot_args.extend(login(USERS[1].0, USERS[1].1, &ca.ca_cert));
    let operator = Paho::new(m.port()).login(USERS[2].0, USERS[2].1).tls(ca.ca_cert.clone());
    let cell = Cell::start(spec, CellBroker::External { url: m.url() }, operator).unwrap_or_else(|e| panic!("{e}\n{}", m.log()));

    let out = dir.path().join("export");
    let r = sweep(&cell, &out, &["ply", "pcd"]);
    let e = &r.exported;
    assert!(f(&e["profiles"]) > 150.0, "{e}");
    assert_eq!((e["unposed_profiles"].as_u64(), e["seq_gaps"].as_u64()), (Some(0), Some(0)), "{e}");
    let truth = truth_of(&out.join("cloud.ply"));
    eprintln!(
        "mqtts + passwords + ACL: {} profiles, {} points, RMS {:.4} mm, P99 {:.4} mm",
        e["profiles"], truth.points, truth.rms_mm, truth.p99_mm
    );
    assert!(truth.points > 20_000 && truth.rms_mm < 0.05 && truth.p99_mm < 0.15, "{truth:?}");

    // The ACL holds while the cell works: anonymous clients are refused, and the operator, who
    // may command both devices, cannot speak for the robot on its state topic (MQTT 5: PUBACK 135).
    let anonymous = Paho::new(m.port()).tls(ca.ca_cert.clone()).timeout(Duration::from_secs(5));
    let (exit, refused) = anonymous.run(&["state", "--topic-prefix", "scanner-1"]).expect("paho ran");
    assert_eq!(exit, 2, "an anonymous client got in: {refused}");
    let op5 = cell.client().clone().mqtt5();
    let forged = op5.publish("robot-1/state", r#"{"X":0,"Y":0,"Z":0,"A":0,"B":0,"C":0}"#, false).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(forged["reason_code"], 135, "{forged}");
    let status = cell.scanner_ok("Status", &json!({})).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(status["state"]["reconnects"], 0, "{status}");
}

/// Runs `swath ARGS…`, which must fail within 4 s, before the devices' 5 s start wait is
/// over: a refusal ends the wait at once (exit code, stderr, how long it took).
fn refused(args: &[&str]) -> (Option<i32>, String, Duration) {
    let started = Instant::now();
    let (exit, _, stderr) = swath_code(args);
    let took = started.elapsed();
    assert!(took < Duration::from_secs(4), "{args:?} took {took:?} to give up (the 5 s start wait instead of the refusal?)");
    (exit, stderr, took)
}

#[test]
fn a_wrong_password_or_an_untrusted_ca_stops_the_device_with_a_clear_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    let ca = TestCa::generate(dir.path()).unwrap_or_else(|e| panic!("{e}"));
    let other_dir = dir.path().join("other");
    std::fs::create_dir(&other_dir).expect("mkdir");
    let other = TestCa::generate(&other_dir).unwrap_or_else(|e| panic!("{e}"));
    let m = secured_broker(&ca);
    let url = m.url();
    let ids = ["--scanner-id", "scanner-1", "--robot-id", "robot-1"];
    for (what, device, login_args, cause) in [
        ("wrong password", "serve", login("scanner-1", "not-the-password", &ca.ca_cert), &["notauthorized", "not authorized"][..]),
        ("wrong password", "robot-sim", login("robot-1", "not-the-password", &ca.ca_cert), &["notauthorized", "not authorized"][..]),
        ("untrusted CA", "serve", login(USERS[0].0, USERS[0].1, &other.ca_cert), &["invalid peer certificate", "unknown issuer"][..]),
        ("untrusted CA", "robot-sim", login(USERS[1].0, USERS[1].1, &other.ca_cert), &["invalid peer certificate", "unknown issuer"][..]),
    ] {
        let mut args = vec![device, "--broker", url.as_str()];
        args.extend(if device == "serve" { &ids[..] } else { &ids[2..] });
        args.extend(login_args.iter().map(String::as_str));
        let (exit, stderr, took) = refused(&args);
        eprintln!("{what}, {device}: exit {exit:?} after {:.2} s: {}", took.as_secs_f64(), stderr.trim());
        assert_eq!(exit, Some(1), "{what}, {device}: {stderr}");
        assert!(stderr.contains(&url), "{what}, {device}: the message names no broker: {stderr}");
        let lower = stderr.to_lowercase();
        assert!(cause.iter().any(|c| lower.contains(&c.to_lowercase())), "{what}, {device}: the cause is not named: {stderr}");
    }
}
