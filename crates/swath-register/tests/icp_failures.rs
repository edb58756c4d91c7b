//! Bad input and untrustworthy results: clear errors carrying their figures, never a panic or
//! a wrong pose. Synthetic clouds (independent geometry), so these run in milliseconds.

#![allow(clippy::unwrap_used)] // a test (and its simulation helpers) reports failure by panicking

use nalgebra::Isometry3;
use swath_cloud::PointCloud;
use swath_register::{icp, information_matrix, Error, IcpOptions, Kernel, Method};

/// Points on three faces of a 20 mm box corner, 0.5 mm apart (well constrained).
fn corner() -> PointCloud {
    let mut points = Vec::new();
    for i in 0..40 {
        for j in 0..40 {
            let (a, b) = (i as f32 * 0.5, j as f32 * 0.5);
            points.extend([[a, b, 0.0], [0.0, a, b], [b, 0.0, a]]);
        }
    }
    PointCloud::from_positions(points)
}

/// A 20 mm square of z = 0, 0.5 mm apart.
fn plane() -> PointCloud {
    PointCloud::from_positions((0..1600).map(|k| [(k % 40) as f32 * 0.5, (k / 40) as f32 * 0.5, 0.0]).collect())
}

fn shifted(cloud: &PointCloud, d: [f32; 3]) -> PointCloud {
    let mut out = cloud.clone();
    out.positions.iter_mut().for_each(|p| *p = [p[0] + d[0], p[1] + d[1], p[2] + d[2]]);
    out
}

#[test]
fn a_small_offset_on_the_corner_is_undone_by_every_method() {
    let target = corner();
    let source = shifted(&target, [0.1, -0.05, 0.08]);
    for method in [Method::PointToPlane, Method::Gicp, Method::PointToPoint] {
        let options = IcpOptions { method, kernel: Kernel::None, max_iterations: 100, ..IcpOptions::default() };
        let r = icp(&source, &target, &Isometry3::identity(), &options).unwrap();
        let t = r.target_from_source.translation.vector;
        assert!((t - nalgebra::Vector3::new(-0.1, 0.05, -0.08)).norm() < 1e-4, "{method:?}: {t}");
        assert!(r.rms_mm < 1e-4 && r.inlier_share > 0.99, "{method:?}: {r:?}");
    }
}

#[test]
fn disjoint_clouds_report_no_overlap() {
    let target = corner();
    let source = shifted(&target, [500.0, 0.0, 0.0]);
    let err = icp(&source, &target, &Isometry3::identity(), &IcpOptions::default()).unwrap_err();
    assert!(matches!(err, Error::TooLittleOverlap { inlier_share, .. } if inlier_share == 0.0), "{err}");
    assert!(err.to_string().contains("0.0 % of the source's points matched within 1 mm"), "{err}");
}

#[test]
fn a_partial_overlap_below_the_required_share_is_refused_with_the_figure() {
    let target = corner();
    // Keep a third of the target (one face) plus far-away copies of the rest as the source.
    let mut source = shifted(&target, [300.0, 0.0, 0.0]);
    source.positions.extend(corner().positions.iter().step_by(3));
    let options = IcpOptions { min_inlier_share: 0.5, ..IcpOptions::default() };
    match icp(&source, &target, &Isometry3::identity(), &options).unwrap_err() {
        Error::TooLittleOverlap { inlier_share, required, .. } => {
            assert!((inlier_share - 0.25).abs() < 0.01 && required == 0.5, "{inlier_share}");
        }
        other => panic!("{other}"),
    }
}

#[test]
fn a_single_plane_names_its_free_directions() {
    let target = plane();
    let source = shifted(&target, [0.0, 0.0, 0.05]);
    let err = icp(&source, &target, &Isometry3::identity(), &IcpOptions::default()).unwrap_err();
    match &err {
        Error::Degenerate { count, free } => {
            assert_eq!(*count, 3, "{free}");
            assert!(
                free.contains("rotation about (0.00, 0.00, 1.00)")
                    || free.contains("rotation about (-0.00, -0.00, 1.00)")
                    || free.contains("rotation about (0.00, 0.00, -1.00)")
                    || free.contains("rotation about (-0.00, -0.00, -1.00)"),
                "{free}"
            );
        }
        other => panic!("{other}"),
    }
}

