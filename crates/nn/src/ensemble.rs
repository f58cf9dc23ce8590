//! N MLPs in one: every layer is a single batched matmul over the members.

use aec_core::Precision;
use tch::{nn, Tensor};

use crate::HiddenMath;

/// N independent ReLU MLPs with the same widths, stored as stacked weights.
///
/// Layer `i` holds `weight: [N, in, out]` and `bias: [N, 1, out]`, and computes
/// `baddbmm(bias, x, weight)` for all members at once. Initialisation matches
/// N separate `nn::Linear`s: `U(−1/√in, 1/√in)` for weights and biases.
///
/// In [`Precision::Bf16`] the hidden layers' `baddbmm` and ReLU run in bf16
/// on bf16 casts (or roundings, see [`HiddenMath`]) of the input and the
/// fp32 weights; the output layer runs in fp32, and returns fp32.
#[derive(Debug)]
pub struct EnsembleMlp {
    members: usize,
    weights: Vec<Tensor>,
    biases: Vec<Tensor>,
    math: HiddenMath,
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
            math: HiddenMath::Fp32,
        }
    }

    /// The same ensemble computing its hidden layers in `precision`.
    pub fn with_precision(mut self, precision: Precision) -> Self {
        self.math = HiddenMath::for_precision(precision);
        self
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
        let math = self.math;
        for (i, (w, b)) in self.weights.iter().zip(&self.biases).enumerate() {
            let (w, b) = if detach {
                (w.detach(), b.detach())
            } else {
                (w.shallow_clone(), b.shallow_clone())
            };
            h = if i == last {
                // The output layer always multiplies in fp32.
                b.baddbmm(&math.to_fp32(h), &w, 1.0, 1.0)
            } else {
                let out = math
                    .operand(&b)
                    .baddbmm(&math.operand(&h), &math.operand(&w), 1.0, 1.0);
                math.result(out).relu()
            };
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

    /// bf16 rounding of an f32, to nearest with ties to even (what libtorch's
    /// conversion does for finite values).
    fn round_to_bf16(x: f32) -> f32 {
        let bits = x.to_bits();
        let lsb = (bits >> 16) & 1;
        f32::from_bits((bits + 0x7fff + lsb) & 0xffff_0000)
    }

    /// The same weights computing in `math`.
    fn sharing(ensemble: &EnsembleMlp, math: HiddenMath) -> EnsembleMlp {
        EnsembleMlp {
            math,
            members: ensemble.members,
            weights: ensemble.weights.iter().map(Tensor::shallow_clone).collect(),
            biases: ensemble.biases.iter().map(Tensor::shallow_clone).collect(),
        }
    }

    #[test]
    fn native_bf16_matches_a_brute_force_bf16_computation() {
        bf16_matches_a_brute_force_bf16_computation(HiddenMath::Bf16Native);
    }

    #[test]
    fn emulated_bf16_matches_a_brute_force_bf16_computation() {
        bf16_matches_a_brute_force_bf16_computation(HiddenMath::Bf16Emulated);
    }

    fn bf16_matches_a_brute_force_bf16_computation(math: HiddenMath) {
        tch::set_num_threads(1);
        tch::manual_seed(4);
        let vs = nn::VarStore::new(Device::Cpu);
        let (n, input, hidden, batch) = (3usize, 5usize, [8usize, 6], 4usize);
        let ensemble = sharing(&EnsembleMlp::new(&vs.root(), n, input, &hidden, 2), math);
        let x = Tensor::randn([batch as i64, input as i64], (Kind::Float, Device::Cpu));
        let out = ensemble.forward(&x);
        assert_eq!(out.kind(), Kind::Float, "the output layer returns fp32");

        let values = |t: &Tensor| -> Vec<f32> {
            Vec::<f32>::try_from(t.to_kind(Kind::Float).flatten(0, -1)).unwrap()
        };
        let layers: Vec<(Vec<f32>, Vec<f32>, usize, usize)> = ensemble
            .layers()
            .map(|(w, b)| {
                let size = w.size();
                (values(w), values(b), size[1] as usize, size[2] as usize)
            })
            .collect();
        let xs = values(&x);
        let got = values(&out);
        for m in 0..n {
            for r in 0..batch {
                // One member on one row, in f64, rounding to bf16 where the
                // hidden layers do: their inputs, weights, biases and outputs.
                let mut h: Vec<f64> = xs[r * input..(r + 1) * input]
                    .iter()
                    .map(|&v| v as f64)
                    .collect();
                for (l, (w, b, fan_in, fan_out)) in layers.iter().enumerate() {
                    let hidden_layer = l + 1 < layers.len();
                    let round = |v: f32| if hidden_layer { round_to_bf16(v) } else { v };
                    h = (0..*fan_out)
                        .map(|o| {
                            let mut acc = round(b[m * fan_out + o]) as f64;
                            for (i, hi) in h.iter().enumerate() {
                                let wi = round(w[(m * fan_in + i) * fan_out + o]) as f64;
                                acc += round(*hi as f32) as f64 * wi;
                            }
                            if hidden_layer {
                                (round_to_bf16(acc as f32) as f64).max(0.0)
                            } else {
                                acc
                            }
                        })
                        .collect();
                }
                for (o, expected) in h.iter().enumerate() {
                    let actual = got[(m * batch + r) * 2 + o] as f64;
                    // Within one bf16 step of the last hidden layer's
                    // magnitude: the two sum in different orders.
                    assert!(
                        (actual - expected).abs() <= 1e-2 * expected.abs().max(0.1),
                        "member {m}, row {r}, output {o}: {actual} vs {expected}"
                    );
                }
            }
        }
        // And bf16 really ran: fp32 gives another answer.
        let fp32 = sharing(&ensemble, HiddenMath::Fp32);
        let gap = (fp32.forward(&x) - &out).abs().max().double_value(&[]);
        assert!(gap > 0.0, "bf16 and fp32 agree to the last bit");
    }

    #[test]
    fn bf16_gradients_reach_the_fp32_weights_close_to_fp32_ones() {
        tch::set_num_threads(1);
        tch::manual_seed(6);
        let vs = nn::VarStore::new(Device::Cpu);
        let fp32 = EnsembleMlp::new(&vs.root(), 2, 6, &[32, 32], 1);
        let x = Tensor::randn([64, 6], (Kind::Float, Device::Cpu));
        let gradients = |math: HiddenMath| -> Vec<Tensor> {
            let net = sharing(&fp32, math);
            for w in &net.weights {
                w.shallow_clone().zero_grad();
            }
            net.forward(&x).square().mean(Kind::Float).backward();
            net.weights.iter().map(|w| w.grad().copy()).collect()
        };
        let exact = gradients(HiddenMath::Fp32);
        let bf16 = [HiddenMath::Bf16Native, HiddenMath::Bf16Emulated].map(gradients);
        let pairs = bf16.iter().flat_map(|g| exact.iter().zip(g).enumerate());
        for (layer, (e, b)) in pairs {
            assert_eq!(
                b.kind(),
                Kind::Float,
                "layer {layer}'s gradient is not fp32"
            );
            let relative = (b - e).norm().double_value(&[]) / e.norm().double_value(&[]);
            assert!(
                relative < 0.05,
                "layer {layer}: bf16 gradient off by {relative:.3} of its norm"
            );
        }
    }
}
