//! Pairwise registration of two reduced steel-node sweeps from the twin (true pose: identity).

mod support;

use nalgebra::Isometry3;
use support::*;
use swath_register::{icp, IcpOptions, Kernel, Method};

#[test]
fn explore() {
    let clouds = steel_node_sweeps_voxelled(&[0, 1], 0.3, 700, 0.5);
    let (target, source0) = (&clouds[0], &clouds[1]);
    let c = centroid(target);
    println!("points {} {}", target.len(), source0.len());
    for (mm, deg) in [(0.5, 0.3), (1.0, 0.5)] {
        let off = offset_about(&c, mm, deg);
        let source = moved(source0, &off);
        for method in [Method::PointToPlane, Method::Gicp, Method::PointToPoint] {
            let options = IcpOptions { method, max_iterations: 100, ..IcpOptions::default() };
            let t = std::time::Instant::now();
            let result = icp(&source, target, &Isometry3::identity(), &options);
            match result {
                Ok(r) => {
                    let (e, a) = error_at(&(r.target_from_source * off), &c);
                    println!(
                        "{mm} {deg} {method:?}: err {e:.5} mm {a:.5} deg rms {:.4} share {:.3} it {} {:?}",
                        r.rms_mm,
                        r.inlier_share,
                        r.iterations,
                        t.elapsed()
                    );
                }
                Err(e) => println!("{mm} {deg} {method:?}: {e}"),
            }
        }
    }
    let _ = Kernel::None;
}
