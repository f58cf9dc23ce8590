//! A trained policy as plain numbers: what `aec export` writes to ONNX and
//! TorchScript, and what any runtime can evaluate without the toolkit.
//!
//! Every agent's actor has the same deterministic path:
//!
//! ```text
//! obs [B, obs_dim] → dense layers, ReLU between → out [B, outputs]
//! unit   = tanh(out[:, :A])                         [B, A], in (−1, 1)
//! action = offset + scale · clamp(unit, −1, 1)      [B, A], env units
//! ```
//!
//! with `scale = (high − low)/2` and `offset = (high + low)/2`. A stochastic
//! actor has a Gaussian head beside it, described by [`GaussianHead`].

use serde::Serialize;

/// One dense layer `y = x Wᵀ + b`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DenseLayer {
    /// Input width.
    pub inputs: usize,
    /// Output width.
    pub outputs: usize,
    /// `W`, `[outputs, inputs]`, row-major (PyTorch's `nn.Linear` layout).
    pub weight: Vec<f32>,
    /// `b`, `[outputs]`.
    pub bias: Vec<f32>,
}

/// The Gaussian of a stochastic actor, read from `out[:, A:2A]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GaussianHead {
    /// `log_std = min + (max − min) · (tanh(out[:, A:2A]) + 1) / 2`.
    pub log_std_min: f64,
    /// The largest log standard deviation.
    pub log_std_max: f64,
    /// `true` (SAC): the Gaussian's mean is `out[:, :A]`, and a sample is
    /// squashed, `tanh(mean + std ε)`. `false` (CVPO): the mean is already
    /// `tanh(out[:, :A])`, and a sample `mean + std ε` is clamped to (−1, 1).
    pub squashed_sample: bool,
}

impl GaussianHead {
    /// `(a, b)` with `log_std = a · tanh(out[:, A:2A]) + b`: the map
    /// above as one multiply and one add.
    pub fn log_std_affine(&self) -> (f64, f64) {
        let half = (self.log_std_max - self.log_std_min) / 2.0;
        (half, self.log_std_min + half)
    }
}

/// A deterministic actor and, for a stochastic one, its Gaussian head.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PolicyGraph {
    /// The observation width.
    pub obs_dim: usize,
    /// The action width A.
    pub act_dim: usize,
    /// The trunk, first to last; ReLU after every layer but the last.
    pub layers: Vec<DenseLayer>,
    /// The action space's lower bounds, `[A]`.
    pub action_low: Vec<f32>,
    /// The action space's upper bounds, `[A]`.
    pub action_high: Vec<f32>,
    /// The stochastic head, for actors that have one.
    pub gaussian: Option<GaussianHead>,
}

impl PolicyGraph {
    /// `(scale, offset)`, each `[A]`: `scale = (high − low)/2`,
    /// `offset = (high + low)/2`.
    pub fn scale_offset(&self) -> (Vec<f32>, Vec<f32>) {
        let bounds = self.action_low.iter().zip(&self.action_high);
        bounds
            .map(|(lo, hi)| ((hi - lo) / 2.0, (hi + lo) / 2.0))
            .unzip()
    }

    /// The trunk's output `out` for one observation, in f64.
    fn trunk(&self, row: &[f32]) -> Vec<f64> {
        let mut h: Vec<f64> = row.iter().map(|&x| f64::from(x)).collect();
        for (i, layer) in self.layers.iter().enumerate() {
            let last = i + 1 == self.layers.len();
            h = (0..layer.outputs)
                .map(|o| {
                    let w = &layer.weight[o * layer.inputs..(o + 1) * layer.inputs];
                    let y = f64::from(layer.bias[o])
                        + w.iter()
                            .zip(&h)
                            .map(|(&w, x)| f64::from(w) * x)
                            .sum::<f64>();
                    if last {
                        y
                    } else {
                        y.max(0.0)
                    }
                })
                .collect();
        }
        h
    }

