//! The robot side of the frame chain, composed in one place.

use swath_geom::Iso3;

/// The flange pose carried by a reported TCP pose: `base_from_flange = base_from_tcp ·
/// tcp_from_flange`, with `tcp_from_flange = flange_from_tcp⁻¹` (the active tool), mm.
pub fn base_from_flange(base_from_tcp: &Iso3, flange_from_tcp: &Iso3) -> Iso3 {
    base_from_tcp * flange_from_tcp.inverse()
}

#[cfg(test)]
mod tests {
    use super::*;
    use swath_geom::{Point3, UnitQuat, Vector3};

    #[test]
    fn the_tool_tip_of_the_flange_pose_is_the_reported_tcp() {
        // A 200 mm tool along flange Z; the TCP at (500, 0, 300) pointing down (180° about X).
        let flange_from_tcp = Iso3::translation(0.0, 0.0, 200.0);
        let base_from_tcp =
            Iso3::from_parts(Vector3::new(500.0, 0.0, 300.0).into(), UnitQuat::from_euler_angles(std::f64::consts::PI, 0.0, 0.0));
        let flange = base_from_flange(&base_from_tcp, &flange_from_tcp);
        // The flange sits 200 mm up the tool from the TCP (tool points down): z = 500.
        assert!((flange.translation.vector - Vector3::new(500.0, 0.0, 500.0)).norm() < 1e-9);
        let tip = flange * Point3::new(0.0, 0.0, 200.0);
        assert!((tip - Point3::new(500.0, 0.0, 300.0)).norm() < 1e-9);
    }
}
