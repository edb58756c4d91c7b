//! Recorded sessions: everything a capture produced, in one MCAP file that Foxglove opens.
//!
//! Every message is JSON (`message_encoding = "json"`, schemas `jsonschema`). Swath's own
//! channels hold the exact data — every float as base64 of its little-endian bytes, so a
//! replay is bit-exact:
//!
//! | topic | schema | content |
//! |---|---|---|
//! | `/swath/cell` | `swath.Cell` | cell TOML, session metadata, profile and pose counts (one message) |
//! | `/swath/profile` | `swath.Profile` | one per profile: index, stamp (ns), seq, x/z (f32), intensity/width (u16) |
//! | `/swath/pose` | `swath.Pose` | one per pose: index, stamp (ns), `base_from_tcp` (7 × f64), native robot values |
//! | `/swath/truth` | `swath.Truth` | ground truth (one message, when known): scene, mesh, per-profile `base_from_sensor`, exposure stamps |
//!
//! Foxglove's well-known types show the scan (metres, as Foxglove expects):
//!
//! | topic | schema | content |
//! |---|---|---|
//! | `/robot/pose` | `foxglove.PoseInFrame` | the TCP in frame `base` |
//! | `/tf` | `foxglove.FrameTransform` | `world → base`, `tcp → sensor` (from the cell), `base → tcp` per pose |
//! | `/profiler/points` | `foxglove.PointCloud` | each profile in frame `sensor` (x, y = 0, z, intensity) |
//!
//! Log times are nanoseconds on the robot clock: a pose at its stamp, a profile at its stamp + δ
//! (the cell's `time_offset_ms`), negative times clamped to 0; the exact stamps are in the
//! payloads. The reader uses only the `/swath/*` channels.

use std::collections::BTreeMap;
use std::io::{Cursor, Seek, Write};
use std::path::Path;

use base64::engine::general_purpose::STANDARD as B64;
use base64::Engine as _;
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use swath_cell::CellConfig;
use swath_cloud::Profile;
use swath_geom::pose::Convention;
use swath_geom::Iso3;

use crate::error::{Error, Result};

/// Ground truth of a simulated capture.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Truth {
    /// Name of the scene (e.g. a built-in twin scene).
    pub scene: String,
    /// Reference to the scene mesh (path or name), when there is one.
    pub mesh: Option<String>,
    /// The true sensor pose per profile, base frame, mm.
    pub base_from_sensor: Vec<Iso3>,
    /// The true exposure time per profile, robot clock, ns.
    pub exposure_nanos: Vec<i64>,
}

/// Descriptive data of a session.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct SessionMeta {
    /// Name of the capture.
    pub name: String,
    /// When it was recorded (RFC 3339), or empty.
    pub created: String,
    /// Convention of the native pose values in [`Session::pose_values`], when recorded.
    pub robot_convention: Option<Convention>,
    /// Free text.
    pub notes: String,
}

/// Everything one capture produced.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Session {
    /// The cell configuration as TOML (see `swath-cell`); empty means the default cell.
    pub cell_toml: String,
    /// The profiles, in arrival order (sensor clock stamps).
    pub profiles: Vec<Profile>,
    /// The robot stream: `(stamp_nanos, base_from_tcp)`, mm, robot clock.
    pub poses: Vec<(i64, Iso3)>,
    /// The robot's own numbers for each pose (in `meta.robot_convention`): empty, or one entry per pose.
    pub pose_values: Vec<Vec<f64>>,
    /// Ground truth, for simulated captures.
    pub truth: Option<Truth>,
    /// Descriptive data.
    pub meta: SessionMeta,
}

#[derive(Serialize, Deserialize)]
struct CellMsg {
    cell_toml: String,
    meta: SessionMeta,
    profile_count: usize,
    pose_count: usize,
    has_truth: bool,
}

#[derive(Serialize, Deserialize)]
struct ProfileMsg {
    index: usize,
    stamp_nanos: i64,
    seq: u64,
    count: usize,
    x_mm_f32le: String,
    z_mm_f32le: String,
    intensity_u16le: Option<String>,
    width_u16le: Option<String>,
}

