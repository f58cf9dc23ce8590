//! The bytes that the Python side's `Stepper` (`python/aec_gym_shim.py`)
//! packs for a step, a reset, a render and a description, read back here.
//! The same layouts serve both ways of running an env: the in-process
//! bridge gets them as a Python `bytes`, an env worker writes them to its
//! pipe. All numbers are little-endian.
//!
//! - step: reward `f64`, cost `f64` (NaN when the env has no cost of its
//!   own), terminated `u8`, truncated `u8`, then the observation
//!   (`obs_dim` × `f64`), then for a gymnasium env one presence byte per
//!   info key asked for followed by one `f64` per key, then `qpos[0:2]`
//!   (2 × `f64`) when the wrapper reads the position.
//! - reset: the observation, then `qpos[0:2]` when asked for.
//! - render: height `u32`, width `u32`, fps `f64`, then the RGB bytes.

use std::collections::BTreeMap;

use aec_core::{BoxSpace, Error, Needs, Result};
use serde::Deserialize;

/// What the Python side reads of the environment once it is made.
#[derive(Debug, Deserialize)]
pub struct Description {
    /// `[shape, low, high]`, or `{"error": …}` for a space of another kind.
    pub observation_space: SpaceDescription,
    /// The same for the actions.
    pub action_space: SpaceDescription,
    /// The id's own time limit, if it has one.
    pub time_limit: Option<usize>,
    /// `unwrapped.dt`; 0 when the env has none.
    pub dt: f64,
}

/// One space of a [`Description`].
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum SpaceDescription {
    /// A Box: its shape and flattened bounds.
    Box(Vec<usize>, Vec<BoundValue>, Vec<BoundValue>),
    /// Anything else, as Python described it.
    Other {
        /// Python's words for the space.
        error: String,
    },
}

/// One end of a Box's range: a number, or `"inf"` / `"-inf"` (JSON has no
/// infinity).
#[derive(Clone, Copy, Debug)]
pub struct BoundValue(pub f64);

impl<'de> Deserialize<'de> for BoundValue {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Written {
            Number(f64),
            Text(String),
        }
        match Written::deserialize(deserializer)? {
            Written::Number(x) => Ok(BoundValue(x)),
            Written::Text(text) => text
                .parse()
                .map(BoundValue)
                .map_err(|_| serde::de::Error::custom(format!("a bound `{text}` is not a number"))),
        }
    }
}

impl SpaceDescription {
    /// The space as the toolkit's `BoxSpace`; an error naming `name` (and
    /// `label`, the env) for a space that is not a flat Box.
    pub fn to_box(&self, label: &str, name: &str) -> Result<BoxSpace> {
        match self {
            SpaceDescription::Other { error } => Err(Error::Env(format!(
                "{label}: its {name} is not supported: only continuous Box spaces are ({error})"
            ))),
            SpaceDescription::Box(shape, _, _) if shape.len() != 1 => Err(Error::Env(format!(
                "{label}: its {name} has shape {shape:?}; only flat (1-D) Box spaces are supported"
            ))),
            SpaceDescription::Box(_, low, high) => {
                let f = |v: &[BoundValue]| v.iter().map(|x| x.0 as f32).collect();
                BoxSpace::new(f(low), f(high))
            }
        }
    }
}

/// One step as the Python side read it, before the cost wrapper.
#[derive(Clone, Debug, PartialEq)]
pub struct RawStep {
    /// The env's reward.
    pub reward: f64,
    /// Safety-Gymnasium's own cost; `None` for a gymnasium env.
    pub cost: Option<f64>,
    /// Whether a terminal state was reached.
    pub terminated: bool,
    /// Whether a time limit cut the episode.
    pub truncated: bool,
    /// The observation after the step.
    pub obs: Vec<f32>,
    /// The info keys asked for that were present.
    pub info: BTreeMap<String, f64>,
    /// `qpos[0:2]` after the step, when asked for.
    pub position: Option<[f64; 2]>,
}

/// The layout of a step reply: what the wrapper asks for and the
/// observation's length fix its size.
#[derive(Clone, Debug)]
pub struct Layout {
    /// The observation's length.
    pub obs_dim: usize,
    /// Whether the cost is the env's own (Safety-Gymnasium): no info block.
    pub own_cost: bool,
    /// The info keys, required ones first, in the order the spec lists them.
    pub info_keys: Vec<String>,
    /// Whether `qpos[0:2]` follows.
    pub position: bool,
}

const STEP_HEADER: usize = 8 + 8 + 1 + 1;

/// Reads `f64`s from the front of a byte slice.
struct Cursor<'a> {
    bytes: &'a [u8],
}

impl Cursor<'_> {
    fn take(&mut self, n: usize) -> &[u8] {
        let (head, tail) = self.bytes.split_at(n);
        self.bytes = tail;
        head
    }

    fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.take(8).try_into().expect("8 bytes"))
    }

    fn obs(&mut self, dim: usize) -> Vec<f32> {
        (0..dim).map(|_| self.f64() as f32).collect()
    }

    fn position(&mut self) -> [f64; 2] {
        [self.f64(), self.f64()]
    }
}

impl Layout {
    /// The layout for an env of `obs_dim` observations whose cost comes
    /// from a wrapper with `needs`, or from the env itself.
    pub fn new(obs_dim: usize, own_cost: bool, needs: &Needs) -> Self {
        let info_keys = if own_cost {
            Vec::new()
        } else {
            needs
                .info_keys
                .iter()
                .chain(&needs.optional_info_keys)
                .cloned()
                .collect()
        };
        Layout {
            obs_dim,
            own_cost,
            info_keys,
            position: needs.position,
        }
    }

