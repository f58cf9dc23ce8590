//! The replay buffer: preallocated, contiguous, sampled by index gather.

use rand::Rng as _;
use tch::Tensor;

use crate::rng::Rng;
use crate::transition::{Batch, Transition};

/// A ring buffer of transitions in flat `f32` arrays, one per field, allocated
/// once at construction. Pushing copies into the arrays; sampling draws
/// indices and gathers the rows into reusable scratch arrays, then copies each
/// field into one tensor. Nothing is allocated per transition.
///
/// Terminated and truncated are stored apart, so a transition cut by a time
/// limit still bootstraps. Episode starts are flagged, which is what a
/// start-state buffer built on replay (the "w/o FCB" baseline) samples from.
#[derive(Debug)]
pub struct ReplayBuffer {
    capacity: usize,
    obs_dim: usize,
    act_dim: usize,
    len: usize,
    next: usize,
    obs: Vec<f32>,
    action: Vec<f32>,
    reward: Vec<f32>,
    cost: Vec<f32>,
    next_obs: Vec<f32>,
    terminated: Vec<f32>,
    truncated: Vec<f32>,
    episode_start: Vec<bool>,
    scratch: Scratch,
}

/// Reused gather targets, so sampling allocates only the output tensors.
#[derive(Debug, Default)]
struct Scratch {
    indices: Vec<usize>,
    obs: Vec<f32>,
    action: Vec<f32>,
    reward: Vec<f32>,
    cost: Vec<f32>,
    next_obs: Vec<f32>,
    terminated: Vec<f32>,
    truncated: Vec<f32>,
}

impl ReplayBuffer {
    /// A buffer holding up to `capacity` transitions.
    pub fn new(capacity: usize, obs_dim: usize, act_dim: usize) -> Self {
        assert!(capacity > 0, "replay capacity must be positive");
        ReplayBuffer {
            capacity,
            obs_dim,
            act_dim,
            len: 0,
            next: 0,
            obs: vec![0.0; capacity * obs_dim],
            action: vec![0.0; capacity * act_dim],
            reward: vec![0.0; capacity],
            cost: vec![0.0; capacity],
            next_obs: vec![0.0; capacity * obs_dim],
            terminated: vec![0.0; capacity],
            truncated: vec![0.0; capacity],
            episode_start: vec![false; capacity],
            scratch: Scratch::default(),
        }
    }

    /// Number of stored transitions.
    /// Bytes of the stored fields in their natural types: f32 observations,
    /// next observations, actions, rewards and costs, and one byte for each
    /// of the three flags.
    pub fn raw_field_bytes(&self) -> usize {
        let floats = self.capacity * (2 * self.obs_dim + self.act_dim + 2);
        floats * std::mem::size_of::<f32>() + 3 * self.capacity
    }

    /// Bytes this buffer allocates for its storage (the sampling scratch
    /// excluded: it holds one batch).
    pub fn allocated_bytes(&self) -> usize {
        let f32s = self.obs.capacity()
            + self.action.capacity()
            + self.reward.capacity()
            + self.cost.capacity()
            + self.next_obs.capacity()
            + self.terminated.capacity()
            + self.truncated.capacity();
        f32s * std::mem::size_of::<f32>() + self.episode_start.capacity()
    }

    /// Transitions held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether nothing is stored yet.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The maximum number of transitions.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Observation width.
    pub fn obs_dim(&self) -> usize {
        self.obs_dim
    }

    /// Action width.
    pub fn act_dim(&self) -> usize {
        self.act_dim
    }

    /// Bytes held by the stored fields (the preallocated arrays).
    pub fn storage_bytes(&self) -> usize {
        4 * (self.obs.len()
            + self.action.len()
            + self.reward.len()
            + self.cost.len()
            + self.next_obs.len()
            + self.terminated.len()
            + self.truncated.len())
            + self.episode_start.len()
    }

