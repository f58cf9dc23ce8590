//! A TorchScript policy loaded from Rust with tch alone, as the book's
//! "Deploying a policy" shows it.

use aec_core::{DenseLayer, PolicyGraph};
use aec_export::{torchscript, Heads};
use tch::{CModule, Tensor};

#[test]
fn a_traced_policy_loads_and_acts_in_rust() -> Result<(), Box<dyn std::error::Error>> {
    tch::set_num_threads(1);
    // One layer, 3 observations → 2 actions in [−2, 2] × [0, 1].
    let graph = PolicyGraph {
        obs_dim: 3,
        act_dim: 2,
        layers: vec![DenseLayer {
            inputs: 3,
            outputs: 2,
            weight: vec![0.5, -1.0, 0.25, 1.0, 0.0, -0.5],
            bias: vec![0.1, -0.2],
        }],
        action_low: vec![-2.0, 0.0],
        action_high: vec![2.0, 1.0],
        gaussian: None,
    };
    let dir = tempfile::tempdir()?;
    let path = dir.path().join("policy.pt");
    torchscript::write(&graph, Heads::default(), &path)?;

    // ANCHOR: load
    let policy = CModule::load(&path)?;
    let obs = Tensor::from_slice(&[0.1f32, -0.2, 0.3]).view([1, 3]);
    let action = tch::no_grad(|| policy.forward_ts(&[obs]))?; // [1, act_dim]
    let action = Vec::<f32>::try_from(action.view([-1]))?;
    // ANCHOR_END: load

    let expected = graph.actions(&[0.1, -0.2, 0.3]);
    for (a, e) in action.iter().zip(&expected) {
        assert!((a - e).abs() < 1e-6, "{action:?} against {expected:?}");
    }
    Ok(())
}