#[test]
fn empty_and_nan_only_clouds_are_errors() {
    let target = corner();
    let empty = PointCloud::from_positions(Vec::new());
    let nan = PointCloud::from_positions(vec![[f32::NAN; 3]; 10]);
    for bad in [&empty, &nan] {
        let e = icp(bad, &target, &Isometry3::identity(), &IcpOptions::default()).unwrap_err();
        assert!(matches!(&e, Error::EmptyCloud { which } if which == "source"), "{e}");
        let e = icp(&target, bad, &Isometry3::identity(), &IcpOptions::default()).unwrap_err();
        assert!(matches!(&e, Error::EmptyCloud { which } if which == "target") || matches!(e, Error::Filter(_)), "{e}");
        assert!(information_matrix(bad, &target, &Isometry3::identity(), 1.0).is_err());
    }
    // NaN points among good ones are skipped, not matched.
    let mut mixed = corner();
    mixed.positions.extend([[f32::NAN; 3]; 100]);
    let r = icp(&mixed, &target, &Isometry3::identity(), &IcpOptions::default()).unwrap();
    assert!(r.inlier_share > 0.99 && r.rms_mm < 1e-5, "{r:?}");
}

#[test]
fn bad_options_are_refused() {
    let c = corner();
    let id = Isometry3::identity();
    let bad = [
        IcpOptions { max_correspondence_mm: 0.0, ..IcpOptions::default() },
        IcpOptions { max_correspondence_mm: -1.0, ..IcpOptions::default() },
        IcpOptions { max_correspondence_mm: f64::NAN, ..IcpOptions::default() },
        IcpOptions { max_iterations: 0, ..IcpOptions::default() },
        IcpOptions { min_inlier_share: 1.5, ..IcpOptions::default() },
        IcpOptions { max_rms_share: 0.0, ..IcpOptions::default() },
        IcpOptions { kernel: Kernel::Huber(-0.1), ..IcpOptions::default() },
        IcpOptions { kernel: Kernel::Tukey(0.0), ..IcpOptions::default() },
        IcpOptions { max_normal_angle_rad: Some(-0.1), ..IcpOptions::default() },
        IcpOptions { max_normal_angle_rad: Some(f64::NAN), ..IcpOptions::default() },
        IcpOptions { normals: swath_filter::Neighbourhood::Nearest { k: 2 }, ..IcpOptions::default() },
    ];
    for options in bad {
        let e = icp(&c, &c, &id, &options).unwrap_err();
        assert!(matches!(e, Error::BadParameter { .. } | Error::Filter(_)), "{options:?}: {e}");
    }
    let nan_pose = Isometry3::translation(f64::NAN, 0.0, 0.0);
    assert!(matches!(icp(&c, &c, &nan_pose, &IcpOptions::default()), Err(Error::BadParameter { .. })));
    assert!(information_matrix(&c, &c, &id, 0.0).is_err());
}

/// The information matrix is Σ JᵀJ with J = [−[q]×, I] (independent arithmetic on two points).
#[test]
fn information_matrix_of_identical_points() {
    let cloud = PointCloud::from_positions(vec![[1.0, 0.0, 0.0], [0.0, 2.0, 0.0]]);
    let info = information_matrix(&cloud, &cloud, &Isometry3::identity(), 0.5).unwrap();
    // Translation block: 2 I. Rotation block: Σ (|q|² I − q qᵀ) = diag(0,1,1) + diag(4,0,4).
    assert!((info[(3, 3)] - 2.0).abs() < 1e-12 && (info[(5, 5)] - 2.0).abs() < 1e-12);
    assert!((info[(0, 0)] - 4.0).abs() < 1e-12 && (info[(1, 1)] - 1.0).abs() < 1e-12 && (info[(2, 2)] - 5.0).abs() < 1e-12);
}
