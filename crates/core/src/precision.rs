//! `train.precision`: the number format of the networks' hidden-layer
//! matmuls, and what this CPU offers for bf16.
//!
//! In [`Precision::Bf16`] every hidden layer of every network (critic
//! ensembles, actors) multiplies in bfloat16: its input, weight and bias are
//! cast to bf16 for the matmul and its ReLU. Everything else stays fp32: the
//! master weights and their gradients (the casts are differentiable, so the
//! gradient reaches the fp32 weights as fp32), the Adam moments, the output
//! layer, every loss, every reduction, the quantile loss's prefix sums and
//! the f64 bookkeeping. Checkpoints hold the fp32 weights either way, so a
//! run may resume in the other precision.

use serde::{Deserialize, Serialize};

/// The number format of the hidden layers' matmuls.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Precision {
    /// Every matmul in fp32.
    #[default]
    Fp32,
    /// Hidden-layer matmuls in bfloat16; weights, optimiser, output layer,
    /// losses and reductions in fp32.
    Bf16,
}

impl Precision {
    /// The YAML spelling: `fp32` or `bf16`.
    pub fn name(self) -> &'static str {
        match self {
            Precision::Fp32 => "fp32",
            Precision::Bf16 => "bf16",
        }
    }

    /// The kind the hidden layers compute in.
    pub fn hidden_kind(self) -> tch::Kind {
        match self {
            Precision::Fp32 => tch::Kind::Float,
            Precision::Bf16 => tch::Kind::BFloat16,
        }
    }
}

impl std::fmt::Display for Precision {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The `/proc/cpuinfo` flags that make bf16 matmuls fast: AVX-512 BF16
/// dot products, and the AMX tiles with their bf16 multiply (oneDNN, inside
/// libtorch, uses AMX when the CPU and the kernel offer it).
pub const BF16_FLAGS: [&str; 3] = ["avx512_bf16", "amx_bf16", "amx_tile"];

/// Which of [`BF16_FLAGS`] this CPU reports.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct CpuBf16Support {
    /// The flags found, in [`BF16_FLAGS`] order.
    pub found: Vec<String>,
    /// The flags missing, in [`BF16_FLAGS`] order.
    pub missing: Vec<String>,
    /// Whether the flags could be read at all (`/proc/cpuinfo` is Linux's).
    pub known: bool,
}

impl CpuBf16Support {
    /// Reads this machine's `/proc/cpuinfo`.
    pub fn detect() -> Self {
        match std::fs::read_to_string("/proc/cpuinfo") {
            Ok(text) => Self::from_cpuinfo(&text),
            Err(_) => CpuBf16Support {
                found: Vec::new(),
                missing: BF16_FLAGS.iter().map(|f| f.to_string()).collect(),
                known: false,
            },
        }
    }

    /// This machine's support, read once per process.
    pub fn this_machine() -> &'static Self {
        static SUPPORT: std::sync::OnceLock<CpuBf16Support> = std::sync::OnceLock::new();
        SUPPORT.get_or_init(Self::detect)
    }

    /// From the text of a `/proc/cpuinfo`: the flags of its first `flags`
    /// line (every core of a machine reports the same).
    pub fn from_cpuinfo(text: &str) -> Self {
        let flags: Vec<&str> = text
            .lines()
            .find_map(|line| {
                let (key, value) = line.split_once(':')?;
                (key.trim() == "flags").then(|| value.split_whitespace().collect())
            })
            .unwrap_or_default();
        let (found, missing): (Vec<&str>, Vec<&str>) =
            BF16_FLAGS.iter().partition(|flag| flags.contains(flag));
        CpuBf16Support {
            found: found.iter().map(|f| f.to_string()).collect(),
            missing: missing.iter().map(|f| f.to_string()).collect(),
            known: !flags.is_empty(),
        }
    }

    /// Whether bf16 matmuls can be expected to beat fp32: AMX with its bf16
    /// multiply. Without it libtorch converts and multiplies bf16 with
    /// vector instructions, which is slower than fp32.
    pub fn fast(&self) -> bool {
        ["amx_bf16", "amx_tile"]
            .iter()
            .all(|flag| self.found.iter().any(|f| f == flag))
    }

    /// The warning `aec train` prints once when `bf16` is asked for on a CPU
    /// without fast bf16; `None` when it has it.
    pub fn slow_bf16_warning(&self) -> Option<String> {
        if self.fast() {
            return None;
        }
        let why = if self.known {
            format!("this CPU lacks {}", self.missing.join(", "))
        } else {
            "this system does not report CPU flags (no /proc/cpuinfo)".to_string()
        };
        Some(format!(
            "`train.precision` is bf16 but {why}: libtorch's bf16 kernels are much slower than \
             fp32 without AMX, so the hidden layers round their operands and results to bf16 \
             around fp32 matmuls (bf16's numbers, slower than fp32; `aec bench` measures both); \
             set `train.precision: fp32` for speed"
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const AMX_CPU: &str = "processor\t: 0\nvendor_id\t: GenuineIntel\n\
        flags\t\t: fpu sse2 avx2 avx512f avx512_bf16 amx_bf16 amx_tile amx_int8\n\
        bugs\t\t: spectre_v1\n\nprocessor\t: 1\nflags\t\t: fpu\n";
    const AVX2_CPU: &str = "processor\t: 0\nflags\t\t: fpu sse2 avx2 fma\n";

    #[test]
    fn flags_are_read_from_the_first_flags_line() {
        let amx = CpuBf16Support::from_cpuinfo(AMX_CPU);
        assert_eq!(amx.found, ["avx512_bf16", "amx_bf16", "amx_tile"]);
        assert!(amx.missing.is_empty() && amx.known && amx.fast());
        assert_eq!(amx.slow_bf16_warning(), None);

        let avx2 = CpuBf16Support::from_cpuinfo(AVX2_CPU);
        assert!(avx2.found.is_empty() && avx2.known && !avx2.fast());
        let warning = avx2.slow_bf16_warning().unwrap();
        assert!(
            warning.contains("lacks avx512_bf16, amx_bf16, amx_tile"),
            "{warning}"
        );
    }

    #[test]
    fn a_flag_must_match_whole() {
        // `amx_bf16x` is not `amx_bf16`.
        let text = "flags\t: avx512_bf16 amx_bf16x amx_tile\n";
        let support = CpuBf16Support::from_cpuinfo(text);
        assert_eq!(support.found, ["avx512_bf16", "amx_tile"]);
        assert_eq!(support.missing, ["amx_bf16"]);
        assert!(!support.fast());
    }

    #[test]
    fn without_cpuinfo_support_is_unknown_and_warned_about() {
        let support = CpuBf16Support::from_cpuinfo("");
        assert!(!support.known && !support.fast());
        assert!(support
            .slow_bf16_warning()
            .unwrap()
            .contains("does not report"));
    }

    #[test]
    fn precision_is_spelled_in_lowercase() {
        let p: Precision = serde_yaml_ng::from_str("bf16").unwrap();
        assert_eq!(p, Precision::Bf16);
        assert_eq!(
            serde_yaml_ng::to_string(&Precision::Fp32).unwrap().trim(),
            "fp32"
        );
        assert!(serde_yaml_ng::from_str::<Precision>("fp16").is_err());
        assert_eq!(Precision::Bf16.hidden_kind(), tch::Kind::BFloat16);
    }
}
