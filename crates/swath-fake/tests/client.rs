//! swath-devices' SCIP client against the fake over loopback TCP: the connect sequence, a
//! counted stream, the clock mapping and the profile frame, judged against scans whose every
//! range is known by construction (not against the codec).
#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use std::net::SocketAddr;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use swath_devices::hokuyo::params::SensorParameters;
use swath_devices::hokuyo::Client;
use swath_fake::clock::DeviceClock;
use swath_fake::hokuyo::{bind, serve, FakeHokuyo, Measured, Scans};

/// Scan `k`: step `i` at `2000 + k + i` mm, intensity `3 i`.
struct Known;

impl Scans for Known {
    fn scan(&self, index: u64) -> Measured {
        Measured { ranges_mm: (0..751).map(|i| 2000 + index as u32 + i).collect(), intensity: (0..751).map(|i| 3 * i).collect() }
    }
}

fn params() -> SensorParameters {
    SensorParameters {
        model: "UHG-08LX".into(),
        dmin_mm: 100,
        dmax_mm: 8000,
        steps_per_turn: 1000,
        first_step: 0,
        last_step: 750,
        front_step: 375,
        scan_rpm: 900,
    }
}

#[test]
fn the_client_streams_known_scans_with_host_stamps() {
    let listener = bind(SocketAddr::from(([127, 0, 0, 1], 0))).unwrap();
    let addr = listener.local_addr().unwrap();
    let stop = Arc::new(AtomicBool::new(false));
    let fake = Arc::new(FakeHokuyo { params: params(), scans: Arc::new(Known), clock: DeviceClock::new(0) });
    let server = {
        let stop = stop.clone();
        std::thread::spawn(move || serve(listener, fake, stop))
    };
    let mut client = Client::connect_tcp(&addr.to_string(), Duration::from_secs(5)).unwrap();
    assert_eq!(client.start(5).unwrap(), &params());
    let clock = *client.clock().unwrap();
    assert!(clock.rms_ns < 5e6, "TM1 pairs scatter {} ns about the fit", clock.rms_ns);
    client.stream(true, 3).unwrap();
    let period_ms = 60_000.0 / 900.0;
    for left in [2u8, 1, 0] {
        let s = client.next_scan().unwrap();
        assert_eq!(s.remaining, left);
        assert!(!s.clock_jump);
        let index = (s.scan.device_ms as f64 / period_ms).round() as u32;
        assert_eq!(s.scan.ranges_mm, (0..751).map(|i| 2000 + index + i).collect::<Vec<_>>());
        let lag_ms = (s.arrival_ns - s.host_ns) as f64 / 1e6;
        assert!((-2.0..period_ms + 20.0).contains(&lag_ms), "a scan arrives after its exposure, within a period: {lag_ms} ms");
        let p = client.to_profile(&s, 0).unwrap();
        // Straight ahead (step 375) along +Z, 90° left (step 625) along +X.
        assert!((p.z_mm[375] - (2375 + index) as f32).abs() < 1e-3 && p.x_mm[375].abs() < 1e-3);
        assert!((p.x_mm[625] - (2625 + index) as f32).abs() < 1e-2 && p.z_mm[625].abs() < 1e-2);
        assert_eq!(p.intensity.as_ref().unwrap()[10], 30);
    }
    client.stop().unwrap();
    stop.store(true, Ordering::Relaxed);
    server.join().unwrap().unwrap();
}

#[test]
fn a_device_that_is_not_there_is_a_clear_error() {
    let listener = bind(SocketAddr::from(([127, 0, 0, 1], 0))).unwrap();
    let addr = listener.local_addr().unwrap();
    drop(listener);
    let err = Client::connect_tcp(&addr.to_string(), Duration::from_secs(1)).err().unwrap().to_string();
    assert!(err.contains(&format!("connecting to {addr}")), "{err}");
}
