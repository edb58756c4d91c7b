//! Streaming a PLY file: a binary vertex element that comes first is read by a second thread
//! in blocks while the first decodes them, so peak memory stays near the size of the cloud.

use std::io::Read;
use std::sync::mpsc;

use super::body::{read_ply_with_progress, truncated, vertex_builder, vertex_layout, BodyReader, PlyData};
use super::header::{parse_header, PlyEncoding, PropKind};
use crate::columns::TASK_RECORDS;
use crate::error::{Error, Result};
use crate::progress::Throttle;

/// Bytes of vertex records read per block when streaming a binary file (two blocks in flight).
const STREAM_BLOCK_BYTES: usize = 2 << 20;

/// Reads a PLY file from a stream of `total_bytes` bytes. A binary vertex element that comes
/// first is decoded in blocks as it arrives, so peak memory stays near the size of the cloud;
/// the rest of the file is read into memory and parsed like [`read_ply`](super::read_ply).
pub fn read_ply_stream(
    input: &mut (dyn Read + Send),
    total_bytes: u64,
    source_name: &str,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<PlyData> {
    let io = |e| Error::Io { action: "read", path: source_name.to_string(), source: e };
    let mut head = Vec::new();
    let header = loop {
        let before = head.len();
        (&mut *input).take(64 << 10).read_to_end(&mut head).map_err(io)?;
        let complete = head.len() == before;
        if let Some(h) = parse_header(&head, source_name, complete)? {
            break h;
        }
    };
    let first = header.elements.first();
    let streamable = header.encoding != PlyEncoding::Ascii
        && first.is_some_and(|e| e.name == "vertex" && e.props.iter().all(|p| matches!(p.kind, PropKind::Scalar(_))));
    if !streamable {
        input.read_to_end(&mut head).map_err(io)?;
        return read_ply_with_progress(&head, source_name, progress);
    }
    let mut throttle = Throttle::new(total_bytes, progress);
    let vertex = &header.elements[0];
    let layout = vertex_layout(vertex);
    let big = header.encoding == PlyEncoding::BinaryBigEndian;
    let body_offset = header.body_offset as u64;
    let need = (vertex.count as u64).checked_mul(layout.stride as u64);
    let available = total_bytes.saturating_sub(body_offset);
    if need.is_none_or(|need| need > available) {
        return Err(truncated(source_name, total_bytes, vertex, layout.stride, available));
    }
    let mut builder = vertex_builder(&layout, vertex, source_name)?;
    let pending = head.split_off(header.body_offset);
    let plan = StreamPlan { stride: layout.stride, count: vertex.count, per_block: records_per_block(layout.stride) };
    let reader_input = &mut *input;
    let pending = std::thread::scope(|scope| -> Result<Vec<u8>> {
        let (free_tx, free_rx) = mpsc::channel::<Vec<u8>>();
        let (full_tx, full_rx) = mpsc::sync_channel::<(Vec<u8>, usize)>(1);
        for _ in 0..2 {
            // Two buffers: one being filled by the reader thread while the other is decoded.
            let _ = free_tx.send(vec![0u8; plan.per_block.min(plan.count) * plan.stride]);
        }
        let reader = scope.spawn(move || read_blocks(reader_input, pending, plan, &free_rx, &full_tx));
        let mut done = 0usize;
        let mut outcome = Ok(());
        while done < plan.count {
            let count = plan.per_block.min(plan.count - done);
            let want = count * plan.stride;
            let file_offset = body_offset + (done * plan.stride) as u64;
            let Ok((block, got)) = full_rx.recv() else { break };
            if got < want {
                let end = file_offset + got as u64;
                outcome = Err(truncated(source_name, end, vertex, plan.stride, end - body_offset));
                break;
            }
            if let Err(e) = layout.decode(&mut builder, &block[..want], done, count, big, file_offset, source_name) {
                outcome = Err(e);
                break;
            }
            done += count;
            throttle.report(file_offset + want as u64);
            let _ = free_tx.send(block);
        }
        drop(free_tx);
        drop(full_rx);
        let pending = match reader.join() {
            Ok(r) => r.map_err(io)?,
            Err(_) => {
                return Err(Error::Unsupported {
                    what: "the PLY reader thread stopped unexpectedly".into(),
                    source_name: source_name.into(),
                })
            }
        };
        outcome?;
        Ok(pending)
    })?;
    let mut block = pending;
    let rest_offset = body_offset as usize + vertex.count * layout.stride;
    input.read_to_end(&mut block).map_err(io)?;
    // Error offsets of later elements must count from the file start: parse the rest as if it
    // followed `rest_offset` bytes.
    let mut reader = BodyReader::new(&header, source_name, &block, 0);
    reader.base = rest_offset as u64;
    reader.cloud = Some(builder.cloud);
    for el in &header.elements[1..] {
        reader.element(el, &mut throttle)?;
    }
    throttle.finish();
    reader.finish(header)
}

/// Sizes of the blocks a binary vertex element is streamed in.
#[derive(Debug, Clone, Copy)]
struct StreamPlan {
    /// Bytes per record.
    stride: usize,
    /// Records in the element.
    count: usize,
    /// Records per block.
    per_block: usize,
}

/// Records per streaming block: about `STREAM_BLOCK_BYTES`, a whole number of parallel tasks.
fn records_per_block(stride: usize) -> usize {
    let records = STREAM_BLOCK_BYTES / stride.max(1);
    if records >= TASK_RECORDS {
        records / TASK_RECORDS * TASK_RECORDS
    } else {
        records.max(1)
    }
}

/// The reader thread of [`read_ply_stream`]: fills free buffers with consecutive blocks (the
/// bytes already read past the header first) and hands them over with the byte count read;
/// stops after a short block or when the decoder hangs up. Returns the unread rest of
/// `pending`.
fn read_blocks(
    input: &mut (dyn Read + Send),
    mut pending: Vec<u8>,
    plan: StreamPlan,
    free: &mpsc::Receiver<Vec<u8>>,
    full: &mpsc::SyncSender<(Vec<u8>, usize)>,
) -> std::io::Result<Vec<u8>> {
    let mut done = 0usize;
    while done < plan.count {
        let want = plan.per_block.min(plan.count - done) * plan.stride;
        let Ok(mut block) = free.recv() else { break };
        let carried = pending.len().min(want);
        block[..carried].copy_from_slice(&pending[..carried]);
        pending.drain(..carried);
        let got = carried + fill(input, &mut block[carried..want])?;
        if full.send((block, got)).is_err() || got < want {
            break;
        }
        done += want / plan.stride;
    }
    Ok(pending)
}

/// Reads until `buf` is full or the input ends; returns the bytes read.
fn fill(input: &mut (dyn Read + Send), buf: &mut [u8]) -> std::io::Result<usize> {
    let mut got = 0;
    while got < buf.len() {
        match input.read(&mut buf[got..]) {
            Ok(0) => break,
            Ok(n) => got += n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(got)
}
