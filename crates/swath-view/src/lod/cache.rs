//! The octree cached beside its cloud: `FILE.swathlod/meta.json` (the [`LodMeta`], with the
//! source's size and modification time) and `FILE.swathlod/chunks.bin`. A cache whose stamp,
//! version or chunk length does not match is rebuilt; it is written to a temporary folder
//! first and renamed, so a crash leaves no half cache.

use std::path::{Path, PathBuf};
use std::time::UNIX_EPOCH;

use crate::error::{Error, Result};
use crate::lod::build::Built;
use crate::lod::{Lod, LodMeta, Stamp, Store, VERSION};

/// The cache folder of `path`: `path` with `.swathlod` appended.
pub fn dir_of(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(".swathlod");
    PathBuf::from(name)
}

/// The size and modification time of `path`.
///
/// # Errors
/// The file's metadata cannot be read.
pub fn stamp(path: &Path) -> Result<Stamp> {
    let meta = std::fs::metadata(path).map_err(|e| Error::unusable(path, format!("cannot read: {e}")))?;
    let mtime_ns = meta.modified().ok().and_then(|t| t.duration_since(UNIX_EPOCH).ok()).map_or(0, |d| d.as_nanos());
    Ok(Stamp { size: meta.len(), mtime_ns })
}

/// The cached octree of `path` when the cache is current, else `None`.
///
/// # Errors
/// The source file's metadata cannot be read.
pub fn load(path: &Path) -> Result<Option<Lod>> {
    let now = stamp(path)?;
    let dir = dir_of(path);
    let Ok(text) = std::fs::read_to_string(dir.join("meta.json")) else { return Ok(None) };
    let Ok(meta) = serde_json::from_str::<LodMeta>(&text) else { return Ok(None) };
    let chunks = dir.join("chunks.bin");
    let expected: u64 = meta.nodes.iter().map(|n| n.bytes).sum();
    let current = meta.version == VERSION && meta.stamp == now && std::fs::metadata(&chunks).is_ok_and(|m| m.len() == expected);
    Ok(current.then_some(Lod { meta, store: Store::File(chunks) }))
}

/// Writes `built` as the cache of `path` and returns it served from there; on failure, the
/// octree back with the reason (so the caller can serve it from memory).
pub fn save(path: &Path, built: Built) -> std::result::Result<Lod, Box<(Built, Error)>> {
    let dir = dir_of(path);
    match write(&dir, &built) {
        Ok(()) => Ok(Lod { meta: built.meta, store: Store::File(dir.join("chunks.bin")) }),
        Err(e) => Err(Box::new((built, e))),
    }
}

fn write(dir: &Path, built: &Built) -> Result<()> {
    use std::io::Write;
    let mut tmp = dir.as_os_str().to_owned();
    tmp.push(format!(".tmp{}", std::process::id()));
    let tmp = PathBuf::from(tmp);
    let err = |path: &Path| {
        let path = path.to_path_buf();
        move |source| Error::Cache { path, source }
    };
    std::fs::create_dir_all(&tmp).map_err(err(&tmp))?;
    let chunks = tmp.join("chunks.bin");
    let mut out = std::io::BufWriter::new(std::fs::File::create(&chunks).map_err(err(&chunks))?);
    for chunk in &built.chunks {
        out.write_all(chunk).map_err(err(&chunks))?;
    }
    out.flush().map_err(err(&chunks))?;
    let meta = serde_json::to_string(&built.meta).map_err(|e| Error::Cache { path: tmp.clone(), source: e.into() })?;
    std::fs::write(tmp.join("meta.json"), meta).map_err(err(&tmp))?;
    if dir.exists() {
        std::fs::remove_dir_all(dir).map_err(err(dir))?;
    }
    std::fs::rename(&tmp, dir).map_err(err(dir))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lod::build::build;
    use swath_cloud::PointCloud;

    #[test]
    fn a_cache_is_used_until_the_file_changes() {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = dir.path().join("c.xyz");
        std::fs::write(&path, "0 0 0\n1 2 3\n").expect("write");
        let cloud = PointCloud::from_positions(vec![[0.0; 3], [1.0, 2.0, 3.0]]);
        let saved = save(&path, build(&cloud, stamp(&path).expect("stamp")).expect("points")).expect("writable");
        let loaded = load(&path).expect("stamp").expect("current cache");
        assert_eq!(loaded.meta, saved.meta);
        assert_eq!(loaded.chunk(0).expect("file").expect("root").len(), 24);
        std::fs::write(&path, "0 0 0\n1 2 3\n4 5 6\n").expect("rewrite");
        assert!(load(&path).expect("stamp").is_none(), "a longer file invalidates the cache");
    }
}
