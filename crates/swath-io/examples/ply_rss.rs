//! Peak memory of reading a binary PLY file: `ply_rss write PATH N` writes N points
//! (xyz + normals, f32) and `ply_rss read PATH` reads it back with `swath_io::read_any_file`
//! and prints one JSON line with the point count, the bytes the cloud's columns hold, the
//! process's peak resident memory (VmHWM) and their ratio. Linux only (reads /proc).
//! `ply_rss read-memory PATH` times decoding alone, the file already in memory, and prints the
//! peak (file bytes and cloud together) too.

use std::path::Path;
use std::time::Instant;

use swath_cloud::PointCloud;

fn synthetic(n: usize) -> PointCloud {
    let mut cloud = PointCloud::from_positions(
        (0..n).map(|i| [(i % 2000) as f32 * 0.05, (i / 2000) as f32 * 0.1, ((i * 7919) % 1000) as f32 * 0.001]).collect(),
    );
    cloud.normals = Some((0..n).map(|i| [0.0, ((i % 3) as f32 - 1.0) * 0.6, 0.8]).collect());
    cloud
}

fn vm_hwm_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    Some(line.split_whitespace().nth(1)?.parse::<u64>().ok()? * 1024)
}

fn column_bytes(c: &PointCloud) -> usize {
    let triples = 1 + c.normals.is_some() as usize + c.sensor_position.is_some() as usize;
    let u16s = [&c.intensity, &c.width, &c.scan_id].iter().filter(|x| x.is_some()).count();
    let u32s = [&c.row, &c.col].iter().filter(|x| x.is_some()).count();
    c.len() * (12 * triples + 2 * u16s + 4 * u32s + 4 * c.scalars.len())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    match args.get(1).map(String::as_str) {
        Some("write") if args.len() == 4 => {
            let cloud = synthetic(args[3].parse()?);
            let started = Instant::now();
            swath_io::write_cloud_file(Path::new(&args[2]), &cloud, &swath_io::WriteOptions::default())?;
            println!("{{\"points\": {}, \"write_s\": {:.4}}}", cloud.len(), started.elapsed().as_secs_f64());
        }
        Some("read") if args.len() == 3 => {
            let started = Instant::now();
            let cloud = swath_io::read_any_file(Path::new(&args[2]))?.cloud;
            let read_s = started.elapsed().as_secs_f64();
            let data = column_bytes(&cloud);
            let hwm = vm_hwm_bytes().unwrap_or(0);
            println!(
                "{{\"points\": {}, \"data_bytes\": {data}, \"vm_hwm_bytes\": {hwm}, \"hwm_over_data\": {:.4}, \"read_s\": {read_s:.4}}}",
                cloud.len(),
                hwm as f64 / data.max(1) as f64
            );
        }
        Some("read-memory") if args.len() == 3 => {
            // Decode time alone: the file is in memory first.
            let bytes = std::fs::read(&args[2])?;
            let started = Instant::now();
            let data = swath_io::ply::read_ply(&bytes, &args[2])?;
            let decode_s = started.elapsed().as_secs_f64();
            let hwm = vm_hwm_bytes().unwrap_or(0);
            println!(
                "{{\"points\": {}, \"file_bytes\": {}, \"data_bytes\": {}, \"vm_hwm_bytes\": {hwm}, \"decode_s\": {decode_s:.4}}}",
                data.cloud.len(),
                bytes.len(),
                column_bytes(&data.cloud)
            );
        }
        _ => return Err("usage: ply_rss write PATH N | ply_rss read PATH | ply_rss read-memory PATH".into()),
    }
    Ok(())
}