    fn step_len(&self) -> usize {
        STEP_HEADER + 8 * self.obs_dim + 9 * self.info_keys.len() + 16 * usize::from(self.position)
    }

    fn reset_len(&self) -> usize {
        8 * self.obs_dim + 16 * usize::from(self.position)
    }

    fn check_len(&self, what: &str, bytes: &[u8], expected: usize) -> Result<()> {
        if bytes.len() == expected {
            Ok(())
        } else {
            Err(Error::Env(format!(
                "a {what} reply of {} bytes from the Python side, where its layout has {expected}: \
                 the shim and the bridge are of different versions",
                bytes.len()
            )))
        }
    }

    /// A step reply.
    pub fn step(&self, bytes: &[u8]) -> Result<RawStep> {
        self.check_len("step", bytes, self.step_len())?;
        let mut at = Cursor { bytes };
        let reward = at.f64();
        let cost = at.f64();
        let flags = at.take(2);
        let (terminated, truncated) = (flags[0] != 0, flags[1] != 0);
        let obs = at.obs(self.obs_dim);
        let present = at.take(self.info_keys.len()).to_vec();
        let mut info = BTreeMap::new();
        for (key, present) in self.info_keys.iter().zip(present) {
            let value = at.f64();
            if present != 0 {
                info.insert(key.clone(), value);
            }
        }
        let position = self.position.then(|| at.position());
        Ok(RawStep {
            reward,
            cost: self.own_cost.then_some(cost),
            terminated,
            truncated,
            obs,
            info,
            position,
        })
    }

    /// A reset reply: the observation and, when asked for, the position.
    pub fn reset(&self, bytes: &[u8]) -> Result<(Vec<f32>, Option<[f64; 2]>)> {
        self.check_len("reset", bytes, self.reset_len())?;
        let mut at = Cursor { bytes };
        let obs = at.obs(self.obs_dim);
        Ok((obs, self.position.then(|| at.position())))
    }
}

/// A render reply as pixels (checked for their size).
pub fn pixels(bytes: &[u8]) -> Result<aec_core::Pixels> {
    if bytes.len() < 16 {
        return Err(Error::Env(format!(
            "a render reply of {} bytes from the Python side, shorter than its 16-byte header",
            bytes.len()
        )));
    }
    let u32_at = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().expect("4 bytes"));
    let pixels = aec_core::Pixels {
        height: u32_at(0),
        width: u32_at(4),
        fps: f64::from_le_bytes(bytes[8..16].try_into().expect("8 bytes")),
        rgb: bytes[16..].to_vec(),
    };
    pixels.check()?;
    Ok(pixels)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn le(values: &[f64]) -> Vec<u8> {
        values.iter().flat_map(|v| v.to_le_bytes()).collect()
    }

    /// A reply packed by hand, field by field, in the order the layout
    /// states, reads back as the values that went in.
    #[test]
    fn a_step_reply_packed_by_hand_reads_back_field_by_field() {
        let needs = Needs {
            info_keys: vec!["x_velocity".into()],
            optional_info_keys: vec!["y_velocity".into()],
            position: true,
        };
        let layout = Layout::new(3, false, &needs);
        let mut bytes = le(&[1.5, f64::NAN]);
        bytes.extend([0u8, 1]);
        bytes.extend(le(&[0.25, -2.0, 7.0]));
        bytes.extend([1u8, 0]);
        bytes.extend(le(&[0.75, 99.0]));
        bytes.extend(le(&[3.0, -4.0]));
        let step = layout.step(&bytes).unwrap();
        assert_eq!(step.reward, 1.5);
        assert_eq!(step.cost, None);
        assert!(!step.terminated && step.truncated);
        assert_eq!(step.obs, vec![0.25, -2.0, 7.0]);
        assert_eq!(step.info.len(), 1, "the absent optional key is left out");
        assert_eq!(step.info["x_velocity"], 0.75);
        assert_eq!(step.position, Some([3.0, -4.0]));

        let err = layout.step(&bytes[1..]).unwrap_err().to_string();
        assert!(err.contains("of different versions"), "{err}");
    }

    #[test]
    fn an_envs_own_cost_has_no_info_block() {
        let layout = Layout::new(1, true, &Needs::default());
        let mut bytes = le(&[-1.0, 2.0]);
        bytes.extend([1u8, 0]);
        bytes.extend(le(&[5.0]));
        let step = layout.step(&bytes).unwrap();
        assert_eq!(step.cost, Some(2.0));
        assert!(step.terminated && !step.truncated);
        assert_eq!(layout.reset(&le(&[4.0])).unwrap(), (vec![4.0], None));
    }

    #[test]
    fn spaces_other_than_flat_boxes_are_named() {
        let other = SpaceDescription::Other {
            error: "Discrete space Discrete(2)".into(),
        };
        let err = other.to_box("gymnasium `CartPole-v1`", "action_space");
        assert!(err
            .unwrap_err()
            .to_string()
            .contains("action_space is not supported: only continuous Box spaces are (Discrete"));
        let image: SpaceDescription =
            serde_json::from_str(r#"[[2, 2], [0, 0, 0, 0], [1, 1, 1, 1]]"#).unwrap();
        let err = image.to_box("env", "observation_space").unwrap_err();
        assert!(err.to_string().contains("shape [2, 2]"), "{err}");
        let open: SpaceDescription =
            serde_json::from_str(r#"[[2], ["-inf", 0.5], ["inf", 1]]"#).unwrap();
        let space = open.to_box("env", "observation_space").unwrap();
        assert_eq!(space.low, vec![f32::NEG_INFINITY, 0.5]);
        assert_eq!(space.high, vec![f32::INFINITY, 1.0]);
    }
}
