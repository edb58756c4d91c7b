//! The embedded broker's memory stays bounded under a steady stream (issue 9 item 5): rumqttd
//! keeps each subscription filter's messages in an in-memory log, and with a log too large for
//! the stream `swath serve`'s RSS grew by every robot state it carried. One test in this file,
//! so the process's RSS is the broker's and this test's alone.

mod common;

use common::{broker, link};
use std::sync::mpsc::Receiver;
use std::time::{Duration, Instant};
use swath_mqtt::{Link, LinkEvent, QoS};

/// One message: a robot state is ~300 B; 8 KiB moves the same bytes as a long soak in seconds.
const PAYLOAD: usize = 8 * 1024;
/// Messages per batch; the publisher waits until the subscriber has them all.
const BATCH: usize = 100;

/// Resident set of this process, MB (Linux /proc).
fn rss_mb() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status (Linux)");
    let kb: f64 = status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .expect("a VmRSS line")
        .trim()
        .trim_end_matches("kB")
        .trim()
        .parse()
        .expect("VmRSS in kB");
    kb / 1024.0
}

/// Publishes `batches` × [`BATCH`] messages on `topic` and waits for each batch at the subscriber.
fn stream(publisher: &Link, events: &Receiver<LinkEvent>, topic: &str, batches: usize) {
    let payload = vec![b'x'; PAYLOAD];
    for _ in 0..batches {
        for _ in 0..BATCH {
            publisher.publish(topic, payload.clone(), QoS::AtLeastOnce, false).expect("publish");
        }
        let deadline = Instant::now() + Duration::from_secs(10);
        let mut got = 0;
        while got < BATCH {
            let left = deadline.checked_duration_since(Instant::now()).expect("the subscriber got a batch within 10 s");
            if let LinkEvent::Message { payload, .. } = events.recv_timeout(left).expect("the subscriber got a batch within 10 s") {
                assert_eq!(payload.len(), PAYLOAD);
                got += 1;
            }
        }
    }
}

#[test]
fn the_embedded_broker_does_not_keep_what_it_delivered() {
    let broker = broker();
    let (_subscriber, events) = link(broker.addr(), "sub", &["cell/robot/state"]);
    let (publisher, _) = link(broker.addr(), "pub", &[]);
    // Warm-up: 8 MB through the broker fills its log for the filter and the allocator's pools.
    stream(&publisher, &events, "cell/robot/state", 10);
    let before = rss_mb();
    // 48 MB more: with rumqttd's log at 100 MB × 10 segments per filter (the setting before)
    // RSS grew by about that much; with 256 KiB × 4 it stays within a few MB.
    stream(&publisher, &events, "cell/robot/state", 60);
    let after = rss_mb();
    let growth = after - before;
    eprintln!("broker memory: RSS {before:.1} MB after 8 MB warm-up, {after:.1} MB after 48 MB more (+{growth:.1} MB)");
    assert!(growth < 8.0, "RSS grew {growth:.1} MB while 48 MB passed through the broker");
}
