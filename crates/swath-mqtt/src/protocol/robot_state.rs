//! `<robot>/state`: the robot's pose, `{"X","Y","Z","A","B","C"}` (mm, degrees) plus the optional
//! source time `"t"` (Unix-epoch ns) and sequence number `"seq"`.

use super::json_object;
use crate::error::{json_type, PayloadError};
use serde_json::{Map, Value};
use swath_geom::pose::{iso_from_kuka, kuka_from_iso};
use swath_geom::Iso3;

/// The KUKA keys in order: X Y Z (mm), A B C (degrees; R = Rz(A)·Ry(B)·Rx(C)).
pub const KUKA_KEYS: [&str; 6] = ["X", "Y", "Z", "A", "B", "C"];

/// One robot state message: the pose of the active tool in the robot base.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotState {
    /// `[X, Y, Z, A, B, C]`: mm and degrees, R = Rz(A)·Ry(B)·Rx(C) (swath-geom's KUKA convention).
    pub kuka: [f64; 6],
    /// Source time: when the robot sampled the pose, Unix-epoch nanoseconds (`"t"`), if sent.
    pub t_nanos: Option<i64>,
    /// The robot's sequence number (`"seq"`), if sent; consecutive states differ by 1.
    pub seq: Option<u64>,
}

impl RobotState {
    /// Reads a state payload.
    ///
    /// # Errors
    /// [`PayloadError`] for an empty, oversized or malformed payload, a non-object, a missing or
    /// non-numeric pose key, a non-finite value, or a `t` / `seq` that is not an integer (`t` an
    /// i64, `seq` a u64); `null` for `t` or `seq` counts as absent.
    pub fn parse(payload: &[u8]) -> Result<RobotState, PayloadError> {
        let map = json_object(payload)?;
        let mut kuka = [0.0; 6];
        for (value, key) in kuka.iter_mut().zip(KUKA_KEYS) {
            *value = finite_number(&map, key)?;
        }
        let t_nanos = optional(&map, "t", "an integer (Unix-epoch ns)", Value::as_i64)?;
        let seq = optional(&map, "seq", "a non-negative integer", Value::as_u64)?;
        Ok(RobotState { kuka, t_nanos, seq })
    }

    /// The state from a pose `base_from_tcp` (mm), as the canonical KUKA triple of swath-geom.
    pub fn from_pose(base_from_tcp: &Iso3, t_nanos: Option<i64>, seq: Option<u64>) -> RobotState {
        RobotState { kuka: kuka_from_iso(base_from_tcp), t_nanos, seq }
    }

    /// The pose `base_from_tcp` (mm).
    pub fn base_from_tcp(&self) -> Iso3 {
        iso_from_kuka(self.kuka)
    }

    /// The JSON payload; `t` and `seq` only when present. A non-finite value is written as `null`
    /// (which [`RobotState::parse`] refuses).
    pub fn to_json(&self) -> Vec<u8> {
        let mut map = Map::new();
        for (value, key) in self.kuka.iter().zip(KUKA_KEYS) {
            map.insert(key.to_string(), Value::from(*value));
        }
        if let Some(t) = self.t_nanos {
            map.insert("t".to_string(), Value::from(t));
        }
        if let Some(seq) = self.seq {
            map.insert("seq".to_string(), Value::from(seq));
        }
        Value::Object(map).to_string().into_bytes()
    }
}

/// A required finite number.
fn finite_number(map: &Map<String, Value>, key: &str) -> Result<f64, PayloadError> {
    match map.get(key) {
        None => Err(PayloadError::MissingKey(key.to_string())),
        Some(Value::Null) => Err(PayloadError::NotFinite(key.to_string())),
        Some(Value::Number(n)) => n.as_f64().filter(|v| v.is_finite()).ok_or_else(|| PayloadError::NotFinite(key.to_string())),
        Some(other) => Err(PayloadError::WrongType { key: key.to_string(), expected: "a number", found: json_type(other).to_string() }),
    }
}

