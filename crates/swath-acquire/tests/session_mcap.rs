//! Sessions: MCAP round trip is bit-exact and replays to the same cloud; damaged files give
//! clear errors.

use std::io::Cursor;

use swath_acquire::session::{read_session, read_session_bytes, session_to_bytes, write_session, Session, SessionMeta, Truth};
use swath_acquire::{build_cloud, AcquireConfig, Error};
use swath_cell::CellConfig;
use swath_cloud::Profile;
use swath_geom::pose::{values_from_iso, Convention};
use swath_geom::Iso3;

fn sample_session() -> Session {
    let cell = CellConfig { time_offset_ms: 3.25, ..CellConfig::default() };
    let profiles: Vec<Profile> = (0..40u64)
        .map(|i| {
            let x: Vec<f32> = (0..64).map(|c| -32.0 + c as f32 * 1.0 / 3.0 + i as f32 * 1e-3).collect();
            let z: Vec<f32> = (0..64).map(|c| if (c + i) % 9 == 0 { f32::NAN } else { 150.0 + (c as f32 * 0.37).sin() }).collect();
            let mut p = Profile::new(-2_000_000 + i as i64 * 2_000_000, 1000 + i, x, z).expect("a valid profile");
            p.intensity = Some((0..64).map(|c| (c * 97 + i as u16) % 4096).collect());
            if i % 2 == 0 {
                p.width = Some(vec![3; 64]);
            }
            p
        })
        .collect();
    let poses: Vec<(i64, Iso3)> = (0..25)
        .map(|k| {
            let f = k as f64;
            (
                -4_000_000 + k * 4_000_000,
                Iso3::new(
                    nalgebra::Vector3::new(1000.0 + f / 3.0, 0.1 * f, 600.0),
                    nalgebra::Vector3::new(std::f64::consts::PI, 0.01 * f, 0.0),
                ),
            )
        })
        .collect();
    let pose_values = poses.iter().map(|(_, p)| values_from_iso(Convention::Kuka, p)).collect();
    let truth = Truth {
        scene: "plane".into(),
        mesh: Some("scenes/plane.stl".into()),
        base_from_sensor: profiles.iter().map(|p| Iso3::translation(p.stamp_nanos as f64 * 1e-7, 1.0 / 3.0, 500.0)).collect(),
        exposure_nanos: profiles.iter().map(|p| p.stamp_nanos + 150_000).collect(),
    };
    Session {
        cell_toml: cell.to_toml_string().expect("the default cell writes"),
        profiles,
        poses,
        pose_values,
        truth: Some(truth),
        meta: SessionMeta {
            name: "unit".into(),
            created: "2026-12-12T11:00:00Z".into(),
            robot_convention: Some(Convention::Kuka),
            notes: "test".into(),
        },
    }
}

fn f32_bits(v: &[f32]) -> Vec<u32> {
    v.iter().map(|f| f.to_bits()).collect()
}

fn iso_bits(p: &Iso3) -> Vec<u64> {
    p.translation.vector.iter().chain(p.rotation.coords.iter()).map(|v| v.to_bits()).collect()
}

#[test]
fn session_round_trip_is_bit_exact_and_replays_to_the_same_cloud() {
    let session = sample_session();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("capture.mcap");
    write_session(&path, &session).unwrap();
    let back = read_session(&path).unwrap();

    assert_eq!(back.cell_toml, session.cell_toml);
    assert_eq!(back.meta, session.meta);
    assert_eq!(back.profiles.len(), session.profiles.len());
    for (a, b) in session.profiles.iter().zip(&back.profiles) {
        assert_eq!((a.stamp_nanos, a.seq), (b.stamp_nanos, b.seq));
        assert_eq!(f32_bits(&a.x_mm), f32_bits(&b.x_mm));
        assert_eq!(f32_bits(&a.z_mm), f32_bits(&b.z_mm), "NaN payloads included");
        assert_eq!((&a.intensity, &a.width), (&b.intensity, &b.width));
    }
    assert_eq!(back.poses.len(), session.poses.len());
    for ((s0, p0), (s1, p1)) in session.poses.iter().zip(&back.poses) {
        assert_eq!(s0, s1);
        assert_eq!(iso_bits(p0), iso_bits(p1));
    }
    // Row by row, so a lost, extra or shortened row fails (flattening would hide a re-split).
    let value_bits = |v: &Vec<Vec<f64>>| v.iter().map(|row| row.iter().map(|x| x.to_bits()).collect::<Vec<_>>()).collect::<Vec<_>>();
    assert_eq!(back.pose_values.len(), session.pose_values.len());
    assert_eq!(value_bits(&back.pose_values), value_bits(&session.pose_values));
    let (t0, t1) = (session.truth.as_ref().unwrap(), back.truth.as_ref().unwrap());
    assert_eq!((&t0.scene, &t0.mesh, &t0.exposure_nanos), (&t1.scene, &t1.mesh, &t1.exposure_nanos));
    assert_eq!(t1.base_from_sensor.len(), t0.base_from_sensor.len(), "true poses");
    assert_eq!(t1.base_from_sensor.iter().map(iso_bits).collect::<Vec<_>>(), t0.base_from_sensor.iter().map(iso_bits).collect::<Vec<_>>());

    let cell = CellConfig::from_toml_str(&back.cell_toml, "replay").unwrap();
    let config = AcquireConfig::from_cell(&cell);
    assert_eq!(config.time_offset_nanos, 3_250_000);
    let (live, live_report) = build_cloud(&session.profiles, &session.poses, &config).unwrap();
    let (replay, replay_report) = build_cloud(&back.profiles, &back.poses, &config).unwrap();
    let bits = |c: &swath_cloud::PointCloud| c.positions.iter().flat_map(|p| p.map(f32::to_bits)).collect::<Vec<_>>();
    assert_eq!(bits(&live), bits(&replay));
    assert_eq!(live_report, replay_report);
    assert!(live_report.posed > 30, "the sample actually maps most rows: {live_report:?}");
}

