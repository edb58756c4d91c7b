//! docs/mosquitto: the ACL confines each device to its own topics, and TLS + passwords keep
//! strangers out — checked on a real Mosquitto with the independent paho client.

use std::collections::BTreeSet;
use std::fs;
use std::path::PathBuf;
use std::time::Duration;

use serde_json::{json, Value};
use swath_testdata::mosquitto::{free_port, write_password_file};
use swath_testdata::{workspace_root, Mosquitto, MosquittoConfig, MosquittoTls, Paho, TestCa};

fn docs(name: &str) -> PathBuf {
    workspace_root().join("docs/mosquitto").join(name)
}

fn users() -> Vec<(String, String)> {
    ["scanner-1", "robot-1", "operator", "observer"].iter().map(|u| (u.to_string(), format!("{u}-secret"))).collect()
}

/// The docs ACL plus a test-only `observer` who may read and write everything (to plant retained
/// messages and to see what really got through).
fn acl_with_observer(dir: &std::path::Path) -> PathBuf {
    let mut acl = fs::read_to_string(docs("acl")).expect("docs/mosquitto/acl");
    acl.push_str("\n# test only\nuser observer\ntopic readwrite #\n");
    let path = dir.join("acl");
    fs::write(&path, acl).expect("write acl");
    path
}

fn as_user(m: &Mosquitto, user: &str) -> Paho {
    Paho::new(m.port()).login(user, &format!("{user}-secret")).timeout(Duration::from_secs(5))
}

fn topics_of(received: &Value) -> BTreeSet<String> {
    received["messages"].as_array().expect("messages").iter().map(|m| m["topic"].as_str().expect("topic").to_string()).collect()
}

fn set(topics: &[&str]) -> BTreeSet<String> {
    topics.iter().map(|t| t.to_string()).collect()
}

/// What the observer retains on every topic.
const PLANTED: &str = r#"{"planted":true}"#;

/// Every topic of two cells, retained by the observer.
const ALL: [&str; 12] = [
    "robot-1/state",
    "robot-1/sim/motion",
    "robot-1/cmd",
    "robot-1/reply",
    "scanner-1/cmd",
    "scanner-1/reply",
    "scanner-1/state",
    "robot-2/state",
    "robot-2/sim/motion",
    "scanner-2/cmd",
    "scanner-2/state",
    "other/topic",
];

fn acl_broker() -> (tempfile::TempDir, Mosquitto) {
    let dir = tempfile::tempdir().expect("tempdir");
    let acl = acl_with_observer(dir.path());
    let m = Mosquitto::start(MosquittoConfig { acl: Some(acl), passwords: Some(users()), ..MosquittoConfig::default() })
        .unwrap_or_else(|e| panic!("{e}"));
    as_user(&m, "observer").publish_all(&ALL, PLANTED, true).expect("observer publish");
    (dir, m)
}

#[test]
fn the_scanner_user_receives_only_its_own_topics() {
    let (_dir, m) = acl_broker();
    let scanner = as_user(&m, "scanner-1");
    // Subscribing to everything: the broker delivers only what the ACL lets it read.
    let got = scanner.subscribe(&["#"], ALL.len(), Duration::from_millis(1500)).expect("subscribe");
    assert_eq!(topics_of(&got), set(&["robot-1/state", "robot-1/sim/motion", "scanner-1/cmd"]), "{got}\nlog:\n{}", m.log());
    // The allowed topics by name are granted (QoS 1) and delivered.
    let allowed = ["robot-1/state", "robot-1/sim/motion", "scanner-1/cmd"];
    let got = scanner.subscribe(&allowed, 3, Duration::from_secs(3)).expect("subscribe");
    assert_eq!(got["granted"], json!([1, 1, 1]), "{got}");
    assert_eq!(topics_of(&got), set(&allowed), "{got}");
    // Another cell's topics, the robot's command topic, its own reply topic (write only): the
    // subscriptions are granted (Mosquitto 2.0.11 does not refuse them) and deliver nothing.
    let denied = ["robot-2/state", "scanner-2/cmd", "robot-1/cmd", "scanner-1/reply", "other/topic"];
    let got = scanner.subscribe(&denied, 1, Duration::from_millis(1000)).expect("subscribe");
    assert_eq!(got["messages"], json!([]), "{got}");
    assert_eq!(got["granted"], json!([1, 1, 1, 1, 1]), "this Mosquitto refuses denied subscriptions: update docs/mosquitto");
}

