//! The TorchScript writer: the policy's function traced by libtorch on
//! constant weights, saved as a module whose `forward(obs)` returns
//! `action`, `[batch, A]`, or with the Gaussian head the three outputs
//! stacked, `[3, batch, A]` (libtorch's tracer saves methods of one return
//! value), which Python unpacks as `action, mean, log_std = module(obs)`.

use std::path::Path;

use aec_core::{PolicyGraph, Result};
use tch::{CModule, Kind, Tensor};

use crate::{check, Heads};

/// `[rows, cols]` f32 from row-major numbers.
fn matrix(values: &[f32], rows: usize, cols: usize) -> Tensor {
    Tensor::from_slice(values).view([rows as i64, cols as i64])
}

/// The graph's numbers as tensors. They are made before tracing starts:
/// libtorch's tracer records a tensor made from a slice inside the trace as
/// `zeros` (the copy of the numbers is invisible to it), while one made
/// before is recorded as a constant with its values.
struct Constants {
    layers: Vec<(Tensor, Tensor)>,
    /// `(high + low)/2` and `(high − low)/2`, `[1, A]`.
    offset: Tensor,
    scale: Tensor,
    /// The bounds, `[1, A]`.
    low: Tensor,
    high: Tensor,
}

impl Constants {
    fn of(graph: &PolicyGraph) -> Self {
        let a = graph.act_dim as i64;
        let row = |values: &[f32]| Tensor::from_slice(values).view([1, a]);
        let (scale, offset) = graph.scale_offset();
        Constants {
            layers: graph
                .layers
                .iter()
                .map(|l| {
                    (
                        matrix(&l.weight, l.outputs, l.inputs),
                        Tensor::from_slice(&l.bias),
                    )
                })
                .collect(),
            offset: row(&offset),
            scale: row(&scale),
            low: row(&graph.action_low),
            high: row(&graph.action_high),
        }
    }
}

/// The policy's outputs for `obs: [batch, obs_dim]`, each `[batch, A]`.
fn forward(graph: &PolicyGraph, constants: &Constants, heads: Heads, obs: &Tensor) -> Vec<Tensor> {
    let a = graph.act_dim as i64;
    let last = constants.layers.len() - 1;
    let mut h = obs.shallow_clone();
    for (i, (w, b)) in constants.layers.iter().enumerate() {
        h = h.linear(w, Some(b));
        if i != last {
            h = h.relu();
        }
    }
    let pre = h.narrow(1, 0, a);
    let unit = pre.tanh();
    // f32 rounding of offset + scale · u can pass a bound by one ulp.
    let action = (&constants.offset + unit.clamp(-1.0, 1.0) * &constants.scale)
        .maximum(&constants.low)
        .minimum(&constants.high);
    let mut outputs = vec![action];
    if let (true, Some(head)) = (heads.gaussian, graph.gaussian.as_ref()) {
        let mean = if head.squashed_sample { pre } else { unit };
        let (slope, intercept) = head.log_std_affine();
        let log_std = h.narrow(1, a, a).tanh() * slope + intercept;
        outputs.extend([mean, log_std]);
    }
    outputs
}

/// Traces the policy of `graph` and saves it to `path`.
pub fn write(graph: &PolicyGraph, heads: Heads, path: &Path) -> Result<()> {
    check(graph, heads)?;
    let constants = Constants::of(graph);
    let example = Tensor::zeros([2, graph.obs_dim as i64], (Kind::Float, tch::Device::Cpu));
    let module = tch::no_grad(|| {
        CModule::create_by_tracing("AecPolicy", "forward", &[example], &mut |inputs| {
            let outputs = forward(graph, &constants, heads, &inputs[0]);
            vec![if outputs.len() == 1 {
                outputs[0].shallow_clone()
            } else {
                Tensor::stack(&outputs, 0)
            }]
        })
    })?;
    module.save(path)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixture;

    #[test]
    fn the_saved_module_loads_and_gives_the_graph_actions_at_any_batch() {
        tch::set_num_threads(1);
        let graph = fixture::graph();
        let dir = std::env::temp_dir().join(format!("aec-export-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("policy.pt");
        write(&graph, Heads { gaussian: true }, &path).unwrap();
        let module = CModule::load(&path).unwrap();
        let rows = 7;
        let obs: Vec<f32> = (0..rows * 3)
            .map(|i| (i as f32 * 0.37).sin() * 2.0)
            .collect();
        let stacked = module.forward_ts(&[matrix(&obs, rows, 3)]).unwrap();
        assert_eq!(stacked.size(), [3, rows as i64, 2]);
        let action = stacked.get(0);
        let (mean, log_std) = graph.gaussian(&obs).unwrap();
        for (k, expected) in [(1, mean), (2, log_std)] {
            let got = Vec::<f32>::try_from(stacked.get(k).view([-1])).unwrap();
            let worst = got
                .iter()
                .zip(&expected)
                .map(|(g, e)| (g - e).abs())
                .fold(0.0f32, f32::max);
            assert!(
                worst < 1e-5,
                "output {k} differs from the graph's by {worst}"
            );
        }
        let got = Vec::<f32>::try_from(action.view([-1])).unwrap();
        let expected = graph.actions(&obs);
        let worst = got
            .iter()
            .zip(&expected)
            .map(|(g, e)| (g - e).abs())
            .fold(0.0f32, f32::max);
        assert!(worst < 1e-5, "traced module and graph differ by {worst}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
