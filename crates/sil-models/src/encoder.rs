//! The transformer encoder layer shared by MPNet and BERT (MiniLM): self
//! attention with an additive bias, residual + LayerNorm, exact-GELU
//! feed-forward, residual + LayerNorm. Only the weight names and the bias
//! differ between the two models.
//!
//! For speed on short inputs a layer runs on plain row-major `f32` values,
//! not candle tensors: between the layers of a sentence there is then no
//! tensor op to dispatch, no strided copy and one buffer per step (the
//! product's output). The Q, K, V projections are one fused matrix product
//! with `1/sqrt(head_dim)` folded into the query weights at load (exact for
//! head sizes that are powers of four); attention is computed per sequence
//! and head in one pass (scores, softmax, weighted values), the residual is
//! added inside LayerNorm's pass, and GELU (a vectorisable erf, max abs
//! error 4.2e-7 against `math.erf` over [-6, 6]) inside the feed-forward
//! product ([`crate::linear`]).

use crate::linear::{linear, Linear, Precision};
use crate::Result;
use candle_core::Tensor;
use candle_nn::VarBuilder;
use pulp::{Simd, WithSimd};
use rayon::prelude::*;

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
    attn_norm: Norm,
    intermediate: Linear,
    output: Linear,
    output_norm: Norm,
    heads: usize,
    head_dim: usize,
}

/// LayerNorm's scale, shift and epsilon.
struct Norm {
    weight: Vec<f32>,
    bias: Vec<f32>,
    eps: f32,
}

impl Norm {
    fn load(vb: VarBuilder, hidden: usize, eps: f64) -> Result<Self> {
        Ok(Self {
            weight: vb.get(hidden, "weight")?.to_vec1()?,
            bias: vb.get(hidden, "bias")?.to_vec1()?,
            eps: eps as f32,
        })
    }

    /// `x ← LayerNorm(x + residual)`, row by row.
    fn add_and_normalise(&self, x: &mut [f32], residual: &[f32]) {
        let h = self.weight.len();
        for (row, res) in x.chunks_exact_mut(h).zip(residual.chunks_exact(h)) {
            for (v, &r) in row.iter_mut().zip(res) {
                *v += r;
            }
            let mean = row.iter().sum::<f32>() / h as f32;
            let var = row.iter().map(|v| (v - mean) * (v - mean)).sum::<f32>() / h as f32;
            let inv = 1.0 / (var + self.eps).sqrt();
            for ((v, &w), &b) in row.iter_mut().zip(&self.weight).zip(&self.bias) {
                *v = (*v - mean) * inv * w + b;
            }
        }
    }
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
            attn_norm: Norm::load(vb.pp(names.attention_norm), h, shape.eps)?,
            intermediate: linear(
                h,
                shape.intermediate,
                vb.pp("intermediate.dense"),
                precision,
            )?,
            output: linear(shape.intermediate, h, vb.pp("output.dense"), precision)?,
            output_norm: Norm::load(vb.pp("output.LayerNorm"), h, shape.eps)?,
            heads: shape.heads,
            head_dim,
        })
    }

    /// `x`: `batch * seq` rows of `hidden` values; `bias`: the attention
    /// bias of every sequence and head, or `None`.
    fn forward(
        &self,
        x: &[f32],
        batch: usize,
        seq: usize,
        bias: Option<&AttentionBias>,
    ) -> Result<Vec<f32>> {
        let rows = batch * seq;
        let qkv = self.qkv.forward_rows(x, rows, false)?;
        let context = self.attention(&qkv, batch, seq, bias);
        let mut a = self.attn_out.forward_rows(&context, rows, false)?;
        self.attn_norm.add_and_normalise(&mut a, x);
        let h = self.intermediate.forward_rows(&a, rows, true)?;
        let mut y = self.output.forward_rows(&h, rows, false)?;
        self.output_norm.add_and_normalise(&mut y, &a);
        Ok(y)
    }

    /// Scaled dot-product attention of every sequence and head: `qkv` holds
    /// each row's queries, keys and values (each `heads × head_dim`); the
    /// context rows come back (`heads × head_dim` each). Sequences run on
    /// the pool's threads.
    fn attention(
        &self,
        qkv: &[f32],
        batch: usize,
        seq: usize,
        bias: Option<&AttentionBias>,
    ) -> Vec<f32> {
        // Blocks of query rows, so that a batch of fewer sequences than
        // threads (one long sentence) still keeps every thread busy; each
        // block transposes its head's keys again (seq · head_dim copies
        // against block · seq · head_dim multiply-adds).
        let rows_per_block = attention_block(seq, batch, rayon::current_num_threads());
        attend(
            qkv,
            batch,
            seq,
            (self.heads, self.head_dim),
            bias,
            rows_per_block,
        )
    }
}

