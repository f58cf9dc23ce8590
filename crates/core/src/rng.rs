//! Seeded random generators.
//!
//! All randomness that training uses after network initialisation comes from
//! these generators (not from libtorch's global one), so the state of a run is
//! the serialisable state of a few `ChaCha8Rng`s.

use rand::SeedableRng;

/// The generator used everywhere in the toolkit.
pub type Rng = rand_chacha::ChaCha8Rng;

/// Independent streams derived from one run seed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u64)]
pub enum Stream {
    /// Exploration noise and warm-up actions.
    Exploration = 1,
    /// Replay and start-state sampling.
    Sampling = 2,
    /// Environment reset seeds.
    Environment = 3,
    /// Evaluation environment reset seeds.
    Evaluation = 4,
    /// Monte-Carlo probe rollouts.
    Probe = 5,
    /// Start-state sampling for the cost estimate.
    StartStates = 6,
    /// The policy noise of a probe rollout, seeded per probe.
    ProbeActions = 7,
    /// The policy noise of a stochastic evaluation, seeded per evaluation.
    EvaluationActions = 8,
    /// A critic ensemble's bootstrap masks, seeded per critic.
    EnsembleMasks = 9,
}

/// A generator for `stream` of the run seeded with `seed`.
pub fn stream(seed: u64, stream: Stream) -> Rng {
    let mut rng = Rng::seed_from_u64(seed);
    rng.set_stream(stream as u64);
    rng
}