#[derive(Serialize, Deserialize)]
struct PoseMsg {
    index: usize,
    stamp_nanos: i64,
    frame_id: String,
    child_frame_id: String,
    /// tx, ty, tz (mm), qx, qy, qz, qw — exact.
    base_from_tcp_f64le: String,
    /// The same, readable (mm).
    translation_mm: [f64; 3],
    /// The same, readable.
    rotation_xyzw: [f64; 4],
    /// Native values, exact; empty when not recorded.
    values_f64le: String,
    /// Native values, readable.
    values: Vec<f64>,
}

#[derive(Serialize, Deserialize)]
struct TruthMsg {
    scene: String,
    mesh: Option<String>,
    rows: usize,
    base_from_sensor_f64le: String,
    exposure_nanos: Vec<i64>,
}

const TOPIC_CELL: &str = "/swath/cell";
const TOPIC_PROFILE: &str = "/swath/profile";
const TOPIC_POSE: &str = "/swath/pose";
const TOPIC_TRUTH: &str = "/swath/truth";

fn mcap_error(source_name: &str) -> impl Fn(mcap::McapError) -> Error + '_ {
    move |e| Error::Mcap { message: e.to_string(), source_name: source_name.to_string() }
}

fn session_error(source_name: &str, message: impl Into<String>) -> Error {
    Error::Session { message: message.into(), source_name: source_name.to_string() }
}

// ---------- exact little-endian encodings ----------

fn b64_f32(values: &[f32]) -> String {
    B64.encode(values.iter().flat_map(|v| v.to_le_bytes()).collect::<Vec<u8>>())
}

fn b64_f64(values: &[f64]) -> String {
    B64.encode(values.iter().flat_map(|v| v.to_le_bytes()).collect::<Vec<u8>>())
}

fn b64_u16(values: &[u16]) -> String {
    B64.encode(values.iter().flat_map(|v| v.to_le_bytes()).collect::<Vec<u8>>())
}

fn decode<const N: usize>(text: &str, what: &str) -> Result<Vec<[u8; N]>, String> {
    let bytes = B64.decode(text).map_err(|e| format!("{what}: bad base64 ({e})"))?;
    if bytes.len() % N != 0 {
        return Err(format!("{what}: {} bytes is not a multiple of {N}", bytes.len()));
    }
    Ok(bytes.chunks_exact(N).map(|c| c.try_into().unwrap_or([0; N])).collect())
}

fn unb64_f32(text: &str, what: &str) -> Result<Vec<f32>, String> {
    Ok(decode::<4>(text, what)?.into_iter().map(f32::from_le_bytes).collect())
}

fn unb64_f64(text: &str, what: &str) -> Result<Vec<f64>, String> {
    Ok(decode::<8>(text, what)?.into_iter().map(f64::from_le_bytes).collect())
}

fn unb64_u16(text: &str, what: &str) -> Result<Vec<u16>, String> {
    Ok(decode::<2>(text, what)?.into_iter().map(u16::from_le_bytes).collect())
}

fn iso_values(iso: &Iso3) -> [f64; 7] {
    let t = iso.translation.vector;
    let q = iso.rotation.coords; // i, j, k, w
    [t.x, t.y, t.z, q.x, q.y, q.z, q.w]
}

fn iso_from_exact(v: &[f64]) -> Iso3 {
    let q = nalgebra::Quaternion::new(v[6], v[3], v[4], v[5]);
    Iso3::from_parts(nalgebra::Translation3::new(v[0], v[1], v[2]), nalgebra::UnitQuaternion::new_unchecked(q))
}

// ---------- Foxglove messages (metres) ----------

fn foxglove_time(nanos: u64) -> Value {
    json!({ "sec": nanos.div_euclid(1_000_000_000), "nsec": nanos.rem_euclid(1_000_000_000) })
}

fn foxglove_pose(iso: &Iso3) -> Value {
    let v = iso_values(iso);
    json!({
        "position": { "x": v[0] / 1000.0, "y": v[1] / 1000.0, "z": v[2] / 1000.0 },
        "orientation": { "x": v[3], "y": v[4], "z": v[5], "w": v[6] },
    })
}

