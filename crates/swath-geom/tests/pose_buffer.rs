//! Pose buffer behaviour against analytic trajectories (independent maths).

use std::f64::consts::FRAC_PI_2;

use approx::assert_relative_eq;
use swath_geom::{Error, Iso3, PoseBuffer, PoseBufferConfig, UnitQuat, Vector3};

const MS: i64 = 1_000_000;

/// Constant linear velocity (mm/s) and constant angular rate about a fixed axis: the exact
/// pose at any time, which lerp + SLERP between samples must reproduce.
fn trajectory(stamp_nanos: i64) -> Iso3 {
    let t_s = stamp_nanos as f64 * 1e-9;
    let velocity_mm_s = Vector3::new(250.0, -40.0, 10.0);
    let axis = nalgebra::Unit::new_normalize(Vector3::new(0.3, -0.2, 1.0));
    let rate_rad_s = 0.8;
    let start = UnitQuat::from_euler_angles(0.1, -0.4, 2.0);
    Iso3::from_parts(
        (Vector3::new(500.0, 0.0, 300.0) + velocity_mm_s * t_s).into(),
        start * UnitQuat::from_axis_angle(&axis, rate_rad_s * t_s),
    )
}

fn buffer(config: PoseBufferConfig) -> PoseBuffer {
    PoseBuffer::new(config)
}

fn rz(angle: f64) -> UnitQuat {
    UnitQuat::from_axis_angle(&Vector3::z_axis(), angle)
}

fn filled(stamps: impl IntoIterator<Item = i64>, config: PoseBufferConfig) -> PoseBuffer {
    let mut b = buffer(config);
    for s in stamps {
        b.insert(s, trajectory(s));
    }
    b
}

#[test]
fn midpoint_of_rz0_and_rz90_is_rz45_with_mean_translation() {
    let mut b = buffer(PoseBufferConfig::default());
    b.insert(0, Iso3::from_parts(Vector3::new(0.0, 0.0, 0.0).into(), rz(0.0)));
    b.insert(10 * MS, Iso3::from_parts(Vector3::new(10.0, -20.0, 4.0).into(), rz(FRAC_PI_2)));
    let mid = b.query(5 * MS).expect("inside");
    // cos 45° = sin 45° = 1/√2: x ↦ (1/√2, 1/√2, 0).
    let h = 0.5_f64.sqrt();
    assert_relative_eq!(mid.rotation * Vector3::x(), Vector3::new(h, h, 0.0), epsilon = 1e-12);
    assert_relative_eq!(mid.translation.vector, Vector3::new(5.0, -10.0, 2.0), epsilon = 1e-12);
}

#[test]
fn interpolation_reproduces_constant_rate_motion() {
    let b = filled((0..=100).map(|i| i * MS), PoseBufferConfig::default());
    for s in [1, 333_333, 12_345_678, 50 * MS + 1, 99 * MS + 999_999] {
        let got = b.query(s).expect("inside");
        let want = trajectory(s);
        assert_relative_eq!(got.translation.vector, want.translation.vector, epsilon = 1e-9); // mm
        assert!(got.rotation.angle_to(&want.rotation) < 1e-12, "stamp {s}");
    }
}

#[test]
fn exact_stamps_return_the_stored_pose() {
    let b = filled((0..10).map(|i| i * MS), PoseBufferConfig::default());
    assert_eq!(b.query(7 * MS), Ok(trajectory(7 * MS)));
    assert_eq!(b.nearest(7 * MS), Ok(trajectory(7 * MS)));
}

#[test]
fn out_of_order_inserts_answer_like_in_order() {
    let n = 101_i64; // prime, so i ↦ 37·i mod n is a permutation
    let in_order = filled((0..n).map(|i| i * MS), PoseBufferConfig::default());
    let shuffled = filled((0..n).map(|i| (37 * i % n) * MS), PoseBufferConfig::default());
    assert_eq!(shuffled.len(), in_order.len());
    assert!(shuffled.iter().zip(in_order.iter()).all(|(a, b)| a == b));
    for s in (0..n * MS).step_by(777_777) {
        assert_eq!(shuffled.query(s), in_order.query(s), "stamp {s}");
    }
}

