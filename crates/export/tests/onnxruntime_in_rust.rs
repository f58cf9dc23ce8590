//! An ONNX policy loaded from Rust with onnxruntime's C API (the `ort`
//! crate, loading the `libonnxruntime` of the Python onnxruntime wheel that
//! `scripts/setup` installs into `.venv`), as the book's "Deploying a
//! policy" shows it.

use std::path::PathBuf;

use aec_core::{DenseLayer, GaussianHead, PolicyGraph};
use aec_export::{onnx, Heads};

/// `libonnxruntime.so.*` of `.venv`'s onnxruntime wheel.
fn onnxruntime_library() -> PathBuf {
    let capi = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../.venv/lib/python3.11/site-packages/onnxruntime/capi");
    std::fs::read_dir(&capi)
        .unwrap_or_else(|e| panic!("{}: {e}; run scripts/setup", capi.display()))
        .map(|e| e.unwrap().path())
        .find(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("libonnxruntime.so."))
        })
        .expect("the onnxruntime wheel ships libonnxruntime.so")
}

#[test]
fn an_onnx_policy_loads_and_acts_in_rust_through_onnxruntime(
) -> Result<(), Box<dyn std::error::Error>> {
    // Two layers, 3 observations → 2 actions in [−2, 2] × [0, 1].
    let graph = PolicyGraph {
        obs_dim: 3,
        act_dim: 2,
        layers: vec![
            DenseLayer {
                inputs: 3,
                outputs: 4,
                weight: (0..12).map(|i| ((i * 7 % 5) as f32 - 2.0) * 0.3).collect(),
                bias: vec![0.1, -0.2, 0.05, 0.0],
            },
            DenseLayer {
                inputs: 4,
                outputs: 2,
                weight: vec![0.5, -1.0, 0.25, 1.0, 0.0, -0.5, 0.75, 0.2],
                bias: vec![0.1, -0.2],
            },
        ],
        action_low: vec![-2.0, 0.0],
        action_high: vec![2.0, 1.0],
        gaussian: None::<GaussianHead>,
    };
    let dir = tempfile::tempdir()?;
    let path = dir.path().join("policy.onnx");
    onnx::write(&graph, Heads::default(), "a test policy", &path)?;
    let observations: Vec<f32> = (0..64 * 3)
        .map(|i| ((i as f32) * 0.37).sin() * 2.0)
        .collect();

    // ANCHOR: load
    let environment = ort::init_from(onnxruntime_library())?.build()?;
    let mut session = ort::session::Session::builder(&environment)?.commit_from_file(&path)?;
    let rows = observations.len() / 3;
    let obs = ort::value::Tensor::from_array(([rows, 3], observations.clone()))?;
    let outputs = session.run(ort::inputs!["obs" => obs])?;
    let (shape, actions) = outputs["action"].try_extract_tensor::<f32>()?; // [rows, act_dim]
                                                                           // ANCHOR_END: load

    assert_eq!(&shape[..], &[rows as i64, 2]);
    let expected: Vec<f32> = observations
        .chunks(3)
        .flat_map(|row| graph.actions(row))
        .collect();
    for (a, e) in actions.iter().zip(&expected) {
        assert!((a - e).abs() < 1e-5, "{a} against {e}");
    }
    Ok(())
}
