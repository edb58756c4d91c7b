//! `swath thickness ascan FILE.csv (--velocity M_S | --calibrate-thickness MM --reference N)`:
//! ultrasonic thickness per A-scan trace from the spacing of successive back-wall echoes
//! (swath-thickness), the sampling rate read from the `t_us` column.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use swath_thickness::{calibrate_velocity, check_velocity, thickness_mm, Gauge, Record};

use crate::output::{count_bar, print_json, Table};

/// The thickness commands.
#[derive(Debug, clap::Subcommand)]
pub enum ThicknessCommand {
    /// Thickness per trace of a pulse-echo A-scan CSV (`t_us`, then one column per trace).
    Ascan(AscanArgs),
    /// A simulated raster over a twin scene: readings fused with poses, Delaunay-meshed.
    Map(Box<crate::cmd::thickness_map::MapArgs>),
}

/// Arguments of `swath thickness ascan`.
#[derive(Debug, clap::Args)]
pub struct AscanArgs {
    /// The A-scan CSV: header `t_us,<trace names…>`, one row per sample.
    pub input: PathBuf,
    /// Wave speed, m/s (e.g. 6320 for aluminium, 5920 for steel).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "calibrate_thickness", required_unless_present = "calibrate_thickness")]
    pub velocity: Option<f64>,
    /// Calibrate the speed on a reference trace of this known thickness, mm.
    #[arg(long, allow_hyphen_values = true, requires = "reference")]
    pub calibrate_thickness: Option<f64>,
    /// The reference trace for --calibrate-thickness, 1-based (1 = the first column after t_us).
    #[arg(long)]
    pub reference: Option<usize>,
    /// Start of the echo gate, µs, instead of the automatic end of the main bang.
    #[arg(long, allow_hyphen_values = true)]
    pub gate_start: Option<f64>,
    /// Longest probe delay (firing to the first back-wall echo minus one round trip), µs.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub max_probe_delay: f64,
}

/// Runs a thickness command.
pub fn run(command: &ThicknessCommand, json: bool) -> Result<()> {
    match command {
        ThicknessCommand::Ascan(args) => ascan(args, json),
        ThicknessCommand::Map(args) => crate::cmd::thickness_map::run(args, json),
    }
}

fn ascan(args: &AscanArgs, json: bool) -> Result<()> {
    let scans = swath_io::ascan::read_ascan_csv_file(&args.input)?;
    let record = Record::new(&scans.time_us, scans.names, scans.traces).with_context(|| args.input.display().to_string())?;
    let mut gauge = Gauge::default();
    gauge.echoes.gate_start_us = args.gate_start;
    gauge.echoes.max_probe_delay_us = args.max_probe_delay;
    let bar = count_bar(record.traces.len() as u64, "traces", json);
    let mut readings = Vec::with_capacity(record.traces.len());
    for k in 0..record.traces.len() {
        readings.push(gauge.read(&record, k).with_context(|| args.input.display().to_string())?);
        bar.inc(1);
    }
    bar.finish_and_clear();
    let (velocity, calibrated) = match (args.velocity, args.calibrate_thickness, args.reference) {
        (Some(v), _, _) => {
            check_velocity(v).context("--velocity")?;
            (v, false)
        }
        (None, Some(d), Some(r)) => {
            if r == 0 || r > readings.len() {
                bail!("--reference {r}: the record has traces 1–{} (1 = {})", readings.len(), readings[0].trace);
            }
            (calibrate_velocity(readings[r - 1].delay_us, d).context("--calibrate-thickness")?, true)
        }
        _ => bail!("give --velocity M_S, or --calibrate-thickness MM with --reference N"),
    };
    let d: Vec<f64> = readings.iter().map(|r| thickness_mm(r.delay_us, velocity)).collect();
    let n = d.len() as f64;
    let mean = d.iter().sum::<f64>() / n;
    let sd = if d.len() > 1 { (d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt() } else { 0.0 };
    if json {
        let mut out = serde_json::json!({
            "thickness_mm": d,
            "traces": readings.iter().map(|r| r.trace.clone()).collect::<Vec<_>>(),
            "round_trip_us": readings.iter().map(|r| r.delay_us).collect::<Vec<_>>(),
            "echo_pairs": readings.iter().map(|r| r.pair).collect::<Vec<_>>(),
            "sampling_mhz": record.sampling_mhz(),
            "mean_mm": mean,
            "std_mm": sd,
        });
        if calibrated {
            out["velocity_m_s"] = serde_json::json!(velocity);
            out["reference"] = serde_json::json!(args.reference);
        }
        print_json(&out);
        return Ok(());
    }
    let mut t = Table::new(&["trace", "echoes timed", "round trip (µs)", "thickness (mm)"]);
    for (r, d) in readings.iter().zip(&d) {
        t.row(&[r.trace.clone(), format!("{}–{}", r.pair[0], r.pair[1]), format!("{:.4}", r.delay_us), format!("{d:.3}")]);
    }
    t.print();
    let mut s = Table::new(&["summary", "value"]);
    s.row(&["traces".to_string(), d.len().to_string()]);
    s.row(&["sampling (MHz)".to_string(), format!("{:.3}", record.sampling_mhz())]);
    let how =
        if calibrated { format!("{velocity:.1} (calibrated on trace {})", args.reference.unwrap_or(0)) } else { format!("{velocity:.1}") };
    s.row(&["wave speed (m/s)".to_string(), how]);
    s.row(&["mean ± σ (mm)".to_string(), format!("{mean:.4} ± {sd:.4}")]);
    s.print();
    Ok(())
}
