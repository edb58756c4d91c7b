//! The test broker itself: a real Mosquitto per test, driven by the independent paho client.
//! Needs `mosquitto` (apt) and `SWATH_PYTHON` with paho-mqtt 2.x (./scripts/test sets both up).

use std::path::PathBuf;
use std::time::Duration;

use serde_json::json;
use swath_testdata::{Mosquitto, MosquittoConfig, Paho};

fn broker() -> Mosquitto {
    Mosquitto::start(MosquittoConfig::default()).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn retained_state_round_trips_through_a_real_mosquitto() {
    let m = broker();
    let paho = Paho::new(m.port());
    let state = json!({"mode": "idle", "points": 0});
    let out = paho.publish("scanner-9/state", &state.to_string(), true).expect("publish");
    assert_eq!(out["published"], true);
    assert_eq!(paho.state("scanner-9").expect("state"), state, "log:\n{}", m.log());
}

#[test]
fn restart_keeps_the_port_and_loses_every_session_and_retained_message() {
    let mut m = broker();
    let port = m.port();
    let paho = Paho::new(port).timeout(Duration::from_secs(3));
    paho.publish("r/state", r#"{"X":1}"#, true).expect("publish");
    m.restart().expect("restart");
    assert_eq!(m.port(), port);
    assert_eq!(m.starts(), 2);
    // No persistence: the retained message is gone, as after a crash of a broker that keeps none.
    let got = paho.subscribe(&["r/state"], 1, Duration::from_millis(500)).expect("subscribe");
    assert_eq!(got["messages"], json!([]), "log:\n{}", m.log());
    paho.publish("r/state", r#"{"X":2}"#, true).expect("publish after the restart");
    assert_eq!(paho.state("r").expect("state"), json!({"X": 2}));
}

#[test]
fn a_stopped_broker_refuses_connections_until_it_resumes() {
    let mut m = broker();
    m.stop().expect("stop");
    let paho = Paho::new(m.port()).timeout(Duration::from_secs(2));
    let (code, out) = paho.run(&["pub", "--topic", "t", "--payload", "x"]).expect("script ran");
    assert_eq!(code, 2, "{out}");
    assert_eq!(out["error"], "connect_failed", "{out}");
    m.resume().expect("resume");
    assert_eq!(paho.publish("t", "x", false).expect("publish")["published"], true);
}

#[test]
fn paho_command_waits_for_the_reply_with_its_own_id() {
    let m = broker();
    let paho = Paho::new(m.port()).timeout(Duration::from_secs(5));
    // A stand-in device: a second paho collects the first `cmd` it sees. The command is sent
    // until the device (a Python starting in parallel) has seen one; nobody replies.
    let port = m.port();
    let device =
        std::thread::spawn(move || Paho::new(port).timeout(Duration::from_secs(20)).subscribe(&["dev/cmd"], 1, Duration::from_secs(20)));
    let quick = paho.timeout(Duration::from_millis(700));
    for _ in 0..20 {
        let (code, out) = quick.run(&["command", "--topic-prefix", "dev", "--command", "Status", "--id", "abc"]).expect("script ran");
        // No device answers: a timeout, with exit code 2, not a hang.
        assert_eq!(code, 2, "{out}");
        assert_eq!(out["error"], "timeout");
        if device.is_finished() {
            break;
        }
    }
    let seen = device.join().expect("device thread").expect("device subscribe");
    let cmd: serde_json::Value = serde_json::from_str(seen["messages"][0]["payload"].as_str().expect("a payload")).expect("JSON");
    assert_eq!(cmd, json!({"command": "Status", "id": "abc", "args": {}}));
}

#[test]
fn raw_publishes_bytes_as_they_are_and_waits_on_another_topic() {
    let m = broker();
    let paho = Paho::new(m.port());
    paho.publish("dev/reply", r#"{"id":null,"ok":false}"#, true).expect("publish");
    let out = paho.raw("dev/cmd", "{not json", Some("dev/reply")).expect("raw");
    assert_eq!(out, json!({"id": null, "ok": false}));
    let got = paho.raw("dev/cmd", "{not json", None).expect("raw");
    assert_eq!(got["published"], true);
}

#[test]
fn a_missing_broker_binary_fails_with_the_apt_command() {
    let err = Mosquitto::start(MosquittoConfig { binary: Some(PathBuf::from("/nonexistent/mosquitto")), ..MosquittoConfig::default() })
        .expect_err("no broker there");
    assert!(err.message().contains("apt-get install -y mosquitto"), "{err}");
}

#[test]
fn a_configuration_mosquitto_rejects_fails_with_its_log() {
    let err =
        Mosquitto::start(MosquittoConfig { extra: vec!["no_such_option 1".into()], ..MosquittoConfig::default() }).expect_err("a bad conf");
    assert!(err.message().contains("no_such_option"), "{err}");
}

#[test]
fn a_taken_port_fails_with_the_reason() {
    let holder = std::net::TcpListener::bind("127.0.0.1:0").expect("bind");
    let port = holder.local_addr().expect("addr").port();
    let err = Mosquitto::start(MosquittoConfig { port: Some(port), ..MosquittoConfig::default() }).expect_err("the port is taken");
    assert!(err.message().contains("Address already in use"), "{err}");
}

#[test]
fn a_saved_persistent_session_survives_a_kill_restart_and_gets_what_was_queued_in_order() {
    let mut m = Mosquitto::start(MosquittoConfig { persistence: true, ..MosquittoConfig::default() }).unwrap_or_else(|e| panic!("{e}"));
    let observer = Paho::new(m.port()).session("observer");
    observer.subscribe(&["robot-1/state"], 1, Duration::from_millis(100)).expect("make the session");
    m.save().expect("save");
    m.restart().expect("restart");
    // Published while the observer is away, after the restart: queued for its session.
    let topics = vec!["robot-1/state"; 50];
    let publisher = Paho::new(m.port());
    for i in 0..5 {
        publisher.publish_all(&topics[..10], &format!("{{\"batch\":{i}}}"), false).expect("publish");
    }
    let got = observer.subscribe(&["robot-1/state"], 50, Duration::from_secs(5)).expect("come back");
    let batches: Vec<i64> = got["messages"]
        .as_array()
        .expect("messages")
        .iter()
        .map(|msg| {
            let v: serde_json::Value = serde_json::from_str(msg["payload"].as_str().expect("text")).expect("json");
            v["batch"].as_i64().expect("batch")
        })
        .collect();
    let want: Vec<i64> = (0..5).flat_map(|i| [i; 10]).collect();
    assert_eq!(batches, want, "log:\n{}", m.log());
    // Without persistence the same steps lose the session.
    let mut plain = broker();
    let observer = Paho::new(plain.port()).session("observer");
    observer.subscribe(&["t"], 1, Duration::from_millis(100)).expect("make the session");
    plain.restart().expect("restart");
    Paho::new(plain.port()).publish("t", "lost", false).expect("publish");
    let got = observer.subscribe(&["u"], 1, Duration::from_millis(500)).expect("come back");
    assert_eq!(got["messages"], json!([]));
}
