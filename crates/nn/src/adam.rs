//! Adam (Kingma & Ba 2015) with state that can be saved and restored.
//!
//! tch's optimiser keeps its moments inside libtorch where they cannot be
//! read back, so a resumed run would restart them from zero. This one keeps
//! them as tensors, which checkpoints save like any other.

use aec_core::{PluginState, Result, Stateful};
use tch::Tensor;

/// Adam's hyper-parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdamConfig {
    /// Learning rate.
    pub lr: f64,
    /// Decay of the first moment.
    pub beta1: f64,
    /// Decay of the second moment.
    pub beta2: f64,
    /// Added to the second moment's root.
    pub eps: f64,
}

impl AdamConfig {
    /// PyTorch's defaults with learning rate `lr`.
    pub fn with_lr(lr: f64) -> Self {
        AdamConfig {
            lr,
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
        }
    }
}

/// Adam over a fixed list of parameters.
#[derive(Debug)]
pub struct Adam {
    config: AdamConfig,
    params: Vec<Tensor>,
    first_moments: Vec<Tensor>,
    second_moments: Vec<Tensor>,
    steps: i64,
}

impl Adam {
    /// An optimiser for `params` (shallow clones of the trainable variables).
    pub fn new(params: Vec<Tensor>, config: AdamConfig) -> Self {
        let zeros = |p: &Tensor| p.zeros_like().detach();
        Adam {
            first_moments: params.iter().map(zeros).collect(),
            second_moments: params.iter().map(zeros).collect(),
            params,
            config,
            steps: 0,
        }
    }

    /// The hyper-parameters.
    pub fn config(&self) -> AdamConfig {
        self.config
    }

    /// Sets the learning rate of the next steps (a schedule's).
    pub fn set_lr(&mut self, lr: f64) {
        self.config.lr = lr;
    }

    /// The parameters it steps.
    pub fn params(&self) -> &[Tensor] {
        &self.params
    }

    /// Completed steps.
    pub fn steps(&self) -> i64 {
        self.steps
    }

    /// Clears every parameter's gradient.
    pub fn zero_grad(&mut self) {
        for p in &mut self.params {
            p.zero_grad();
        }
    }

    /// Zero the gradients, back-propagate `loss`, and take one step.
    pub fn backward_step(&mut self, loss: &Tensor) {
        self.zero_grad();
        loss.backward();
        self.step();
    }

    /// One Adam step from the current gradients; parameters without a
    /// gradient are left alone.
    pub fn step(&mut self) {
        self.steps += 1;
        let AdamConfig {
            lr,
            beta1,
            beta2,
            eps,
        } = self.config;
        let t = self.steps as i32;
        let bias1 = 1.0 - beta1.powi(t);
        let bias2_sqrt = (1.0 - beta2.powi(t)).sqrt();
        tch::no_grad(|| {
            for ((p, m), v) in self
                .params
                .iter_mut()
                .zip(&mut self.first_moments)
                .zip(&mut self.second_moments)
            {
                let g = p.grad();
                if !g.defined() {
                    continue;
                }
                // m ← β1 m + (1 − β1) g ;  v ← β2 v + (1 − β2) g²
                let _ = m.lerp_(&g, 1.0 - beta1);
                let _ = v.g_mul_scalar_(beta2).addcmul_(&(&g * (1.0 - beta2)), &g);
                // p ← p − lr/(1 − β1^t) · m / (√v / √(1 − β2^t) + ε)
                let denom = (v.sqrt() / bias2_sqrt) + eps;
                let _ = p.addcdiv_(&(&*m * (-lr / bias1)), &denom);
            }
        });
    }
}

/// Scales the gradients of `params` so that their joint L2 norm is at most
/// `max_norm` (PyTorch's `clip_grad_norm_`), and returns the norm before
/// clipping. Parameters without a gradient are left out.
pub fn clip_grad_norm(params: &[Tensor], max_norm: f64) -> f64 {
    tch::no_grad(|| {
        let grads: Vec<Tensor> = params
            .iter()
            .map(Tensor::grad)
            .filter(Tensor::defined)
            .collect();
        let total = grads
            .iter()
            .map(|g| g.square().sum(tch::Kind::Double).double_value(&[]))
            .sum::<f64>()
            .sqrt();
        let scale = max_norm / (total + 1e-6);
        if scale < 1.0 {
            for mut g in grads {
                let _ = g.g_mul_scalar_(scale);
            }
        }
        total
    })
}

impl Stateful for Adam {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        state.put("steps", self.steps);
        for (i, (m, v)) in self
            .first_moments
            .iter()
            .zip(&self.second_moments)
            .enumerate()
        {
            state
                .put_tensor(&format!("m.{i}"), m)
                .put_tensor(&format!("v.{i}"), v);
        }
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        let steps = state.get("steps")?;
        tch::no_grad(|| -> Result<()> {
            for i in 0..self.params.len() {
                self.first_moments[i].copy_(state.tensor(&format!("m.{i}"))?);
                self.second_moments[i].copy_(state.tensor(&format!("v.{i}"))?);
            }
            Ok(())
        })?;
        self.steps = steps;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::nn::{self, OptimizerConfig};
    use tch::{Device, Kind};

    fn quadratic_loss(x: &Tensor) -> Tensor {
        // A fixed, anisotropic quadratic, so moments differ per coordinate.
        let scale = Tensor::from_slice(&[1.0f32, 10.0, 0.1, 3.0]);
        (x * x * scale).sum(Kind::Float) + x.get(0) * 2.0
    }

    #[test]
    fn matches_libtorchs_adam_step_for_step() {
        tch::set_num_threads(1);
        let start = [0.5f32, -1.0, 2.0, 0.3];

        let vs = nn::VarStore::new(Device::Cpu);
        let x_ref = vs.root().var_copy("x", &Tensor::from_slice(&start));
        let mut reference = nn::Adam::default().build(&vs, 0.05).unwrap();

        let x_ours = Tensor::from_slice(&start).set_requires_grad(true);
        let mut ours = Adam::new(vec![x_ours.shallow_clone()], AdamConfig::with_lr(0.05));

        for _ in 0..20 {
            reference.backward_step(&quadratic_loss(&x_ref));
            ours.backward_step(&quadratic_loss(&x_ours));
        }
        let diff = (&x_ref - &x_ours).abs().max().double_value(&[]);
        assert!(diff < 1e-6, "parameters differ by {diff}");
        assert_eq!(ours.steps(), 20);
    }

    #[test]
    fn restored_state_continues_exactly() {
        tch::set_num_threads(1);
        let run = |split: Option<usize>| {
            let x = Tensor::from_slice(&[1.0f32, 1.0, 1.0, 1.0]).set_requires_grad(true);
            let mut adam = Adam::new(vec![x.shallow_clone()], AdamConfig::with_lr(0.1));
            for i in 0..10 {
                if split == Some(i) {
                    let saved = adam.state().unwrap();
                    let copied = saved.deep_copy();
                    adam = Adam::new(vec![x.shallow_clone()], AdamConfig::with_lr(0.1));
                    adam.load_state(&copied).unwrap();
                }
                adam.backward_step(&quadratic_loss(&x));
            }
            Vec::<f32>::try_from(&x.detach()).unwrap()
        };
        assert_eq!(run(None), run(Some(4)));
    }
}