    /// The deterministic action of every row of `obs` (`[B · obs_dim]`,
    /// row-major; a partial last row is ignored), computed in f64 from the
    /// numbers alone: the reference that agents and exported graphs are
    /// checked against. The action is clamped to the bounds.
    pub fn actions(&self, obs: &[f32]) -> Vec<f32> {
        let mut actions = Vec::with_capacity(obs.len() / self.obs_dim.max(1) * self.act_dim);
        for row in obs.chunks_exact(self.obs_dim.max(1)) {
            let out = self.trunk(row);
            let bounds = self.action_low.iter().zip(&self.action_high);
            for (out, (&low, &high)) in out.iter().zip(bounds) {
                let unit = out.tanh().clamp(-1.0, 1.0);
                let (low, high) = (f64::from(low), f64::from(high));
                let action = (high + low) / 2.0 + (high - low) / 2.0 * unit;
                actions.push(action.clamp(low, high) as f32);
            }
        }
        actions
    }

    /// The Gaussian head's `(mean, log_std)` for every row of `obs`, each
    /// `[B · A]`, in f64 from the numbers alone; `None` without a head.
    pub fn gaussian(&self, obs: &[f32]) -> Option<(Vec<f32>, Vec<f32>)> {
        let head = self.gaussian?;
        let (a, b) = head.log_std_affine();
        let (mut mean, mut log_std) = (Vec::new(), Vec::new());
        for row in obs.chunks_exact(self.obs_dim.max(1)) {
            let out = self.trunk(row);
            for k in 0..self.act_dim {
                let m = if head.squashed_sample {
                    out[k]
                } else {
                    out[k].tanh()
                };
                mean.push(m as f32);
                log_std.push((a * out[self.act_dim + k].tanh() + b) as f32);
            }
        }
        Some((mean, log_std))
    }

    /// Checks that the layers chain from `obs_dim` to enough outputs.
    pub fn check(&self) -> crate::Result<()> {
        if self.layers.is_empty() || self.obs_dim == 0 || self.act_dim == 0 {
            return Err(crate::Error::State(format!(
                "policy: {} layers for {} observations and {} actions",
                self.layers.len(),
                self.obs_dim,
                self.act_dim
            )));
        }
        let mut width = self.obs_dim;
        for (i, layer) in self.layers.iter().enumerate() {
            if layer.inputs != width
                || layer.weight.len() != layer.inputs * layer.outputs
                || layer.bias.len() != layer.outputs
            {
                return Err(crate::Error::State(format!(
                    "policy layer {i}: {} × {} with {} weights and {} biases after a width of {width}",
                    layer.outputs,
                    layer.inputs,
                    layer.weight.len(),
                    layer.bias.len()
                )));
            }
            width = layer.outputs;
        }
        let needed = self.act_dim * if self.gaussian.is_some() { 2 } else { 1 };
        if width < needed
            || self.action_low.len() != self.act_dim
            || self.action_high.len() != self.act_dim
        {
            return Err(crate::Error::State(format!(
                "policy: {width} outputs and bounds of {} and {} for {} actions",
                self.action_low.len(),
                self.action_high.len(),
                self.act_dim
            )));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actions_follow_the_layers_tanh_and_bounds_by_hand() {
        // obs → [2 → 2] ReLU → [2 → 1]; obs (1, −2):
        // h = relu([1·1 + 0·(−2) + 0, 0.5·1 + 1·(−2) + 0.1]) = [1, 0]
        // out = 2·1 − 1·0 − 0.5 = 1.5, unit = tanh(1.5), action in [0, 4].
        let graph = PolicyGraph {
            obs_dim: 2,
            act_dim: 1,
            layers: vec![
                DenseLayer {
                    inputs: 2,
                    outputs: 2,
                    weight: vec![1.0, 0.0, 0.5, 1.0],
                    bias: vec![0.0, 0.1],
                },
                DenseLayer {
                    inputs: 2,
                    outputs: 1,
                    weight: vec![2.0, -1.0],
                    bias: vec![-0.5],
                },
            ],
            action_low: vec![0.0],
            action_high: vec![4.0],
            gaussian: None,
        };
        graph.check().unwrap();
        let expected = 2.0 + 2.0 * 1.5f64.tanh();
        let got = graph.actions(&[1.0, -2.0]);
        assert!(
            (f64::from(got[0]) - expected).abs() < 1e-6,
            "{got:?} vs {expected}"
        );
        let wrong = PolicyGraph {
            act_dim: 2,
            ..graph
        };
        assert!(wrong.check().is_err());
    }
}