/// Scaled dot-product attention of `batch` sequences of `seq` rows
/// (`(heads, head_dim)` each), in tasks of `rows_per_block` query rows; the
/// result does not depend on the blocks (every sum runs in the same order).
fn attend(
    qkv: &[f32],
    batch: usize,
    seq: usize,
    (heads, d): (usize, usize),
    bias: Option<&AttentionBias>,
    rows_per_block: usize,
) -> Vec<f32> {
    let hidden = heads * d;
    let mut context = vec![0f32; batch * seq * hidden];
    let arch = pulp::Arch::new();
    let blocks: Vec<(usize, usize, &mut [f32])> = context
        .chunks_mut(seq * hidden)
        .enumerate()
        .flat_map(|(b, out)| {
            out.chunks_mut(rows_per_block * hidden)
                .enumerate()
                .map(move |(k, rows)| (b, k * rows_per_block, rows))
        })
        .collect();
    blocks.into_par_iter().for_each(|(b, first, out)| {
        arch.dispatch(SequenceAttention {
            qkv: &qkv[b * seq * 3 * hidden..][..seq * 3 * hidden],
            out,
            first,
            bias: bias.map(|bias| (bias, b)),
            seq,
            heads,
            head_dim: d,
        })
    });
    context
}

/// Query rows per attention task: a whole sequence when the batch has a
/// sequence for every thread, else blocks of at least [`MIN_BLOCK_ROWS`]
/// rows, about two per thread over the batch.
fn attention_block(seq: usize, batch: usize, threads: usize) -> usize {
    if batch >= threads || seq <= MIN_BLOCK_ROWS {
        return seq.max(1);
    }
    let per_sequence = (2 * threads).div_ceil(batch.max(1));
    seq.div_ceil(per_sequence).max(MIN_BLOCK_ROWS)
}

/// Fewest query rows an attention task takes.
const MIN_BLOCK_ROWS: usize = 32;

/// The attention of a block of one sequence's query rows, every head
/// (`first` is the block's first row): a pulp operation, so that it
/// is compiled for the widest vectors the CPU has (chosen at run time; the
/// order of every sum is fixed by the code, so the result is the same on
/// every CPU).
struct SequenceAttention<'a> {
    /// `seq` rows of queries, keys and values.
    qkv: &'a [f32],
    /// The block's context rows, zeroed.
    out: &'a mut [f32],
    /// The sequence's row the block starts at.
    first: usize,
    /// The bias and this sequence's index in it.
    bias: Option<(&'a AttentionBias, usize)>,
    seq: usize,
    heads: usize,
    head_dim: usize,
}

/// Query rows a tile of attention takes at once.
const QUERIES: usize = 4;

/// `S`'s vector of the first lanes of `v` (`v` at least that long).
#[inline(always)]
fn load<S: Simd>(v: &[f32]) -> S::f32s {
    S::as_simd_f32s(v).0[0]
}

/// Stores `x` into the first lanes of `v`.
#[inline(always)]
fn store<S: Simd>(v: &mut [f32], x: S::f32s) {
    S::as_mut_simd_f32s(v).0[0] = x;
}

