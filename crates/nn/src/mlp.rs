//! A ReLU multilayer perceptron.

use tch::{nn, Tensor};

/// `input → hidden[0] → … → output`, ReLU between layers, none after the last.
/// Parameters are named by path: `p / "l0" / "weight"`, `p / "l1" / …`.
#[derive(Debug)]
pub struct Mlp {
    layers: Vec<nn::Linear>,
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
        Mlp { layers }
    }

    /// `x: [batch, input]` → `[batch, output]`.
    pub fn forward(&self, x: &Tensor) -> Tensor {
        let last = self.layers.len() - 1;
        let mut h = x.shallow_clone();
        for (i, layer) in self.layers.iter().enumerate() {
            h = h.apply(layer);
            if i < last {
                h = h.relu();
            }
        }
        h
    }

    /// The layers, first to last.
    pub fn layers(&self) -> &[nn::Linear] {
        &self.layers
    }
}
