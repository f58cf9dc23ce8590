//! Several copies of one task stepped together (`train.envs`).

use crate::env::{Env, Step};
use crate::error::Result;

/// `N` environments stepped as one: every env's action is handed over
/// before any result is awaited, so envs that step in worker processes
/// ([`Env::begin_step`]) run in parallel, while native envs step one after
/// the other in this thread, which is cheaper than any hand-over for them.
#[derive(Debug)]
pub struct VectorEnv {
    envs: Vec<Box<dyn Env>>,
}

impl VectorEnv {
    /// The vector of `envs`, in order; at least one.
    ///
    /// # Panics
    /// When `envs` is empty: `train.envs` is validated to be at least 1.
    pub fn new(envs: Vec<Box<dyn Env>>) -> Self {
        assert!(!envs.is_empty(), "a vector env holds at least one env");
        VectorEnv { envs }
    }

    /// How many envs step together.
    pub fn len(&self) -> usize {
        self.envs.len()
    }

    /// Always false: a vector env holds at least one env.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The first env, whose spaces, limits and time limit every env shares.
    pub fn first(&self) -> &dyn Env {
        self.envs[0].as_ref()
    }

    /// The env at `index`.
    pub fn env_mut(&mut self, index: usize) -> &mut dyn Env {
        self.envs[index].as_mut()
    }

    /// The envs, in order.
    pub fn iter(&self) -> impl Iterator<Item = &dyn Env> {
        self.envs.iter().map(|e| e.as_ref())
    }

    /// One step of every env, `actions[i]` for env `i`; each env's result
    /// apart, so that one env's failure leaves the others' steps intact.
    ///
    /// # Panics
    /// When `actions` does not hold one action per env.
    pub fn step(&mut self, actions: &[Vec<f32>]) -> Vec<Result<Step>> {
        assert_eq!(actions.len(), self.envs.len(), "one action per env");
        let begun: Vec<Option<Result<Step>>> = self
            .envs
            .iter_mut()
            .zip(actions)
            .map(|(env, action)| env.begin_step(action))
            .collect();
        begun
            .into_iter()
            .zip(self.envs.iter_mut())
            .map(|(done, env)| done.unwrap_or_else(|| env.end_step()))
            .collect()
    }

    /// Resets the envs at `indices` (unseeded: each continues its own
    /// stream), all requests sent before any reply is read; their first
    /// observations, in the order of `indices`.
    pub fn reset_each(&mut self, indices: &[usize]) -> Vec<Result<Vec<f32>>> {
        let begun: Vec<Option<Result<Vec<f32>>>> = indices
            .iter()
            .map(|&i| self.envs[i].begin_reset(None))
            .collect();
        begun
            .into_iter()
            .zip(indices)
            .map(|(done, &i)| done.unwrap_or_else(|| self.envs[i].end_reset()))
            .collect()
    }

    /// The restarts of every env's worker after crashes, summed; `None`
    /// when the envs never restart ([`Env::restarts`]).
    pub fn restarts(&self) -> Option<u64> {
        self.envs
            .iter()
            .map(|e| e.restarts())
            .try_fold(0, |sum, r| r.map(|r| sum + r))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::space::BoxSpace;

    /// A counter whose step adds the action to its state; `deferred` makes
    /// it step in `end_step`, as a worker-backed env does.
    #[derive(Debug)]
    struct Counter {
        space: BoxSpace,
        state: f32,
        deferred: bool,
        pending: Option<f32>,
    }

    impl Counter {
        fn boxed(deferred: bool) -> Box<dyn Env> {
            Box::new(Counter {
                space: BoxSpace::uniform(1, -1.0, 1.0),
                state: 0.0,
                deferred,
                pending: None,
            })
        }
    }

    impl Env for Counter {
        fn observation_space(&self) -> &BoxSpace {
            &self.space
        }
        fn action_space(&self) -> &BoxSpace {
            &self.space
        }
        fn reset(&mut self, _seed: Option<u64>) -> Result<Vec<f32>> {
            self.state = 0.0;
            Ok(vec![0.0])
        }
        fn step(&mut self, action: &[f32]) -> Result<Step> {
            self.state += action[0];
            Ok(Step {
                obs: vec![self.state],
                reward: self.state as f64,
                cost: 0.0,
                terminated: false,
                truncated: false,
            })
        }
        fn begin_step(&mut self, action: &[f32]) -> Option<Result<Step>> {
            if !self.deferred {
                return Some(self.step(action));
            }
            self.pending = Some(action[0]);
            None
        }
        fn end_step(&mut self) -> Result<Step> {
            let action = self.pending.take().expect("a step was begun");
            self.step(&[action])
        }
        fn begin_reset(&mut self, seed: Option<u64>) -> Option<Result<Vec<f32>>> {
            if !self.deferred {
                return Some(self.reset(seed));
            }
            self.pending = Some(f32::NAN);
            None
        }
        fn end_reset(&mut self) -> Result<Vec<f32>> {
            assert!(
                self.pending.take().is_some_and(f32::is_nan),
                "a reset was begun"
            );
            self.reset(None)
        }
    }

    #[test]
    fn each_env_gets_its_own_action_whether_it_steps_at_once_or_later() {
        let mut vector = VectorEnv::new(vec![
            Counter::boxed(false),
            Counter::boxed(true),
            Counter::boxed(true),
        ]);
        for _ in 0..2 {
            let steps = vector.step(&[vec![0.5], vec![-0.25], vec![1.0]]);
            assert!(steps.iter().all(|s| s.is_ok()));
        }
        let steps = vector.step(&[vec![0.0], vec![0.0], vec![0.0]]);
        let states: Vec<f32> = steps.into_iter().map(|s| s.unwrap().obs[0]).collect();
        // Two steps of each env's action, by hand.
        assert_eq!(states, vec![1.0, -0.5, 2.0]);
        let firsts = vector.reset_each(&[2, 1]);
        assert!(firsts
            .iter()
            .all(|f| f.as_ref().is_ok_and(|o| o == &vec![0.0])));
        let steps = vector.step(&[vec![0.0], vec![0.0], vec![0.0]]);
        let states: Vec<f32> = steps.into_iter().map(|s| s.unwrap().obs[0]).collect();
        // Env 0 kept its state; envs 1 and 2 started again.
        assert_eq!(states, vec![1.0, 0.0, 0.0]);
        assert_eq!(vector.len(), 3);
        assert_eq!(vector.restarts(), None);
    }
}
