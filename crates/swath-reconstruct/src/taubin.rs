//! Taubin λ/μ smoothing (Taubin 1995): a shrinking Laplacian step `p += λ·Δp` followed by an
//! inflating one `p += μ·Δp` with μ < −λ, so high-frequency noise is damped while the low
//! frequencies (the shape, its size) pass; and plain Laplacian smoothing (λ steps only), which
//! shrinks, to compare.
//!
//! `Δp_i` is the uniform umbrella operator: the mean of `p_i`'s edge neighbours minus `p_i`.
//! Vertices without neighbours stay where they are. Computed in f64 per step, parallel over
//! vertices, double-buffered (every step reads the previous positions only).

use rayon::prelude::*;
use swath_mesh::TriMesh;

use crate::error::{Error, Result};
use crate::neighbours::Neighbours;

/// Parameters of [`taubin_smooth`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaubinOptions {
    /// Shrinking factor, 0 < λ ≤ 1 (default 0.5).
    pub lambda: f64,
    /// Inflating factor, −1 ≤ μ < −λ (default −0.53).
    pub mu: f64,
    /// λ/μ pairs, ≥ 1 (default 10).
    pub iterations: usize,
}

impl Default for TaubinOptions {
    fn default() -> Self {
        Self { lambda: 0.5, mu: -0.53, iterations: 10 }
    }
}

impl TaubinOptions {
    /// Checks the ranges above.
    pub fn validate(&self) -> Result<()> {
        if !(self.lambda > 0.0 && self.lambda <= 1.0) {
            return Err(Error::BadParameter { what: "λ (lambda)", value: self.lambda, why: "must be in (0, 1]".into() });
        }
        if !(self.mu >= -1.0 && self.mu < -self.lambda) {
            let why = format!("must be in [−1, −λ) = [−1, {}) so the inflating step outweighs the shrinking one", -self.lambda);
            return Err(Error::BadParameter { what: "μ (mu)", value: self.mu, why });
        }
        check_iterations(self.iterations)
    }
}

fn check_iterations(iterations: usize) -> Result<()> {
    if iterations == 0 {
        return Err(Error::BadParameter { what: "iterations", value: 0.0, why: "must be ≥ 1".into() });
    }
    Ok(())
}

/// One umbrella step `p_i += factor · (mean of neighbours − p_i)` from `from` into `to`.
fn step(nb: &Neighbours, from: &[[f64; 3]], to: &mut [[f64; 3]], factor: f64) {
    to.par_iter_mut().enumerate().for_each(|(v, out)| {
        let p = from[v];
        let ns = nb.of_vertex(v);
        if ns.is_empty() {
            *out = p;
            return;
        }
        let mut mean = [0.0f64; 3];
        for &n in ns {
            let q = from[n as usize];
            mean = [mean[0] + q[0], mean[1] + q[1], mean[2] + q[2]];
        }
        let k = 1.0 / ns.len() as f64;
        *out = [0, 1, 2].map(|i| p[i] + factor * (mean[i] * k - p[i]));
    });
}

/// The mesh after applying `factors` in turn, `iterations` times.
fn smooth(mesh: &TriMesh, factors: &[f64], iterations: usize) -> Result<TriMesh> {
    mesh.validate()?;
    let nb = Neighbours::of(mesh);
    let mut a: Vec<[f64; 3]> = mesh.vertices.iter().map(|v| v.map(f64::from)).collect();
    let mut b = a.clone();
    for _ in 0..iterations {
        for &f in factors {
            step(&nb, &a, &mut b, f);
            std::mem::swap(&mut a, &mut b);
        }
    }
    let vertices = a.iter().map(|p| p.map(|x| x as f32)).collect();
    Ok(TriMesh { vertices, triangles: mesh.triangles.clone(), vertex_normals: None })
}

/// Taubin λ/μ smoothing of `mesh` (see the module docs); triangles unchanged, vertex normals
/// dropped. Errors on parameters out of range or invalid triangle indices.
pub fn taubin_smooth(mesh: &TriMesh, options: &TaubinOptions) -> Result<TriMesh> {
    options.validate()?;
    smooth(mesh, &[options.lambda, options.mu], options.iterations)
}

/// Plain Laplacian smoothing, `iterations` steps of `p += λ·Δp` (0 < λ ≤ 1): it shrinks; kept
/// to show what Taubin's μ step prevents.
pub fn laplacian_smooth(mesh: &TriMesh, lambda: f64, iterations: usize) -> Result<TriMesh> {
    if !(lambda > 0.0 && lambda <= 1.0) {
        return Err(Error::BadParameter { what: "λ (lambda)", value: lambda, why: "must be in (0, 1]".into() });
    }
    check_iterations(iterations)?;
    smooth(mesh, &[lambda], iterations)
}
