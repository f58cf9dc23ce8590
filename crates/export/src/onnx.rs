//! The ONNX writer: the few messages of ONNX's `onnx.proto` an MLP policy
//! needs, declared with prost's derive and their field numbers, and the
//! graph built from them.
//!
//! The graph (opset 13), for a trunk of L layers:
//!
//! ```text
//! obs ─Gemm─Relu─ … ─Gemm→ out ─Slice[:, :A]─Tanh─Clip(−1, 1)─Mul(scale)─Add(offset)─Max(low)─Min(high)→ action
//!                          out ─Slice[:, :A] → mean (squashed head) / unit (tanh'd-mean head)
//!                          out ─Slice[:, A:2A]─Tanh─Mul(a)─Add(b) → log_std
//! ```

use std::path::Path;

use aec_core::{PolicyGraph, Result};
use prost::Message;

use crate::{check, Heads};

/// ONNX's `TensorProto.DataType` values used here.
const FLOAT: i32 = 1;
const INT64: i32 = 7;
/// `AttributeProto.AttributeType.INT`.
const ATTRIBUTE_INT: i32 = 2;
/// The IR version of ONNX 1.8 and later (opset 13).
const IR_VERSION: i64 = 7;
/// The operator set the graph uses.
pub const OPSET: i64 = 13;

/// `ModelProto`.
#[derive(Clone, PartialEq, Message)]
pub struct ModelProto {
    /// `ir_version = 1`.
    #[prost(int64, tag = "1")]
    pub ir_version: i64,
    /// `producer_name = 2`.
    #[prost(string, tag = "2")]
    pub producer_name: String,
    /// `producer_version = 3`.
    #[prost(string, tag = "3")]
    pub producer_version: String,
    /// `doc_string = 6`.
    #[prost(string, tag = "6")]
    pub doc_string: String,
    /// `graph = 7`.
    #[prost(message, optional, tag = "7")]
    pub graph: Option<GraphProto>,
    /// `opset_import = 8`.
    #[prost(message, repeated, tag = "8")]
    pub opset_import: Vec<OperatorSetIdProto>,
}

/// `OperatorSetIdProto`.
#[derive(Clone, PartialEq, Message)]
pub struct OperatorSetIdProto {
    /// `domain = 1` ("" is the default domain).
    #[prost(string, tag = "1")]
    pub domain: String,
    /// `version = 2`.
    #[prost(int64, tag = "2")]
    pub version: i64,
}

/// `GraphProto`.
#[derive(Clone, PartialEq, Message)]
pub struct GraphProto {
    /// `node = 1`, in topological order.
    #[prost(message, repeated, tag = "1")]
    pub node: Vec<NodeProto>,
    /// `name = 2`.
    #[prost(string, tag = "2")]
    pub name: String,
    /// `initializer = 5`: the constants.
    #[prost(message, repeated, tag = "5")]
    pub initializer: Vec<TensorProto>,
    /// `input = 11`.
    #[prost(message, repeated, tag = "11")]
    pub input: Vec<ValueInfoProto>,
    /// `output = 12`.
    #[prost(message, repeated, tag = "12")]
    pub output: Vec<ValueInfoProto>,
}

/// `NodeProto`.
#[derive(Clone, PartialEq, Message)]
pub struct NodeProto {
    /// `input = 1`.
    #[prost(string, repeated, tag = "1")]
    pub input: Vec<String>,
    /// `output = 2`.
    #[prost(string, repeated, tag = "2")]
    pub output: Vec<String>,
    /// `name = 3`.
    #[prost(string, tag = "3")]
    pub name: String,
    /// `op_type = 4`.
    #[prost(string, tag = "4")]
    pub op_type: String,
    /// `attribute = 5`.
    #[prost(message, repeated, tag = "5")]
    pub attribute: Vec<AttributeProto>,
}

/// `AttributeProto`, for integer attributes.
#[derive(Clone, PartialEq, Message)]
pub struct AttributeProto {
    /// `name = 1`.
    #[prost(string, tag = "1")]
    pub name: String,
    /// `i = 3`.
    #[prost(int64, tag = "3")]
    pub i: i64,
    /// `type = 20`.
    #[prost(int32, tag = "20")]
    pub r#type: i32,
}

/// `TensorProto`, its numbers little-endian in `raw_data`.
#[derive(Clone, PartialEq, Message)]
pub struct TensorProto {
    /// `dims = 1`.
    #[prost(int64, repeated, tag = "1")]
    pub dims: Vec<i64>,
    /// `data_type = 2`.
    #[prost(int32, tag = "2")]
    pub data_type: i32,
    /// `name = 8`.
    #[prost(string, tag = "8")]
    pub name: String,
    /// `raw_data = 9`.
    #[prost(bytes = "vec", tag = "9")]
    pub raw_data: Vec<u8>,
}

/// `ValueInfoProto`.
#[derive(Clone, PartialEq, Message)]
pub struct ValueInfoProto {
    /// `name = 1`.
    #[prost(string, tag = "1")]
    pub name: String,
    /// `type = 2`.
    #[prost(message, optional, tag = "2")]
    pub r#type: Option<TypeProto>,
}

