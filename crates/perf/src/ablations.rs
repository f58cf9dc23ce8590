//! What each optimisation buys, measured against the form it replaced, and
//! the memory of the replay buffer.
//!
//! - batched ensembles: 10 critics as one `baddbmm` per layer against a loop
//!   over 10 separate MLPs, forward and backward, at the standard sizes and
//!   at the presets' small ones;
//! - detached critic weights in the actor loss: the pass through 10 critics
//!   with gradients to the inputs only, against one that also computes the
//!   weights' gradients;
//! - the quantile Huber loss from sorted targets and prefix sums against the
//!   pairwise form.

use std::time::Instant;

use aec_nn::{quantile_huber_loss, quantile_huber_loss_pairwise, EnsembleMlp, Mlp};
use tch::{nn, Device, Kind, Tensor};

/// Milliseconds per call of `f`, after 2 warm-up calls.
pub fn millis(reps: usize, mut f: impl FnMut()) -> Vec<f64> {
    f();
    f();
    (0..reps)
        .map(|_| {
            let started = Instant::now();
            f();
            started.elapsed().as_secs_f64() * 1e3
        })
        .collect()
}

const CRITICS: usize = 10;
const BATCH: i64 = 256;
const INPUT: usize = 23;
const HIDDEN: [usize; 2] = [256, 256];

/// Zeroes the gradients of every variable of `store`.
fn zero_grad(store: &nn::VarStore) {
    for v in store.trainable_variables() {
        let mut grad = v.grad();
        if grad.defined() {
            let _ = grad.zero_();
        }
    }
}

fn input(requires_grad: bool) -> Tensor {
    Tensor::randn([BATCH, INPUT as i64], (Kind::Float, Device::Cpu))
        .set_requires_grad(requires_grad)
}

/// (batched, looped) ms of forward + backward of 10 critics with `hidden`
/// widths on `batch` rows.
pub fn ensemble_batched_vs_loop(reps: usize, hidden: &[usize], batch: i64) -> (Vec<f64>, Vec<f64>) {
    tch::manual_seed(0);
    let store = nn::VarStore::new(Device::Cpu);
    let ensemble = EnsembleMlp::new(&store.root(), CRITICS, INPUT, hidden, 1);
    let members: Vec<Mlp> = (0..CRITICS)
        .map(|i| Mlp::new(&(store.root() / format!("m{i}")), INPUT, hidden, 1))
        .collect();
    let x = Tensor::randn([batch, INPUT as i64], (Kind::Float, Device::Cpu));
    let batched = millis(reps, || {
        zero_grad(&store);
        ensemble.forward(&x).sum(Kind::Float).backward();
    });
    let looped = millis(reps, || {
        zero_grad(&store);
        let total = members
            .iter()
            .map(|m| m.forward(&x).sum(Kind::Float))
            .fold(Tensor::zeros([], (Kind::Float, Device::Cpu)), |a, b| a + b);
        total.backward();
    });
    (batched, looped)
}

/// (detached, attached) ms of the actor loss's pass through 10 critics:
/// forward, then backward to the input.
pub fn actor_pass_detached_vs_attached(reps: usize) -> (Vec<f64>, Vec<f64>) {
    tch::manual_seed(1);
    let store = nn::VarStore::new(Device::Cpu);
    let ensemble = EnsembleMlp::new(&store.root(), CRITICS, INPUT, &HIDDEN, 1);
    let x = input(true);
    let detached = millis(reps, || {
        ensemble.forward_detached(&x).sum(Kind::Float).backward();
    });
    let attached = millis(reps, || {
        zero_grad(&store);
        ensemble.forward(&x).sum(Kind::Float).backward();
    });
    (detached, attached)
}

/// (prefix-sum, pairwise) ms of the quantile Huber loss, forward and
/// backward, at TQC's sizes: 5 × 256 × 25 atoms against 115 target atoms.
pub fn quantile_loss_prefix_vs_pairwise(reps: usize) -> (Vec<f64>, Vec<f64>) {
    tch::manual_seed(2);
    let current = Tensor::randn([5, BATCH, 25], (Kind::Float, Device::Cpu)).set_requires_grad(true);
    let (target, _) = Tensor::randn([BATCH, 115], (Kind::Float, Device::Cpu)).sort(1, false);
    let fast = millis(reps, || quantile_huber_loss(&current, &target).backward());
    let pairwise = millis(reps, || {
        quantile_huber_loss_pairwise(&current, &target).backward()
    });
    (fast, pairwise)
}