#[test]
fn duplicate_stamp_replaces_the_pose() {
    let mut b = buffer(PoseBufferConfig::default());
    b.insert(5, Iso3::translation(1.0, 0.0, 0.0));
    b.insert(9, Iso3::translation(3.0, 0.0, 0.0));
    b.insert(5, Iso3::translation(2.0, 0.0, 0.0));
    assert_eq!(b.len(), 2);
    assert_eq!(b.query(5), Ok(Iso3::translation(2.0, 0.0, 0.0)));
}

#[test]
fn gap_longer_than_allowed_is_an_error() {
    let config = PoseBufferConfig { max_gap_nanos: 20 * MS, ..PoseBufferConfig::default() };
    let b = filled([0, 10 * MS, 40 * MS, 50 * MS], config);
    assert!(b.query(5 * MS).is_ok());
    let expected = Error::Gap { stamp_nanos: 25 * MS, gap_nanos: 30 * MS, max_gap_nanos: 20 * MS };
    assert_eq!(b.query(25 * MS), Err(expected.clone()));
    assert_eq!(b.nearest(25 * MS), Err(expected));
}

#[test]
fn out_of_range_without_extrapolation() {
    let b = filled([10 * MS, 20 * MS], PoseBufferConfig::default());
    let expected = |stamp_nanos| Error::OutOfRange { stamp_nanos, first_nanos: 10 * MS, last_nanos: 20 * MS, max_extrapolation_nanos: 0 };
    assert_eq!(b.query(10 * MS - 1), Err(expected(10 * MS - 1)));
    assert_eq!(b.query(20 * MS + 1), Err(expected(20 * MS + 1)));
    assert_eq!(b.nearest(20 * MS + 1), Err(expected(20 * MS + 1)));
}

#[test]
fn bounded_extrapolation_continues_the_motion() {
    let config = PoseBufferConfig { max_extrapolation_nanos: 5 * MS, ..PoseBufferConfig::default() };
    let b = filled((10..=20).map(|i| i * MS), config);
    for s in [5 * MS, 8 * MS, 23 * MS, 25 * MS] {
        let got = b.query(s).expect("within extrapolation");
        let want = trajectory(s);
        assert_relative_eq!(got.translation.vector, want.translation.vector, epsilon = 1e-9); // mm
        assert!(got.rotation.angle_to(&want.rotation) < 1e-12, "stamp {s}");
    }
    assert_eq!(b.nearest(25 * MS), Ok(trajectory(20 * MS)));
    assert!(matches!(b.query(25 * MS + 1), Err(Error::OutOfRange { max_extrapolation_nanos, .. }) if max_extrapolation_nanos == 5 * MS));
    assert!(matches!(b.query(5 * MS - 1), Err(Error::OutOfRange { .. })));
}

#[test]
fn extrapolation_needs_two_poses() {
    let config = PoseBufferConfig { max_extrapolation_nanos: 5 * MS, ..PoseBufferConfig::default() };
    let b = filled([10 * MS], config);
    assert_eq!(b.query(10 * MS), Ok(trajectory(10 * MS)));
    assert_eq!(b.query(12 * MS), Err(Error::CannotExtrapolate { stamp_nanos: 12 * MS, pose_stamp_nanos: 10 * MS }));
}

#[test]
fn capacity_bounds_memory_and_counts_drops() {
    let capacity = 64;
    let config = PoseBufferConfig { capacity, ..PoseBufferConfig::default() };
    let mut b = buffer(config);
    for i in 0..(10 * capacity as i64) {
        b.insert(i * MS, trajectory(i * MS));
        assert!(b.len() <= capacity);
    }
    assert_eq!(b.len(), capacity);
    assert_eq!(b.dropped_count(), 9 * capacity as u64);
    assert_eq!(b.first_stamp(), Some(9 * capacity as i64 * MS));
    assert_eq!(b.last_stamp(), Some((10 * capacity as i64 - 1) * MS));
    // An insert older than everything held is the oldest, so it is the one dropped.
    b.insert(0, trajectory(0));
    assert_eq!(b.first_stamp(), Some(9 * capacity as i64 * MS));
    assert_eq!(b.dropped_count(), 9 * capacity as u64 + 1);
}

