//! Taubin smoothing of a noisy sphere against the true sphere (independent maths: the distance
//! of a point p to the sphere of radius R about the origin is | |p| − R |): the surface gets
//! closer to the truth and neither its radius nor its volume shrinks — while plain Laplacian
//! smoothing with as many steps shrinks it. Bad λ/μ and iteration counts are refused.

use std::collections::HashMap;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use swath_mesh::{topology, TriMesh};
use swath_reconstruct::{laplacian_smooth, taubin_smooth, Error, TaubinOptions};

const R: f64 = 50.0;

/// Icosahedron subdivided `levels` times, vertices on the sphere of radius [`R`], outward.
fn icosphere(levels: usize) -> TriMesh {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v: Vec<[f64; 3]> = vec![
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ];
    let mut f: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..levels {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
        let mut next = Vec::with_capacity(f.len() * 4);
        for tri in &f {
            let mut m = [0u32; 3];
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                m[k] = *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                    let (p, q) = (v[a as usize], v[b as usize]);
                    v.push([(p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0, (p[2] + q[2]) / 2.0]);
                    (v.len() - 1) as u32
                });
            }
            next.extend([[tri[0], m[0], m[2]], [tri[1], m[1], m[0]], [tri[2], m[2], m[1]], m]);
        }
        f = next;
    }
    let vertices = v
        .iter()
        .map(|p| {
            let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            p.map(|x| (x / n * R) as f32)
        })
        .collect();
    TriMesh { vertices, triangles: f, vertex_normals: None }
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
    let mut m = icosphere(4); // 2562 vertices, 5120 triangles, ≈ 2.4 mm edges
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
    let clean = icosphere(4);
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
    let m = icosphere(0);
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