    /// Stores `t`, overwriting the oldest transition once full.
    pub fn push(&mut self, t: &Transition<'_>) {
        assert_eq!(t.obs.len(), self.obs_dim, "observation width");
        assert_eq!(t.next_obs.len(), self.obs_dim, "next observation width");
        assert_eq!(t.action.len(), self.act_dim, "action width");
        let i = self.next;
        let (o, a) = (self.obs_dim, self.act_dim);
        self.obs[i * o..(i + 1) * o].copy_from_slice(t.obs);
        self.next_obs[i * o..(i + 1) * o].copy_from_slice(t.next_obs);
        self.action[i * a..(i + 1) * a].copy_from_slice(t.action);
        self.reward[i] = t.reward;
        self.cost[i] = t.cost;
        self.terminated[i] = f32::from(u8::from(t.terminated));
        self.truncated[i] = f32::from(u8::from(t.truncated));
        self.episode_start[i] = t.episode_start;
        self.next = (self.next + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
    }

    /// The stored transition at slot `i` (for inspection and tests).
    pub fn get(&self, i: usize) -> Transition<'_> {
        assert!(i < self.len, "slot {i} is empty");
        let (o, a) = (self.obs_dim, self.act_dim);
        Transition {
            obs: &self.obs[i * o..(i + 1) * o],
            action: &self.action[i * a..(i + 1) * a],
            reward: self.reward[i],
            cost: self.cost[i],
            next_obs: &self.next_obs[i * o..(i + 1) * o],
            terminated: self.terminated[i] != 0.0,
            truncated: self.truncated[i] != 0.0,
            episode_start: self.episode_start[i],
        }
    }

    fn draw_indices(&mut self, batch_size: usize, rng: &mut Rng) {
        assert!(!self.is_empty(), "sampling an empty replay buffer");
        let len = self.len;
        self.scratch.indices.clear();
        self.scratch
            .indices
            .extend((0..batch_size).map(|_| rng.random_range(0..len)));
    }

    /// A uniform batch of `batch_size` transitions (with replacement).
    pub fn sample(&mut self, batch_size: usize, rng: &mut Rng) -> Batch {
        self.draw_indices(batch_size, rng);
        let (o, a) = (self.obs_dim, self.act_dim);
        let s = &mut self.scratch;
        gather_rows(&self.obs, o, &s.indices, &mut s.obs);
        gather_rows(&self.next_obs, o, &s.indices, &mut s.next_obs);
        gather_rows(&self.action, a, &s.indices, &mut s.action);
        gather_rows(&self.reward, 1, &s.indices, &mut s.reward);
        gather_rows(&self.cost, 1, &s.indices, &mut s.cost);
        gather_rows(&self.terminated, 1, &s.indices, &mut s.terminated);
        gather_rows(&self.truncated, 1, &s.indices, &mut s.truncated);
        let b = batch_size as i64;
        Batch {
            obs: Tensor::from_slice(&s.obs).view([b, o as i64]),
            action: Tensor::from_slice(&s.action).view([b, a as i64]),
            reward: Tensor::from_slice(&s.reward).view([b, 1]),
            cost: Tensor::from_slice(&s.cost).view([b, 1]),
            next_obs: Tensor::from_slice(&s.next_obs).view([b, o as i64]),
            terminated: Tensor::from_slice(&s.terminated).view([b, 1]),
            truncated: Tensor::from_slice(&s.truncated).view([b, 1]),
        }
    }

    /// `batch_size` observations drawn uniformly: `[batch, obs_dim]`.
    pub fn sample_obs(&mut self, batch_size: usize, rng: &mut Rng) -> Tensor {
        self.draw_indices(batch_size, rng);
        let s = &mut self.scratch;
        gather_rows(&self.obs, self.obs_dim, &s.indices, &mut s.obs);
        Tensor::from_slice(&s.obs).view([batch_size as i64, self.obs_dim as i64])
    }
}

/// First bytes of a saved replay buffer; the digit is the format version.
const SAVED_MAGIC: &[u8; 8] = b"AECRPL01";

