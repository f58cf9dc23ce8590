//! N MLPs in one: every layer is a single batched matmul over the members.

use tch::{nn, Tensor};

/// N independent ReLU MLPs with the same widths, stored as stacked weights.
///
/// Layer `i` holds `weight: [N, in, out]` and `bias: [N, 1, out]`, and computes
/// `baddbmm(bias, x, weight)` for all members at once. Initialisation matches
/// N separate `nn::Linear`s: `U(−1/√in, 1/√in)` for weights and biases.
#[derive(Debug)]
pub struct EnsembleMlp {
    members: usize,
    weights: Vec<Tensor>,
    biases: Vec<Tensor>,
}

impl EnsembleMlp {
    /// Builds `members` MLPs `input → hidden… → output` under `p`
    /// (`p / "w0"`, `p / "b0"`, …).
    pub fn new(
        p: &nn::Path<'_>,
        members: usize,
        input: usize,
        hidden: &[usize],
        output: usize,
    ) -> Self {
        assert!(members >= 1, "an ensemble needs at least one member");
        let widths: Vec<usize> = std::iter::once(input)
            .chain(hidden.iter().copied())
            .chain(std::iter::once(output))
            .collect();
        let n = members as i64;
        let (mut weights, mut biases) = (Vec::new(), Vec::new());
        for (i, w) in widths.windows(2).enumerate() {
            let (fan_in, fan_out) = (w[0] as i64, w[1] as i64);
            let bound = 1.0 / (fan_in as f64).sqrt();
            let init = nn::Init::Uniform {
                lo: -bound,
                up: bound,
            };
            weights.push(p.var(&format!("w{i}"), &[n, fan_in, fan_out], init));
            biases.push(p.var(&format!("b{i}"), &[n, 1, fan_out], init));
        }
        EnsembleMlp {
            members,
            weights,
            biases,
        }
    }

    /// Number of members N.
    pub fn members(&self) -> usize {
        self.members
    }

    /// `x: [batch, input]` (shared by all members) or `[N, batch, input]`
    /// → `[N, batch, output]`.
    pub fn forward(&self, x: &Tensor) -> Tensor {
        self.run(x, false)
    }

    /// Like [`EnsembleMlp::forward`] with the parameters detached: gradients
    /// flow to `x` only.
    pub fn forward_detached(&self, x: &Tensor) -> Tensor {
        self.run(x, true)
    }

    fn run(&self, x: &Tensor, detach: bool) -> Tensor {
        let n = self.members as i64;
        let mut h = match x.dim() {
            2 => {
                let size = x.size();
                x.unsqueeze(0).expand([n, size[0], size[1]], false)
            }
            3 => x.shallow_clone(),
            d => panic!("ensemble input must be [batch, in] or [N, batch, in], got {d} dims"),
        };
        debug_assert_eq!(h.size()[0], n);
        let last = self.weights.len() - 1;
        for (i, (w, b)) in self.weights.iter().zip(&self.biases).enumerate() {
            h = if detach {
                b.detach().baddbmm(&h, &w.detach(), 1.0, 1.0)
            } else {
                b.baddbmm(&h, w, 1.0, 1.0)
            };
            if i < last {
                h = h.relu();
            }
        }
        h
    }

    /// `(weight [N, in, out], bias [N, 1, out])` of every layer.
    pub fn layers(&self) -> impl Iterator<Item = (&Tensor, &Tensor)> {
        self.weights.iter().zip(&self.biases)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::{Device, Kind};

    #[test]
    fn ensemble_equals_n_separate_mlps_with_the_same_weights() {
        tch::set_num_threads(1);
        tch::manual_seed(11);
        let vs = nn::VarStore::new(Device::Cpu);
        let (n, input, hidden, output, batch) = (5, 7, [16, 9], 3, 13);
        let ensemble = EnsembleMlp::new(&vs.root(), n, input, &hidden, output);
        let x = Tensor::randn([batch, input as i64], (Kind::Float, Device::Cpu));
        let together = ensemble.forward(&x);
        assert_eq!(together.size(), vec![n as i64, batch, output as i64]);

        for member in 0..n as i64 {
            // An independent MLP per member, its weights copied from the stack.
            let member_vs = nn::VarStore::new(Device::Cpu);
            let mlp = crate::Mlp::new(&member_vs.root(), input, &hidden, output);
            tch::no_grad(|| {
                for (linear, (w, b)) in mlp.layers().iter().zip(ensemble.layers()) {
                    linear
                        .ws
                        .shallow_clone()
                        .copy_(&w.get(member).transpose(0, 1));
                    linear
                        .bs
                        .as_ref()
                        .unwrap()
                        .shallow_clone()
                        .copy_(&b.get(member).squeeze_dim(0));
                }
            });
            let alone = mlp.forward(&x);
            let diff = (together.get(member) - alone).abs().max().double_value(&[]);
            assert!(diff < 1e-6, "member {member} differs by {diff}");
        }
    }

    #[test]
    fn detached_forward_passes_gradients_to_inputs_only() {
        tch::set_num_threads(1);
        tch::manual_seed(2);
        let vs = nn::VarStore::new(Device::Cpu);
        let ensemble = EnsembleMlp::new(&vs.root(), 3, 4, &[8], 1);
        let x = Tensor::randn([6, 4], (Kind::Float, Device::Cpu)).set_requires_grad(true);
        ensemble.forward_detached(&x).sum(Kind::Float).backward();
        assert!(x.grad().defined());
        for (w, _) in ensemble.layers() {
            assert!(!w.grad().defined(), "a weight received a gradient");
        }
        // Same values as the attached forward.
        let diff = (ensemble.forward(&x) - ensemble.forward_detached(&x))
            .abs()
            .max()
            .double_value(&[]);
        assert!(diff < 1e-7);
    }

    #[test]
    fn members_are_initialised_independently() {
        tch::set_num_threads(1);
        tch::manual_seed(5);
        let vs = nn::VarStore::new(Device::Cpu);
        let ensemble = EnsembleMlp::new(&vs.root(), 2, 3, &[4], 1);
        let (w, _) = ensemble.layers().next().unwrap();
        let gap = (w.get(0) - w.get(1)).abs().max().double_value(&[]);
        assert!(gap > 1e-3);
        let bound = 1.0 / 3f64.sqrt();
        assert!(w.abs().max().double_value(&[]) <= bound);
    }
}
