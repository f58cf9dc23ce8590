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

/// Adam over a fixed list of parameters, kept end to end in one buffer.
///
/// A small network's update is dominated by libtorch's per-op overhead,
/// not by arithmetic: ten ops per parameter tensor for the step and more
/// for clipping. So [`Adam::new`] moves the parameters into one flat
/// buffer (each parameter's data becomes a view of it, the `VarStore` keeps
/// its variables), and binds each gradient to a view of a flat gradient
/// buffer on the first step it has one: backward then accumulates into that
/// buffer in place, and a step, a clip or zeroing is a handful of ops on
/// it, whatever the number of tensors. The arithmetic is the same element
/// by element.
///
/// The step writes through the buffer, so it does not bump the parameters'
/// version counters: a loss computed before a step must not be
/// back-propagated after it (no agent does).
#[derive(Debug)]
pub struct Adam {
    config: AdamConfig,
    params: Vec<Tensor>,
    /// `(offset, shape)` of each parameter in the buffers.
    layout: Vec<(i64, Vec<i64>)>,
    /// Every parameter's values, `[P]`.
    flat_params: Tensor,
    /// Every parameter's gradient, `[P]` (zero where none is bound yet).
    flat_grads: Tensor,
    /// Whether parameter i's gradient is a view of `flat_grads` yet.
    bound: Vec<bool>,
    /// m, `[P]`.
    first_moment: Tensor,
    /// v, `[P]`.
    second_moment: Tensor,
    steps: i64,
}

impl Adam {
    /// An optimiser for `params` (shallow clones of the trainable variables,
    /// all of one kind, on one device). Their values move into the
    /// optimiser's buffer; every handle to them sees the same values.
    pub fn new(params: Vec<Tensor>, config: AdamConfig) -> Self {
        let (kind, device) = params
            .first()
            .map_or((tch::Kind::Float, tch::Device::Cpu), |p| {
                (p.kind(), p.device())
            });
        let mut layout = Vec::with_capacity(params.len());
        let mut total = 0i64;
        for p in &params {
            assert!(
                p.kind() == kind && p.device() == device,
                "Adam: every parameter must share one kind and device ({kind:?} on {device:?}, \
                 got {:?} on {:?})",
                p.kind(),
                p.device()
            );
            layout.push((total, p.size()));
            total += p.numel() as i64;
        }
        let flat_params = Tensor::zeros([total], (kind, device));
        let mut params = params;
        tch::no_grad(|| {
            for (p, (offset, shape)) in params.iter_mut().zip(&layout) {
                let mut view = flat_params
                    .narrow(0, *offset, shape.iter().product())
                    .view(&shape[..]);
                view.copy_(p);
                p.set_data(&view);
            }
        });
        let zeros = || Tensor::zeros([total], (kind, device));
        Adam {
            config,
            bound: vec![false; params.len()],
            params,
            layout,
            flat_params,
            flat_grads: zeros(),
            first_moment: zeros(),
            second_moment: zeros(),
            steps: 0,
        }
    }

    /// The view of `buffer` that holds parameter `i`.
    fn view(&self, buffer: &Tensor, i: usize) -> Tensor {
        let (offset, shape) = &self.layout[i];
        buffer
            .narrow(0, *offset, shape.iter().product())
            .view(&shape[..])
    }

    /// Makes every gradient that exists a view of `flat_grads`, copying its
    /// values in (`keep`) or not (it is about to be zeroed).
    fn bind_gradients(&mut self, keep: bool) {
        if self.bound.iter().all(|b| *b) {
            return;
        }
        tch::no_grad(|| {
            for i in 0..self.params.len() {
                if self.bound[i] {
                    continue;
                }
                let mut grad = self.params[i].grad();
                if !grad.defined() {
                    continue;
                }
                let mut view = self.view(&self.flat_grads, i);
                if keep {
                    view.copy_(&grad);
                }
                grad.set_data(&view);
                self.bound[i] = true;
            }
        });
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
        self.bind_gradients(false);
        let _ = self.flat_grads.zero_();
    }

    /// Zero the gradients, back-propagate `loss`, and take one step.
    pub fn backward_step(&mut self, loss: &Tensor) {
        self.zero_grad();
        loss.backward();
        self.step();
    }

