//! A recorded [`Session`] as a [`Scanner`]: the same driver interface real sensors implement.

use std::convert::Infallible;

use swath_cloud::Profile;

use crate::scanner::{Scanner, ScannerInfo, ScannerKind};
use crate::session::Session;

/// Hands out the recorded profiles of a session, stamps and all, in order; `None` after the
/// last one.
#[derive(Debug, Clone)]
pub struct RecordedScanner {
    profiles: Vec<Profile>,
    next: usize,
    info: ScannerInfo,
}

impl RecordedScanner {
    /// A scanner replaying the profiles of `session`; `kind` says what measured them. Its info
    /// is read off the recording: samples of the first profile, the rate of the shortest stamp
    /// step (Hz), the range of the finite Z values (mm; 0 when there are none).
    pub fn new(session: &Session, kind: ScannerKind) -> Self {
        let profiles = session.profiles.clone();
        let z = profiles.iter().flat_map(|p| p.z_mm.iter().copied()).filter(|z| z.is_finite());
        let (min_z, max_z) = z.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(f64::from(v)), hi.max(f64::from(v))));
        let shortest_period = profiles.windows(2).map(|w| w[1].stamp_nanos - w[0].stamp_nanos).filter(|&d| d > 0).min();
        let info = ScannerInfo {
            model: format!("recording: {}", session.meta.name),
            kind,
            samples_per_profile: profiles.first().map_or(0, Profile::len),
            max_rate_hz: shortest_period.map_or(0.0, |d| 1e9 / d as f64),
            min_range_mm: if min_z.is_finite() { min_z } else { 0.0 },
            max_range_mm: if max_z.is_finite() { max_z } else { 0.0 },
        };
        Self { profiles, next: 0, info }
    }

    /// Profiles not yet handed out.
    pub fn remaining(&self) -> usize {
        self.profiles.len() - self.next
    }
}

impl Scanner for RecordedScanner {
    type Error = Infallible;

    fn info(&self) -> ScannerInfo {
        self.info.clone()
    }

    fn next_profile(&mut self) -> Result<Option<Profile>, Infallible> {
        let profile = self.profiles.get(self.next).cloned();
        self.next += usize::from(profile.is_some());
        Ok(profile)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn info_is_read_off_the_recording_and_the_profiles_come_back_in_order() {
        let profile = |stamp, seq, z: Vec<f32>| Profile::new(stamp, seq, vec![0.0; z.len()], z).expect("valid");
        let mut session = Session::default();
        session.meta.name = "three".into();
        // Stamp steps 4 ms and 2 ms: the fastest rate is 500 Hz; finite Z spans 310–455 mm.
        session.profiles =
            vec![profile(0, 0, vec![400.0, f32::NAN]), profile(4_000_000, 1, vec![310.0, 455.0]), profile(6_000_000, 2, vec![f32::NAN; 2])];
        let mut scanner = RecordedScanner::new(&session, ScannerKind::TimeOfFlight);
        let info = scanner.info();
        assert_eq!((info.model.as_str(), info.kind, info.samples_per_profile), ("recording: three", ScannerKind::TimeOfFlight, 2));
        assert!((info.max_rate_hz - 500.0).abs() < 1e-9, "{}", info.max_rate_hz);
        assert_eq!((info.min_range_mm, info.max_range_mm), (310.0, 455.0));
        for expected in &session.profiles {
            assert_eq!(scanner.next_profile().expect("infallible").map(|p| p.seq), Some(expected.seq));
        }
        assert_eq!(scanner.remaining(), 0);
        assert!(scanner.next_profile().expect("infallible").is_none());
        assert!(scanner.next_profile().expect("infallible").is_none(), "stays ended");
    }
}
