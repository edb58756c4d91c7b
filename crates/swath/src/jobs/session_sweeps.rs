//! A recorded session cut back into the sweeps a calibration compares.

use swath_acquire::session::Session;
use swath_calib::SweepData;
use swath_geom::Iso3;

/// Longest pause inside one sweep's pose stream; a longer one starts a new sweep, ns.
pub const SWEEP_BREAK_NANOS: i64 = 1_000_000_000;

/// Cuts a session into sweeps at pauses of the pose stream longer than [`SWEEP_BREAK_NANOS`];
/// each profile goes with the sweep whose pose stamps span its stamp. Profiles outside every
/// sweep are counted in the second value, not silently lost.
pub fn sweeps_of_session(session: &Session, flange_from_tcp: &Iso3) -> (Vec<SweepData>, usize) {
    let mut sweeps: Vec<SweepData> = Vec::new();
    for &(stamp, pose) in &session.poses {
        let new_sweep = sweeps.last().and_then(|s| s.base_from_tcp.last()).is_none_or(|&(last, _)| stamp - last > SWEEP_BREAK_NANOS);
        if new_sweep {
            sweeps.push(SweepData { profiles: Vec::new(), base_from_tcp: Vec::new(), flange_from_tcp: *flange_from_tcp });
        }
        if let Some(s) = sweeps.last_mut() {
            s.base_from_tcp.push((stamp, pose));
        }
    }
    let mut orphans = 0;
    for profile in &session.profiles {
        let home = sweeps.iter_mut().find(|s| matches!((s.base_from_tcp.first(), s.base_from_tcp.last()), (Some(a), Some(b)) if a.0 <= profile.stamp_nanos && profile.stamp_nanos <= b.0));
        match home {
            Some(s) => s.profiles.push(profile.clone()),
            None => orphans += 1,
        }
    }
    (sweeps, orphans)
}
