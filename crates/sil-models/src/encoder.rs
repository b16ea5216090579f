//! The transformer encoder layer shared by MPNet and BERT (MiniLM): self
//! attention with an additive bias, residual + LayerNorm, exact-GELU
//! feed-forward, residual + LayerNorm. Only the weight names and the bias
//! differ between the two models.
//!
//! For speed on short inputs: the Q, K, V projections are one fused matrix
//! product with `1/sqrt(head_dim)` folded into the query weights at load
//! (exact for head sizes that are powers of four), linear layers use the
//! small-input orientation of [`crate::linear`], and GELU uses a vectorisable
//! erf (max abs error 4.2e-7 against `math.erf`, checked over [-6, 6]).

use crate::linear::{linear, Linear, Precision};
use crate::Result;
use candle_core::{Module, Tensor};
use candle_nn::{layer_norm, LayerNorm, VarBuilder};

/// Where a layer's weights live inside `encoder.layer.N`.
#[derive(Debug, Clone, Copy)]
pub struct LayerNames {
    /// Query, key, value and attention-output projections, in that order.
    pub attention: [&'static str; 4],
    /// LayerNorm after attention.
    pub attention_norm: &'static str,
}

/// Hugging Face BERT names.
pub const BERT_NAMES: LayerNames = LayerNames {
    attention: [
        "attention.self.query",
        "attention.self.key",
        "attention.self.value",
        "attention.output.dense",
    ],
    attention_norm: "attention.output.LayerNorm",
};

/// Hugging Face MPNet names.
pub const MPNET_NAMES: LayerNames = LayerNames {
    attention: [
        "attention.attn.q",
        "attention.attn.k",
        "attention.attn.v",
        "attention.attn.o",
    ],
    attention_norm: "attention.LayerNorm",
};

/// Shape of a layer.
#[derive(Debug, Clone, Copy)]
pub struct LayerShape {
    /// Hidden width.
    pub hidden: usize,
    /// Attention heads.
    pub heads: usize,
    /// Feed-forward width.
    pub intermediate: usize,
    /// LayerNorm epsilon.
    pub eps: f64,
}

/// One encoder layer.
pub struct EncoderLayer {
    qkv: Linear,
    attn_out: Linear,
    attn_norm: LayerNorm,
    intermediate: Linear,
    output: Linear,
    output_norm: LayerNorm,
    heads: usize,
    head_dim: usize,
}

impl EncoderLayer {
    /// Loads layer weights from `vb` (= `encoder.layer.N`); the linear
    /// layers compute in `precision`.
    pub fn load(
        vb: VarBuilder,
        shape: LayerShape,
        names: &LayerNames,
        precision: Precision,
    ) -> Result<Self> {
        let h = shape.hidden;
        let head_dim = h / shape.heads;
        let scale = 1.0 / (head_dim as f64).sqrt();
        let get = |name: &str| -> Result<(Tensor, Tensor)> {
            let vb = vb.pp(name);
            Ok((vb.get((h, h), "weight")?, vb.get(h, "bias")?))
        };
        let [q, k, v, o] = names.attention;
        let (wq, bq) = get(q)?;
        let (wk, bk) = get(k)?;
        let (wv, bv) = get(v)?;
        let w = Tensor::cat(&[(wq * scale)?, wk, wv], 0)?;
        let b = Tensor::cat(&[(bq * scale)?, bk, bv], 0)?;
        Ok(Self {
            qkv: Linear::with_precision(w, Some(b), precision)?,
            attn_out: linear(h, h, vb.pp(o), precision)?,
            attn_norm: layer_norm(h, shape.eps, vb.pp(names.attention_norm))?,
            intermediate: linear(
                h,
                shape.intermediate,
                vb.pp("intermediate.dense"),
                precision,
            )?,
            output: linear(shape.intermediate, h, vb.pp("output.dense"), precision)?,
            output_norm: layer_norm(h, shape.eps, vb.pp("output.LayerNorm"))?,
            heads: shape.heads,
            head_dim,
        })
    }