#[test]
fn empty_buffer_reports_the_stamp() {
    let b = buffer(PoseBufferConfig::default());
    assert!(b.is_empty());
    assert_eq!(b.first_stamp(), None);
    assert_eq!(b.query(42), Err(Error::EmptyBuffer { stamp_nanos: 42 }));
    assert_eq!(b.nearest(42), Err(Error::EmptyBuffer { stamp_nanos: 42 }));
}

#[test]
fn nearest_picks_the_closer_sample() {
    let b = filled([0, 10 * MS], PoseBufferConfig::default());
    assert_eq!(b.nearest(4 * MS), Ok(trajectory(0)));
    assert_eq!(b.nearest(5 * MS), Ok(trajectory(0))); // tie → earlier
    assert_eq!(b.nearest(6 * MS), Ok(trajectory(10 * MS)));
}

#[test]
fn extreme_stamps_do_not_overflow() {
    let mut b = buffer(PoseBufferConfig::default());
    b.insert(i64::MIN, Iso3::identity());
    b.insert(i64::MAX, Iso3::identity());
    assert!(matches!(b.query(0), Err(Error::Gap { gap_nanos: i64::MAX, .. })));
    let wide = PoseBufferConfig { max_gap_nanos: i64::MAX, ..PoseBufferConfig::default() };
    let mut b = buffer(wide);
    b.insert(i64::MIN, Iso3::translation(0.0, 0.0, 0.0));
    b.insert(i64::MAX, Iso3::translation(2.0, 0.0, 0.0));
    // Gap is 2⁶⁴ − 1 ns > i64::MAX, still refused rather than wrapped.
    assert!(matches!(b.query(0), Err(Error::Gap { .. })));
}

#[test]
fn segment_names_the_bracketing_poses_and_the_fraction_query_interpolates_with() {
    let config = PoseBufferConfig { max_extrapolation_nanos: 20 * MS, ..PoseBufferConfig::default() };
    let mut b = buffer(config);
    for k in 0..5 {
        b.insert(k * 20 * MS, trajectory(k * 20 * MS));
    }
    // Between samples 1 and 2, a quarter of the way.
    let s = b.segment(25 * MS).unwrap();
    assert_eq!((s.start.0, s.end.0), (20 * MS, 40 * MS));
    assert_relative_eq!(s.fraction, 0.25, epsilon = 1e-15);
    let interpolated = swath_geom::interpolate::interpolate(&s.start.1, &s.end.1, s.fraction);
    assert_eq!(interpolated, b.query(25 * MS).unwrap());
    // An exact stamp starts its segment; the newest pose ends the last one.
    let exact = b.segment(40 * MS).unwrap();
    assert_eq!((exact.start.0, exact.end.0, exact.fraction), (40 * MS, 60 * MS, 0.0));
    let newest = b.segment(80 * MS).unwrap();
    assert_eq!((newest.start.0, newest.end.0, newest.fraction), (60 * MS, 80 * MS, 1.0));
    // Extrapolation uses the end segments, with a fraction outside [0, 1].
    let before = b.segment(-10 * MS).unwrap();
    assert_eq!((before.start.0, before.end.0, before.fraction), (0, 20 * MS, -0.5));
    let after = b.segment(90 * MS).unwrap();
    assert_eq!((after.start.0, after.fraction), (60 * MS, 1.5));
    // The same limits as query.
    assert!(matches!(b.segment(101 * MS), Err(Error::OutOfRange { .. })));
    let mut single = buffer(config);
    single.insert(0, trajectory(0));
    assert!(matches!(single.segment(0), Err(Error::CannotExtrapolate { .. })));
}