    /// Scales the gradients so that their joint L2 norm is at most
    /// `max_norm` (PyTorch's `clip_grad_norm_`), and returns the norm before
    /// clipping.
    pub fn clip_grad_norm(&mut self, max_norm: f64) -> f64 {
        self.bind_gradients(true);
        tch::no_grad(|| {
            let total = self
                .flat_grads
                .square()
                .sum(tch::Kind::Double)
                .double_value(&[])
                .sqrt();
            let scale = max_norm / (total + 1e-6);
            if scale < 1.0 {
                let _ = self.flat_grads.g_mul_scalar_(scale);
            }
            total
        })
    }

    /// Adds `coefficients ⊙ θ` to the gradient, `coefficients: [P]` in the
    /// buffer's order (see [`Adam::per_element`]): with `2λ` on some
    /// parameters, the gradient of an L2 penalty `λ‖θ‖²` on them.
    pub fn add_scaled_params_to_grad(&mut self, coefficients: &Tensor) {
        self.bind_gradients(true);
        tch::no_grad(|| {
            let _ = self.flat_grads.addcmul_(coefficients, &self.flat_params);
        });
    }

    /// A `[P]` tensor holding `value(i)` over parameter i's elements.
    pub fn per_element(&self, value: impl Fn(usize) -> f64) -> Tensor {
        let out = self.flat_params.zeros_like();
        for i in 0..self.params.len() {
            let _ = self.view(&out, i).fill_(value(i));
        }
        out
    }

    /// One Adam step from the current gradients. A parameter that never had
    /// a gradient has zero moments, so the step leaves it where it is.
    pub fn step(&mut self) {
        self.bind_gradients(true);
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
            let g = &self.flat_grads;
            let (m, v) = (&mut self.first_moment, &mut self.second_moment);
            // m ← β1 m + (1 − β1) g ;  v ← β2 v + (1 − β2) g²
            let _ = m.lerp_(g, 1.0 - beta1);
            let _ = v.g_mul_scalar_(beta2).addcmul_(&(g * (1.0 - beta2)), g);
            // p ← p − lr/(1 − β1^t) · m / (√v / √(1 − β2^t) + ε)
            let denom = (v.sqrt() / bias2_sqrt) + eps;
            let _ = self.flat_params.addcdiv_(&(&*m * (-lr / bias1)), &denom);
        });
    }
}

