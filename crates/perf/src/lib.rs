//! `aec-perf`, the benchmark suite behind `aec bench`: the CPU's bf16 flags, the matmul peak of
//! this machine in fp32 and bf16, one update of SAC, AECSAC, TQC, AECTQC and
//! CVPO at the standard sizes in both precisions (with their GFLOP/s, their
//! fraction of the peak of their precision and bf16's speed-up over fp32),
//! what each optimisation buys, replay sampling and memory, the speed of the
//! native tasks, and where a step's time goes at the presets' small sizes.
//! Each timing is the median of repeated runs, with their min and max.
//! Timings are for comparing builds on one machine in one run, not absolute
//! truths. [`run`] measures and returns a [`Report`]; the front-end prints
//! it ([`Report::text`] is the table `aec bench` shows).
#![warn(missing_docs)]

use std::time::Instant;

use aec_core::rng::{stream, Stream};
use aec_core::{
    Agent, AgentConfig, AgentSpec, BoxSpace, BuildContext, CostLimit, CpuBf16Support, EnvConfig,
    Metrics, Precision, ReplayBuffer, Transition,
};
use aec_envs::{PointCircleConfig, PointGoalConfig, PointRunConfig};
use tch::{Device, Kind, Tensor};

mod ablations;
pub mod flops;
pub mod step_profile;

use flops::{cvpo_update_flops, update_flops, EnsembleShape, UpdateShape};
use rand::Rng as _;
use serde::Serialize;

/// The presets' embedded default: AECSAC on `point_run`.
const DEFAULT_CONFIG: &str = include_str!("../../../examples/configs/point_run/aecsac.yaml");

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

