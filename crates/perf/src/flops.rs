//! The FLOP count of one update, from the network sizes alone, so each
//! measured update time converts to GFLOP/s and a fraction of the matmul
//! peak.
//!
//! Only the matrix products count (biases, activations, losses and the
//! optimiser are a few percent at these sizes). A forward pass of an MLP
//! with widths w_0 … w_L on B rows costs `2 B Σ w_i w_{i+1}` FLOPs, and its
//! backward pass twice that (the gradients of the weights and of the
//! inputs). One update of SAC and its relatives then costs, per critic
//! ensemble C and for the actor A, in forward passes:
//!
//! - C: 1 (targets on s′) + 3 (forward and backward on (s, a)) + 2 (the
//!   actor loss: a forward pass with detached weights and a backward pass to
//!   the inputs only, which costs one forward);
//! - A: 1 (a′ on s′, no gradient) + 1 (a on s) + 2 (backward).
//!
//! So `FLOPs = 6 Σ_C F(C) + 4 F(A)`, with F a forward pass.
//!
//! CVPO's critics do no actor pass, but its E-step values K sampled actions
//! per state in one batched pass of K·B rows: 1 + 3 + K per ensemble. Its
//! actor runs on s′ (1), as π_old on s (1), forward and backward in the
//! M-step (3) and once more for the KL of the step taken (1):
//! `FLOPs = (4 + K) Σ_C F(C) + 6 F(A)` with one M-step iteration.

/// A critic ensemble's shape.
#[derive(Clone, Debug, PartialEq)]
pub struct EnsembleShape {
    /// Critics in the ensemble.
    pub members: usize,
    /// Hidden widths of each critic.
    pub hidden: Vec<usize>,
    /// Outputs of each critic (1, or a quantile critic's atoms).
    pub atoms: usize,
}

/// What one update works on.
#[derive(Clone, Debug, PartialEq)]
pub struct UpdateShape {
    /// Observation width.
    pub obs: usize,
    /// Action width.
    pub act: usize,
    /// Transitions per update.
    pub batch: usize,
    /// Hidden widths of the actor.
    pub actor_hidden: Vec<usize>,
    /// Outputs of the actor: 2 · act for a Gaussian (mean and log-std).
    pub actor_outputs: usize,
    /// The critic ensembles an update trains (reward, cost).
    pub ensembles: Vec<EnsembleShape>,
}

/// FLOPs of one forward pass of an MLP with `widths` on `batch` rows.
pub fn mlp_forward_flops(widths: &[usize], batch: usize) -> f64 {
    let macs: usize = widths.windows(2).map(|w| w[0] * w[1]).sum();
    2.0 * (batch * macs) as f64
}

/// FLOPs of one forward pass of the actor and of every ensemble together,
/// on the batch.
fn forward_flops(shape: &UpdateShape) -> (f64, f64) {
    let actor_widths: Vec<usize> = std::iter::once(shape.obs)
        .chain(shape.actor_hidden.iter().copied())
        .chain(std::iter::once(shape.actor_outputs))
        .collect();
    let actor = mlp_forward_flops(&actor_widths, shape.batch);
    let critics: f64 = shape
        .ensembles
        .iter()
        .map(|e| {
            let widths: Vec<usize> = std::iter::once(shape.obs + shape.act)
                .chain(e.hidden.iter().copied())
                .chain(std::iter::once(e.atoms))
                .collect();
            e.members as f64 * mlp_forward_flops(&widths, shape.batch)
        })
        .sum();
    (actor, critics)
}

/// FLOPs of one update of the SAC family and TD3 (see the module
/// documentation).
pub fn update_flops(shape: &UpdateShape) -> f64 {
    let (actor, critics) = forward_flops(shape);
    6.0 * critics + 4.0 * actor
}

/// FLOPs of one CVPO update with `samples` (K) actions per state and one
/// M-step iteration (see the module documentation).
pub fn cvpo_update_flops(shape: &UpdateShape, samples: usize) -> f64 {
    let (actor, critics) = forward_flops(shape);
    (4.0 + samples as f64) * critics + 6.0 * actor
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_match_a_hand_computation() {
        // [3, 4, 1] on 2 rows: 2 · 2 · (12 + 4) = 64.
        assert_eq!(mlp_forward_flops(&[3, 4, 1], 2), 64.0);
        // obs 2, act 1, batch 2; actor [2, 4, 2]: 2·2·(8 + 8) = 64;
        // 3 critics [3, 4, 1]: 3 · 64 = 192. Update: 6·192 + 4·64 = 1408.
        let shape = UpdateShape {
            obs: 2,
            act: 1,
            batch: 2,
            actor_hidden: vec![4],
            actor_outputs: 2,
            ensembles: vec![EnsembleShape {
                members: 3,
                hidden: vec![4],
                atoms: 1,
            }],
        };
        assert_eq!(update_flops(&shape), 1408.0);
        // CVPO with K = 16: (4 + 16)·192 + 6·64 = 4224.
        assert_eq!(cvpo_update_flops(&shape, 16), 4224.0);
    }
}
