//! Numeric field types, canonical field names and the organised-grid note.

use swath_cloud::Grid;

/// Records decoded or encoded per parallel task.
pub(crate) const TASK_RECORDS: usize = 1 << 15;

/// Numeric type of a PLY property or PCD field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScalarType {
    /// Signed 8-bit integer.
    I8,
    /// Unsigned 8-bit integer.
    U8,
    /// Signed 16-bit integer.
    I16,
    /// Unsigned 16-bit integer.
    U16,
    /// Signed 32-bit integer.
    I32,
    /// Unsigned 32-bit integer.
    U32,
    /// Signed 64-bit integer (PCD only).
    I64,
    /// Unsigned 64-bit integer (PCD only).
    U64,
    /// 32-bit float.
    F32,
    /// 64-bit float.
    F64,
}

impl ScalarType {
    /// Size in bytes.
    pub fn size(self) -> usize {
        match self {
            ScalarType::I8 | ScalarType::U8 => 1,
            ScalarType::I16 | ScalarType::U16 => 2,
            ScalarType::I32 | ScalarType::U32 | ScalarType::F32 => 4,
            ScalarType::I64 | ScalarType::U64 | ScalarType::F64 => 8,
        }
    }

    /// True for the integer types.
    pub fn is_integer(self) -> bool {
        !matches!(self, ScalarType::F32 | ScalarType::F64)
    }

    /// The type of a PLY type name (`uchar`, `uint8`, `float`, `float32`, …).
    pub fn from_ply_name(name: &str) -> Option<Self> {
        Some(match name {
            "char" | "int8" => ScalarType::I8,
            "uchar" | "uint8" => ScalarType::U8,
            "short" | "int16" => ScalarType::I16,
            "ushort" | "uint16" => ScalarType::U16,
            "int" | "int32" => ScalarType::I32,
            "uint" | "uint32" => ScalarType::U32,
            "float" | "float32" => ScalarType::F32,
            "double" | "float64" => ScalarType::F64,
            _ => return None,
        })
    }

    /// The PLY name of this type; 64-bit integers have none and are written as `double`.
    pub fn ply_name(self) -> &'static str {
        match self {
            ScalarType::I8 => "char",
            ScalarType::U8 => "uchar",
            ScalarType::I16 => "short",
            ScalarType::U16 => "ushort",
            ScalarType::I32 => "int",
            ScalarType::U32 => "uint",
            ScalarType::F32 => "float",
            ScalarType::I64 | ScalarType::U64 | ScalarType::F64 => "double",
        }
    }

    /// Reads one value from the first `size()` bytes of `b` (which must hold them).
    #[inline]
    pub(crate) fn load(self, b: &[u8], big: bool) -> f64 {
        macro_rules! get {
            ($t:ty, $n:expr) => {{
                let mut a = [0u8; $n];
                a.copy_from_slice(&b[..$n]);
                (if big { <$t>::from_be_bytes(a) } else { <$t>::from_le_bytes(a) }) as f64
            }};
        }
        match self {
            ScalarType::I8 => b[0] as i8 as f64,
            ScalarType::U8 => b[0] as f64,
            ScalarType::I16 => get!(i16, 2),
            ScalarType::U16 => get!(u16, 2),
            ScalarType::I32 => get!(i32, 4),
            ScalarType::U32 => get!(u32, 4),
            ScalarType::I64 => get!(i64, 8),
            ScalarType::U64 => get!(u64, 8),
            ScalarType::F32 => get!(f32, 4),
            ScalarType::F64 => get!(f64, 8),
        }
    }

    /// Parses a text token as this type; floats parse at their own precision so f32 values
    /// printed shortest-round-trip come back bit-exact. NaN and infinities are accepted.
    pub(crate) fn parse_token(self, token: &str) -> Option<f64> {
        match self {
            ScalarType::F32 => token.parse::<f32>().ok().map(f64::from),
            ScalarType::F64 => token.parse::<f64>().ok(),
            ScalarType::U8 | ScalarType::U16 | ScalarType::U32 | ScalarType::U64 => token.parse::<u64>().ok().map(|v| v as f64),
            _ => token.parse::<i64>().ok().map(|v| v as f64),
        }
        .filter(|v| !self.is_integer() || self.holds(*v))
    }

    fn holds(self, v: f64) -> bool {
        let (lo, hi) = match self {
            ScalarType::I8 => (i8::MIN as f64, i8::MAX as f64),
            ScalarType::U8 => (0.0, u8::MAX as f64),
            ScalarType::I16 => (i16::MIN as f64, i16::MAX as f64),
            ScalarType::U16 => (0.0, u16::MAX as f64),
            ScalarType::I32 => (i32::MIN as f64, i32::MAX as f64),
            ScalarType::U32 => (0.0, u32::MAX as f64),
            _ => return true,
        };
        (lo..=hi).contains(&v)
    }
}

/// The canonical name of a field name across formats (`normal_x` → `nx`).
pub(crate) fn canonical(name: &str) -> &str {
    match name {
        "normal_x" => "nx",
        "normal_y" => "ny",
        "normal_z" => "nz",
        other => other,
    }
}

/// Reads `organised <rows> <cols>` (or `organized …`) from a comment text.
pub(crate) fn parse_grid_note(text: &str) -> Option<Grid> {
    let mut w = text.split_whitespace();
    let word = w.next()?;
    if word != "organised" && word != "organized" {
        return None;
    }
    let rows = w.next()?.parse().ok()?;
    let cols = w.next()?.parse().ok()?;
    Some(Grid { rows, cols })
}
