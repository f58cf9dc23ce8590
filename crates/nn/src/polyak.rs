//! Polyak (exponential moving average) updates of target networks.

use tch::Tensor;

/// `target ← (1 − τ) target + τ source`, in place, outside autograd.
/// `targets` and `sources` pair up by position.
pub fn polyak_update(targets: &[Tensor], sources: &[Tensor], tau: f64) {
    assert_eq!(targets.len(), sources.len(), "parameter lists differ");
    tch::no_grad(|| {
        for (t, s) in targets.iter().zip(sources) {
            // lerp: t + τ (s − t), one fused kernel per tensor.
            let _ = t.shallow_clone().lerp_(s, tau);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polyak_update_matches_the_closed_form() {
        let target = Tensor::from_slice(&[1.0f32, -2.0, 4.0]);
        let source = Tensor::from_slice(&[3.0f32, 0.0, -4.0]);
        polyak_update(&[target.shallow_clone()], &[source], 0.25);
        let got = Vec::<f32>::try_from(&target).unwrap();
        // (1 - 0.25) * t + 0.25 * s
        let want = [1.5f32, -1.5, 2.0];
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-6, "{got:?}");
        }
    }
}
