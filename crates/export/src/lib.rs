//! A trained policy, exported for runtimes outside the toolkit.
//!
//! Both formats take the same [`PolicyGraph`] and compute the same function
//! (the graph's module docs give it):
//!
//! - [`onnx`]: an ONNX model (opset 13) built from ONNX's own protobuf
//!   messages, declared with prost's derive (no protoc, no generated code).
//! - [`torchscript`]: a TorchScript module traced by libtorch, which
//!   `torch.jit.load` and libtorch's `torch::jit::load` read.
//!
//! Inputs and outputs, in both (a TorchScript module returns `action`, or
//! the three outputs stacked as `[3, batch, act_dim]`):
//!
//! | name | shape | meaning |
//! |---|---|---|
//! | `obs` | `[batch, obs_dim]`, f32 | observations |
//! | `action` | `[batch, act_dim]`, f32 | the deterministic action, in the env's units and bounds |
//! | `mean` | `[batch, act_dim]`, f32 | with [`Heads::gaussian`]: the Gaussian's mean (see [`aec_core::GaussianHead`]) |
//! | `log_std` | `[batch, act_dim]`, f32 | with [`Heads::gaussian`]: its log standard deviation |
#![warn(missing_docs)]

pub mod onnx;
pub mod torchscript;

use aec_core::{PolicyGraph, Result};

/// Which outputs an exported policy has besides `action`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Heads {
    /// Also output the stochastic head's `mean` and `log_std`.
    pub gaussian: bool,
}

/// The names of the outputs for `heads`, in order.
pub fn output_names(heads: Heads) -> Vec<&'static str> {
    let mut names = vec!["action"];
    if heads.gaussian {
        names.extend(["mean", "log_std"]);
    }
    names
}

/// Refuses a Gaussian head for a policy that has none, and a malformed graph.
fn check(graph: &PolicyGraph, heads: Heads) -> Result<()> {
    graph.check()?;
    if heads.gaussian && graph.gaussian.is_none() {
        return Err(aec_core::Error::State(
            "this agent's policy is deterministic: it has no Gaussian head to export".into(),
        ));
    }
    Ok(())
}

#[cfg(test)]
pub(crate) mod fixture {
    use aec_core::{DenseLayer, GaussianHead, PolicyGraph};

    /// A 3 → 5 → 4 policy with 2 actions in [−2, 2] × [0, 1] and a squashed
    /// Gaussian head, its numbers a fixed pseudo-random sequence.
    pub fn graph() -> PolicyGraph {
        let mut x = 0.37f32;
        let mut next = move || {
            x = (x * 97.13 + 0.71).fract();
            x * 2.0 - 1.0
        };
        let mut layer = |inputs: usize, outputs: usize| DenseLayer {
            inputs,
            outputs,
            weight: (0..inputs * outputs).map(|_| next()).collect(),
            bias: (0..outputs).map(|_| next() * 0.5).collect(),
        };
        PolicyGraph {
            obs_dim: 3,
            act_dim: 2,
            layers: vec![layer(3, 5), layer(5, 4)],
            action_low: vec![-2.0, 0.0],
            action_high: vec![2.0, 1.0],
            gaussian: Some(GaussianHead {
                log_std_min: -5.0,
                log_std_max: 2.0,
                squashed_sample: true,
            }),
        }
    }
}
