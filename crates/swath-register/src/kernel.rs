//! Robust kernels: the weight iteratively reweighted least squares gives a residual.

use crate::error::{Error, Result};

/// How residuals are weighted in each Gauss–Newton step (IRLS).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kernel {
    /// Plain least squares: every inlier weighs 1.
    None,
    /// Huber with threshold `k` mm: weight 1 up to `k`, then `k / |r|`.
    Huber(f64),
    /// Tukey's biweight with cut-off `c` mm: `(1 − (r/c)²)²` below `c`, 0 beyond.
    Tukey(f64),
}

impl Kernel {
    /// The IRLS weight of a residual `r` (mm), 0 … 1.
    pub fn weight(&self, r: f64) -> f64 {
        let r = r.abs();
        match *self {
            Self::None => 1.0,
            Self::Huber(k) => {
                if r <= k {
                    1.0
                } else {
                    k / r
                }
            }
            Self::Tukey(c) => {
                if r < c {
                    let u = 1.0 - (r / c) * (r / c);
                    u * u
                } else {
                    0.0
                }
            }
        }
    }

    /// Checks that a threshold is finite and positive.
    pub fn validate(&self) -> Result<()> {
        match *self {
            Self::None => Ok(()),
            Self::Huber(v) | Self::Tukey(v) if v.is_finite() && v > 0.0 => Ok(()),
            Self::Huber(v) => Err(Error::BadParameter { what: "Huber threshold (mm)", value: v, why: "must be finite and > 0".into() }),
            Self::Tukey(v) => Err(Error::BadParameter { what: "Tukey cut-off (mm)", value: v, why: "must be finite and > 0".into() }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights() {
        assert_eq!(Kernel::None.weight(5.0), 1.0);
        assert_eq!(Kernel::Huber(0.1).weight(0.05), 1.0);
        assert!((Kernel::Huber(0.1).weight(-0.4) - 0.25).abs() < 1e-15);
        assert_eq!(Kernel::Tukey(0.3).weight(0.0), 1.0);
        assert!((Kernel::Tukey(0.3).weight(0.15) - 0.5625).abs() < 1e-15);
        assert_eq!(Kernel::Tukey(0.3).weight(0.3), 0.0);
        assert!(Kernel::Huber(0.0).validate().is_err());
        assert!(Kernel::Tukey(f64::NAN).validate().is_err());
    }
}