#[test]
fn session_declares_foxglove_schemas_and_json_encoding() {
    let bytes = session_to_bytes(&sample_session()).unwrap();
    let mut seen = std::collections::BTreeMap::new();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        assert_eq!(m.channel.message_encoding, "json");
        let schema = m.channel.schema.as_ref().unwrap();
        assert_eq!(schema.encoding, "jsonschema");
        serde_json::from_slice::<serde_json::Value>(&m.data).unwrap();
        *seen.entry((m.channel.topic.clone(), schema.name.clone())).or_insert(0) += 1;
    }
    assert_eq!(seen[&("/profiler/points".to_string(), "foxglove.PointCloud".to_string())], 40);
    assert_eq!(seen[&("/robot/pose".to_string(), "foxglove.PoseInFrame".to_string())], 25);
    assert_eq!(seen[&("/tf".to_string(), "foxglove.FrameTransform".to_string())], 25 + 2);
    assert_eq!(seen[&("/swath/profile".to_string(), "swath.Profile".to_string())], 40);
}

#[test]
fn foxglove_point_cloud_holds_the_profile_in_metres() {
    let session = sample_session();
    let bytes = session_to_bytes(&session).unwrap();
    let first = mcap::MessageStream::new(&bytes).unwrap().map(|m| m.unwrap()).find(|m| m.channel.topic == "/profiler/points").unwrap();
    let v: serde_json::Value = serde_json::from_slice(&first.data).unwrap();
    use base64::Engine as _;
    let data = base64::engine::general_purpose::STANDARD.decode(v["data"].as_str().unwrap()).unwrap();
    assert_eq!(v["point_stride"], 16);
    assert_eq!(data.len(), 64 * 16);
    let f = |i: usize| f32::from_le_bytes(data[i * 4..i * 4 + 4].try_into().unwrap());
    let p = &session.profiles[0];
    assert_eq!(f(4), p.x_mm[1] / 1000.0);
    assert_eq!(f(4 + 2), p.z_mm[1] / 1000.0);
    assert!(f(2).is_nan(), "sample 0 is invalid and stays NaN");
    assert_eq!(f(4 + 3), f32::from(p.intensity.as_ref().unwrap()[1]));
}

#[test]
fn truncated_or_corrupt_sessions_give_clear_errors() {
    let bytes = session_to_bytes(&sample_session()).unwrap();
    for cut in [0, 5, 8, 100, bytes.len() / 3, bytes.len() / 2, bytes.len() - 30, bytes.len() - 1] {
        let err = read_session_bytes(&bytes[..cut], "cut.mcap").unwrap_err();
        assert!(matches!(err, Error::Mcap { .. } | Error::Session { .. }), "cut at {cut}: {err}");
        assert!(err.to_string().contains("cut.mcap"), "{err}");
    }
    let mut flipped = bytes.clone();
    let middle = flipped.len() / 2;
    flipped[middle] ^= 0x5a;
    assert!(read_session_bytes(&flipped, "flip.mcap").is_err(), "a flipped byte inside a chunk fails its CRC");
    let err = read_session_bytes(b"not an mcap file at all", "text.mcap").unwrap_err();
    assert!(matches!(err, Error::Mcap { .. }), "{err}");
}

#[test]
fn damage_anywhere_never_panics() {
    let bytes = session_to_bytes(&sample_session()).unwrap();
    let step = (bytes.len() / 300).max(1);
    let mut failures = 0;
    for at in (0..bytes.len()).step_by(step) {
        let mut damaged = bytes.clone();
        damaged[at] = damaged[at].wrapping_add(0x3b);
        failures += usize::from(read_session_bytes(&damaged, "damaged.mcap").is_err());
    }
    // Summary-section bytes (index, statistics) are not needed by the linear reader; data bytes are.
    assert!(failures > 300 / 2, "only {failures} of ~300 damaged copies were refused");
}

#[test]
fn an_mcap_without_swath_channels_is_not_a_session() {
    let mut cursor = Cursor::new(Vec::new());
    let mut w = mcap::Writer::new(&mut cursor).unwrap();
    w.finish().unwrap();
    drop(w);
    let err = read_session_bytes(cursor.get_ref(), "empty.mcap").unwrap_err();
    assert!(err.to_string().contains("not a Swath session"), "{err}");
}

#[test]
fn inconsistent_sessions_are_refused_when_written() {
    let mut s = sample_session();
    s.truth.as_mut().unwrap().exposure_nanos.pop();
    assert!(matches!(session_to_bytes(&s), Err(Error::BadInput(_))));
    let mut s = sample_session();
    s.cell_toml = "bogus_key = 1".into();
    assert!(session_to_bytes(&s).unwrap_err().to_string().contains("bogus_key"));
}