impl ReplayBuffer {
    /// Writes the stored transitions to `out`: a header (magic, capacity,
    /// widths, length, next slot as u64 LE), then each field's first `len`
    /// rows as f32 LE, then the three flags as one byte each. Slots past
    /// `len` are never written, so a partly filled buffer saves only what
    /// it holds.
    pub fn save<W: std::io::Write + ?Sized>(&self, out: &mut W) -> std::io::Result<()> {
        out.write_all(SAVED_MAGIC)?;
        for v in [
            self.capacity,
            self.obs_dim,
            self.act_dim,
            self.len,
            self.next,
        ] {
            out.write_all(&(v as u64).to_le_bytes())?;
        }
        let (o, a, n) = (self.obs_dim, self.act_dim, self.len);
        for (field, width) in [
            (&self.obs, o),
            (&self.action, a),
            (&self.reward, 1),
            (&self.cost, 1),
            (&self.next_obs, o),
        ] {
            write_f32s(out, &field[..n * width])?;
        }
        let flags: Vec<u8> = (0..n)
            .flat_map(|i| {
                [
                    u8::from(self.terminated[i] != 0.0),
                    u8::from(self.truncated[i] != 0.0),
                    u8::from(self.episode_start[i]),
                ]
            })
            .collect();
        out.write_all(&flags)
    }

    /// Bytes that [`ReplayBuffer::save`] writes for the current contents.
    pub fn saved_bytes(&self) -> usize {
        let n = self.len;
        8 + 5 * 8 + 4 * n * (2 * self.obs_dim + self.act_dim + 2) + 3 * n
    }

    /// Restores contents written by [`ReplayBuffer::save`] into this buffer,
    /// which must have the same capacity and widths.
    pub fn load<R: std::io::Read + ?Sized>(&mut self, input: &mut R) -> crate::Result<()> {
        let bad = |what: String| crate::Error::State(format!("replay buffer: {what}"));
        let io = |e: std::io::Error| bad(format!("truncated or unreadable ({e})"));
        let mut magic = [0u8; 8];
        input.read_exact(&mut magic).map_err(io)?;
        if &magic != SAVED_MAGIC {
            return Err(bad(
                "not a saved replay buffer, or another format version".into()
            ));
        }
        let mut header = [0usize; 5];
        for v in &mut header {
            let mut word = [0u8; 8];
            input.read_exact(&mut word).map_err(io)?;
            *v = u64::from_le_bytes(word) as usize;
        }
        let [capacity, obs_dim, act_dim, len, next] = header;
        if (capacity, obs_dim, act_dim) != (self.capacity, self.obs_dim, self.act_dim) {
            return Err(bad(format!(
                "saved with capacity {capacity}, observation width {obs_dim} and action width \
                 {act_dim}; this run has {}, {} and {}",
                self.capacity, self.obs_dim, self.act_dim
            )));
        }
        if len > capacity || next >= capacity || (len < capacity && next != len) {
            return Err(bad(format!(
                "inconsistent length {len} and next slot {next}"
            )));
        }
        let (o, a) = (obs_dim, act_dim);
        for (field, width) in [
            (&mut self.obs, o),
            (&mut self.action, a),
            (&mut self.reward, 1),
            (&mut self.cost, 1),
            (&mut self.next_obs, o),
        ] {
            read_f32s(input, &mut field[..len * width]).map_err(io)?;
        }
        let mut flags = vec![0u8; 3 * len];
        input.read_exact(&mut flags).map_err(io)?;
        for (i, f) in flags.chunks_exact(3).enumerate() {
            self.terminated[i] = f32::from(f[0]);
            self.truncated[i] = f32::from(f[1]);
            self.episode_start[i] = f[2] != 0;
        }
        if input.read(&mut [0u8; 1]).map_err(io)? != 0 {
            return Err(bad("trailing bytes after the stored transitions".into()));
        }
        self.len = len;
        self.next = next;
        Ok(())
    }
}

/// Rows converted per write: large enough to amortise the call, small
/// enough that the conversion buffer stays in cache.
const CONVERT_CHUNK: usize = 1 << 14;

fn write_f32s<W: std::io::Write + ?Sized>(out: &mut W, values: &[f32]) -> std::io::Result<()> {
    let mut bytes = Vec::with_capacity(4 * CONVERT_CHUNK.min(values.len()));
    for chunk in values.chunks(CONVERT_CHUNK) {
        bytes.clear();
        bytes.extend(chunk.iter().flat_map(|v| v.to_le_bytes()));
        out.write_all(&bytes)?;
    }
    Ok(())
}

