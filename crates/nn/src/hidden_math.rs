//! How a network's hidden layers multiply: from `train.precision` and what
//! this CPU offers.
//!
//! bf16 on a CPU with AMX runs libtorch's bf16 kernels (oneDNN on the AMX
//! tiles). Without AMX, libtorch multiplies bf16 with a generic kernel that
//! measured about 70 times slower than fp32 here (`aec bench`), so the same
//! numbers are computed another way: the operands are rounded to bf16 and
//! multiplied by the fp32 kernels. A product of two bf16 values is exact in
//! fp32 and AMX accumulates in fp32 too, so this gives native bf16's results
//! (up to the order of the sums) at close to fp32's speed.

use aec_core::{CpuBf16Support, Precision};
use tch::{Kind, Tensor};

/// The arithmetic of a network's hidden layers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HiddenMath {
    /// fp32 throughout.
    Fp32,
    /// bf16 tensors and libtorch's bf16 kernels (AMX where present).
    Bf16Native,
    /// fp32 tensors holding bf16-rounded values: operands and results are
    /// rounded to bf16, products and sums are fp32.
    Bf16Emulated,
}

impl HiddenMath {
    /// The arithmetic `precision` asks for on this machine: native bf16
    /// where the CPU has AMX, emulated otherwise.
    pub fn for_precision(precision: Precision) -> Self {
        match precision {
            Precision::Fp32 => HiddenMath::Fp32,
            Precision::Bf16 if CpuBf16Support::this_machine().fast() => HiddenMath::Bf16Native,
            Precision::Bf16 => HiddenMath::Bf16Emulated,
        }
    }

    /// An operand of a hidden layer (its input, weight or bias) as the
    /// layer multiplies it.
    pub fn operand(self, t: &Tensor) -> Tensor {
        match self {
            HiddenMath::Fp32 => t.shallow_clone(),
            HiddenMath::Bf16Native => t.to_kind(Kind::BFloat16),
            HiddenMath::Bf16Emulated => round_to_bf16(t),
        }
    }

    /// A hidden layer's result as it leaves the layer.
    pub fn result(self, t: Tensor) -> Tensor {
        match self {
            HiddenMath::Fp32 | HiddenMath::Bf16Native => t,
            HiddenMath::Bf16Emulated => round_to_bf16(&t),
        }
    }

    /// The last hidden layer's output as the fp32 output layer takes it.
    pub fn to_fp32(self, t: Tensor) -> Tensor {
        match self {
            HiddenMath::Bf16Native => t.to_kind(Kind::Float),
            HiddenMath::Fp32 | HiddenMath::Bf16Emulated => t,
        }
    }
}

/// `t` (fp32) rounded to the nearest bf16 value, kept in fp32.
fn round_to_bf16(t: &Tensor) -> Tensor {
    t.to_kind(Kind::BFloat16).to_kind(Kind::Float)
}
