//! Sync quality: the arrival − source latency of the last robot states that carried a source
//! stamp (mean and σ, ms).

use std::collections::VecDeque;

use serde::Serialize;

/// How many recent latencies the figures cover.
const WINDOW: usize = 256;

/// The latencies of the last [`WINDOW`] robot states with a source stamp.
#[derive(Debug, Clone, Default)]
pub struct LatencyWindow {
    nanos: VecDeque<i64>,
}

/// Sync quality of the pose stream.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SyncQuality {
    /// Robot states the figures cover.
    pub samples: usize,
    /// Mean arrival − source latency, ms.
    pub latency_mean_ms: f64,
    /// Its standard deviation, ms.
    pub latency_sigma_ms: f64,
}

impl LatencyWindow {
    /// Adds the latency of one robot state (arrival − source, ns).
    pub fn record(&mut self, latency_nanos: i64) {
        if self.nanos.len() == WINDOW {
            self.nanos.pop_front();
        }
        self.nanos.push_back(latency_nanos);
    }

    /// The figures, `None` before any state carried a source stamp.
    pub fn quality(&self) -> Option<SyncQuality> {
        let n = self.nanos.len();
        if n == 0 {
            return None;
        }
        let ms: Vec<f64> = self.nanos.iter().map(|&v| v as f64 * 1e-6).collect();
        let mean = ms.iter().sum::<f64>() / n as f64;
        let var = ms.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64;
        Some(SyncQuality { samples: n, latency_mean_ms: mean, latency_sigma_ms: var.sqrt() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_and_sigma_of_latencies() {
        let mut w = LatencyWindow::default();
        assert!(w.quality().is_none());
        for ms in [6, 8, 10, 8] {
            w.record(ms * 1_000_000);
        }
        let q = w.quality().unwrap();
        assert_eq!(q.samples, 4);
        assert!((q.latency_mean_ms - 8.0).abs() < 1e-12);
        assert!((q.latency_sigma_ms - 2f64.sqrt()).abs() < 1e-12);
    }
}