fn frame_transform(nanos: u64, parent: &str, child: &str, parent_from_child: &Iso3) -> Value {
    let v = iso_values(parent_from_child);
    json!({
        "timestamp": foxglove_time(nanos),
        "parent_frame_id": parent,
        "child_frame_id": child,
        "translation": { "x": v[0] / 1000.0, "y": v[1] / 1000.0, "z": v[2] / 1000.0 },
        "rotation": { "x": v[3], "y": v[4], "z": v[5], "w": v[6] },
    })
}

/// A profile as a Foxglove point cloud in frame `sensor`: x, y, z (m, f32) and intensity (f32).
fn foxglove_points(nanos: u64, profile: &Profile) -> Value {
    let mut data = Vec::with_capacity(profile.len() * 16);
    for i in 0..profile.len() {
        let intensity = profile.intensity.as_ref().and_then(|v| v.get(i)).map_or(0.0, |&v| f32::from(v));
        for v in [profile.x_mm[i] / 1000.0, 0.0, profile.z_mm[i] / 1000.0, intensity] {
            data.extend_from_slice(&v.to_le_bytes());
        }
    }
    let field = |name: &str, offset: u32| json!({ "name": name, "offset": offset, "type": 7 });
    json!({
        "timestamp": foxglove_time(nanos),
        "frame_id": "sensor",
        "pose": foxglove_pose(&Iso3::identity()),
        "point_stride": 16,
        "fields": [field("x", 0), field("y", 4), field("z", 8), field("intensity", 12)],
        "data": B64.encode(data),
    })
}

// ---------- JSON schemas ----------

fn vector3_schema(title: &str) -> Value {
    json!({ "title": title, "type": "object", "properties": {
        "x": { "type": "number" }, "y": { "type": "number" }, "z": { "type": "number" } } })
}

fn quaternion_schema() -> Value {
    json!({ "title": "foxglove.Quaternion", "type": "object", "properties": {
        "x": { "type": "number" }, "y": { "type": "number" }, "z": { "type": "number" }, "w": { "type": "number" } } })
}

fn time_schema() -> Value {
    json!({ "type": "object", "title": "time", "properties": {
        "sec": { "type": "integer", "minimum": 0 }, "nsec": { "type": "integer", "minimum": 0, "maximum": 999_999_999 } } })
}

fn pose_schema() -> Value {
    json!({ "title": "foxglove.Pose", "type": "object", "properties": {
        "position": vector3_schema("foxglove.Vector3"), "orientation": quaternion_schema() } })
}

