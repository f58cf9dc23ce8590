//! What `aec bench` reports: every [`Figure`] with its repetitions'
//! median, minimum and maximum, the CPU's bf16 support, and the step
//! profiles; as JSON (serde) or as the table [`Report::text`] writes.

use aec_core::CpuBf16Support;
use serde::Serialize;

use crate::step_profile;

/// What the bench measured, as `aec bench --json` prints it.
#[derive(Debug, Serialize)]
pub struct Report {
    /// The CPU's bf16 support.
    pub cpu: CpuReport,
    /// Every figure, in the order measured.
    pub figures: Vec<Figure>,
    /// Where a step's time goes, per preset.
    pub step_profiles: Vec<step_profile::PresetProfile>,
}

/// The CPU's bf16 flags, and which bf16 arithmetic runs on them.
#[derive(Debug, Serialize)]
pub struct CpuReport {
    /// The flags found and missing.
    pub bf16: CpuBf16Support,
    /// Whether bf16 runs libtorch's bf16 kernels (AMX).
    pub fast_bf16: bool,
    /// The name of the bf16 arithmetic in use.
    pub bf16_math: &'static str,
}

/// One measured figure.
#[derive(Debug, Serialize)]
pub struct Figure {
    /// What was measured.
    pub name: String,
    /// `ms`, `us`, `steps/s`, `GFLOP/s`, `MB`, `ratio`.
    pub unit: &'static str,
    /// libtorch's intra-op threads.
    pub threads: usize,
    /// For matmul peaks and updates: `fp32` or `bf16`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub precision: Option<&'static str>,
    /// The median of the repetitions.
    pub median: f64,
    /// Their minimum.
    pub min: f64,
    /// Their maximum.
    pub max: f64,
    /// How many were timed.
    pub repetitions: usize,
    /// For updates: the documented FLOP count over the median time.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gflop_per_s: Option<f64>,
    /// For updates: `gflop_per_s` over the matmul peak of the same
    /// precision at the same threads.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_fraction: Option<f64>,
    /// For bf16 updates: the fp32 update's median over this one's.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speedup_over_fp32: Option<f64>,
}

pub(crate) fn figure(
    name: String,
    unit: &'static str,
    threads: usize,
    mut samples: Vec<f64>,
) -> Figure {
    samples.sort_by(|a, b| a.total_cmp(b));
    Figure {
        name,
        unit,
        threads,
        precision: None,
        median: samples[samples.len() / 2],
        min: samples[0],
        max: samples[samples.len() - 1],
        repetitions: samples.len(),
        gflop_per_s: None,
        peak_fraction: None,
        speedup_over_fp32: None,
    }
}

/// A single measured value (memory sizes, ratios).
pub(crate) fn value(name: String, unit: &'static str, v: f64) -> Figure {
    figure(name, unit, 1, vec![v])
}

impl Report {
    /// The bench's text report, as `aec bench` prints it.
    pub fn text(&self) -> String {
        let mut text = String::new();
        self.write_text(&mut text).expect("writing to a String");
        text
    }

    fn write_text(&self, out: &mut String) -> std::fmt::Result {
        use std::fmt::Write as _;
        let (cpu, figures, profiles) = (&self.cpu.bf16, &self.figures, &self.step_profiles);
        let flags = |list: &[String]| {
            if list.is_empty() {
                "none".to_string()
            } else {
                list.join(", ")
            }
        };
        writeln!(
            out,
            "CPU bf16 flags found: {}; missing: {}{}",
            flags(&cpu.found),
            flags(&cpu.missing),
            if cpu.fast() {
                " (bf16 runs libtorch's bf16 kernels, on AMX)"
            } else {
                " (no AMX: bf16 runs emulated, bf16-rounded operands in fp32 matmuls)"
            }
        )?;
        writeln!(
            out,
            "{:<64} {:>7} {:>5} {:>12} {:>12} {:>12} {:>8} {:>8} {:>7} {:>7}",
            "figure",
            "threads",
            "prec",
            "median",
            "min",
            "max",
            "unit",
            "GFLOP/s",
            "of peak",
            "vs fp32"
        )?;
        for f in figures {
            let rate = f.gflop_per_s.map_or(String::new(), |r| format!("{r:.1}"));
            let share = f
                .peak_fraction
                .map_or(String::new(), |p| format!("{:.0}%", 100.0 * p));
            let speedup = f
                .speedup_over_fp32
                .map_or(String::new(), |s| format!("{s:.2}x"));
            writeln!(
                out,
                "{:<64} {:>7} {:>5} {:>12.2} {:>12.2} {:>12.2} {:>8} {:>8} {:>7} {:>7}",
                f.name,
                f.threads,
                f.precision.unwrap_or(""),
                f.median,
                f.min,
                f.max,
                f.unit,
                rate,
                share,
                speedup
            )?;
        }
        for p in profiles {
            writeln!(
                out,
                "\nstep profile, {} ({} steps after the warm-up, 1 thread): {:.2} ms/step \
             ({:.0} steps/s), {:.1}% outside the update",
                p.preset,
                p.steps,
                p.ms_per_step,
                p.steps_per_s,
                100.0 * p.outside_update_share
            )?;
            for phase in &p.phases {
                writeln!(
                    out,
                    "  {:<40} {:>8.3} ms {:>6.1}%",
                    phase.phase,
                    phase.ms_per_step,
                    100.0 * phase.share
                )?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_json_report_has_the_shape_aec_bench_json_documents() {
        let mut update = figure(
            "SAC update (1.00 GFLOP)".into(),
            "ms",
            1,
            vec![3.0, 1.0, 2.0],
        );
        update.precision = Some("fp32");
        update.gflop_per_s = Some(0.5);
        let report = Report {
            cpu: CpuReport {
                bf16: CpuBf16Support::this_machine().clone(),
                fast_bf16: false,
                bf16_math: "emulated",
            },
            figures: vec![update, value("replay: bytes".into(), "ratio", 1.25)],
            step_profiles: Vec::new(),
        };
        let json = serde_json::to_value(&report).unwrap();
        let keys = |v: &serde_json::Value| -> Vec<String> {
            v.as_object().unwrap().keys().cloned().collect()
        };
        assert_eq!(keys(&json), ["cpu", "figures", "step_profiles"]);
        assert_eq!(keys(&json["cpu"]), ["bf16", "bf16_math", "fast_bf16"]);
        let first = &json["figures"][0];
        // The median of 1, 2, 3; unset optional fields are left out.
        assert_eq!(
            (first["median"].as_f64(), first["min"].as_f64()),
            (Some(2.0), Some(1.0))
        );
        assert_eq!(first["repetitions"], 3);
        assert_eq!(first["precision"], "fp32");
        assert!(first.get("peak_fraction").is_none());
        assert_eq!(
            keys(&json["figures"][1]),
            [
                "max",
                "median",
                "min",
                "name",
                "repetitions",
                "threads",
                "unit"
            ]
        );
        assert!(report.text().contains("replay: bytes"));
    }
}
