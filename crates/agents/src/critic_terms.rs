//! How every agent turns critic outputs into its two loss terms: the
//! critics' regression loss against a reduced target, and the value the
//! actor climbs. Shared by SAC, TQC, TD3 and the constraint head, so a
//! `quantile` ensemble trains the same way wherever it is plugged in.

use aec_core::TargetReducer;
use serde::{Deserialize, Serialize};
use tch::{Kind, Tensor};

/// The critics' loss: `current: [N, B, atoms]` (differentiable) against
/// `target: [B, kept]` (detached).
///
/// - Scalar critics (`atoms` = 1): the squared error to the mean of the kept
///   values, averaged over the batch and summed over members, so each
///   member's gradient is that of its own mean squared error.
/// - Distributional critics (`atoms` > 1): the quantile Huber loss of every
///   current atom against every kept target atom
///   ([`aec_nn::quantile_huber_loss`], the mean over all pairs as in TQC).
pub fn critic_loss(current: &Tensor, target: &Tensor) -> Tensor {
    let size = current.size();
    debug_assert_eq!(size.len(), 3, "critic values must be [N, B, atoms]");
    if size[2] == 1 {
        let scalar_target = target.mean_dim([-1i64].as_slice(), true, Kind::Float); // [B, 1]
        (current - scalar_target.unsqueeze(0))
            .square()
            .mean(Kind::Float)
            * size[0] as f64
    } else {
        aec_nn::quantile_huber_loss(current, target)
    }
}

/// Which value of the reward critic the actor maximises.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ActorValue {
    /// The mean of the reward reducer's output: SAC's min over its two
    /// critics.
    Reduced,
    /// The mean over every member and atom: TQC's actor, which does not
    /// truncate.
    Mean,
    /// The first member only (mean over its atoms): TD3's `Q_1`.
    First,
}

/// The actor's value `[B, 1]` from `values: [N, B, atoms]`.
pub fn actor_value(form: ActorValue, values: &Tensor, reducer: &dyn TargetReducer) -> Tensor {
    match form {
        ActorValue::Reduced => {
            reducer
                .reduce(values)
                .mean_dim([-1i64].as_slice(), true, Kind::Float)
        }
        ActorValue::Mean => values
            .mean_dim([0i64, 2].as_slice(), false, Kind::Float)
            .unsqueeze(1),
        ActorValue::First => values
            .get(0)
            .mean_dim([-1i64].as_slice(), true, Kind::Float),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aec_core::Stateful;
    use tch::Device;

    #[derive(Debug)]
    struct MinOverMembers;
    impl Stateful for MinOverMembers {}
    impl TargetReducer for MinOverMembers {
        fn reduce(&self, values: &Tensor) -> Tensor {
            values.amin([0i64].as_slice(), false)
        }
    }

    /// `[2, 2, 2]`: member 0 = [[1, 3], [5, 7]], member 1 = [[2, 0], [4, 4]].
    fn values() -> Tensor {
        Tensor::from_slice(&[1.0f32, 3.0, 5.0, 7.0, 2.0, 0.0, 4.0, 4.0]).view([2, 2, 2])
    }

    fn column(t: &Tensor) -> Vec<f32> {
        Vec::<f32>::try_from(t.view([-1])).unwrap()
    }

    #[test]
    fn actor_values_are_the_documented_means() {
        let v = values();
        // min over members: [[1, 0], [4, 4]] → means [0.5, 4].
        assert_eq!(
            column(&actor_value(ActorValue::Reduced, &v, &MinOverMembers)),
            [0.5, 4.0]
        );
        // all atoms of sample 0: (1+3+2+0)/4; sample 1: (5+7+4+4)/4.
        assert_eq!(
            column(&actor_value(ActorValue::Mean, &v, &MinOverMembers)),
            [1.5, 5.0]
        );
        // member 0 only: (1+3)/2, (5+7)/2.
        assert_eq!(
            column(&actor_value(ActorValue::First, &v, &MinOverMembers)),
            [2.0, 6.0]
        );
    }

    #[test]
    fn scalar_critics_regress_to_the_mean_of_the_kept_values() {
        // Two members with values 1 and 3 for one sample; kept target atoms
        // 0 and 4 (mean 2): each member's squared error is 1.
        let current = Tensor::from_slice(&[1.0f32, 3.0]).view([2, 1, 1]);
        let target = Tensor::from_slice(&[0.0f32, 4.0]).view([1, 2]);
        let loss = critic_loss(&current, &target).double_value(&[]);
        assert!((loss - 2.0).abs() < 1e-6, "{loss}");
        let quantiles = Tensor::zeros([1, 1, 3], (Kind::Float, Device::Cpu));
        let want = aec_nn::quantile_huber_loss(&quantiles, &target).double_value(&[]);
        let got = critic_loss(&quantiles, &target).double_value(&[]);
        assert_eq!(got, want, "several atoms use the quantile Huber loss");
    }
}
