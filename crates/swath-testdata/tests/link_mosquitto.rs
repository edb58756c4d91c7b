//! swath-mqtt's `Link` against a real Mosquitto: TLS + password + the docs ACL, and the reconnect
//! across a broker restart with every queued QoS 1 publish delivered, in order. The other side is
//! the independent paho client. Needs `mosquitto` (apt) and `SWATH_PYTHON` with paho-mqtt 2.x.

use std::sync::mpsc::Receiver;
use std::time::{Duration, Instant};

use serde_json::json;
use swath_mqtt::{BrokerUrl, Link, LinkConfig, LinkEvent, QoS};
use swath_testdata::{workspace_root, Mosquitto, MosquittoConfig, MosquittoTls, Paho, TestCa};

/// The next message event within `timeout` (connection events skipped).
fn next_message(events: &Receiver<LinkEvent>, timeout: Duration) -> Option<(String, Vec<u8>)> {
    let deadline = Instant::now() + timeout;
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match events.recv_timeout(left) {
            Ok(LinkEvent::Message { topic, payload, .. }) => return Some((topic, payload)),
            Ok(_) => continue,
            Err(_) => return None,
        }
    }
}

/// Polls `cond` every 10 ms until true or `timeout`; whether it became true.
fn eventually(timeout: Duration, mut cond: impl FnMut() -> bool) -> bool {
    let deadline = Instant::now() + timeout;
    while Instant::now() < deadline {
        if cond() {
            return true;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    cond()
}

fn url(text: &str) -> BrokerUrl {
    BrokerUrl::parse(text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

#[test]
fn the_link_works_over_tls_with_a_password_under_the_docs_acl() {
    let dir = tempfile::tempdir().expect("tempdir");
    let ca = TestCa::generate(dir.path()).unwrap_or_else(|e| panic!("{e}"));
    let users = ["scanner-1", "operator", "observer"].map(|u| (u.to_string(), format!("{u}-secret"))).to_vec();
    // The docs ACL plus a test-only observer who may write anywhere.
    let mut acl = std::fs::read_to_string(workspace_root().join("docs/mosquitto/acl")).expect("docs ACL");
    acl.push_str("\nuser observer\ntopic readwrite #\n");
    std::fs::write(dir.path().join("acl"), acl).expect("write the ACL");
    let m = Mosquitto::start(MosquittoConfig {
        acl: Some(dir.path().join("acl")),
        passwords: Some(users),
        tls: Some(MosquittoTls { ca: ca.clone() }),
        ..MosquittoConfig::default()
    })
    .unwrap_or_else(|e| panic!("{e}"));
    // The scanner device: its command topic, and another cell's one the ACL refuses.
    let config = LinkConfig {
        tls_ca: Some(ca.ca_cert.clone()),
        username: Some("scanner-1".into()),
        password: Some("scanner-1-secret".into()),
        ..LinkConfig::new(url(&m.url()), "scanner-1")
            .subscribe("scanner-1/cmd", QoS::AtLeastOnce)
            .subscribe("scanner-2/cmd", QoS::AtLeastOnce)
    };
    let (link, events) = Link::connect(config).expect("link");
    assert!(link.wait_connected(Duration::from_secs(5)), "{:?}\nlog:\n{}", link.stats(), m.log());
    // Mosquitto 2.0.11 grants the subscription the ACL denies (and delivers nothing on it).
    assert_eq!(link.stats().refused_subscriptions, 0, "{:?}", link.stats());
    // scanner-2/cmd, then scanner-1/cmd: only the second reaches the link.
    let observer = Paho::new(m.port()).tls(ca.ca_cert.clone()).login("observer", "observer-secret");
    observer.publish("scanner-2/cmd", r#"{"command":"Status","id":"2"}"#, false).expect("observer publishes");
    let operator = Paho::new(m.port()).tls(ca.ca_cert.clone()).login("operator", "operator-secret");
    operator.publish("scanner-1/cmd", r#"{"command":"Status","id":"1"}"#, false).expect("operator publishes");
    let (topic, payload) = next_message(&events, Duration::from_secs(5)).expect("the command arrives");
    assert_eq!((topic.as_str(), payload.as_slice()), ("scanner-1/cmd", br#"{"command":"Status","id":"1"}"#.as_slice()));
    // The link's retained state reaches the operator over TLS.
    link.publish("scanner-1/state", br#"{"mode":"idle"}"#.to_vec(), QoS::AtLeastOnce, true).expect("publish");
    assert_eq!(operator.state("scanner-1").expect("operator reads"), json!({"mode": "idle"}));
    // A publish outside the ACL is dropped by the broker, never delivered.
    link.publish("robot-1/cmd", br#"{"evil":1}"#.to_vec(), QoS::AtLeastOnce, true).expect("publish");
    assert!(eventually(Duration::from_secs(3), || link.stats().acked >= 2));
    let got = observer.subscribe(&["robot-1/#", "scanner-1/state"], 2, Duration::from_millis(700)).expect("subscribe");
    let topics: Vec<&str> = got["messages"].as_array().expect("messages").iter().filter_map(|m| m["topic"].as_str()).collect();
    assert_eq!(topics, ["scanner-1/state"], "{got}");
    drop(link);

    // The wrong password: never connected, the reason reported.
    let wrong = LinkConfig {
        tls_ca: Some(ca.ca_cert.clone()),
        username: Some("scanner-1".into()),
        password: Some("guess".into()),
        ..LinkConfig::new(url(&m.url()), "scanner-1-wrong")
    };
    let (link, events) = Link::connect(wrong).expect("link");
    // Mosquitto's ConnAck says no: the wait ends at once, not after its 5 s.
    let asked = std::time::Instant::now();
    let ready = link.wait_ready(Duration::from_secs(5));
    assert!(matches!(&ready, swath_mqtt::Ready::Refused(why) if why.contains("refused")), "{ready:?}");
    assert!(asked.elapsed() < Duration::from_secs(2), "the refusal took {:?}", asked.elapsed());
    match events.recv_timeout(Duration::from_secs(3)) {
        Ok(LinkEvent::Disconnected { reason }) => assert!(reason.contains("refused"), "{reason}"),
        other => panic!("{other:?}"),
    }
    // Trusting another CA: the TLS handshake fails, never connected.
    let other = tempfile::tempdir().expect("tempdir");
    let stranger = TestCa::generate(other.path()).expect("another CA");
    let mistrust = LinkConfig {
        tls_ca: Some(stranger.ca_cert),
        username: Some("scanner-1".into()),
        password: Some("scanner-1-secret".into()),
        ..LinkConfig::new(url(&m.url()), "scanner-1-mistrust")
    };
    let (link, _events) = Link::connect(mistrust).expect("link");
    assert!(!link.wait_connected(Duration::from_secs(2)));
    assert!(link.stats().last_error.is_some());
}

#[test]
fn the_link_reconnects_across_a_mosquitto_restart_and_delivers_every_queued_publish_in_order() {
    let mut m = Mosquitto::start(MosquittoConfig { persistence: true, ..MosquittoConfig::default() }).unwrap_or_else(|e| panic!("{e}"));
    // The observer: a paho persistent session, saved with the broker's database, so it keeps
    // receiving across the kill without racing the link's reconnect.
    let observer = Paho::new(m.port()).session("observer").timeout(Duration::from_secs(20));
    observer.subscribe(&["robot-1/state"], 1, Duration::from_millis(100)).expect("make the session");
    let config = LinkConfig::new(url(&m.url()), "robot-1");
    let (link, _events) = Link::connect(config).expect("link");
    assert!(link.wait_connected(Duration::from_secs(5)));
    let state = |seq: u64| json!({"X": 0.0, "Y": 0.0, "Z": seq as f64, "A": 0.0, "B": 0.0, "C": 0.0, "seq": seq}).to_string();
    let online = 20;
    for seq in 0..online {
        link.publish("robot-1/state", state(seq), QoS::AtLeastOnce, false).expect("publish online");
    }
    assert!(eventually(Duration::from_secs(5), || link.stats().acked == online), "{:?}", link.stats());
    m.save().expect("save the observer's session with what it has queued");
    m.stop().expect("kill the broker");
    assert!(eventually(Duration::from_secs(5), || !link.is_connected()), "the link never noticed");
    // 4 s of 50 Hz states while the broker is down.
    let offline = 200;
    for seq in online..online + offline {
        link.publish("robot-1/state", state(seq), QoS::AtLeastOnce, false).expect("queued while offline");
    }
    assert!(link.stats().queued_offline >= offline, "{:?}", link.stats());
    let resumed = Instant::now();
    m.resume().expect("start the broker again");
    assert!(link.wait_connected(Duration::from_secs(5)), "no reconnect within 5 s: {:?}", link.stats());
    let reconnect = resumed.elapsed();
    assert!(eventually(Duration::from_secs(10), || link.stats().acked >= online + offline), "{:?}", link.stats());
    let stats = link.stats();
    assert_eq!((stats.reconnects, stats.dropped_full), (1, 0), "{stats:?}");
    // Everything, in order: QoS 1 is at least once, so a repeat (never a gap) would be allowed.
    let total = usize::try_from(online + offline).expect("small");
    let got = observer.subscribe(&["robot-1/state"], total, Duration::from_secs(10)).expect("the observer comes back");
    let seqs: Vec<u64> = got["messages"]
        .as_array()
        .expect("messages")
        .iter()
        .map(|msg| {
            let v: serde_json::Value = serde_json::from_str(msg["payload"].as_str().expect("text")).expect("JSON");
            v["seq"].as_u64().expect("seq")
        })
        .collect();
    let mut deduped = seqs.clone();
    deduped.dedup();
    assert_eq!(deduped, (0..online + offline).collect::<Vec<_>>(), "repeats {}; log:\n{}", seqs.len() - deduped.len(), m.log());
    println!("reconnect after the broker came back: {} ms; {} repeats", reconnect.as_millis(), seqs.len() - deduped.len());
}

#[test]
fn the_link_resubscribes_after_a_restart_that_kept_no_session() {
    let mut m = Mosquitto::start(MosquittoConfig::default()).unwrap_or_else(|e| panic!("{e}"));
    let config = LinkConfig::new(url(&m.url()), "scanner-1").subscribe("scanner-1/cmd", QoS::AtLeastOnce);
    let (link, events) = Link::connect(config).expect("link");
    assert!(link.wait_connected(Duration::from_secs(5)));
    m.restart().expect("restart");
    assert!(eventually(Duration::from_secs(5), || link.stats().reconnects == 1 && link.is_connected()), "{:?}", link.stats());
    // A broker with no memory of the link: the command still arrives, because the link subscribed again.
    Paho::new(m.port()).publish("scanner-1/cmd", r#"{"command":"Status","id":"after"}"#, false).expect("publish");
    let (topic, payload) = next_message(&events, Duration::from_secs(5)).expect("the command arrives after the restart");
    assert_eq!(topic, "scanner-1/cmd");
    assert_eq!(payload, br#"{"command":"Status","id":"after"}"#.to_vec());
}