impl WithSimd for SequenceAttention<'_> {
    type Output = ();

    /// Tiles of [`QUERIES`] query rows: their scores against two vectors
    /// of keys at a time, and their context two vectors of a head's values
    /// at a time, in registers (each input loaded once serves four rows).
    /// Every sum runs in the plain order — a score over the head's values
    /// `c` = 0, 1, …, a context value over the keys `j` = 0, 1, …, each step a
    /// product then a sum (not fused) — so the vector width changes nothing.
    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) {
        let Self {
            qkv: rows,
            out,
            first,
            bias,
            seq,
            heads,
            head_dim: d,
        } = self;
        let lanes = std::mem::size_of::<S::f32s>() / std::mem::size_of::<f32>();
        let hidden = heads * d;
        let block = out.len() / hidden;
        // One head's keys transposed and padded with zeros to whole pairs
        // of vectors, `keys[c · width + j]`; the padding's scores are never
        // read.
        let width = seq.next_multiple_of(2 * lanes);
        let mut keys = vec![0f32; d * width];
        let mut scores = vec![0f32; QUERIES * width];
        // The head's values that whole pairs of vectors cover, then the
        // rest one by one.
        let paired = d - d % (2 * lanes);
        let zero = simd.splat_f32s(0.0);
        let query = |i: usize, head: usize| &rows[i * 3 * hidden + head * d..][..d];
        let value = |j: usize, head: usize| &rows[j * 3 * hidden + 2 * hidden + head * d..][..d];
        for head in 0..heads {
            for j in 0..seq {
                let k = &rows[j * 3 * hidden + hidden + head * d..][..d];
                for (c, &v) in k.iter().enumerate() {
                    keys[c * width + j] = v;
                }
            }
            for r0 in (0..block).step_by(QUERIES) {
                let n = QUERIES.min(block - r0);
                // A tile's missing rows repeat its last; they are not kept.
                let q: [&[f32]; QUERIES] =
                    std::array::from_fn(|t| query(first + r0 + t.min(n - 1), head));
                for j0 in (0..width).step_by(2 * lanes) {
                    let mut acc = [[zero; 2]; QUERIES];
                    for c in 0..d {
                        let kc = &keys[c * width + j0..];
                        let k = [load::<S>(kc), load::<S>(&kc[lanes..])];
                        for (acc, q) in acc.iter_mut().zip(&q) {
                            let qc = simd.splat_f32s(q[c]);
                            acc[0] = simd.add_f32s(acc[0], simd.mul_f32s(qc, k[0]));
                            acc[1] = simd.add_f32s(acc[1], simd.mul_f32s(qc, k[1]));
                        }
                    }
                    for (t, acc) in acc.iter().enumerate() {
                        let s = &mut scores[t * width + j0..];
                        store::<S>(s, acc[0]);
                        store::<S>(&mut s[lanes..], acc[1]);
                    }
                }
                for t in 0..n {
                    let s = &mut scores[t * width..][..seq];
                    if let Some((bias, b)) = bias {
                        for (s, &v) in s.iter_mut().zip(bias.row(b, head, first + r0 + t)) {
                            *s += v;
                        }
                    }
                    softmax(s);
                }
                for c0 in (0..paired).step_by(2 * lanes) {
                    let mut acc = [[zero; 2]; QUERIES];
                    for j in 0..seq {
                        let vj = &value(j, head)[c0..];
                        let v = [load::<S>(vj), load::<S>(&vj[lanes..])];
                        for (t, acc) in acc.iter_mut().enumerate() {
                            let p = simd.splat_f32s(scores[t.min(n - 1) * width + j]);
                            acc[0] = simd.add_f32s(acc[0], simd.mul_f32s(p, v[0]));
                            acc[1] = simd.add_f32s(acc[1], simd.mul_f32s(p, v[1]));
                        }
                    }
                    for (t, acc) in acc.iter().enumerate().take(n) {
                        let ctx = &mut out[(r0 + t) * hidden + head * d + c0..];
                        store::<S>(ctx, acc[0]);
                        store::<S>(&mut ctx[lanes..], acc[1]);
                    }
                }
                for t in 0..n {
                    let ctx = &mut out[(r0 + t) * hidden + head * d..][..d];
                    for (j, &p) in scores[t * width..][..seq].iter().enumerate() {
                        for (c, &vv) in ctx[paired..].iter_mut().zip(&value(j, head)[paired..]) {
                            *c += p * vv;
                        }
                    }
                }
            }
        }
    }
}