/// `TypeProto`, whose `value` oneof holds a tensor type.
#[derive(Clone, PartialEq, Message)]
pub struct TypeProto {
    /// `tensor_type = 1`.
    #[prost(message, optional, tag = "1")]
    pub tensor_type: Option<TensorTypeProto>,
}

/// `TypeProto.Tensor`.
#[derive(Clone, PartialEq, Message)]
pub struct TensorTypeProto {
    /// `elem_type = 1`.
    #[prost(int32, tag = "1")]
    pub elem_type: i32,
    /// `shape = 2`.
    #[prost(message, optional, tag = "2")]
    pub shape: Option<TensorShapeProto>,
}

/// `TensorShapeProto`.
#[derive(Clone, PartialEq, Message)]
pub struct TensorShapeProto {
    /// `dim = 1`.
    #[prost(message, repeated, tag = "1")]
    pub dim: Vec<Dimension>,
}

/// `TensorShapeProto.Dimension`: a size, or a named symbolic one.
#[derive(Clone, PartialEq, Message)]
pub struct Dimension {
    /// `dim_value = 1`.
    #[prost(int64, optional, tag = "1")]
    pub dim_value: Option<i64>,
    /// `dim_param = 2`.
    #[prost(string, optional, tag = "2")]
    pub dim_param: Option<String>,
}

/// Builds the graph's nodes and constants, naming intermediate values.
#[derive(Default)]
struct Builder {
    nodes: Vec<NodeProto>,
    constants: Vec<TensorProto>,
}

impl Builder {
    fn floats(&mut self, name: &str, dims: &[i64], values: &[f32]) -> String {
        self.constants.push(TensorProto {
            dims: dims.to_vec(),
            data_type: FLOAT,
            name: name.into(),
            raw_data: values.iter().flat_map(|v| v.to_le_bytes()).collect(),
        });
        name.into()
    }

    fn int64s(&mut self, name: &str, values: &[i64]) -> String {
        self.constants.push(TensorProto {
            dims: vec![values.len() as i64],
            data_type: INT64,
            name: name.into(),
            raw_data: values.iter().flat_map(|v| v.to_le_bytes()).collect(),
        });
        name.into()
    }

    /// Adds `op(inputs) → output` and returns `output`.
    fn node(
        &mut self,
        op: &str,
        inputs: &[&str],
        output: &str,
        attributes: &[(&str, i64)],
    ) -> String {
        self.nodes.push(NodeProto {
            input: inputs.iter().map(|s| s.to_string()).collect(),
            output: vec![output.into()],
            name: output.into(),
            op_type: op.into(),
            attribute: attributes
                .iter()
                .map(|&(name, i)| AttributeProto {
                    name: name.into(),
                    i,
                    r#type: ATTRIBUTE_INT,
                })
                .collect(),
        });
        output.into()
    }

    /// `out[:, from..to]`.
    fn columns(&mut self, out: &str, from: usize, to: usize, name: &str) -> String {
        let starts = self.int64s(&format!("{name}_starts"), &[from as i64]);
        let ends = self.int64s(&format!("{name}_ends"), &[to as i64]);
        let axes = self.int64s(&format!("{name}_axes"), &[1]);
        self.node("Slice", &[out, &starts, &ends, &axes], name, &[])
    }
}

/// `[batch, width]` f32, the batch symbolic.
fn batch_of(name: &str, width: usize) -> ValueInfoProto {
    ValueInfoProto {
        name: name.into(),
        r#type: Some(TypeProto {
            tensor_type: Some(TensorTypeProto {
                elem_type: FLOAT,
                shape: Some(TensorShapeProto {
                    dim: vec![
                        Dimension {
                            dim_value: None,
                            dim_param: Some("batch".into()),
                        },
                        Dimension {
                            dim_value: Some(width as i64),
                            dim_param: None,
                        },
                    ],
                }),
            }),
        }),
    }
}