#[test]
fn the_scanner_user_can_publish_only_its_reply_and_state() {
    let (_dir, m) = acl_broker();
    let scanner = as_user(&m, "scanner-1");
    let written: [&str; 6] = ["scanner-1/reply", "scanner-1/state", "scanner-1/cmd", "robot-1/state", "robot-1/cmd", "scanner-2/state"];
    let out = scanner.publish_all(&written, r#"{"by":"scanner-1"}"#, true).expect("publish");
    assert_eq!(out["published"], true, "{out}");
    // What the observer now sees retained: the scanner's two topics overwritten, the rest as planted.
    let got = as_user(&m, "observer").subscribe(&written, written.len(), Duration::from_secs(3)).expect("subscribe");
    for t in written {
        let payload = got["messages"]
            .as_array()
            .expect("messages")
            .iter()
            .find(|msg| msg["topic"] == t)
            .map(|msg| msg["payload"].as_str().unwrap_or_default().to_string());
        let want = if t == "scanner-1/reply" || t == "scanner-1/state" { r#"{"by":"scanner-1"}"# } else { PLANTED };
        assert_eq!(payload.as_deref(), Some(want), "{t}: {got}\nlog:\n{}", m.log());
    }
    // MQTT 5 says so in the PUBACK: 135 = not authorised, against 16 (accepted, no matching
    // subscribers) for its own topic.
    let v5 = scanner.clone().mqtt5();
    assert_eq!(v5.publish("scanner-1/state", "{}", false).expect("own")["reason_code"], 16);
    let refused = v5.publish("scanner-2/state", "{}", false).expect("other")["reason_code"].clone();
    assert_eq!(refused, json!(135));
}

#[test]
fn the_robot_and_operator_users_work_the_cell_together() {
    let (_dir, m) = acl_broker();
    // The robot writes its state; the operator and the scanner both read it.
    as_user(&m, "robot-1").publish("robot-1/state", r#"{"X":1}"#, true).expect("robot publish");
    assert_eq!(as_user(&m, "operator").state("robot-1").expect("operator reads"), json!({"X": 1}));
    assert_eq!(as_user(&m, "scanner-1").state("robot-1").expect("scanner reads"), json!({"X": 1}));
    // The operator cannot impersonate the robot.
    as_user(&m, "operator").publish("robot-1/state", r#"{"X":666}"#, true).expect("publish");
    assert_eq!(as_user(&m, "scanner-1").state("robot-1").expect("scanner reads"), json!({"X": 1}));
}

#[test]
fn anonymous_and_wrong_password_clients_are_refused() {
    let (_dir, m) = acl_broker();
    let (code, out) = Paho::new(m.port()).run(&["state", "--topic-prefix", "robot-1"]).expect("ran");
    assert_eq!((code, out["error"].as_str()), (2, Some("connection_refused")), "{out}");
    let wrong = Paho::new(m.port()).login("scanner-1", "guess");
    let (code, out) = wrong.run(&["state", "--topic-prefix", "robot-1"]).expect("ran");
    assert_eq!((code, out["error"].as_str()), (2, Some("connection_refused")), "{out}");
}

/// A TLS + password broker, its CA kept in `dir`.
fn tls_broker(dir: &std::path::Path) -> Mosquitto {
    let ca = TestCa::generate(dir).unwrap_or_else(|e| panic!("{e}"));
    Mosquitto::start(MosquittoConfig {
        passwords: Some(vec![("scanner-1".into(), "right".into())]),
        tls: Some(MosquittoTls { ca }),
        ..MosquittoConfig::default()
    })
    .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn tls_with_the_right_password_connects_and_everything_else_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let m = tls_broker(dir.path());
    let ca = m.ca_file().expect("a CA");
    assert!(m.url().starts_with("mqtts://localhost:"), "{}", m.url());
    let good = Paho::new(m.port()).tls(ca.clone()).login("scanner-1", "right");
    good.publish("scanner-1/state", r#"{"tls":true}"#, true).expect("publish over TLS");
    assert_eq!(good.state("scanner-1").expect("state over TLS"), json!({"tls": true}));
    // 127.0.0.1 is in the certificate too.
    let mut by_ip = good.clone();
    by_ip.host = "127.0.0.1".into();
    assert_eq!(by_ip.state("scanner-1").expect("state by IP"), json!({"tls": true}));

    let fail = |p: &Paho, why: &str| {
        let (code, out) = p.clone().timeout(Duration::from_secs(3)).run(&["state", "--topic-prefix", "scanner-1"]).expect("ran");
        assert_eq!(code, 2, "{why}: {out}");
        out["error"].as_str().unwrap_or_default().to_string()
    };
    let wrong = Paho::new(m.port()).tls(ca.clone()).login("scanner-1", "wrong");
    assert_eq!(fail(&wrong, "wrong password"), "connection_refused");
    let anonymous = Paho::new(m.port()).tls(ca);
    assert_eq!(fail(&anonymous, "no password"), "connection_refused");
    // Plain TCP to the TLS port: no CONNACK ever comes.
    let plain = Paho::new(m.port()).login("scanner-1", "right");
    assert!(["timeout", "connection_refused", "connect_failed"].contains(&fail(&plain, "plain TCP").as_str()));
    // A client trusting another CA rejects the broker's certificate.
    let other = tempfile::tempdir().expect("tempdir");
    let stranger = TestCa::generate(other.path()).expect("another CA");
    let mistrust = Paho::new(m.port()).tls(stranger.ca_cert).login("scanner-1", "right");
    assert_eq!(fail(&mistrust, "another CA"), "connect_failed");
}

#[test]
fn the_documented_mosquitto_conf_runs_as_written() {
    // docs/mosquitto/mosquitto.conf with only its paths and port rewritten (and `user root`, so a
    // root CI run keeps reading a private temp dir): TLS, passwords and the docs ACL at once.
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    TestCa::generate(d).unwrap_or_else(|e| panic!("{e}"));
    write_password_file(&d.join("passwords"), &users()).unwrap_or_else(|e| panic!("{e}"));
    fs::copy(docs("acl"), d.join("acl")).expect("copy the docs ACL");
    let port = free_port().expect("a port");
    let conf = fs::read_to_string(docs("mosquitto.conf")).expect("docs/mosquitto/mosquitto.conf");
    assert!(conf.contains("listener 8883\n") && conf.contains("/etc/mosquitto/swath/"), "{conf}");
    let conf = format!(
        "user root\n{}",
        conf.replace("/etc/mosquitto/swath", &d.display().to_string()).replace("listener 8883\n", &format!("listener {port} 127.0.0.1\n"))
    );
    fs::write(d.join("mosquitto.conf"), conf).expect("write conf");
    let m = Mosquitto::start(MosquittoConfig { port: Some(port), conf_file: Some(d.join("mosquitto.conf")), ..MosquittoConfig::default() })
        .unwrap_or_else(|e| panic!("{e}"));
    let tls = |user: &str| Paho::new(port).tls(d.join("ca.crt")).login(user, &format!("{user}-secret"));
    tls("scanner-1").publish("scanner-1/state", r#"{"mode":"idle"}"#, true).expect("scanner publishes");
    assert_eq!(tls("operator").state("scanner-1").expect("operator reads"), json!({"mode": "idle"}), "log:\n{}", m.log());
    // A user with a password but no entry in the ACL reads nothing; a wrong password is refused.
    let nobody = tls("observer").timeout(Duration::from_secs(2));
    let (code, out) = nobody.run(&["state", "--topic-prefix", "scanner-1"]).expect("ran");
    assert_eq!((code, out["error"].as_str()), (2, Some("timeout")), "{out}");
    let wrong = Paho::new(port).tls(d.join("ca.crt")).login("scanner-1", "operator-secret");
    let (code, out) = wrong.run(&["state", "--topic-prefix", "scanner-1"]).expect("ran");
    assert_eq!((code, out["error"].as_str()), (2, Some("connection_refused")), "{out}");
}