/// Softmax in place, shifted by the maximum: the exponentials in one
/// vectorised pass ([`exp_nonpositive`]), then their sum in order.
#[inline(always)]
fn softmax(v: &mut [f32]) {
    let max = v.iter().fold(f32::NEG_INFINITY, |m, &x| m.max(x));
    for x in v.iter_mut() {
        *x = exp_nonpositive(*x - max);
    }
    let sum: f32 = v.iter().sum();
    for x in v.iter_mut() {
        *x /= sum;
    }
}

/// e^x for x ≤ 0 (a softmax's shifted scores), within 2 ulp of `f32::exp`
/// down to e^-87 (≈ 1.6e-38; below, that value): x = n·ln 2 + r with
/// |r| ≤ ln 2 / 2, e^r by Cephes' degree-7 polynomial, 2^n in the exponent
/// bits. Plain arithmetic without branches, so that the compiler
/// vectorises the loop; the same bits on every CPU (no fused operations).
#[inline(always)]
pub(crate) fn exp_nonpositive(x: f32) -> f32 {
    const LN2_HI: f32 = 0.693_359_4;
    const LN2_LO: f32 = -2.121_944_4e-4;
    const P: [f32; 6] = [
        1.987_569_1e-4,
        1.398_2e-3,
        8.333_452e-3,
        4.166_579_6e-2,
        0.166_666_65,
        0.5,
    ];
    // Rounds to the nearest integer (ties to even) for |v| < 2^22.
    const ROUND: f32 = 12_582_912.0;
    let x = x.clamp(-87.0, 0.0);
    let n = (x * std::f32::consts::LOG2_E + ROUND) - ROUND;
    let r = x - n * LN2_HI - n * LN2_LO;
    let p = P[1..].iter().fold(P[0], |acc, &c| acc * r + c);
    let e = 1.0 + r + r * r * p;
    e * f32::from_bits(((n as i32 + 127) << 23) as u32)
}

/// The additive attention bias of every sequence, head, query and key
/// (`(batch, heads, seq, seq)` values), made once per forward pass.
pub struct AttentionBias {
    values: Vec<f32>,
    heads: usize,
    seq: usize,
}

impl AttentionBias {
    /// From a tensor broadcastable to `(batch, heads, seq, seq)`.
    pub fn new(bias: &Tensor, batch: usize, heads: usize, seq: usize) -> Result<Self> {
        let values = bias
            .broadcast_as((batch, heads, seq, seq))?
            .contiguous()?
            .flatten_all()?
            .to_vec1::<f32>()?;
        Ok(Self { values, heads, seq })
    }

    /// The biases of query `i`'s scores in sequence `b`, head `head`.
    fn row(&self, b: usize, head: usize, i: usize) -> &[f32] {
        &self.values[((b * self.heads + head) * self.seq + i) * self.seq..][..self.seq]
    }
}