/// An optional integer: absent or `null` → `None`.
fn optional<T>(
    map: &Map<String, Value>,
    key: &str,
    expected: &'static str,
    read: impl Fn(&Value) -> Option<T>,
) -> Result<Option<T>, PayloadError> {
    match map.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(value) => read(value).map(Some).ok_or_else(|| PayloadError::WrongType {
            key: key.to_string(),
            expected,
            found: match value {
                Value::Number(n) => format!("the number {n}"),
                other => json_type(other).to_string(),
            },
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::MAX_PAYLOAD_BYTES;
    use nalgebra::{Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

    const GOOD: &str = r#"{"X":100.5,"Y":-20,"Z":380,"A":90,"B":0,"C":180,"t":1765780000123456789,"seq":42}"#;

    #[test]
    fn parses_a_full_state() {
        let s = RobotState::parse(GOOD.as_bytes()).unwrap();
        assert_eq!(s.kuka, [100.5, -20.0, 380.0, 90.0, 0.0, 180.0]);
        assert_eq!(s.t_nanos, Some(1_765_780_000_123_456_789));
        assert_eq!(s.seq, Some(42));
    }

    #[test]
    fn t_and_seq_are_optional_and_extra_keys_ignored() {
        let s = RobotState::parse(br#"{"X":1,"Y":2,"Z":3,"A":4,"B":5,"C":6,"seq":null,"tool":"laser"}"#).unwrap();
        assert_eq!(s.t_nanos, None);
        assert_eq!(s.seq, None);
    }

    #[test]
    fn round_trips_through_json() {
        let s = RobotState { kuka: [1.25, -2.5, 3.0, 10.0, -20.0, 30.0], t_nanos: Some(-5), seq: Some(u64::MAX) };
        assert_eq!(RobotState::parse(&s.to_json()).unwrap(), s);
        let bare = RobotState { t_nanos: None, seq: None, ..s };
        let text = String::from_utf8(bare.to_json()).unwrap();
        assert!(!text.contains("\"t\"") && !text.contains("seq"), "{text}");
    }

    fn err(payload: &[u8]) -> PayloadError {
        RobotState::parse(payload).unwrap_err()
    }

    #[test]
    fn every_error_path_is_an_error_naming_the_key() {
        assert_eq!(err(b""), PayloadError::Empty);
        assert_eq!(err(b"  \n"), PayloadError::Empty);
        assert!(matches!(err(b"{\"X\":1,"), PayloadError::Json(_)));
        assert!(matches!(err(b"\xff\xfe"), PayloadError::Json(_)));
        assert!(matches!(err(br#"{"X":NaN,"Y":0,"Z":0,"A":0,"B":0,"C":0}"#), PayloadError::Json(_)));
        assert!(matches!(err(br#"{"X":1e999,"Y":0,"Z":0,"A":0,"B":0,"C":0}"#), PayloadError::Json(_)));
        assert_eq!(err(b"[1,2,3]"), PayloadError::NotObject("an array"));
        assert_eq!(err(b"42"), PayloadError::NotObject("a number"));
        assert_eq!(err(br#"{"X":1,"Y":2,"Z":3,"A":4,"B":5}"#), PayloadError::MissingKey("C".into()));
        assert_eq!(err(br#"{"x":1,"Y":2,"Z":3,"A":4,"B":5,"C":6}"#), PayloadError::MissingKey("X".into()));
        let wrong = err(br#"{"X":1,"Y":"2","Z":3,"A":4,"B":5,"C":6}"#);
        assert_eq!(wrong, PayloadError::WrongType { key: "Y".into(), expected: "a number", found: "a string".into() });
        assert!(wrong.to_string().contains("\"Y\""), "{wrong}");
        assert_eq!(err(br#"{"X":1,"Y":2,"Z":null,"A":4,"B":5,"C":6}"#), PayloadError::NotFinite("Z".into()));
        let t = err(br#"{"X":1,"Y":2,"Z":3,"A":4,"B":5,"C":6,"t":1.5}"#);
        assert!(matches!(&t, PayloadError::WrongType { key, .. } if key == "t"), "{t}");
        let seq = err(br#"{"X":1,"Y":2,"Z":3,"A":4,"B":5,"C":6,"seq":-1}"#);
        assert!(matches!(&seq, PayloadError::WrongType { key, .. } if key == "seq"), "{seq}");
        let seq = err(br#"{"X":1,"Y":2,"Z":3,"A":4,"B":5,"C":6,"seq":"7"}"#);
        assert!(matches!(&seq, PayloadError::WrongType { key, .. } if key == "seq"), "{seq}");
        let huge = vec![b' '; MAX_PAYLOAD_BYTES].into_iter().chain(GOOD.bytes()).collect::<Vec<u8>>();
        assert!(matches!(err(&huge), PayloadError::TooLarge { .. }));
    }

    #[test]
    fn non_finite_values_are_sent_as_null_and_refused() {
        let s = RobotState { kuka: [f64::NAN, 0.0, 0.0, 0.0, f64::INFINITY, 0.0], t_nanos: None, seq: None };
        assert_eq!(RobotState::parse(&s.to_json()).unwrap_err(), PayloadError::NotFinite("X".into()));
    }

    /// KUKA → Iso3 against independent numbers: R = Rz(A)·Ry(B)·Rx(C) written out by hand.
    #[test]
    fn kuka_pose_matches_rz_ry_rx_written_out() {
        let (a, b, c) = (30f64.to_radians(), -20f64.to_radians(), 50f64.to_radians());
        let rz = Matrix3::new(a.cos(), -a.sin(), 0.0, a.sin(), a.cos(), 0.0, 0.0, 0.0, 1.0);
        let ry = Matrix3::new(b.cos(), 0.0, b.sin(), 0.0, 1.0, 0.0, -b.sin(), 0.0, b.cos());
        let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, c.cos(), -c.sin(), 0.0, c.sin(), c.cos());
        let expected = rz * ry * rx;
        let s = RobotState::parse(br#"{"X":10,"Y":-20,"Z":300,"A":30,"B":-20,"C":50}"#).unwrap();
        let pose = s.base_from_tcp();
        let r = pose.rotation.to_rotation_matrix().into_inner();
        assert!((r - expected).abs().max() < 1e-12, "{r} vs {expected}");
        assert_eq!(pose.translation.vector, Vector3::new(10.0, -20.0, 300.0));
        // A = 90°: the tool's x axis points along base +y.
        let turned = RobotState::parse(br#"{"X":0,"Y":0,"Z":0,"A":90,"B":0,"C":0}"#).unwrap().base_from_tcp();
        assert!((turned.rotation * Vector3::x() - Vector3::y()).norm() < 1e-12);
    }

    #[test]
    fn from_pose_gives_back_the_pose() {
        let rot = Rotation3::from_matrix_unchecked(UnitQuaternion::from_euler_angles(0.3, -0.4, 1.2).to_rotation_matrix().into_inner());
        let pose = Iso3::from_parts(Translation3::new(400.0, -50.0, 620.0), UnitQuaternion::from_rotation_matrix(&rot));
        let s = RobotState::from_pose(&pose, Some(7), Some(3));
        let back = RobotState::parse(&s.to_json()).unwrap().base_from_tcp();
        assert!((back.translation.vector - pose.translation.vector).norm() < 1e-9);
        assert!(back.rotation.angle_to(&pose.rotation) < 1e-12);
        assert_eq!((s.t_nanos, s.seq), (Some(7), Some(3)));
    }
}
