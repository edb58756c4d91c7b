//! Profiles of different lengths into one organised grid.

use crate::Profile;

/// Pads every profile with invalid samples (x, z NaN; intensity and width 0) to the widest
/// one, so profiles of different lengths (e.g. one YAML file each) still form one organised
/// grid. Valid samples are untouched.
pub fn pad_to_common_width(profiles: &mut [Profile]) {
    let width = profiles.iter().map(Profile::len).max().unwrap_or(0);
    for p in profiles.iter_mut().filter(|p| p.len() < width) {
        p.x_mm.resize(width, f32::NAN);
        p.z_mm.resize(width, f32::NAN);
        if let Some(v) = p.intensity.as_mut() {
            v.resize(width, 0);
        }
        if let Some(v) = p.width.as_mut() {
            v.resize(width, 0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shorter_profiles_get_invalid_samples_up_to_the_widest() {
        let mut short = Profile::new(0, 0, vec![1.0], vec![300.0]).expect("valid");
        short.intensity = Some(vec![7]);
        let long = Profile::new(1, 1, vec![1.0, 2.0, 3.0], vec![300.0, 301.0, 302.0]).expect("valid");
        let mut profiles = vec![short, long.clone()];
        pad_to_common_width(&mut profiles);
        assert_eq!(profiles[0].len(), 3);
        assert_eq!((profiles[0].x_mm[0], profiles[0].z_mm[0]), (1.0, 300.0));
        assert!(profiles[0].x_mm[1..].iter().chain(&profiles[0].z_mm[1..]).all(|v| v.is_nan()));
        assert_eq!(profiles[0].intensity, Some(vec![7, 0, 0]));
        assert_eq!(profiles[0].width, None);
        assert_eq!(profiles[1], long);
        profiles[0].validate().expect("a padded profile is consistent");
    }
}
