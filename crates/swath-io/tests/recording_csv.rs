//! Plain-text recordings: profile CSV and pose CSV, round trips and malformed input.

use swath_cloud::Profile;
use swath_geom::pose::Convention;
use swath_geom::Iso3;
use swath_io::recording::{parse_pose_csv, parse_profile_csv, write_pose_csv, write_profile_csv};
use swath_io::{Error, Location};

fn line_of(err: &Error) -> Option<usize> {
    match err {
        Error::Malformed { at: Location::Line(l), .. } => Some(*l),
        _ => None,
    }
}

#[test]
fn profile_csv_with_header_nan_and_empty_fields() {
    let text = "t_ns,seq,x0,z0,x1,z1,x2,z2\n\
                1000,7, -1.5, 200.25, NaN, NaN, 2.5, 201\n\
                # a comment\n\
                \n\
                2000,8,-1.5,200.5,,,2.5,201.5\n";
    let profiles = parse_profile_csv(text.as_bytes(), "p.csv").unwrap();
    assert_eq!(profiles.len(), 2);
    assert_eq!((profiles[0].stamp_nanos, profiles[0].seq), (1000, 7));
    assert_eq!(profiles[0].x_mm[0], -1.5);
    assert_eq!(profiles[0].z_mm[0], 200.25);
    assert!(!profiles[0].is_valid(1) && !profiles[1].is_valid(1), "NaN and empty are invalid samples");
    assert_eq!(profiles[1].z_mm[2], 201.5);
    assert_eq!(profiles[1].len(), 3, "the invalid sample keeps its place");
}

#[test]
fn profile_csv_without_header_is_accepted() {
    let profiles = parse_profile_csv(b"5,1,0,1\n6,2,0,2\n", "p").unwrap();
    assert_eq!(profiles.iter().map(|p| p.z_mm[0]).collect::<Vec<_>>(), vec![1.0, 2.0]);
}

#[test]
fn profile_csv_round_trip_is_bit_exact() {
    let x: Vec<f32> = (0..50).map(|i| -25.0 + i as f32 * 1.0 / 3.0).collect();
    let z: Vec<f32> = (0..50).map(|i| if i % 7 == 0 { f32::NAN } else { 300.0 + (i as f32).sin() * 0.1234567 }).collect();
    let profiles: Vec<Profile> =
        (0..4).map(|r| Profile::new(1_700_000_000_000_000_000 + r * 4_000_000, r as u64, x.clone(), z.clone()).unwrap()).collect();
    let back = parse_profile_csv(write_profile_csv(&profiles).as_bytes(), "rt").unwrap();
    assert_eq!(back.len(), profiles.len());
    for (a, b) in profiles.iter().zip(&back) {
        assert_eq!((a.stamp_nanos, a.seq), (b.stamp_nanos, b.seq));
        let bits = |v: &[f32]| v.iter().map(|f| if f.is_nan() { u32::MAX } else { f.to_bits() }).collect::<Vec<_>>();
        assert_eq!(bits(&a.x_mm), bits(&b.x_mm));
        assert_eq!(bits(&a.z_mm), bits(&b.z_mm));
    }
}

#[test]
fn malformed_profile_lines_are_reported_with_their_line() {
    let cases: [(&str, usize, &str); 6] = [
        ("t_ns,seq,x0,z0\n1,0,1,2\nabc,1,1,2\n", 3, "t_ns"),
        ("1,0,1,2\n2,-4,1,2\n", 2, "sequence"),
        ("1,0,1,2\n2,1,1\n", 2, "pairs"),
        ("1,0,1,2\n2,1,1,2,3,4\n", 2, "1 samples like line 1"),
        ("1,0,1,zz\n", 1, "'zz'"),
        ("1,0,1,inf\n", 1, "finite"),
    ];
    for (text, line, needle) in cases {
        let err = parse_profile_csv(text.as_bytes(), "bad.csv").unwrap_err();
        assert_eq!(line_of(&err), Some(line), "{text:?}: {err}");
        let msg = err.to_string();
        assert!(msg.contains(needle) && msg.contains("bad.csv"), "{text:?}: {msg}");
    }
    assert!(matches!(parse_profile_csv(&[0x31, 0xff, 0x2c], "bin"), Err(Error::Malformed { at: Location::Byte(1), .. })));
}

#[test]
fn kuka_pose_csv_matches_independent_rotation() {
    // A = 90°, B = 0, C = 0: Rz(90°) maps x → y.
    let text = "t_ns,X,Y,Z,A,B,C\n10,100,200,300,90,0,0\n20,100,200,310,0,0,180\n";
    let poses = parse_pose_csv(text.as_bytes(), "poses.csv", Convention::Kuka).unwrap();
    assert_eq!(poses.len(), 2);
    assert_eq!(poses[0].0, 10);
    let x_axis = poses[0].1.rotation * nalgebra::Vector3::x();
    assert!((x_axis - nalgebra::Vector3::y()).norm() < 1e-12);
    assert_eq!(poses[0].1.translation.vector, nalgebra::Vector3::new(100.0, 200.0, 300.0));
    let z_axis = poses[1].1.rotation * nalgebra::Vector3::z(); // C = 180°: Rx(π) flips z
    assert!((z_axis + nalgebra::Vector3::z()).norm() < 1e-12);
}

#[test]
fn pose_csv_round_trip_in_every_convention() {
    let poses: Vec<(i64, Iso3)> = (0..5)
        .map(|i| {
            let f = i as f64;
            (
                i * 4_000_000,
                Iso3::new(nalgebra::Vector3::new(900.0 + f, -50.0 * f, 400.0), nalgebra::Vector3::new(0.1 * f, -0.2, 0.3 + 0.05 * f)),
            )
        })
        .collect();
    for convention in Convention::ALL {
        let back = parse_pose_csv(write_pose_csv(&poses, convention).as_bytes(), "rt", convention).unwrap();
        assert_eq!(back.len(), poses.len(), "{convention:?}");
        for ((s0, p0), (s1, p1)) in poses.iter().zip(&back) {
            assert_eq!(s0, s1);
            let d = (p0.to_homogeneous() - p1.to_homogeneous()).abs().max();
            assert!(d < 1e-9, "{convention}: {d} mm");
        }
    }
}

#[test]
fn malformed_pose_lines_are_reported_with_their_line() {
    let err = parse_pose_csv(b"0,1,2,3,0,0,0\n5,1,2,3,0,0\n", "p.csv", Convention::Kuka).unwrap_err();
    assert_eq!(line_of(&err), Some(2), "{err}");
    assert!(err.to_string().contains("6 kuka values"), "{err}");
    let err = parse_pose_csv(b"0,1,2,3,0,0,0\n\n7.5,1,2,3,0,0,0\n", "p.csv", Convention::Kuka).unwrap_err();
    assert_eq!(line_of(&err), Some(3), "{err}");
    let err = parse_pose_csv(b"0,1,2,3,0,0,0,0\n", "q.csv", Convention::Abb).unwrap_err();
    assert!(err.to_string().contains("quaternion"), "a zero quaternion is rejected: {err}");
    let err = parse_pose_csv(b"0,1,2,NaN,0,0,0\n", "n.csv", Convention::Kuka).unwrap_err();
    assert_eq!(line_of(&err), Some(1), "{err}");
}
