//! Taubin smoothing of a noisy sphere against the true sphere (independent maths: the distance
//! of a point p to the sphere of radius R about the origin is | |p| − R |): the surface gets
//! closer to the truth and neither its radius nor its volume shrinks — while plain Laplacian
//! smoothing with as many steps shrinks it. Bad λ/μ and iteration counts are refused.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use swath_mesh::{topology, TriMesh};
use swath_reconstruct::{laplacian_smooth, taubin_smooth, Error, TaubinOptions};

const R: f64 = 50.0;

/// The twin's icosphere of radius [`R`] (vertices on the sphere, outward), fine enough for a
/// chordal error of `max_chordal_error_mm`: 0.15 mm gives 4 subdivisions (2562 vertices, 5120
/// triangles, ≈ 2.4 mm edges), 20 mm none (the icosahedron).
fn icosphere(max_chordal_error_mm: f64) -> TriMesh {
    swath_twin::primitives::sphere(R, max_chordal_error_mm).expect("icosphere")
}

fn radius(p: &[f32; 3]) -> f64 {
    p.iter().map(|&x| f64::from(x).powi(2)).sum::<f64>().sqrt()
}

/// (RMS distance to the true sphere, mean radius), mm.
fn against_truth(m: &TriMesh) -> (f64, f64) {
    let n = m.vertices.len() as f64;
    let rms = (m.vertices.iter().map(|p| (radius(p) - R).powi(2)).sum::<f64>() / n).sqrt();
    (rms, m.vertices.iter().map(radius).sum::<f64>() / n)
}

/// Enclosed volume by the divergence theorem, mm³.
fn volume(m: &TriMesh) -> f64 {
    m.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| m.vertices[i as usize].map(f64::from));
            (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0
        })
        .sum()
}

fn noisy_sphere() -> TriMesh {
    let mut m = icosphere(0.15);
    assert_eq!((m.vertices.len(), m.triangles.len()), (2562, 5120));
    let noise = Normal::new(0.0, 0.3).expect("normal");
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    for p in &mut m.vertices {
        let s = 1.0 + noise.sample(&mut rng) / R;
        *p = p.map(|x| (f64::from(x) * s) as f32);
    }
    m
}

#[test]
fn taubin_denoises_a_sphere_without_shrinking_it_and_laplacian_shrinks() {
    let clean = icosphere(0.15);
    let noisy = noisy_sphere();
    assert!(topology(&noisy).is_closed() && topology(&noisy).is_consistently_oriented());
    let true_volume = 4.0 / 3.0 * std::f64::consts::PI * R.powi(3);
    let options = TaubinOptions { lambda: 0.5, mu: -0.53, iterations: 10 };
    let taubin = taubin_smooth(&noisy, &options).expect("taubin");
    let laplace = laplacian_smooth(&noisy, 0.5, 2 * options.iterations).expect("laplacian");
    let (rms0, r0) = against_truth(&noisy);
    let (rms_t, r_t) = against_truth(&taubin);
    let (rms_l, r_l) = against_truth(&laplace);
    // The tessellation alone: faces lie inside the sphere, so its volume is a little short.
    let v_clean = volume(&clean);
    let (v0, v_t, v_l) = (volume(&noisy), volume(&taubin), volume(&laplace));
    println!(
        "noisy:     rms {rms0:.4} mm, mean radius {r0:.4} mm, volume {:.5} of true ({:.5} clean)",
        v0 / true_volume,
        v_clean / true_volume
    );
    println!("taubin:    rms {rms_t:.4} mm, mean radius {r_t:.4} mm, volume {:.5}", v_t / true_volume);
    println!("laplacian: rms {rms_l:.4} mm, mean radius {r_l:.4} mm, volume {:.5}", v_l / true_volume);
    // Measured (σ 0.3 mm radial noise, 10 × (0.5, −0.53)): RMS 0.296 → 0.124 mm; mean radius
    // +0.045 mm (+0.09 %, μ's slight inflation); volume 0.99784 → 1.00052 of the true sphere.
    assert!(rms_t < 0.5 * rms0 && rms_t < 0.15, "{rms0} → {rms_t}");
    assert!((r_t - R).abs() < 0.1, "Taubin mean radius {r_t}");
    assert!((v_t - v_clean).abs() / true_volume < 0.004, "Taubin volume {v_t} vs clean {v_clean}");
    // Measured: Laplacian (20 × 0.5) shrinks the radius by 1.39 mm and the volume by 8.2 %.
    assert!(R - r_l > 1.0, "Laplacian mean radius {r_l}: expected to shrink");
    assert!((v_clean - v_l) / true_volume > 0.05, "Laplacian volume {v_l}");
    assert!(rms_l > rms0, "Laplacian moves the surface off the truth: {rms_l}");
    assert_eq!(taubin.triangles, noisy.triangles);
}

#[test]
fn bad_parameters_are_refused() {
    let m = icosphere(20.0);
    for bad in [
        TaubinOptions { lambda: 0.0, ..TaubinOptions::default() },
        TaubinOptions { lambda: 1.5, ..TaubinOptions::default() },
        TaubinOptions { lambda: f64::NAN, ..TaubinOptions::default() },
        TaubinOptions { mu: -0.4, ..TaubinOptions::default() },
        TaubinOptions { mu: 0.5, ..TaubinOptions::default() },
        TaubinOptions { mu: -1.5, ..TaubinOptions::default() },
        TaubinOptions { iterations: 0, ..TaubinOptions::default() },
    ] {
        assert!(matches!(taubin_smooth(&m, &bad), Err(Error::BadParameter { .. })), "{bad:?}");
    }
    assert!(taubin_smooth(&m, &TaubinOptions { mu: -0.4, ..TaubinOptions::default() }).unwrap_err().to_string().contains("μ (mu) = -0.4"));
    assert!(matches!(laplacian_smooth(&m, 0.5, 0), Err(Error::BadParameter { .. })));
    let broken = TriMesh { vertices: vec![[0.0; 3]; 3], triangles: vec![[0, 1, 7]], vertex_normals: None };
    assert!(matches!(taubin_smooth(&broken, &TaubinOptions::default()), Err(Error::Mesh(_))));
}