fn read_f32s<R: std::io::Read + ?Sized>(input: &mut R, values: &mut [f32]) -> std::io::Result<()> {
    let mut bytes = vec![0u8; 4 * CONVERT_CHUNK.min(values.len())];
    for chunk in values.chunks_mut(CONVERT_CHUNK) {
        let bytes = &mut bytes[..4 * chunk.len()];
        input.read_exact(bytes)?;
        for (v, b) in chunk.iter_mut().zip(bytes.chunks_exact(4)) {
            *v = f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
        }
    }
    Ok(())
}

/// Copies rows `indices` of the row-major `[_, width]` array `src` into `dst`.
fn gather_rows(src: &[f32], width: usize, indices: &[usize], dst: &mut Vec<f32>) {
    dst.clear();
    for &i in indices {
        dst.extend_from_slice(&src[i * width..(i + 1) * width]);
    }
}

#[cfg(test)]
mod tests {

    #[test]
    fn memory_is_the_raw_fields_plus_the_flags_stored_as_floats() {
        // 10 × (obs 3, act 2): raw = 10·(3 + 3 + 2 + 2)·4 + 3·10 = 430 bytes;
        // stored = 10·(3 + 2 + 1 + 1 + 3 + 1 + 1)·4 + 10 = 490 bytes.
        let replay = ReplayBuffer::new(10, 3, 2);
        assert_eq!(replay.raw_field_bytes(), 430);
        assert_eq!(replay.allocated_bytes(), 490);
    }

    use super::*;
    use crate::rng::{stream, Stream};

    fn push_numbered(buffer: &mut ReplayBuffer, k: usize) {
        let v = k as f32;
        buffer.push(&Transition {
            obs: &[v, -v],
            action: &[10.0 * v],
            reward: v,
            cost: 2.0 * v,
            next_obs: &[v + 1.0, -v - 1.0],
            terminated: k % 5 == 4,
            truncated: k % 7 == 6,
            episode_start: k.is_multiple_of(3),
        });
    }

    #[test]
    fn wraps_around_overwriting_the_oldest_transitions() {
        let mut buffer = ReplayBuffer::new(4, 2, 1);
        for k in 0..6 {
            push_numbered(&mut buffer, k);
        }
        assert_eq!(buffer.len(), 4);
        // Slots 0 and 1 now hold transitions 4 and 5; slots 2 and 3 hold 2 and 3.
        let rewards: Vec<f32> = (0..4).map(|i| buffer.get(i).reward).collect();
        assert_eq!(rewards, vec![4.0, 5.0, 2.0, 3.0]);
        assert_eq!(buffer.get(0).obs, &[4.0, -4.0]);
        assert_eq!(buffer.get(1).next_obs, &[6.0, -6.0]);
    }

    #[test]
    fn terminated_and_truncated_are_kept_apart() {
        let mut buffer = ReplayBuffer::new(16, 2, 1);
        for k in 0..14 {
            push_numbered(&mut buffer, k);
        }
        for k in 0..14 {
            let t = buffer.get(k);
            assert_eq!(t.terminated, k % 5 == 4, "terminated at {k}");
            assert_eq!(t.truncated, k % 7 == 6, "truncated at {k}");
            assert_eq!(t.episode_start, k.is_multiple_of(3), "episode start at {k}");
        }
    }

