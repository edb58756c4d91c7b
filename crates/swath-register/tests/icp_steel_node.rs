//! Pairwise registration of two reduced steel-node sweeps from the twin. Both are mapped with
//! their true poses, so the truth is exact: the source is moved by a known offset, and
//! `target_from_source · offset` must come back as the identity. Errors are measured at the
//! target's centroid (the part). Issue 8's target: within 0.02 mm / 0.005°.

mod support;

use nalgebra::{Isometry3, Point3};
use rand::{Rng, SeedableRng};
use support::*;
use swath_register::{icp, Error, IcpOptions, Kernel, Method};

const TARGET_MM: f64 = 0.02;
const TARGET_DEG: f64 = 0.005;

/// Registers the source moved by `mm` / `deg` and returns (error mm, error °, RMS mm, share).
fn register(source_motion: (f64, f64), options: &IcpOptions, outliers: bool) -> (f64, f64, f64, f64) {
    let (target, source) = steel_node_pair();
    let c = centroid(target);
    let offset = offset_about(&c, source_motion.0, source_motion.1);
    let mut source = moved(source, &offset);
    if outliers {
        add_ghosts(&mut source);
    }
    let r = icp(&source, target, &Isometry3::identity(), options).unwrap();
    let (e, a) = error_at(&(r.target_from_source * offset), &c);
    println!("{source_motion:?} {:?} {:?}: {e:.5} mm {a:.5}° RMS {:.4} mm, {:.3} matched, {} iterations", options.method, options.kernel, r.rms_mm, r.inlier_share, r.iterations);
    (e, a, r.rms_mm, r.inlier_share)
}

/// 5 % of the points turned into ghosts: moved 0.6 mm (± 0.1) toward their sensor, as a
/// secondary reflection would put them — a one-sided, gross error within the 1 mm distance.
fn add_ghosts(cloud: &mut swath_cloud::PointCloud) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let sensors = cloud.sensor_position.clone().unwrap();
    for (p, s) in cloud.positions.iter_mut().zip(&sensors) {
        if rng.random::<f64>() < 0.05 {
            let (pv, sv) = (Point3::from(p.map(f64::from)), Point3::from(s.map(f64::from)));
            let q = pv + (sv - pv).normalize() * rng.random_range(0.5..0.7);
            *p = [q.x as f32, q.y as f32, q.z as f32];
        }
    }
}

#[test]
fn point_to_plane_and_gicp_reach_the_target_from_both_starts() {
    for start in [(0.5, 0.3), (1.0, 0.5)] {
        let plane = IcpOptions::default();
        let (e, a, rms, share) = register(start, &plane, false);
        // Measured 0.0052 mm / 0.0015°, RMS 0.0167 mm (profiler σ 0.02 mm), 72.4 % overlap.
        assert!(e < TARGET_MM && a < TARGET_DEG);
        assert!(e < 0.008 && a < 0.003, "{e} mm {a}°");
        assert!((0.012..0.022).contains(&rms), "{rms}");
        assert!((0.70..0.75).contains(&share), "{share}");
        let gicp = IcpOptions { method: Method::Gicp, ..IcpOptions::default() };
        let (e, a, rms, _) = register(start, &gicp, false);
        // Measured 0.0075 mm / 0.0008°, RMS 0.0168 mm.
        assert!(e < TARGET_MM && a < TARGET_DEG);
        assert!(e < 0.011 && a < 0.002, "{e} mm {a}°");
        assert!((0.012..0.022).contains(&rms), "{rms}");
    }
}

/// Point-to-point on 0.5 mm voxels is reported as it is: the voxel grids of the two sweeps do
/// not share points, so nearest points pull toward grid positions (measured 0.33 mm / 0.27°).
#[test]
fn point_to_point_is_far_less_accurate() {
    let options = IcpOptions { method: Method::PointToPoint, ..IcpOptions::default() };
    let (e, a, rms, _) = register((0.5, 0.3), &options, false);
    assert!(e > 10.0 * TARGET_MM, "{e}");
    assert!(e < 0.5 && a < 0.4, "{e} mm {a}°");
    assert!(rms > 0.1, "{rms}");
}

#[test]
fn kernels_resist_five_percent_ghosts_plain_least_squares_does_not() {
    let start = (0.5, 0.3);
    let none = register(start, &IcpOptions { kernel: Kernel::None, ..IcpOptions::default() }, true);
    let huber = register(start, &IcpOptions { kernel: Kernel::Huber(0.1), ..IcpOptions::default() }, true);
    let tukey = register(start, &IcpOptions { kernel: Kernel::Tukey(0.3), ..IcpOptions::default() }, true);
    for (e, a, _, _) in [huber, tukey] {
        assert!(e < TARGET_MM && a < TARGET_DEG, "{e} mm {a}°");
    }
    assert!(none.0 > 2.0 * tukey.0.max(huber.0), "none {none:?} huber {huber:?} tukey {tukey:?}");
}

/// 20 mm off with a 1 mm distance: refused with the figures, not a wrong pose.
#[test]
fn a_start_20_mm_off_is_refused() {
    let (target, source) = steel_node_pair();
    let c = centroid(target);
    let source = moved(source, &offset_about(&c, 20.0, 0.0));
    let err = icp(&source, target, &Isometry3::identity(), &IcpOptions::default()).unwrap_err();
    println!("{err}");
    match err {
        Error::StartTooFarOff { rms_mm, inlier_share, .. } => assert!(rms_mm > 0.3 && inlier_share < 0.5),
        Error::TooLittleOverlap { inlier_share, required, .. } => assert!(inlier_share < required),
        other => panic!("{other}"),
    }
}