fn figure(name: String, unit: &'static str, threads: usize, mut samples: Vec<f64>) -> Figure {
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
fn value(name: String, unit: &'static str, v: f64) -> Figure {
    figure(name, unit, 1, vec![v])
}

/// Runs every benchmark; `quick` runs few repetitions (a smoke test, not
/// a measurement).
pub fn run(quick: bool) -> anyhow::Result<Report> {
    aec_plugins::link_all();
    let mut figures = Vec::new();
    let cpu = CpuBf16Support::this_machine();
    let matmul_reps = if quick { 2 } else { 20 };
    // libtorch's bf16 matmul without AMX is slow enough that the quick
    // bench (CI's smoke run) times a smaller one there.
    let slow_bf16 = |precision: Precision| precision == Precision::Bf16 && !cpu.fast();
    let reps_of = |precision: Precision| {
        if slow_bf16(precision) {
            matmul_reps.min(3)
        } else {
            matmul_reps
        }
    };
    let matmul_size = |precision: Precision| {
        if quick && slow_bf16(precision) {
            256
        } else {
            1024
        }
    };
    // peak[precision][threads]
    let mut peak = [[0.0; 3]; 2];
    for (p, precision) in PRECISIONS.iter().enumerate() {
        for threads in [1, 2] {
            tch::set_num_threads(threads as i32);
            let n = matmul_size(*precision);
            let mut f = figure(
                format!("matmul peak ({precision}, {n} x {n} x {n})"),
                "GFLOP/s",
                threads,
                matmul_gflops(n, reps_of(*precision), precision.hidden_kind()),
            );
            f.precision = Some(precision.name());
            peak[p][threads] = f.median;
            figures.push(f);
        }
    }
    let (env_steps, env_reps) = if quick { (5_000, 1) } else { (500_000, 5) };
    let envs: Vec<(&str, Box<dyn EnvConfig>)> = vec![
        ("point_run", Box::new(PointRunConfig::default())),
        ("point_circle", Box::new(PointCircleConfig::default())),
        ("point_goal", Box::new(PointGoalConfig::default())),
    ];
    for (name, config) in envs {
        let samples = (0..env_reps)
            .map(|_| env_steps_per_second(config.as_ref(), env_steps))
            .collect::<anyhow::Result<Vec<_>>>()?;
        figures.push(figure(format!("env {name}"), "steps/s", 1, samples));
    }

    figures.extend(bridge_figures(
        if quick { 500 } else { 20_000 },
        if quick { 1 } else { 3 },
    ));

    let (capacity, sample_reps) = if quick { (10_000, 5) } else { (1_000_000, 500) };
    let resident_before = aec_core::memory::resident_bytes();
    let mut replay = ReplayBuffer::new(capacity, 17, 6);
    random_transitions(&mut replay, capacity);
    let resident_growth = aec_core::memory::resident_bytes()
        .zip(resident_before)
        .map(|(after, before)| after - before);
    figures.push(figure(
        format!("replay sample 256 of {capacity}"),
        "us",
        1,
        replay_sample_micros(&mut replay, sample_reps),
    ));
    let mb = 1e-6;
    let raw = replay.raw_field_bytes() as f64;
    figures.push(value(
        format!("replay {capacity} x (obs 17, act 6): raw bytes of the fields"),
        "MB",
        raw * mb,
    ));
    figures.push(value(
        "replay: bytes allocated / raw bytes".into(),
        "ratio",
        replay.allocated_bytes() as f64 / raw,
    ));
    if let Some(growth) = resident_growth {
        figures.push(value(
            "replay: resident growth when filled / raw bytes".into(),
            "ratio",
            growth / raw,
        ));
    }
    figures.extend(checkpoint_figures(&replay)?);
    drop(replay);

    let update_reps = if quick { 2 } else { 30 };
    for (name, agent, flop_count) in UPDATES {
        let gflop = flop_count() / 1e9;
        for threads in [1, 2] {
            tch::set_num_threads(threads as i32);
            let config: Box<dyn AgentConfig> = serde_yaml_ng::from_str(agent)?;
            let mut fp32_median = None;
            for (p, precision) in PRECISIONS.iter().enumerate() {
                let mut f = figure(
                    format!("{name} update ({gflop:.2} GFLOP)"),
                    "ms",
                    threads,
                    update_millis(config.as_ref(), *precision, update_reps)?,
                );
                let rate = gflop / (f.median / 1e3);
                f.precision = Some(precision.name());
                f.gflop_per_s = Some(rate);
                // Emulated bf16 multiplies with the fp32 kernels: its
                // ceiling is fp32's.
                let ceiling = if cpu.fast() { p } else { 0 };
                f.peak_fraction = Some(rate / peak[ceiling][threads]);
                match fp32_median {
                    None => fp32_median = Some(f.median),
                    Some(fp32) => f.speedup_over_fp32 = Some(fp32 / f.median),
                }
                figures.push(f);
            }
        }
    }
    tch::set_num_threads(1);

    // 8000 steps past the presets' 2000-step warm-up hold their evaluation
    // and checkpoint at step 5000 (those at 10 000 are the run's last,
    // outside the loop).
    let profiles = step_profile::run(if quick { 100 } else { 8000 })?;

    let ablation_reps = if quick { 2 } else { 30 };
    let pairs = [
        (
            "10 critics [256, 256] x 256 fwd+bwd: batched",
            "10 critics [256, 256] x 256 fwd+bwd: loop of 10 MLPs",
            ablations::ensemble_batched_vs_loop(ablation_reps, &[256, 256], 256),
        ),
        (
            "10 critics [64, 64] x 128 fwd+bwd: batched",
            "10 critics [64, 64] x 128 fwd+bwd: loop of 10 MLPs",
            ablations::ensemble_batched_vs_loop(ablation_reps, &[64, 64], 128),
        ),
        (
            "actor pass through 10 critics: detached weights",
            "actor pass through 10 critics: attached weights",
            ablations::actor_pass_detached_vs_attached(ablation_reps),
        ),
        (
            "quantile Huber 5x256x25 vs 115: prefix sums",
            "quantile Huber 5x256x25 vs 115: pairwise",
            ablations::quantile_loss_prefix_vs_pairwise(ablation_reps),
        ),
    ];
    for (ours, theirs, (a, b)) in pairs {
        figures.push(figure(ours.into(), "ms", 1, a));
        figures.push(figure(theirs.into(), "ms", 1, b));
    }

    if let Some(peak) = aec_core::memory::peak_resident_bytes() {
        figures.push(value(
            "peak resident memory of this run".into(),
            "MB",
            peak * 1e-6,
        ));
    }

    Ok(Report {
        cpu: CpuReport {
            fast_bf16: cpu.fast(),
            bf16: cpu.clone(),
            bf16_math: bf16_math_name(),
        },
        figures,
        step_profiles: profiles,
    })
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

/// Steps per second under a fixed cycle of pre-drawn random actions, so the
/// figure measures the task, not the random generator.
fn env_steps_per_second(config: &dyn EnvConfig, steps: usize) -> anyhow::Result<f64> {
    let mut env = config.build(&BuildContext::new("env"))?;
    let mut rng = stream(0, Stream::Exploration);
    let actions: Vec<Vec<f32>> = (0..1024)
        .map(|_| env.action_space().sample(&mut rng))
        .collect();
    env.reset(Some(0))?;
    let started = Instant::now();
    for t in 0..steps {
        let step = env.step(&actions[t % actions.len()])?;
        if step.terminated || step.truncated {
            env.reset(None)?;
        }
    }
    Ok(steps as f64 / started.elapsed().as_secs_f64())
}

fn random_transitions(replay: &mut ReplayBuffer, count: usize) {
    let mut rng = stream(0, Stream::Sampling);
    let (o, a) = (replay.obs_dim(), replay.act_dim());
    let mut row = |n: usize| -> Vec<f32> { (0..n).map(|_| rng.random_range(-1.0..1.0)).collect() };
    for k in 0..count {
        let (obs, next, act) = (row(o), row(o), row(a));
        replay.push(&Transition {
            obs: &obs,
            action: &act,
            reward: obs[0],
            cost: next[0].abs(),
            next_obs: &next,
            terminated: k % 1000 == 999,
            truncated: false,
            episode_start: k % 1000 == 0,
        });
    }
}

fn replay_sample_micros(replay: &mut ReplayBuffer, reps: usize) -> Vec<f64> {
    let mut rng = stream(1, Stream::Sampling);
    (0..reps)
        .map(|_| {
            let started = Instant::now();
            let batch = replay.sample(256, &mut rng);
            let elapsed = started.elapsed().as_secs_f64() * 1e6;
            drop(batch);
            elapsed
        })
        .collect()
}

/// The agents whose update is timed, at their defaults: actor [256, 256];
/// SAC critics 2 × [256, 256]; AECSAC adds 10 cost critics [256, 256]; TQC
/// critics 5 × 25 atoms × [512, 512, 512]; AECTQC adds as many quantile cost
/// critics; CVPO 2 reward and 2 cost critics [256, 256] with K = 16 samples
/// per state. The constrained SAC-family ones run AEC and the PID
/// multiplier. The third entry counts an update's FLOPs.
type UpdateEntry = (&'static str, &'static str, fn() -> f64);
const UPDATES: [UpdateEntry; 5] = [
    ("SAC, 2 critics [256, 256]", "{type: sac}", || {
        update_flops(&standard_shape(vec![sac_critics(2)]))
    }),
    (
        "AECSAC, + 10 cost critics",
        "{type: sac, cost_critic: {}}",
        || update_flops(&standard_shape(vec![sac_critics(2), sac_critics(10)])),
    ),
    ("TQC, 5 x 25 [512, 512, 512]", "{type: tqc}", || {
        update_flops(&standard_shape(vec![tqc_critics()]))
    }),
    (
        "AECTQC, + 5 x 25 cost critics",
        "{type: tqc, cost_critic: {ensemble: {type: quantile}}}",
        || update_flops(&standard_shape(vec![tqc_critics(), tqc_critics()])),
    ),
    (
        "CVPO, 2 + 2 critics [256, 256], K = 16",
        "{type: cvpo, actor: {hidden: [256, 256]}, e_step: {samples: 16}}",
        || cvpo_update_flops(&standard_shape(vec![sac_critics(2), sac_critics(2)]), 16),
    ),
];

fn sac_critics(members: usize) -> EnsembleShape {
    EnsembleShape {
        members,
        hidden: vec![256, 256],
        atoms: 1,
    }
}

fn tqc_critics() -> EnsembleShape {
    EnsembleShape {
        members: 5,
        hidden: vec![512, 512, 512],
        atoms: 25,
    }
}

/// Walker2d's sizes, batch 256, the Gaussian actor [256, 256].
fn standard_shape(ensembles: Vec<EnsembleShape>) -> UpdateShape {
    UpdateShape {
        obs: 17,
        act: 6,
        batch: 256,
        actor_hidden: vec![256, 256],
        actor_outputs: 12,
        ensembles,
    }
}

/// How `train.precision: bf16` computes on this machine.
fn bf16_math_name() -> &'static str {
    match aec_nn::HiddenMath::for_precision(Precision::Bf16) {
        aec_nn::HiddenMath::Bf16Native => "native",
        _ => "emulated",
    }
}

/// The precisions every update is timed in, fp32 first.
const PRECISIONS: [Precision; 2] = [Precision::Fp32, Precision::Bf16];

/// GFLOP/s of an `n`³ matmul in `kind`.
fn matmul_gflops(n: i64, reps: usize, kind: Kind) -> Vec<f64> {
    let a = Tensor::randn([n, n], (Kind::Float, Device::Cpu)).to_kind(kind);
    let b = Tensor::randn([n, n], (Kind::Float, Device::Cpu)).to_kind(kind);
    let flop = 2.0 * (n * n * n) as f64;
    ablations::millis(reps, || {
        let _ = a.matmul(&b);
    })
    .into_iter()
    .map(|ms| flop / (ms / 1e3) / 1e9)
    .collect()
}

/// Steps/s of gymnasium's Hopper-v4 in a plain Python loop and through the
/// bridge, and the bridge's time over Python's; nothing when the gymnasium
/// venv is missing or fails (the bench then says why on stderr).
fn bridge_figures(steps: usize, reps: usize) -> Vec<Figure> {
    let cost = aec_plugin_costs::VelocityConfig::default();
    let runs: Result<Vec<_>, _> = (0..reps)
        .map(|_| aec_gym::overhead::measure("Hopper-v4", &cost, steps))
        .collect();
    match runs {
        Ok(runs) => {
            let rate = |s: f64| steps as f64 / s;
            vec![
                figure(
                    "gymnasium Hopper-v4: Python step loop".into(),
                    "steps/s",
                    1,
                    runs.iter().map(|r| rate(r.python_s)).collect(),
                ),
                figure(
                    "gymnasium Hopper-v4: through the bridge".into(),
                    "steps/s",
                    1,
                    runs.iter().map(|r| rate(r.bridge_s)).collect(),
                ),
                figure(
                    "gymnasium bridge: time / Python loop time".into(),
                    "ratio",
                    1,
                    runs.iter().map(|r| r.ratio()).collect(),
                ),
            ]
        }
        Err(e) => {
            eprintln!("bench: skipping the gymnasium bridge: {e}");
            Vec::new()
        }
    }
}

/// Size, write time and verify-and-read time of a whole checkpoint: an
/// AECSAC agent of the standard sizes and `replay` (full), written to the
/// system's temporary folder with every file synced.
fn checkpoint_figures(replay: &ReplayBuffer) -> anyhow::Result<Vec<Figure>> {
    use aec_train::{checkpoint, Cursor};
    let config: Box<dyn AgentConfig> = serde_yaml_ng::from_str("{type: sac, cost_critic: {}}")?;
    let agent = config.build(&BuildContext::new("agent"), &walker_sized_spec())?;
    let state = aec_core::Stateful::state(agent.as_ref())?;
    let trainer = checkpoint::TrainerState {
        cursor: Cursor {
            step: replay.len() as u64,
            obs: vec![0.0; replay.obs_dim()],
            ..Cursor::new(0)
        },
        env: None,
        log: Default::default(),
        wall_s: 0.0,
    };
    let dir = tempfile::tempdir()?;
    let started = Instant::now();
    let path = checkpoint::write(dir.path(), "", &trainer, &state, replay, 1)?;
    let write_s = started.elapsed().as_secs_f64();
    let bytes: u64 = std::fs::read_dir(&path)?
        .map(|e| Ok(e?.metadata()?.len()))
        .collect::<std::io::Result<Vec<u64>>>()?
        .iter()
        .sum();
    let started = Instant::now();
    let (loaded, _) = checkpoint::load_newest(dir.path())?;
    let mut back = ReplayBuffer::new(replay.capacity(), replay.obs_dim(), replay.act_dim());
    loaded.load_replay(&mut back)?;
    let read_s = started.elapsed().as_secs_f64();
    let what = format!("checkpoint, AECSAC + replay of {}", replay.len());
    Ok(vec![
        value(format!("{what}: size"), "MB", bytes as f64 * 1e-6),
        value(format!("{what}: write + fsync"), "s", write_s),
        value(format!("{what}: verify + read"), "s", read_s),
    ])
}

fn walker_sized_spec() -> AgentSpec {
    AgentSpec {
        observation_space: BoxSpace::uniform(17, -f32::INFINITY, f32::INFINITY),
        action_space: BoxSpace::uniform(6, -1.0, 1.0),
        // A discounted limit, so that the constraint head estimates Ĵc at
        // start states (FCB), the paper's and the costlier path.
        cost_limit: Some(CostLimit::discounted(25.0, 0.99)),
        max_episode_steps: Some(1000),
        seed: 0,
        precision: aec_core::Precision::Fp32,
    }
}

/// Milliseconds per update in `precision` on random transitions of
/// Walker2d's sizes.
fn update_millis(
    config: &dyn AgentConfig,
    precision: Precision,
    reps: usize,
) -> anyhow::Result<Vec<f64>> {
    tch::manual_seed(0);
    let spec = AgentSpec {
        precision,
        ..walker_sized_spec()
    };
    let mut agent: Box<dyn Agent> = config.build(&BuildContext::new("agent"), &spec)?;
    let mut replay = ReplayBuffer::new(10_000, 17, 6);
    random_transitions(&mut replay, 10_000);
    let mut metrics = Metrics::new();
    for _ in 0..3 {
        agent.update(&mut replay, &mut metrics)?;
    }
    (0..reps)
        .map(|_| {
            let started = Instant::now();
            agent.update(&mut replay, &mut metrics)?;
            Ok(started.elapsed().as_secs_f64() * 1e3)
        })
        .collect()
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