impl Stateful for Adam {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        state.put("steps", self.steps);
        // One pair per parameter, as before the buffers: old checkpoints load.
        for i in 0..self.params.len() {
            state
                .put_tensor(&format!("m.{i}"), &self.view(&self.first_moment, i).copy())
                .put_tensor(&format!("v.{i}"), &self.view(&self.second_moment, i).copy());
        }
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        let steps = state.get("steps")?;
        tch::no_grad(|| -> Result<()> {
            for i in 0..self.params.len() {
                self.view(&self.first_moment, i)
                    .copy_(state.tensor(&format!("m.{i}"))?);
                self.view(&self.second_moment, i)
                    .copy_(state.tensor(&format!("v.{i}"))?);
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

    /// PyTorch's `clip_grad_norm_` tensor by tensor: the reference for
    /// [`Adam::clip_grad_norm`].
    fn clip_grad_norm(params: &[Tensor], max_norm: f64) -> f64 {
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

    /// A tiny two-layer network's loss, and the same network's variables
    /// in a second store, for comparing two optimisers on one problem.
    fn two_layer_loss(vs: &nn::VarStore, x: &Tensor) -> Tensor {
        let vars = crate::sorted_variables(vs);
        let get = |name: &str| &vars.iter().find(|(n, _)| n == name).unwrap().1;
        let h = x.matmul(get("w1")).tanh() + get("b1");
        (h.matmul(get("w2")) - 1.0).square().mean(Kind::Float)
    }

    fn two_layer_store() -> nn::VarStore {
        let vs = nn::VarStore::new(Device::Cpu);
        let root = vs.root();
        let init = |shape: &[i64], seed: i64| {
            tch::manual_seed(seed);
            Tensor::randn(shape, (Kind::Float, Device::Cpu))
        };
        let _ = root.var_copy("w1", &init(&[3, 5], 1));
        let _ = root.var_copy("b1", &init(&[5], 2));
        let _ = root.var_copy("w2", &init(&[5, 2], 3));
        // Never in the loss: Adam must leave it where it is.
        let _ = root.var_copy("unused", &init(&[4], 4));
        vs
    }

    #[test]
    fn the_flat_buffer_steps_several_tensors_as_libtorchs_adam_does() {
        tch::set_num_threads(1);
        let x = Tensor::from_slice(&[0.1f32, -0.4, 0.9, 1.5, 0.2, -0.7]).view([2, 3]);
        let reference_store = two_layer_store();
        let mut reference = nn::Adam::default().build(&reference_store, 0.01).unwrap();
        let store = two_layer_store();
        let params = crate::sorted_variables(&store)
            .into_iter()
            .map(|(_, t)| t)
            .collect();
        let mut ours = Adam::new(params, AdamConfig::with_lr(0.01));
        let unused_before = crate::sorted_variables(&store)
            .into_iter()
            .find(|(n, _)| n == "unused")
            .unwrap()
            .1
            .copy();
        for _ in 0..25 {
            reference.backward_step(&two_layer_loss(&reference_store, &x));
            ours.backward_step(&two_layer_loss(&store, &x));
        }
        // The store's own variables moved: they are views of the buffer.
        for ((name, r), (_, o)) in crate::sorted_variables(&reference_store)
            .into_iter()
            .zip(crate::sorted_variables(&store))
        {
            let diff = (&r - &o).abs().max().double_value(&[]);
            assert!(diff < 1e-6, "{name} differs by {diff}");
        }
        let unused = crate::sorted_variables(&store)
            .into_iter()
            .find(|(n, _)| n == "unused")
            .unwrap()
            .1;
        assert!(
            unused.equal(&unused_before),
            "a parameter without gradient moved"
        );
    }

    #[test]
    fn clipping_the_buffer_equals_clipping_tensor_by_tensor() {
        tch::set_num_threads(1);
        let x = Tensor::from_slice(&[0.1f32, -0.4, 0.9, 1.5, 0.2, -0.7]).view([2, 3]);
        let clipped = |flat: bool| -> (f64, Vec<Tensor>) {
            let store = two_layer_store();
            let params: Vec<Tensor> = crate::sorted_variables(&store)
                .into_iter()
                .map(|(_, t)| t)
                .collect();
            let mut adam = Adam::new(
                params.iter().map(Tensor::shallow_clone).collect(),
                AdamConfig::with_lr(0.01),
            );
            adam.zero_grad();
            two_layer_loss(&store, &x).backward();
            let norm = if flat {
                adam.clip_grad_norm(0.05)
            } else {
                clip_grad_norm(&params, 0.05)
            };
            let grads = params
                .iter()
                .filter(|p| p.grad().defined())
                .map(|p| p.grad().copy())
                .collect();
            (norm, grads)
        };
        let (norm_flat, grads_flat) = clipped(true);
        let (norm_each, grads_each) = clipped(false);
        assert!(norm_flat > 0.05, "the case must clip: norm {norm_flat}");
        assert!((norm_flat - norm_each).abs() < 1e-9 * norm_each);
        for (a, b) in grads_flat.iter().zip(&grads_each) {
            assert!((a - b).abs().max().double_value(&[]) < 1e-7);
        }
    }

    #[test]
    fn the_l2_gradient_is_twice_lambda_theta_where_selected() {
        tch::set_num_threads(1);
        let store = two_layer_store();
        let named = crate::sorted_variables(&store);
        let params: Vec<Tensor> = named.iter().map(|(_, t)| t.shallow_clone()).collect();
        let mut adam = Adam::new(params, AdamConfig::with_lr(0.01));
        // Every parameter gets a (zero) gradient, as after a backward pass.
        let zero: Tensor = named.iter().map(|(_, t)| t.sum(Kind::Float) * 0.0).sum();
        zero.backward();
        // Only the weight matrices, λ = 0.5: g = 2 · 0.5 · θ = θ there, 0 elsewhere.
        let coefficients = adam.per_element(|i| {
            if named[i].0.starts_with('w') {
                1.0
            } else {
                0.0
            }
        });
        adam.add_scaled_params_to_grad(&coefficients);
        for (name, t) in &named {
            let expected = if name.starts_with('w') {
                t.copy()
            } else {
                t.zeros_like()
            };
            assert!(t.grad().equal(&expected), "{name}: {:?}", t.grad());
        }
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
