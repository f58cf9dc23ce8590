//! A multilayer perceptron: ReLU between layers (the off-policy agents'),
//! or tanh (the on-policy ones', as OmniSafe and SB3 build them).

use aec_core::Precision;
use tch::{nn, Tensor};

use crate::HiddenMath;

/// The nonlinearity between an [`Mlp`]'s layers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Activation {
    /// `max(0, x)`, the default.
    Relu,
    /// `tanh(x)`.
    Tanh,
}

/// `input → hidden[0] → … → output`, ReLU (or [`Activation::Tanh`]) between
/// layers, none after the last.
/// Parameters are named by path: `p / "l0" / "weight"`, `p / "l1" / …`.
///
/// In [`Precision::Bf16`] the hidden layers compute in bf16 (input, weight
/// and bias cast or rounded for the matmul, see [`HiddenMath`]) and the
/// output layer in fp32, on the fp32 weights; the casts are differentiable,
/// so gradients reach the fp32 weights.
#[derive(Debug)]
pub struct Mlp {
    layers: Vec<nn::Linear>,
    math: HiddenMath,
    activation: Activation,
}

impl Mlp {
    /// Builds the layers under `p` with PyTorch's default initialisation.
    pub fn new(p: &nn::Path<'_>, input: usize, hidden: &[usize], output: usize) -> Self {
        let widths: Vec<usize> = std::iter::once(input)
            .chain(hidden.iter().copied())
            .chain(std::iter::once(output))
            .collect();
        let layers = widths
            .windows(2)
            .enumerate()
            .map(|(i, w)| {
                nn::linear(
                    p / format!("l{i}"),
                    w[0] as i64,
                    w[1] as i64,
                    Default::default(),
                )
            })
            .collect();
        Mlp {
            layers,
            math: HiddenMath::Fp32,
            activation: Activation::Relu,
        }
    }

    /// The same network with `activation` between its layers.
    pub fn with_activation(mut self, activation: Activation) -> Self {
        self.activation = activation;
        self
    }

    /// The same network computing its hidden layers in `precision`.
    pub fn with_precision(mut self, precision: Precision) -> Self {
        self.math = HiddenMath::for_precision(precision);
        self
    }

    /// `x: [batch, input]` (fp32) → `[batch, output]` (fp32).
    pub fn forward(&self, x: &Tensor) -> Tensor {
        let last = self.layers.len() - 1;
        let mut h = x.shallow_clone();
        let math = self.math;
        for layer in &self.layers[..last] {
            let bias = layer.bs.as_ref().map(|b| math.operand(b));
            let out = math
                .operand(&h)
                .linear(&math.operand(&layer.ws), bias.as_ref());
            h = match self.activation {
                Activation::Relu => math.result(out).relu(),
                Activation::Tanh => math.result(out).tanh(),
            };
        }
        math.to_fp32(h).apply(&self.layers[last])
    }

    /// The layers, first to last.
    pub fn layers(&self) -> &[nn::Linear] {
        &self.layers
    }

    /// The layers' fp32 weights and biases as plain numbers, first to last.
    pub fn dense_layers(&self) -> Vec<aec_core::DenseLayer> {
        let numbers = |t: &Tensor| -> Vec<f32> {
            Vec::<f32>::try_from(t.detach().to_kind(tch::Kind::Float).contiguous().view([-1]))
                .expect("f32 parameters")
        };
        self.layers
            .iter()
            .map(|layer| {
                let size = layer.ws.size();
                aec_core::DenseLayer {
                    inputs: size[1] as usize,
                    outputs: size[0] as usize,
                    weight: numbers(&layer.ws),
                    bias: layer
                        .bs
                        .as_ref()
                        .map(numbers)
                        .unwrap_or_else(|| vec![0.0; size[0] as usize]),
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::{Device, Kind};

    /// The same weights computing in `math`.
    fn sharing(mlp: &Mlp, math: HiddenMath) -> Mlp {
        let layers = mlp
            .layers
            .iter()
            .map(|l| nn::Linear {
                ws: l.ws.shallow_clone(),
                bs: l.bs.as_ref().map(Tensor::shallow_clone),
            })
            .collect();
        Mlp {
            layers,
            math,
            activation: Activation::Relu,
        }
    }

    /// Both bf16 arithmetics, against fp32 and against each other.
    #[test]
    fn bf16_hidden_layers_stay_close_to_fp32_and_return_fp32() {
        tch::set_num_threads(1);
        tch::manual_seed(8);
        let vs = nn::VarStore::new(Device::Cpu);
        let fp32 = Mlp::new(&vs.root(), 7, &[32, 32], 3);
        let x = Tensor::randn([16, 7], (Kind::Float, Device::Cpu));
        let exact = fp32.forward(&x);
        let out = sharing(&fp32, HiddenMath::Bf16Native).forward(&x);
        assert_eq!(out.kind(), Kind::Float);
        let relative = (&out - &exact).norm().double_value(&[]) / exact.norm().double_value(&[]);
        // bf16 keeps 8 significant bits: about 0.4% per rounding.
        assert!(
            relative > 0.0 && relative < 0.03,
            "relative error {relative}"
        );
        let emulated = sharing(&fp32, HiddenMath::Bf16Emulated).forward(&x);
        assert_eq!(emulated.kind(), Kind::Float);
        // The same bf16 numbers; only the order of the fp32 sums differs.
        let apart = (&emulated - &out).norm().double_value(&[]) / out.norm().double_value(&[]);
        assert!(apart < 0.01, "native and emulated bf16 differ by {apart}");
        out.sum(Kind::Float).backward();
        for v in vs.trainable_variables() {
            assert_eq!(v.grad().kind(), Kind::Float);
            assert!(v.grad().abs().sum(Kind::Float).double_value(&[]) > 0.0);
        }
    }
}