/// Runs `layers` on `x` `(batch * seq, hidden)` with an attention `bias`
/// broadcastable to `(batch, heads, seq, seq)`; the hidden states `(batch,
/// seq, hidden)` come back.
pub fn run_layers(
    layers: &[EncoderLayer],
    x: &Tensor,
    batch: usize,
    seq: usize,
    bias: Option<&Tensor>,
) -> Result<Tensor> {
    let (rows, hidden) = x.dims2()?;
    let Some(first) = layers.first() else {
        return Ok(x.reshape((batch, seq, hidden))?);
    };
    let bias = bias
        .map(|b| AttentionBias::new(b, batch, first.heads, seq))
        .transpose()?;
    let mut values = x.flatten_all()?.to_vec1::<f32>()?;
    for layer in layers {
        values = layer.forward(&values, batch, seq, bias.as_ref())?;
    }
    debug_assert_eq!(values.len(), rows * hidden);
    Ok(Tensor::from_vec(values, (batch, seq, hidden), x.device())?)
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

/// erf as a rational function of x² on [-4, 4] (saturating beyond), the
/// form Eigen and XLA use for `float`; written so the compiler vectorises it.
#[inline(always)]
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
    fn exp_of_softmax_scores_is_within_two_ulp() {
        let mut x = 0.0f32;
        while x > -87.0 {
            let (got, want) = (exp_nonpositive(x), x.exp());
            let ulp = (want.to_bits() as i64 - got.to_bits() as i64).abs();
            assert!(ulp <= 2, "exp({x}) = {got}, want {want}");
            x -= 0.001_37;
        }
        assert_eq!(exp_nonpositive(0.0), 1.0);
        assert!(exp_nonpositive(-1e30) < 1e-37);
        assert!(exp_nonpositive(f32::NEG_INFINITY) < 1e-37);
    }

    fn pseudo(n: usize, seed: u32) -> Vec<f32> {
        let mut x = seed;
        (0..n)
            .map(|_| {
                x = x.wrapping_mul(1_103_515_245).wrapping_add(12345);
                (x >> 8) as f32 / (1u32 << 23) as f32 - 1.0
            })
            .collect()
    }

    #[test]
    fn attention_does_not_depend_on_its_blocks() {
        for d in [8, 32] {
            blocks_agree(d);
        }
        assert_eq!(attention_block(45, 2, 2), 45);
        assert_eq!(attention_block(384, 1, 2), 96);
        assert_eq!(attention_block(40, 1, 2), 32);
    }

    /// Attention as plainly written: every score and context value summed
    /// in order, a product then a sum.
    fn plain_attention(qkv: &[f32], seq: usize, (heads, d): (usize, usize)) -> Vec<f32> {
        let hidden = heads * d;
        let mut out = vec![0f32; seq * hidden];
        for head in 0..heads {
            for i in 0..seq {
                let q = &qkv[i * 3 * hidden + head * d..][..d];
                let mut scores: Vec<f32> = (0..seq)
                    .map(|j| {
                        let k = &qkv[j * 3 * hidden + hidden + head * d..][..d];
                        q.iter().zip(k).fold(0.0, |s, (&a, &b)| s + a * b)
                    })
                    .collect();
                softmax(&mut scores);
                let ctx = &mut out[i * hidden + head * d..][..d];
                for (j, &p) in scores.iter().enumerate() {
                    let v = &qkv[j * 3 * hidden + 2 * hidden + head * d..][..d];
                    for (c, &vv) in ctx.iter_mut().zip(v) {
                        *c += p * vv;
                    }
                }
            }
        }
        out
    }

    #[test]
    fn attention_is_the_plain_sums_whatever_the_vectors() {
        // Head sizes of whole vector pairs (32, 64), of a pair and a rest
        // (40), and below one vector (8); sequences shorter and longer
        // than a tile of keys, blocks with a partial tile of queries.
        for (d, seq) in [(32, 1), (32, 13), (64, 45), (40, 33), (8, 5)] {
            let heads = 2;
            let qkv = pseudo(seq * 3 * heads * d, 777 + seq as u32);
            let want = plain_attention(&qkv, seq, (heads, d));
            for rows in [seq, 3, 7] {
                assert_eq!(
                    attend(&qkv, 1, seq, (heads, d), None, rows),
                    want,
                    "d {d}, seq {seq}, rows {rows}"
                );
            }
            let mut scalar = vec![0f32; seq * heads * d];
            SequenceAttention {
                qkv: &qkv,
                out: &mut scalar,
                first: 0,
                bias: None,
                seq,
                heads,
                head_dim: d,
            }
            .with_simd(pulp::Scalar::new());
            assert_eq!(scalar, want, "scalar, d {d}, seq {seq}");
        }
    }

    fn blocks_agree(d: usize) {
        let (batch, seq, heads) = (2, 45, 3);
        let hidden = heads * d;
        let qkv = pseudo(batch * seq * 3 * hidden, 12345);
        let whole = attend(&qkv, batch, seq, (heads, d), None, seq);
        for rows in [1, 7, 32, 44] {
            assert_eq!(attend(&qkv, batch, seq, (heads, d), None, rows), whole);
        }
    }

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
