//! Adam for one scalar kept on the host: the Lagrange multipliers and
//! duals that a controller or CVPO steps once an update, where a tensor
//! would cost more than the arithmetic.

use serde::{Deserialize, Serialize};

/// Adam's moments of one variable (β₁ 0.9, β₂ 0.999, ε 1e-8, PyTorch's
/// defaults), with bias correction. The state serialises as
/// `{first, second, steps}`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ScalarAdam {
    first: f64,
    second: f64,
    steps: i32,
}

impl ScalarAdam {
    /// The change Adam makes to a variable whose loss has `gradient`, at
    /// rate `lr`: `−lr m̂ / (√v̂ + ε)`, about `lr` in size once the
    /// gradient's sign is steady.
    pub fn step(&mut self, gradient: f64, lr: f64) -> f64 {
        let (beta1, beta2, eps) = (0.9, 0.999, 1e-8);
        self.steps += 1;
        self.first = beta1 * self.first + (1.0 - beta1) * gradient;
        self.second = beta2 * self.second + (1.0 - beta2) * gradient * gradient;
        let first = self.first / (1.0 - beta1.powi(self.steps));
        let second = self.second / (1.0 - beta2.powi(self.steps));
        -lr * first / (second.sqrt() + eps)
    }
}

#[cfg(test)]
mod tests {
    use super::ScalarAdam;

    /// The first step is `−lr · sign(g)` (m̂ = g, v̂ = g²), the second
    /// by hand from the moments' definitions.
    #[test]
    fn the_first_two_steps_are_the_hand_computed_ones() {
        let mut adam = ScalarAdam::default();
        assert!((adam.step(4.0, 0.1) + 0.1).abs() < 1e-9);
        // m = 0.9·0.4 + 0.1·(−2) = 0.16, m̂ = 0.16/0.19;
        // v = 0.999·0.016 + 0.001·4 = 0.019984, v̂ = 0.019984/0.001999.
        let m_hat: f64 = 0.16 / 0.19;
        let v_hat: f64 = 0.019984 / (1.0 - 0.999f64.powi(2));
        let expected = -0.1 * m_hat / (v_hat.sqrt() + 1e-8);
        assert!((adam.step(-2.0, 0.1) - expected).abs() < 1e-12);
    }
}
