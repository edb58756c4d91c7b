//! A dropped connection mid-stream: a TCP proxy between the robot's link and the broker is cut
//! for 1.5 s and restored (what a broker restart or a network outage looks like to a client).
//! The link must reconnect within 5 s of the broker coming back, subscribe again, and deliver
//! every QoS 1 message published while offline, in order, none lost.

mod common;

use common::{broker, link, next_message, url_of, wait_for, Proxy};
use std::time::{Duration, Instant};
use swath_mqtt::{Link, LinkConfig, LinkEvent, QoS};

#[test]
fn an_outage_mid_stream_loses_nothing_and_keeps_order() {
    let broker = broker();
    let proxy = Proxy::start(broker.addr());
    let (observer, observed) = link(broker.addr(), "observer", &["r1/state"]);
    let config = LinkConfig::new(url_of(proxy.addr), "robot").subscribe("r1/cmd", QoS::AtLeastOnce);
    let (robot, robot_events) = Link::connect(config).unwrap();
    assert!(robot.wait_connected(Duration::from_secs(5)));

    // The robot streams states at ~200 Hz (seq 0..N) on its own thread while the proxy is cut
    // for `outage` and restored; this thread watches the robot's link events as they come.
    const N: u64 = 600;
    let outage = Duration::from_millis(1500);
    let start = Instant::now();
    let (restored_at, back_after) = std::thread::scope(|scope| {
        let streamer = scope.spawn(|| {
            let mut cut_at = None;
            let mut restored_at = None;
            for seq in 0..N {
                robot.publish("r1/state", format!("{{\"seq\":{seq}}}").into_bytes(), QoS::AtLeastOnce, false).unwrap();
                if seq == 150 {
                    proxy.cut();
                    cut_at = Some(Instant::now());
                }
                if cut_at.is_some_and(|t| t.elapsed() >= outage) && restored_at.is_none() {
                    proxy.restore();
                    restored_at = Some(Instant::now());
                }
                std::thread::sleep(Duration::from_millis(5));
            }
            restored_at.expect("the outage ended during the stream")
        });
        // Connected (the first connection), disconnected by the cut, connected again.
        let (_, before) = wait_for(&robot_events, Duration::from_secs(5), |e| matches!(e, LinkEvent::Disconnected { .. }))
            .expect("the robot link saw the cut");
        assert_eq!(before, [LinkEvent::Connected]);
        wait_for(&robot_events, Duration::from_secs(10), |e| *e == LinkEvent::Connected).expect("the robot link reconnected");
        let connected_again = Instant::now();
        let restored_at = streamer.join().unwrap();
        (restored_at, connected_again.saturating_duration_since(restored_at))
    });
    assert!(back_after < Duration::from_secs(5), "reconnected {back_after:?} after the restore");
    assert!(back_after <= Duration::from_secs(2), "reconnected {back_after:?} after the restore (backoff ≤ 1 s)");
    let _ = restored_at;
    let stats = robot.stats();
    assert_eq!((stats.reconnects, stats.dropped_full), (1, 0), "{stats:?}");
    assert!(stats.queued_offline > 100, "{stats:?}");

    // Every state arrives; first occurrences in order (QoS 1 may repeat the ones in flight).
    let mut first_seen = Vec::new();
    let mut repeats = 0;
    let deadline = Instant::now() + Duration::from_secs(10);
    while (first_seen.len() as u64) < N && Instant::now() < deadline {
        let Some((_, payload, _)) = next_message(&observed, Duration::from_secs(5)) else { break };
        let value: serde_json::Value = serde_json::from_slice(&payload).unwrap();
        let seq = value["seq"].as_u64().unwrap();
        if first_seen.contains(&seq) {
            repeats += 1;
        } else {
            first_seen.push(seq);
        }
    }
    let expected: Vec<u64> = (0..N).collect();
    assert_eq!(first_seen, expected, "lost or reordered states ({} received, {repeats} repeats)", first_seen.len());
    assert!(repeats <= 100, "{repeats} repeats");
    assert_eq!(observer.stats().reconnects, 0);

    // Subscribed again: a command published now reaches the robot.
    let (commander, _) = link(broker.addr(), "commander", &[]);
    commander.publish("r1/cmd", br#"{"command":"Status","id":"1"}"#.to_vec(), QoS::AtLeastOnce, false).unwrap();
    let (topic, _, _) = next_message(&robot_events, Duration::from_secs(5)).expect("the command after the reconnect");
    assert_eq!(topic, "r1/cmd");
    eprintln!(
        "outage {outage:?}: reconnected {back_after:?} after the restore, {} queued offline, {} resent, {repeats} repeats, {:?} total",
        stats.queued_offline,
        stats.resent,
        start.elapsed()
    );
}

/// Publishes in flight when the connection drops (sent, never acknowledged: the network stalled
/// first) are sent again after the reconnect. rumqttc alone would discard them, since the broker
/// keeps no session for a clean-session client.
#[test]
fn publishes_in_flight_at_a_drop_are_sent_again() {
    let broker = broker();
    let proxy = Proxy::start(broker.addr());
    let (_observer, observed) = link(broker.addr(), "observer-stall", &["r2/state"]);
    let (robot, robot_events) = link(proxy.addr, "robot-stall", &[]);
    for seq in 0..20u64 {
        robot.publish("r2/state", format!("{seq}").into_bytes(), QoS::AtLeastOnce, false).unwrap();
    }
    let mut seen = Vec::new();
    while seen.len() < 20 {
        let (_, payload, _) = next_message(&observed, Duration::from_secs(5)).expect("the states before the stall");
        seen.push(String::from_utf8(payload).unwrap().parse::<u64>().unwrap());
    }
    // Their acknowledgements come back through the proxy too: wait for all 20 before the stall,
    // or the ones still on their way would (rightly, QoS 1 is at-least-once) be sent again.
    let deadline = Instant::now() + Duration::from_secs(5);
    while robot.stats().acked < 20 && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(5));
    }
    assert_eq!(robot.stats().acked, 20, "the states before the stall were acknowledged");
    proxy.stall();
    for seq in 20..50u64 {
        robot.publish("r2/state", format!("{seq}").into_bytes(), QoS::AtLeastOnce, false).unwrap();
    }
    std::thread::sleep(Duration::from_millis(300)); // handed to rumqttc, written, held by the proxy
    let acked_before_cut = robot.stats().acked;
    proxy.cut();
    std::thread::sleep(Duration::from_millis(300));
    proxy.restore();
    wait_for(&robot_events, Duration::from_secs(5), |e| matches!(e, LinkEvent::Disconnected { .. })).expect("the drop");
    wait_for(&robot_events, Duration::from_secs(5), |e| *e == LinkEvent::Connected).expect("the reconnect");
    while seen.len() < 50 {
        let Some((_, payload, _)) = next_message(&observed, Duration::from_secs(5)) else { break };
        seen.push(String::from_utf8(payload).unwrap().parse::<u64>().unwrap());
    }
    assert_eq!(seen, (0..50).collect::<Vec<_>>(), "lost or reordered");
    // The last acknowledgements may still be on their way.
    let deadline = Instant::now() + Duration::from_secs(2);
    while robot.stats().acked < 50 && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(10));
    }
    let stats = robot.stats();
    assert_eq!(acked_before_cut, 20, "the stalled publishes were not acknowledged before the cut: {stats:?}");
    assert_eq!(stats.resent, 30, "{stats:?}");
    assert_eq!(stats.acked, 50, "{stats:?}");
}
