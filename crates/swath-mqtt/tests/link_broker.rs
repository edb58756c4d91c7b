//! The link against the embedded broker: subscribe, publish QoS 0 and 1, retained state, users.

mod common;

use common::{broker, link, next_message, url_of, wait_for};
use std::time::Duration;
use swath_mqtt::{now_nanos, Link, LinkConfig, LinkEvent, QoS, Ready};

const WAIT: Duration = Duration::from_secs(5);

#[test]
fn publish_qos0_and_qos1_round_trip_with_arrival_stamps() {
    let broker = broker();
    let (subscriber, events) = link(broker.addr(), "sub", &["cell/#"]);
    let (publisher, _) = link(broker.addr(), "pub", &[]);
    let before = now_nanos();
    publisher.publish("cell/r1/state", b"zero".to_vec(), QoS::AtMostOnce, false).unwrap();
    publisher.publish("cell/r1/state", b"one".to_vec(), QoS::AtLeastOnce, false).unwrap();
    let (t0, p0, a0) = next_message(&events, WAIT).expect("QoS 0 message");
    let (t1, p1, a1) = next_message(&events, WAIT).expect("QoS 1 message");
    let after = now_nanos();
    assert_eq!((t0.as_str(), p0.as_slice(), t1.as_str(), p1.as_slice()), ("cell/r1/state", &b"zero"[..], "cell/r1/state", &b"one"[..]));
    assert!(before <= a0 && a0 <= a1 && a1 <= after, "arrival stamps {a0} {a1} outside [{before}, {after}]");
    assert!(subscriber.stats().received >= 2);
    std::thread::sleep(Duration::from_millis(200));
    let stats = publisher.stats();
    assert_eq!((stats.published, stats.acked, stats.dropped_full, stats.queued_offline), (2, 1, 0, 0), "{stats:?}");
}

#[test]
fn a_late_subscriber_sees_the_retained_state() {
    let broker = broker();
    let (publisher, _) = link(broker.addr(), "scanner", &[]);
    publisher.publish("scanner1/state", br#"{"mode":"idle"}"#.to_vec(), QoS::AtLeastOnce, true).unwrap();
    publisher.publish("scanner1/state", br#"{"mode":"capturing"}"#.to_vec(), QoS::AtLeastOnce, true).unwrap();
    std::thread::sleep(Duration::from_millis(300));
    let (_late, events) = link(broker.addr(), "late", &["scanner1/state"]);
    let (topic, payload, _) = next_message(&events, WAIT).expect("the retained state");
    assert_eq!((topic.as_str(), payload.as_slice()), ("scanner1/state", &br#"{"mode":"capturing"}"#[..]));
}

#[test]
fn users_and_passwords_are_checked_by_the_broker() {
    let users = [("scanner".to_string(), "s3cret".to_string())];
    let broker = swath_mqtt::EmbeddedBroker::start_with_users("127.0.0.1:0".parse().unwrap(), &users).unwrap();
    let port = broker.addr().port();
    let good = swath_mqtt::BrokerUrl::parse(&format!("mqtt://scanner:s3cret@127.0.0.1:{port}")).unwrap();
    let (ok, _) = Link::connect(LinkConfig::new(good, "good")).unwrap();
    assert_eq!(ok.wait_ready(WAIT), Ready::Connected);
    let config =
        LinkConfig { username: Some("scanner".into()), password: Some("wrong".into()), ..LinkConfig::new(url_of(broker.addr()), "bad") };
    let (bad, events) = Link::connect(config).unwrap();
    // rumqttd closes the socket without a ConnAck: that is no definite refusal to the link
    // (a broker going down looks the same), so the wait runs out (Mosquitto's ConnAck refusal
    // ends it at once: swath-testdata's link_mosquitto).
    assert_eq!(bad.wait_ready(Duration::from_millis(600)), Ready::TimedOut);
    let (event, _) = wait_for(&events, WAIT, |e| matches!(e, LinkEvent::Disconnected { .. })).expect("a refusal");
    assert!(!bad.is_connected(), "{event:?}");
    assert!(
        bad.stats().last_error.is_some_and(|e| e.contains("refused") || e.contains("closed") || e.contains("I/O")),
        "{:?}",
        bad.stats()
    );
}

#[test]
fn dropping_a_link_sends_what_it_queued_first() {
    let broker = broker();
    let (_observer, observed) = link(broker.addr(), "observer-drop", &["r3/state"]);
    let (robot, _) = link(broker.addr(), "dropme", &[]);
    assert_eq!(link_threads("mqtt-link-dropm"), 1);
    for seq in 0..200u32 {
        robot.publish("r3/state", seq.to_string().into_bytes(), QoS::AtLeastOnce, false).unwrap();
    }
    drop(robot);
    let seen: Vec<u32> =
        (0..200).map_while(|_| next_message(&observed, WAIT).map(|(_, p, _)| String::from_utf8(p).unwrap().parse().unwrap())).collect();
    assert_eq!(seen, (0..200).collect::<Vec<_>>());
    // And its thread has stopped.
    let deadline = std::time::Instant::now() + WAIT;
    while link_threads("mqtt-link-dropm") > 0 && std::time::Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(20));
    }
    assert_eq!(link_threads("mqtt-link-dropm"), 0, "the link's thread outlived it");
}

/// Threads of this process whose name starts with `prefix` (Linux: /proc/self/task/*/comm,
/// names cut to 15 bytes).
fn link_threads(prefix: &str) -> usize {
    std::fs::read_dir("/proc/self/task")
        .map(|tasks| {
            tasks
                .filter_map(|t| std::fs::read_to_string(t.ok()?.path().join("comm")).ok())
                .filter(|name| name.trim_end().starts_with(prefix))
                .count()
        })
        .unwrap_or(0)
}