/// The ONNX model of `graph` with the outputs `heads` asks for.
pub fn model(graph: &PolicyGraph, heads: Heads, doc: &str) -> Result<ModelProto> {
    check(graph, heads)?;
    let a = graph.act_dim;
    let mut b = Builder::default();
    let mut h = "obs".to_string();
    let last = graph.layers.len() - 1;
    for (i, layer) in graph.layers.iter().enumerate() {
        let dims = [layer.outputs as i64, layer.inputs as i64];
        let w = b.floats(&format!("l{i}.weight"), &dims, &layer.weight);
        let bias = b.floats(&format!("l{i}.bias"), &[layer.outputs as i64], &layer.bias);
        let out = if i == last {
            "out".into()
        } else {
            format!("l{i}.linear")
        };
        h = b.node("Gemm", &[&h, &w, &bias], &out, &[("transB", 1)]);
        if i != last {
            h = b.node("Relu", &[&h], &format!("l{i}.relu"), &[]);
        }
    }
    let pre = b.columns(&h, 0, a, "pre_tanh");
    let unit = b.node("Tanh", &[&pre], "unit", &[]);
    let (low, high) = (
        b.floats("clip_low", &[], &[-1.0]),
        b.floats("clip_high", &[], &[1.0]),
    );
    let clipped = b.node("Clip", &[&unit, &low, &high], "unit_clipped", &[]);
    let (half_range, middle) = graph.scale_offset();
    let scale = b.floats("action_scale", &[a as i64], &half_range);
    let offset = b.floats("action_offset", &[a as i64], &middle);
    let scaled = b.node("Mul", &[&clipped, &scale], "action_scaled", &[]);
    let shifted = b.node("Add", &[&scaled, &offset], "action_unbounded", &[]);
    // f32 rounding of offset + scale · u can pass a bound by one ulp.
    let low = b.floats("action_low", &[a as i64], &graph.action_low);
    let high = b.floats("action_high", &[a as i64], &graph.action_high);
    let above = b.node("Max", &[&shifted, &low], "action_above_low", &[]);
    b.node("Min", &[&above, &high], "action", &[]);
    if heads.gaussian {
        let head = graph.gaussian.as_ref().expect("checked above");
        if head.squashed_sample {
            b.node("Identity", &[&pre], "mean", &[]);
        } else {
            b.node("Identity", &[&unit], "mean", &[]);
        }
        let raw = b.columns(&h, a, 2 * a, "log_std_raw");
        let raw = b.node("Tanh", &[&raw], "log_std_tanh", &[]);
        let (slope, intercept) = head.log_std_affine();
        let slope = b.floats("log_std_slope", &[], &[slope as f32]);
        let intercept = b.floats("log_std_intercept", &[], &[intercept as f32]);
        let spread = b.node("Mul", &[&raw, &slope], "log_std_spread", &[]);
        b.node("Add", &[&spread, &intercept], "log_std", &[]);
    }
    let outputs = crate::output_names(heads)
        .into_iter()
        .map(|name| batch_of(name, a))
        .collect();
    Ok(ModelProto {
        ir_version: IR_VERSION,
        producer_name: "aec".into(),
        producer_version: env!("CARGO_PKG_VERSION").into(),
        doc_string: doc.into(),
        graph: Some(GraphProto {
            node: b.nodes,
            name: "policy".into(),
            initializer: b.constants,
            input: vec![batch_of("obs", graph.obs_dim)],
            output: outputs,
        }),
        opset_import: vec![OperatorSetIdProto {
            domain: String::new(),
            version: OPSET,
        }],
    })
}

/// Writes the ONNX model of `graph` to `path`.
pub fn write(graph: &PolicyGraph, heads: Heads, doc: &str, path: &Path) -> Result<()> {
    let bytes = model(graph, heads, doc)?.encode_to_vec();
    std::fs::write(path, bytes).map_err(|cause| aec_core::Error::Io {
        path: path.to_path_buf(),
        cause,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixture;

    #[test]
    fn the_model_decodes_with_the_trunk_head_and_outputs_it_was_given() {
        let graph = fixture::graph();
        let bytes = model(&graph, Heads { gaussian: true }, "test")
            .unwrap()
            .encode_to_vec();
        let decoded = ModelProto::decode(bytes.as_slice()).unwrap();
        let g = decoded.graph.unwrap();
        let ops: Vec<&str> = g.node.iter().map(|n| n.op_type.as_str()).collect();
        assert_eq!(&ops[..3], ["Gemm", "Relu", "Gemm"]);
        assert!(ops.contains(&"Clip") && ops.contains(&"Identity"));
        let outputs: Vec<&str> = g.output.iter().map(|o| o.name.as_str()).collect();
        assert_eq!(outputs, ["action", "mean", "log_std"]);
        // The first layer's weights come back bit for bit, [outputs, inputs].
        let w0 = g
            .initializer
            .iter()
            .find(|t| t.name == "l0.weight")
            .unwrap();
        assert_eq!(w0.dims, [5, 3]);
        let numbers: Vec<f32> = w0
            .raw_data
            .chunks(4)
            .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
            .collect();
        assert_eq!(numbers, graph.layers[0].weight);
        // Every node reads only the input, constants or earlier outputs.
        let mut known: Vec<String> = g.initializer.iter().map(|t| t.name.clone()).collect();
        known.push("obs".into());
        for node in &g.node {
            for input in &node.input {
                assert!(known.contains(input), "{} reads unknown {input}", node.name);
            }
            known.extend(node.output.iter().cloned());
        }
    }

    #[test]
    fn a_gaussian_head_is_refused_for_a_deterministic_policy() {
        let graph = aec_core::PolicyGraph {
            gaussian: None,
            ..fixture::graph()
        };
        let err = model(&graph, Heads { gaussian: true }, "")
            .unwrap_err()
            .to_string();
        assert!(err.contains("no Gaussian head"), "{err}");
        assert!(model(&graph, Heads::default(), "").is_ok());
    }
}