fn foxglove_schemas() -> [(&'static str, Value); 3] {
    let numeric_type = json!({ "title": "foxglove.NumericType", "oneOf": [
        { "title": "UNKNOWN", "const": 0 }, { "title": "UINT8", "const": 1 }, { "title": "INT8", "const": 2 },
        { "title": "UINT16", "const": 3 }, { "title": "INT16", "const": 4 }, { "title": "UINT32", "const": 5 },
        { "title": "INT32", "const": 6 }, { "title": "FLOAT32", "const": 7 }, { "title": "FLOAT64", "const": 8 } ] });
    [
        (
            "foxglove.PoseInFrame",
            json!({ "title": "foxglove.PoseInFrame", "type": "object", "properties": {
            "timestamp": time_schema(), "frame_id": { "type": "string" }, "pose": pose_schema() } }),
        ),
        (
            "foxglove.FrameTransform",
            json!({ "title": "foxglove.FrameTransform", "type": "object", "properties": {
            "timestamp": time_schema(), "parent_frame_id": { "type": "string" }, "child_frame_id": { "type": "string" },
            "translation": vector3_schema("foxglove.Vector3"), "rotation": quaternion_schema() } }),
        ),
        (
            "foxglove.PointCloud",
            json!({ "title": "foxglove.PointCloud", "type": "object", "properties": {
            "timestamp": time_schema(), "frame_id": { "type": "string" }, "pose": pose_schema(),
            "point_stride": { "type": "integer", "minimum": 0 },
            "fields": { "type": "array", "items": { "title": "foxglove.PackedElementField", "type": "object", "properties": {
                "name": { "type": "string" }, "offset": { "type": "integer", "minimum": 0 }, "type": numeric_type } } },
            "data": { "type": "string", "contentEncoding": "base64" } } }),
        ),
    ]
}

fn swath_schema(title: &str, properties: Value) -> Value {
    json!({ "title": title, "type": "object", "properties": properties })
}

fn swath_schemas() -> [(&'static str, Value); 4] {
    let b64 = |d: &str| json!({ "type": "string", "contentEncoding": "base64", "description": d });
    let int = json!({ "type": "integer" });
    [
        (
            "swath.Cell",
            swath_schema(
                "swath.Cell",
                json!({
            "cell_toml": { "type": "string", "description": "cell configuration, TOML" },
            "meta": { "type": "object" }, "profile_count": int, "pose_count": int, "has_truth": { "type": "boolean" } }),
            ),
        ),
        (
            "swath.Profile",
            swath_schema(
                "swath.Profile",
                json!({
            "index": int, "stamp_nanos": int, "seq": int, "count": int,
            "x_mm_f32le": b64("x per sample, mm, little-endian f32"), "z_mm_f32le": b64("z per sample, mm, little-endian f32"),
            "intensity_u16le": b64("intensity per sample, little-endian u16, or null"),
            "width_u16le": b64("width per sample, little-endian u16, or null") }),
            ),
        ),
        (
            "swath.Pose",
            swath_schema(
                "swath.Pose",
                json!({
            "index": int, "stamp_nanos": int, "frame_id": { "type": "string" }, "child_frame_id": { "type": "string" },
            "base_from_tcp_f64le": b64("tx ty tz (mm) qx qy qz qw, little-endian f64"),
            "translation_mm": { "type": "array", "items": { "type": "number" } },
            "rotation_xyzw": { "type": "array", "items": { "type": "number" } },
            "values_f64le": b64("native robot values, little-endian f64"),
            "values": { "type": "array", "items": { "type": "number" } } }),
            ),
        ),
        (
            "swath.Truth",
            swath_schema(
                "swath.Truth",
                json!({
            "scene": { "type": "string" }, "mesh": { "type": ["string", "null"] }, "rows": int,
            "base_from_sensor_f64le": b64("per profile tx ty tz (mm) qx qy qz qw, little-endian f64"),
            "exposure_nanos": { "type": "array", "items": int } }),
            ),
        ),
    ]
}

// ---------- writing ----------

/// One message to write: log time (ns), topic, JSON payload.
struct Outgoing {
    log_time: u64,
    topic: &'static str,
    data: Vec<u8>,
}

fn to_json(value: &impl Serialize) -> Result<Vec<u8>> {
    serde_json::to_vec(value).map_err(|e| Error::BadInput(format!("cannot encode JSON: {e}")))
}

fn log_time(stamp_nanos: i64) -> u64 {
    u64::try_from(stamp_nanos).unwrap_or(0)
}

fn check_session(session: &Session) -> Result<()> {
    if !session.pose_values.is_empty() && session.pose_values.len() != session.poses.len() {
        return Err(Error::BadInput(format!("{} poses but {} native value lists", session.poses.len(), session.pose_values.len())));
    }
    if let Some(t) = &session.truth {
        let n = session.profiles.len();
        if t.base_from_sensor.len() != n || t.exposure_nanos.len() != n {
            return Err(Error::BadInput(format!(
                "{n} profiles but truth holds {} poses and {} exposure stamps",
                t.base_from_sensor.len(),
                t.exposure_nanos.len()
            )));
        }
    }
    session.profiles.iter().try_for_each(|p| p.validate().map_err(Error::from))
}

fn messages(session: &Session, cell: &CellConfig) -> Result<Vec<Outgoing>> {
    let offset = cell.time_offset_nanos();
    let first = session.poses.iter().map(|p| p.0).chain(session.profiles.iter().map(|p| p.stamp_nanos.saturating_add(offset))).min();
    let t0 = log_time(first.unwrap_or(0));
    let mut out = vec![Outgoing {
        log_time: t0,
        topic: TOPIC_CELL,
        data: to_json(&CellMsg {
            cell_toml: session.cell_toml.clone(),
            meta: session.meta.clone(),
            profile_count: session.profiles.len(),
            pose_count: session.poses.len(),
            has_truth: session.truth.is_some(),
        })?,
    }];
    let tcp_from_sensor = cell.flange_from_tcp.inverse() * cell.flange_from_sensor;
    out.push(Outgoing { log_time: t0, topic: "/tf", data: to_json(&frame_transform(t0, "world", "base", &cell.world_from_base))? });
    out.push(Outgoing { log_time: t0, topic: "/tf", data: to_json(&frame_transform(t0, "tcp", "sensor", &tcp_from_sensor))? });
    if let Some(truth) = &session.truth {
        let exact: Vec<f64> = truth.base_from_sensor.iter().flat_map(iso_values).collect();
        let msg = TruthMsg {
            scene: truth.scene.clone(),
            mesh: truth.mesh.clone(),
            rows: truth.base_from_sensor.len(),
            base_from_sensor_f64le: b64_f64(&exact),
            exposure_nanos: truth.exposure_nanos.clone(),
        };
        out.push(Outgoing { log_time: t0, topic: TOPIC_TRUTH, data: to_json(&msg)? });
    }
    for (index, (stamp, base_from_tcp)) in session.poses.iter().enumerate() {
        let t = log_time(*stamp);
        let values = session.pose_values.get(index).cloned().unwrap_or_default();
        let v = iso_values(base_from_tcp);
        let msg = PoseMsg {
            index,
            stamp_nanos: *stamp,
            frame_id: "base".into(),
            child_frame_id: "tcp".into(),
            base_from_tcp_f64le: b64_f64(&v),
            translation_mm: [v[0], v[1], v[2]],
            rotation_xyzw: [v[3], v[4], v[5], v[6]],
            values_f64le: b64_f64(&values),
            values,
        };
        out.push(Outgoing { log_time: t, topic: TOPIC_POSE, data: to_json(&msg)? });
        let in_frame = json!({ "timestamp": foxglove_time(t), "frame_id": "base", "pose": foxglove_pose(base_from_tcp) });
        out.push(Outgoing { log_time: t, topic: "/robot/pose", data: to_json(&in_frame)? });
        out.push(Outgoing { log_time: t, topic: "/tf", data: to_json(&frame_transform(t, "base", "tcp", base_from_tcp))? });
    }
    for (index, p) in session.profiles.iter().enumerate() {
        let t = log_time(p.stamp_nanos.saturating_add(offset));
        let msg = ProfileMsg {
            index,
            stamp_nanos: p.stamp_nanos,
            seq: p.seq,
            count: p.len(),
            x_mm_f32le: b64_f32(&p.x_mm),
            z_mm_f32le: b64_f32(&p.z_mm),
            intensity_u16le: p.intensity.as_deref().map(b64_u16),
            width_u16le: p.width.as_deref().map(b64_u16),
        };
        out.push(Outgoing { log_time: t, topic: TOPIC_PROFILE, data: to_json(&msg)? });
        out.push(Outgoing { log_time: t, topic: "/profiler/points", data: to_json(&foxglove_points(t, p))? });
    }
    out.sort_by_key(|m| m.log_time); // stable: same-time messages keep their order
    Ok(out)
}

/// Writes `session` as MCAP into `writer`; `name` names the destination in errors.
///
/// # Errors
/// An invalid cell TOML, inconsistent lengths (native values, truth), a failing writer.
pub fn write_session_to<W: Write + Seek>(writer: W, session: &Session, name: &str) -> Result<()> {
    check_session(session)?;
    let cell = CellConfig::from_toml_str(&session.cell_toml, &format!("{name} /swath/cell"))
        .map_err(|e| Error::BadInput(format!("session cell configuration: {e}")))?;
    let outgoing = messages(session, &cell)?;
    let err = mcap_error(name);
    let options = mcap::WriteOptions::new().profile("swath").library(concat!("swath-acquire ", env!("CARGO_PKG_VERSION")));
    let mut mcap_writer = options.create(writer).map_err(&err)?;
    let mut channels: BTreeMap<&str, u16> = BTreeMap::new();
    let topics = [
        (TOPIC_CELL, "swath.Cell"),
        (TOPIC_PROFILE, "swath.Profile"),
        (TOPIC_POSE, "swath.Pose"),
        (TOPIC_TRUTH, "swath.Truth"),
        ("/robot/pose", "foxglove.PoseInFrame"),
        ("/tf", "foxglove.FrameTransform"),
        ("/profiler/points", "foxglove.PointCloud"),
    ];
    let schemas: BTreeMap<&str, Value> = swath_schemas().into_iter().chain(foxglove_schemas()).collect();
    for (topic, schema_name) in topics {
        let schema = schemas.get(schema_name).map(|s| s.to_string()).unwrap_or_default();
        let schema_id = mcap_writer.add_schema(schema_name, "jsonschema", schema.as_bytes()).map_err(&err)?;
        let channel_id = mcap_writer.add_channel(schema_id, topic, "json", &BTreeMap::new()).map_err(&err)?;
        channels.insert(topic, channel_id);
    }
    for (sequence, m) in outgoing.iter().enumerate() {
        let channel_id = channels.get(m.topic).copied().unwrap_or_default();
        let header = mcap::records::MessageHeader { channel_id, sequence: sequence as u32, log_time: m.log_time, publish_time: m.log_time };
        mcap_writer.write_to_known_channel(&header, &m.data).map_err(&err)?;
    }
    mcap_writer.finish().map_err(&err)?;
    Ok(())
}

/// The session as MCAP bytes.
pub fn session_to_bytes(session: &Session) -> Result<Vec<u8>> {
    let mut cursor = Cursor::new(Vec::new());
    write_session_to(&mut cursor, session, "memory")?;
    Ok(cursor.into_inner())
}

/// Writes `session` to an MCAP file at `path`.
pub fn write_session(path: &Path, session: &Session) -> Result<()> {
    let bytes = session_to_bytes(session)?;
    std::fs::write(path, bytes).map_err(|source| Error::Io { action: "write", path: path.display().to_string(), source })
}

// ---------- reading ----------

#[derive(Default)]
struct Collected {
    cell: Option<CellMsg>,
    profiles: Vec<ProfileMsg>,
    poses: Vec<PoseMsg>,
    truth: Option<TruthMsg>,
}

fn parse_message<T: for<'de> Deserialize<'de>>(data: &[u8], topic: &str, sequence: u32, source_name: &str) -> Result<T> {
    serde_json::from_slice(data).map_err(|e| session_error(source_name, format!("{topic} message {sequence}: {e}")))
}

fn collect(bytes: &[u8], source_name: &str) -> Result<Collected> {
    let err = mcap_error(source_name);
    let mut c = Collected::default();
    let options = mcap::read::Options::ValidateChunkCrcs.into();
    for message in mcap::MessageStream::new_with_options(bytes, options).map_err(&err)? {
        let m = message.map_err(&err)?;
        let (topic, seq) = (m.channel.topic.as_str(), m.sequence);
        match topic {
            TOPIC_CELL => c.cell = Some(parse_message(&m.data, topic, seq, source_name)?),
            TOPIC_PROFILE => c.profiles.push(parse_message(&m.data, topic, seq, source_name)?),
            TOPIC_POSE => c.poses.push(parse_message(&m.data, topic, seq, source_name)?),
            TOPIC_TRUTH => c.truth = Some(parse_message(&m.data, topic, seq, source_name)?),
            _ => {}
        }
    }
    Ok(c)
}

fn profile_from(msg: ProfileMsg) -> Result<Profile, String> {
    let what = |column: &str| format!("/swath/profile {} {column}", msg.index);
    let decode_u16 = |v: &Option<String>, column: &str| v.as_deref().map(|t| unb64_u16(t, &what(column))).transpose();
    let profile = Profile {
        stamp_nanos: msg.stamp_nanos,
        seq: msg.seq,
        x_mm: unb64_f32(&msg.x_mm_f32le, &what("x"))?,
        z_mm: unb64_f32(&msg.z_mm_f32le, &what("z"))?,
        intensity: decode_u16(&msg.intensity_u16le, "intensity")?,
        width: decode_u16(&msg.width_u16le, "width")?,
    };
    if profile.len() != msg.count {
        return Err(format!("{}: {} samples, header says {}", what("x"), profile.len(), msg.count));
    }
    profile.validate().map_err(|e| e.to_string())?;
    Ok(profile)
}

fn pose_from(msg: &PoseMsg) -> Result<((i64, Iso3), Vec<f64>), String> {
    let what = format!("/swath/pose {}", msg.index);
    let v = unb64_f64(&msg.base_from_tcp_f64le, &what)?;
    if v.len() != 7 {
        return Err(format!("{what}: {} pose values, expected 7", v.len()));
    }
    Ok(((msg.stamp_nanos, iso_from_exact(&v)), unb64_f64(&msg.values_f64le, &what)?))
}

fn truth_from(msg: TruthMsg, profiles: usize) -> Result<Truth, String> {
    let v = unb64_f64(&msg.base_from_sensor_f64le, "/swath/truth base_from_sensor")?;
    if v.len() != 7 * profiles || msg.exposure_nanos.len() != profiles || msg.rows != profiles {
        return Err(format!("/swath/truth holds {} poses and {} stamps for {profiles} profiles", v.len() / 7, msg.exposure_nanos.len()));
    }
    Ok(Truth {
        scene: msg.scene,
        mesh: msg.mesh,
        base_from_sensor: v.chunks_exact(7).map(iso_from_exact).collect(),
        exposure_nanos: msg.exposure_nanos,
    })
}

/// Indices must be exactly 0..n after sorting (none missing, none twice).
fn check_indices(indices: impl Iterator<Item = usize>, expected: usize, topic: &str) -> Result<(), String> {
    let mut count = 0;
    for (k, index) in indices.enumerate() {
        if index != k {
            return Err(format!("{topic}: message index {index} where {k} was expected (missing or repeated messages)"));
        }
        count += 1;
    }
    if count != expected {
        return Err(format!("{topic}: {count} messages, the cell message says {expected}"));
    }
    Ok(())
}

/// Reads a session from MCAP bytes; `source_name` names the input in errors.
///
/// # Errors
/// A truncated or corrupt container, chunk CRCs checked ([`Error::Mcap`]); missing, repeated or malformed
/// `/swath/*` messages ([`Error::Session`]).
pub fn read_session_bytes(bytes: &[u8], source_name: &str) -> Result<Session> {
    let mut c = collect(bytes, source_name)?;
    let cell = c.cell.take().ok_or_else(|| session_error(source_name, "no /swath/cell message: not a Swath session"))?;
    c.profiles.sort_by_key(|m| m.index);
    c.poses.sort_by_key(|m| m.index);
    let bad = |m: String| session_error(source_name, m);
    check_indices(c.profiles.iter().map(|m| m.index), cell.profile_count, TOPIC_PROFILE).map_err(bad)?;
    check_indices(c.poses.iter().map(|m| m.index), cell.pose_count, TOPIC_POSE).map_err(bad)?;
    if cell.has_truth != c.truth.is_some() {
        return Err(bad(format!(
            "the cell message says has_truth = {}, but /swath/truth is {}",
            cell.has_truth,
            if c.truth.is_some() { "present" } else { "missing" }
        )));
    }
    let profiles = c.profiles.into_iter().map(profile_from).collect::<Result<Vec<_>, String>>().map_err(bad)?;
    let mut poses = Vec::with_capacity(c.poses.len());
    let mut pose_values = Vec::with_capacity(c.poses.len());
    for msg in &c.poses {
        let (pose, values) = pose_from(msg).map_err(bad)?;
        poses.push(pose);
        pose_values.push(values);
    }
    if pose_values.iter().all(Vec::is_empty) {
        pose_values.clear();
    }
    let truth = c.truth.map(|t| truth_from(t, profiles.len())).transpose().map_err(bad)?;
    Ok(Session { cell_toml: cell.cell_toml, profiles, poses, pose_values, truth, meta: cell.meta })
}

/// Reads a session from an MCAP file.
pub fn read_session(path: &Path) -> Result<Session> {
    let bytes = std::fs::read(path).map_err(|source| Error::Io { action: "read", path: path.display().to_string(), source })?;
    read_session_bytes(&bytes, &path.display().to_string())
}