    /// `x`: `(batch * seq, hidden)`; `bias`: broadcastable to
    /// `(batch, heads, seq, seq)` (relative positions and/or padding), or `None`.
    pub fn forward(
        &self,
        x: &Tensor,
        batch: usize,
        seq: usize,
        bias: Option<&Tensor>,
    ) -> Result<Tensor> {
        let qkv = self
            .qkv
            .forward(x)?
            .reshape((batch, seq, 3, self.heads, self.head_dim))?
            .permute((2, 0, 3, 1, 4))?
            .contiguous()?;
        let (q, k, v) = (qkv.get(0)?, qkv.get(1)?, qkv.get(2)?);
        let mut scores = q.matmul(&k.t()?)?;
        if let Some(bias) = bias {
            scores = scores.broadcast_add(bias)?;
        }
        let probs = candle_nn::ops::softmax_last_dim(&scores)?;
        let context = probs
            .matmul(&v)?
            .transpose(1, 2)?
            .contiguous()?
            .reshape((batch * seq, self.heads * self.head_dim))?;
        let a = self
            .attn_norm
            .forward(&(self.attn_out.forward(&context)? + x)?)?;
        let h = gelu_erf(&self.intermediate.forward(&a)?)?;
        Ok(self.output_norm.forward(&(self.output.forward(&h)? + a)?)?)
    }
}

/// The common start of both models' loaders: refuses an activation other
/// than exact GELU, accepts weights under an optional `prefix.` (as the
/// Hugging Face task checkpoints store them), and loads `layers` encoder layers
/// whose linear layers compute in `precision`.
/// Returns the (prefixed) builder for the model's own tensors and the layers.
pub fn load_encoder<'a>(
    vb: VarBuilder<'a>,
    prefix: &str,
    hidden_act: &str,
    layers: usize,
    shape: LayerShape,
    names: &LayerNames,
    precision: Precision,
) -> Result<(VarBuilder<'a>, Vec<EncoderLayer>)> {
    if hidden_act != "gelu" {
        return Err(crate::Error::Invalid(format!(
            "{prefix} activation `{hidden_act}` is not supported (expected gelu)"
        )));
    }
    let vb = if vb.contains_tensor(&format!("{prefix}.embeddings.word_embeddings.weight")) {
        vb.pp(prefix)
    } else {
        vb
    };
    let layers = (0..layers)
        .map(|i| EncoderLayer::load(vb.pp(format!("encoder.layer.{i}")), shape, names, precision))
        .collect::<Result<Vec<_>>>()?;
    Ok((vb, layers))
}

/// Additive attention bias `(batch, 1, 1, seq)`: 0 where `mask` is 1, the most
/// negative float where it is 0 (as Hugging Face does).
pub fn padding_bias(mask: &Tensor) -> Result<Tensor> {
    let (batch, seq) = mask.dims2()?;
    let mask = mask.to_dtype(candle_core::DType::F32)?;
    let blocked = ((mask.ones_like()? - mask)? * f64::from(f32::MIN))?;
    Ok(blocked.reshape((batch, 1, 1, seq))?)
}

/// Exact GELU, `x/2 · (1 + erf(x/√2))`, elementwise.
fn gelu_erf(x: &Tensor) -> Result<Tensor> {
    let values: Vec<f32> = x
        .flatten_all()?
        .to_vec1::<f32>()?
        .into_iter()
        .map(|v| 0.5 * v * (1.0 + erf(v * std::f32::consts::FRAC_1_SQRT_2)))
        .collect();
    Ok(Tensor::from_vec(values, x.shape(), x.device())?)
}

/// erf as a rational function of x² on [-4, 4] (saturating beyond), the
/// form Eigen and XLA use for `float`; written so the compiler vectorises it.
pub fn erf(x: f32) -> f32 {
    const A: [f32; 7] = [
        -2.726_142_3e-10,
        2.770_681_4e-8,
        -2.101_024e-6,
        -5.692_506_4e-5,
        -7.349_906_3e-4,
        -2.9546e-3,
        -1.609_603_3e-2,
    ];
    const B: [f32; 5] = [
        -1.456_607_2e-5,
        -2.133_740_6e-4,
        -1.682_827e-3,
        -7.373_329e-3,
        -1.426_474e-2,
    ];
    let x = x.clamp(-4.0, 4.0);
    let x2 = x * x;
    let p = A[1..].iter().fold(A[0], |acc, &c| acc * x2 + c) * x;
    let q = B[1..].iter().fold(B[0], |acc, &c| acc * x2 + c);
    p / q
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn erf_matches_known_values() {
        // Values of erf from tables (Abramowitz & Stegun 7.1).
        for (x, want) in [
            (0.0f32, 0.0f32),
            (0.5, 0.520_499_9),
            (1.0, 0.842_700_8),
            (2.0, 0.995_322_3),
            (-1.5, -0.966_105_1),
            (10.0, 1.0),
        ] {
            assert!((erf(x) - want).abs() < 1e-6, "erf({x}) = {}", erf(x));
        }
    }
}
