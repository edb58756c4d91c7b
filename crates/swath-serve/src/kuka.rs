//! A pose on the wire: KUKA `{"X","Y","Z","A","B","C"}`, mm and degrees, R = Rz(A)·Ry(B)·Rx(C)
//! (swath-geom's KUKA convention), the frame of the active tool in the robot base.

use serde::{Deserialize, Serialize};
use swath_geom::pose::{iso_from_kuka, kuka_from_iso};
use swath_geom::Iso3;

/// A KUKA pose as commands carry it (`base_from_tcp`; mm, degrees).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct KukaPose {
    /// X, mm.
    pub X: f64,
    /// Y, mm.
    pub Y: f64,
    /// Z, mm.
    pub Z: f64,
    /// A (about Z), degrees.
    pub A: f64,
    /// B (about Y), degrees.
    pub B: f64,
    /// C (about X), degrees.
    pub C: f64,
}

impl KukaPose {
    /// The pose as an [`Iso3`] (mm); an error naming the value when one is not finite.
    pub fn to_iso(&self) -> Result<Iso3, String> {
        let values = [self.X, self.Y, self.Z, self.A, self.B, self.C];
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(format!("{} is {} (must be finite)", ["X", "Y", "Z", "A", "B", "C"][i], values[i]));
        }
        Ok(iso_from_kuka(values))
    }

    /// The canonical KUKA values of a pose.
    pub fn from_iso(pose: &Iso3) -> Self {
        let [x, y, z, a, b, c] = kuka_from_iso(pose);
        KukaPose { X: x, Y: y, Z: z, A: a, B: b, C: c }
    }

    /// The pose as a JSON object.
    pub fn json(pose: &Iso3) -> serde_json::Value {
        serde_json::to_value(Self::from_iso(pose)).unwrap_or(serde_json::Value::Null)
    }
}