    #[test]
    fn sampled_rows_are_whole_stored_transitions() {
        let mut buffer = ReplayBuffer::new(8, 2, 1);
        for k in 0..11 {
            push_numbered(&mut buffer, k);
        }
        let mut rng = stream(7, Stream::Sampling);
        let batch = buffer.sample(64, &mut rng);
        assert_eq!(batch.obs.size(), vec![64, 2]);
        assert_eq!(batch.reward.size(), vec![64, 1]);
        let obs = Vec::<f32>::try_from(batch.obs.flatten(0, -1)).unwrap();
        let act = Vec::<f32>::try_from(batch.action.flatten(0, -1)).unwrap();
        let rew = Vec::<f32>::try_from(batch.reward.flatten(0, -1)).unwrap();
        let cost = Vec::<f32>::try_from(batch.cost.flatten(0, -1)).unwrap();
        let next = Vec::<f32>::try_from(batch.next_obs.flatten(0, -1)).unwrap();
        let term = Vec::<f32>::try_from(batch.terminated.flatten(0, -1)).unwrap();
        let mut seen = std::collections::BTreeSet::new();
        for row in 0..64 {
            let k = rew[row];
            // Only the 8 newest transitions (3..=10) survive.
            assert!(
                (3.0..=10.0).contains(&k),
                "sampled an overwritten transition {k}"
            );
            seen.insert(k as i64);
            assert_eq!(obs[2 * row], k);
            assert_eq!(obs[2 * row + 1], -k);
            assert_eq!(act[row], 10.0 * k);
            assert_eq!(cost[row], 2.0 * k);
            assert_eq!(next[2 * row], k + 1.0);
            assert_eq!(term[row], if k as usize % 5 == 4 { 1.0 } else { 0.0 });
        }
        assert!(
            seen.len() >= 6,
            "64 uniform draws over 8 slots hit only {seen:?}"
        );
    }

    #[test]
    fn a_saved_buffer_loads_back_to_the_same_transitions_and_samples() {
        for pushed in [0, 5, 8, 11] {
            let mut buffer = ReplayBuffer::new(8, 2, 1);
            for k in 0..pushed {
                push_numbered(&mut buffer, k);
            }
            let mut bytes = Vec::new();
            buffer.save(&mut bytes).unwrap();
            assert_eq!(bytes.len(), buffer.saved_bytes());
            let mut restored = ReplayBuffer::new(8, 2, 1);
            restored.load(&mut bytes.as_slice()).unwrap();
            assert_eq!(restored.len(), buffer.len());
            for i in 0..buffer.len() {
                assert_eq!(
                    restored.get(i),
                    buffer.get(i),
                    "slot {i} after {pushed} pushes"
                );
            }
            // The ring position survives: the next push lands in the same slot.
            push_numbered(&mut buffer, 100);
            push_numbered(&mut restored, 100);
            for i in 0..buffer.len() {
                assert_eq!(restored.get(i), buffer.get(i));
            }
            if pushed > 0 {
                let (mut r1, mut r2) = (stream(3, Stream::Sampling), stream(3, Stream::Sampling));
                let (a, b) = (buffer.sample(16, &mut r1), restored.sample(16, &mut r2));
                assert!(a.obs.equal(&b.obs) && a.truncated.equal(&b.truncated));
            }
        }
    }

    #[test]
    fn a_damaged_or_mismatched_save_is_refused_with_the_reason() {
        let mut buffer = ReplayBuffer::new(8, 2, 1);
        for k in 0..6 {
            push_numbered(&mut buffer, k);
        }
        let mut bytes = Vec::new();
        buffer.save(&mut bytes).unwrap();
        let short = &bytes[..bytes.len() - 1];
        let err = ReplayBuffer::new(8, 2, 1)
            .load(&mut &short[..])
            .unwrap_err();
        assert!(err.to_string().contains("truncated"), "{err}");
        let mut long = bytes.clone();
        long.push(0);
        let err = ReplayBuffer::new(8, 2, 1)
            .load(&mut long.as_slice())
            .unwrap_err();
        assert!(err.to_string().contains("trailing"), "{err}");
        let err = ReplayBuffer::new(9, 2, 1)
            .load(&mut bytes.as_slice())
            .unwrap_err();
        assert!(err.to_string().contains("capacity 8"), "{err}");
        let err = ReplayBuffer::new(8, 2, 1)
            .load(&mut &b"garbage!"[..])
            .unwrap_err();
        assert!(err.to_string().contains("format"), "{err}");
    }

    #[test]
    fn storage_is_preallocated_to_the_raw_size_of_the_fields() {
        let buffer = ReplayBuffer::new(1000, 17, 6);
        let raw = 1000 * (4 * (17 + 17 + 6 + 1 + 1 + 1 + 1) + 1);
        assert_eq!(buffer.storage_bytes(), raw);
    }
}
