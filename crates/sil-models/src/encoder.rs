//! The transformer encoder shared by MPNet and BERT (MiniLM): token
//! embeddings, then layers of self attention with an additive bias,
//! residual + LayerNorm, exact-GELU feed-forward, residual + LayerNorm.
//! Only the weight names, the positions and the bias differ between the
//! two models.
//!
//! For speed on short inputs [`encode`] runs on plain row-major `f32`
//! values from the token ids to the hidden states, no candle op on the way:
//! there is no tensor op to dispatch, no strided copy, one buffer per step
//! (the product's output), and nothing that wakes the rayon pool while the
//! team ([`crate::team`]) runs the products and attention. The Q, K, V projections are one fused matrix product
//! with `1/sqrt(head_dim)` folded into the query weights at load (exact for
//! head sizes that are powers of four); attention is computed per sequence
//! and head in one pass (scores, softmax, weighted values), the residual is
//! added inside LayerNorm's pass, and GELU (a vectorisable erf, max abs
//! error 4.2e-7 against `math.erf` over [-6, 6]) inside the feed-forward
//! product ([`crate::linear`]). A batch is its sequences' real tokens one
//! after the other (each sequence's attention over its own rows): padding
//! costs nothing, and a sentence batched is the sentence alone, to the bit.

use crate::linear::{linear, Linear, Precision};
use crate::Result;
use candle_core::Tensor;
use candle_nn::VarBuilder;
use pulp::{Simd, WithSimd};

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

/// The fields of a transformer encoder's `config.json` that BERT and
/// MPNet share (each model's `Config` holds them flattened, beside its own).
#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
pub struct TransformerConfig {
    /// Vocabulary size.
    pub vocab_size: usize,
    /// Width of the hidden states.
    pub hidden_size: usize,
    /// Number of transformer layers.
    pub num_hidden_layers: usize,
    /// Attention heads per layer.
    pub num_attention_heads: usize,
    /// Width of the feed-forward layer.
    pub intermediate_size: usize,
    /// Rows of the position-embedding table.
    pub max_position_embeddings: usize,
    /// LayerNorm epsilon (1e-12 for MiniLM, 1e-5 for MPNet).
    pub layer_norm_eps: f64,
    /// Activation; only the exact erf GELU (`"gelu"`) is supported.
    pub hidden_act: String,
}

impl TransformerConfig {
    /// The shape of each layer.
    pub fn layer_shape(&self) -> LayerShape {
        LayerShape {
            hidden: self.hidden_size,
            heads: self.num_attention_heads,
            intermediate: self.intermediate_size,
            eps: self.layer_norm_eps,
        }
    }

    /// The shape of the token embeddings, positions counted from
    /// `first_position`, with `token_types` rows of token-type embeddings.
    pub fn embedding_shape(
        &self,
        first_position: usize,
        token_types: Option<usize>,
    ) -> EmbeddingShape {
        EmbeddingShape {
            vocab: self.vocab_size,
            positions: self.max_position_embeddings,
            hidden: self.hidden_size,
            eps: self.layer_norm_eps,
            first_position,
            token_types,
        }
    }
}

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
        pulp::Arch::new().dispatch(NormRows {
            norm: self,
            rows: x,
            residual: Some(residual),
        });
    }

    /// `row ← LayerNorm(row)`.
    fn normalise(&self, row: &mut [f32]) {
        pulp::Arch::new().dispatch(NormRows {
            norm: self,
            rows: row,
            residual: None,
        });
    }
}

/// LayerNorm of rows, with a residual added first: a pulp operation, so
/// that it is compiled for the widest vectors the CPU has; the sums run in
/// [`sum16`]'s fixed order, so the result is the same on every CPU.
struct NormRows<'a> {
    norm: &'a Norm,
    rows: &'a mut [f32],
    residual: Option<&'a [f32]>,
}

impl WithSimd for NormRows<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(self, _: S) {
        let Norm { weight, bias, eps } = self.norm;
        let h = weight.len();
        for (r, row) in self.rows.chunks_exact_mut(h).enumerate() {
            if let Some(residual) = self.residual {
                for (v, &x) in row.iter_mut().zip(&residual[r * h..][..h]) {
                    *v += x;
                }
            }
            let mean = sum16(row, |v| v) / h as f32;
            let var = sum16(row, |v| (v - mean) * (v - mean)) / h as f32;
            let inv = 1.0 / (var + eps).sqrt();
            for ((v, &w), &b) in row.iter_mut().zip(weight).zip(bias) {
                *v = (*v - mean) * inv * w + b;
            }
        }
    }
}

/// The sum of `f(v)` over `values` in 16 interleaved partial sums (one
/// vector of AVX-512, two of AVX2), which are then added in order, and the
/// last values one by one: the same bits whatever the vector width.
#[inline(always)]
fn sum16(values: &[f32], f: impl Fn(f32) -> f32) -> f32 {
    let mut partial = [0f32; 16];
    let chunks = values.chunks_exact(16);
    let rest = chunks.remainder();
    for chunk in chunks {
        for (p, &v) in partial.iter_mut().zip(chunk) {
            *p += f(v);
        }
    }
    let sum = partial.iter().fold(0.0, |s, &p| s + p);
    rest.iter().fold(sum, |s, &v| s + f(v))
}

/// A model's token embeddings: each token's word row plus its position's
/// row (plus, for BERT, token type 0's row), then LayerNorm.
pub struct TokenEmbeddings {
    /// `vocab × hidden` word rows.
    words: Vec<f32>,
    /// `positions × hidden` position rows.
    positions: Vec<f32>,
    /// Added to every token after its position (BERT's token type 0).
    constant: Option<Vec<f32>>,
    /// The position row of a sequence's first token (2 for MPNet).
    first_position: usize,
    norm: Norm,
    hidden: usize,
}

/// Where a model's embedding tables are and how they are read.
#[derive(Debug, Clone, Copy)]
pub struct EmbeddingShape {
    /// Word rows.
    pub vocab: usize,
    /// Position rows.
    pub positions: usize,
    /// Hidden width.
    pub hidden: usize,
    /// LayerNorm epsilon.
    pub eps: f64,
    /// The position row of a sequence's first token.
    pub first_position: usize,
    /// Token-type rows (BERT), of which row 0 is added to every token.
    pub token_types: Option<usize>,
}

impl TokenEmbeddings {
    /// Loads `word_embeddings`, `position_embeddings`, optionally
    /// `token_type_embeddings` and `LayerNorm` from `vb` (= `embeddings`).
    pub fn load(vb: VarBuilder, shape: EmbeddingShape) -> Result<Self> {
        let h = shape.hidden;
        let table = |name: &str, rows: usize| -> Result<Vec<f32>> {
            Ok(vb
                .pp(name)
                .get((rows, h), "weight")?
                .flatten_all()?
                .to_vec1()?)
        };
        let constant = match shape.token_types {
            Some(types) => Some(table("token_type_embeddings", types)?[..h].to_vec()),
            None => None,
        };
        Ok(Self {
            words: table("word_embeddings", shape.vocab)?,
            positions: table("position_embeddings", shape.positions)?,
            constant,
            first_position: shape.first_position,
            norm: Norm::load(vb.pp("LayerNorm"), h, shape.eps)?,
            hidden: h,
        })
    }

    /// The embedded rows of every sequence's tokens, one sequence after
    /// the other; an id outside the vocabulary or a sequence longer than
    /// the position table is an error.
    fn rows(&self, sequences: &[&[u32]]) -> Result<Vec<f32>> {
        let h = self.hidden;
        let vocab = self.words.len() / h;
        let longest = self.positions.len() / h - self.first_position.min(self.positions.len() / h);
        let tokens = sequences.iter().map(|s| s.len()).sum::<usize>();
        let mut rows = Vec::with_capacity(tokens * h);
        for sequence in sequences {
            if sequence.len() > longest {
                return Err(crate::Error::Invalid(format!(
                    "a sequence of {} tokens is longer than the model's {longest} positions",
                    sequence.len()
                )));
            }
            for (j, &id) in sequence.iter().enumerate() {
                let id = id as usize;
                if id >= vocab {
                    return Err(crate::Error::Invalid(format!(
                        "token id {id} is outside the vocabulary of {vocab}"
                    )));
                }
                let start = rows.len();
                let word = &self.words[id * h..][..h];
                let position = &self.positions[(self.first_position + j) * h..][..h];
                rows.extend(word.iter().zip(position).map(|(w, p)| w + p));
                let row = &mut rows[start..];
                if let Some(c) = &self.constant {
                    for (v, c) in row.iter_mut().zip(c) {
                        *v += c;
                    }
                }
                self.norm.normalise(row);
            }
        }
        Ok(rows)
    }
}

/// The hidden states of every sequence's tokens, one sequence after the
/// other (`hidden` values a row): the embeddings, then `layers`, with an
/// attention `bias` shared by every sequence (at least as long as the
/// longest), computed on plain rows (no tensors) and only for real tokens.
pub fn encode(
    embeddings: &TokenEmbeddings,
    layers: &[EncoderLayer],
    sequences: &[&[u32]],
    bias: Option<&AttentionBias>,
) -> Result<Vec<f32>> {
    let spans: Vec<Span> = sequences
        .iter()
        .scan(0, |start, s| {
            let span = Span {
                start: *start,
                len: s.len(),
            };
            *start += s.len();
            Some(span)
        })
        .collect();
    let longest = spans.iter().map(|s| s.len).max().unwrap_or(0);
    if let (Some(bias), Some(layer)) = (bias, layers.first()) {
        if bias.seq() < longest || bias.heads() != layer.heads {
            return Err(crate::Error::Invalid(format!(
                "an attention bias of {} heads and {} tokens for {} heads and {longest} tokens",
                bias.heads(),
                bias.seq(),
                layer.heads
            )));
        }
    }
    let mut rows = embeddings.rows(sequences)?;
    for layer in layers {
        rows = layer.forward(&rows, &spans, bias)?;
    }
    Ok(rows)
}

/// The hidden states `(batch, seq, hidden)` of the padded batch
/// `input_ids` `(batch, seq)` whose real tokens `mask` marks (see
/// [`real_tokens`]): `states` of the real tokens (the rows of [`encode`]),
/// padded with zero rows.
pub fn forward_padded(
    input_ids: &Tensor,
    mask: Option<&Tensor>,
    hidden: usize,
    states: impl FnOnce(&[&[u32]]) -> Result<Vec<f32>>,
) -> Result<Tensor> {
    let (batch, seq) = input_ids.dims2()?;
    let ids = real_tokens(input_ids, mask)?;
    let sequences: Vec<&[u32]> = ids.iter().map(Vec::as_slice).collect();
    let rows = states(&sequences)?;
    let mut out = vec![0f32; batch * seq * hidden];
    let mut start = 0;
    for (b, ids) in ids.iter().enumerate() {
        let n = ids.len() * hidden;
        out[b * seq * hidden..][..n].copy_from_slice(&rows[start..][..n]);
        start += n;
    }
    Ok(Tensor::from_vec(
        out,
        (batch, seq, hidden),
        input_ids.device(),
    )?)
}

/// The token ids of each row of `input_ids` `(batch, seq)` that `mask`
/// marks real (all without a mask); a mask that is not, row by row, ones
/// and then zeros (a right-padded batch) is an error.
fn real_tokens(input_ids: &Tensor, mask: Option<&Tensor>) -> Result<Vec<Vec<u32>>> {
    let mut ids = input_ids.to_vec2::<u32>()?;
    if let Some(mask) = mask {
        let rows = mask.to_dtype(candle_core::DType::F32)?.to_vec2::<f32>()?;
        if rows.len() != ids.len() {
            return Err(crate::Error::Invalid(format!(
                "an attention mask of {} rows for {} sequences",
                rows.len(),
                ids.len()
            )));
        }
        for (row, ids) in rows.iter().zip(&mut ids) {
            let len = row.iter().take_while(|&&m| m != 0.0).count();
            if row.len() != ids.len() || row[len..].iter().any(|&m| m != 0.0) {
                return Err(crate::Error::Invalid(
                    "the attention mask must be ones then zeros in every row (right padding)"
                        .into(),
                ));
            }
            ids.truncate(len);
        }
    }
    Ok(ids)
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

    /// `x`: the rows of every sequence, one after the other (`hidden`
    /// values each; `spans` says where each sequence's rows lie); `bias`:
    /// the attention bias shared by every sequence, or `None`.
    fn forward(&self, x: &[f32], spans: &[Span], bias: Option<&AttentionBias>) -> Result<Vec<f32>> {
        let rows = spans.iter().map(|s| s.len).sum();
        let qkv = self.qkv.forward_rows(x, rows, false)?;
        let threads = crate::team::width();
        let context = attend(&qkv, spans, (self.heads, self.head_dim), bias, |len| {
            attention_block(len, spans.len(), threads)
        });
        let mut a = self.attn_out.forward_rows(&context, rows, false)?;
        self.attn_norm.add_and_normalise(&mut a, x);
        let h = self.intermediate.forward_rows(&a, rows, true)?;
        let mut y = self.output.forward_rows(&h, rows, false)?;
        self.output_norm.add_and_normalise(&mut y, &a);
        Ok(y)
    }
}

/// Where one sequence's rows lie among a layer's rows: `len` rows from
/// `start` (a batch's padding is not among them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Span {
    /// The sequence's first row.
    pub start: usize,
    /// Its rows (real tokens).
    pub len: usize,
}

/// Scaled dot-product attention of every sequence of `spans` (rows of
/// `(heads, head_dim)` queries, keys and values in `qkv`), each over its
/// own rows, on the pool's threads in tasks of `block_rows(len)` query
/// rows of a sequence of `len` (blocks, so that a batch of fewer sequences
/// than threads — one long sentence — still keeps every thread busy; each
/// block transposes its head's keys again: seq · head_dim copies against
/// block · seq · head_dim multiply-adds). The result does not depend on
/// the blocks (every sum runs in the same order).
fn attend(
    qkv: &[f32],
    spans: &[Span],
    (heads, d): (usize, usize),
    bias: Option<&AttentionBias>,
    block_rows: impl Fn(usize) -> usize,
) -> Vec<f32> {
    let hidden = heads * d;
    let rows = spans.iter().map(|s| s.len).sum::<usize>();
    let mut context = vec![0f32; rows * hidden];
    let arch = pulp::Arch::new();
    // Each task takes its own block's output (the locks are never contended).
    let mut blocks: Vec<std::sync::Mutex<(usize, usize, &mut [f32])>> = Vec::new();
    let mut rest = context.as_mut_slice();
    for (b, span) in spans.iter().enumerate() {
        let (out, tail) = rest.split_at_mut(span.len * hidden);
        rest = tail;
        let per_block = block_rows(span.len).max(1);
        for (k, rows) in out.chunks_mut(per_block * hidden).enumerate() {
            blocks.push(std::sync::Mutex::new((b, k * per_block, rows)));
        }
    }
    crate::team::for_each_task(blocks.len(), |task| {
        let mut block = blocks[task].lock().unwrap_or_else(|e| e.into_inner());
        let (b, first, ref mut out) = *block;
        let span = spans[b];
        arch.dispatch(SequenceAttention {
            qkv: &qkv[span.start * 3 * hidden..][..span.len * 3 * hidden],
            out,
            first,
            bias,
            seq: span.len,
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
    /// The bias shared by every sequence.
    bias: Option<&'a AttentionBias>,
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
                    if let Some(bias) = bias {
                        for (s, &v) in s.iter_mut().zip(bias.row(head, first + r0 + t)) {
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

/// The additive attention bias of every head, query and key
/// (`(heads, seq, seq)` values), shared by every sequence of a pass (a
/// shorter sequence reads its top-left corner).
pub struct AttentionBias {
    values: Vec<f32>,
    heads: usize,
    seq: usize,
}

impl AttentionBias {
    /// `bias(head, i, j)` for every head and query `i`, key `j` < `seq`.
    pub fn new(heads: usize, seq: usize, bias: impl Fn(usize, usize, usize) -> f32) -> Self {
        let mut values = Vec::with_capacity(heads * seq * seq);
        for head in 0..heads {
            for i in 0..seq {
                values.extend((0..seq).map(|j| bias(head, i, j)));
            }
        }
        Self { values, heads, seq }
    }

    /// The biases of query `i`'s scores in head `head` (one for each of
    /// the bias's `seq` keys).
    fn row(&self, head: usize, i: usize) -> &[f32] {
        &self.values[(head * self.seq + i) * self.seq..][..self.seq]
    }

    /// Sequences it covers.
    fn seq(&self) -> usize {
        self.seq
    }

    /// Heads it covers.
    fn heads(&self) -> usize {
        self.heads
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
    config: &TransformerConfig,
    names: &LayerNames,
    precision: Precision,
) -> Result<(VarBuilder<'a>, Vec<EncoderLayer>)> {
    let hidden_act = &config.hidden_act;
    let layers = config.num_hidden_layers;
    let shape = config.layer_shape();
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

    /// `batch` sequences of `seq` rows, one after the other.
    fn whole(batch: usize, seq: usize) -> Vec<Span> {
        (0..batch)
            .map(|b| Span {
                start: b * seq,
                len: seq,
            })
            .collect()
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
                    attend(&qkv, &whole(1, seq), (heads, d), None, |_| rows),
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
        let spans = whole(batch, seq);
        let once = attend(&qkv, &spans, (heads, d), None, |len| len);
        for rows in [1, 7, 32, 44] {
            assert_eq!(attend(&qkv, &spans, (heads, d), None, |_| rows), once);
        }
    }

    /// `n` layers of pseudo-random weights, BERT names, f32.
    fn layers(n: usize, shape: LayerShape) -> Vec<EncoderLayer> {
        let dev = candle_core::Device::Cpu;
        let (h, i) = (shape.hidden, shape.intermediate);
        let mut tensors = std::collections::HashMap::new();
        let mut seed = 1;
        let mut put = |name: String, dims: &[usize]| {
            let n = dims.iter().product();
            seed += 1;
            let values: Vec<f32> = pseudo(n, seed).iter().map(|v| v * 0.3).collect();
            tensors.insert(name, Tensor::from_vec(values, dims, &dev).unwrap());
        };
        for layer in 0..n {
            let p = format!("encoder.layer.{layer}");
            for name in BERT_NAMES.attention {
                put(format!("{p}.{name}.weight"), &[h, h]);
                put(format!("{p}.{name}.bias"), &[h]);
            }
            for (name, rows, cols) in [("intermediate.dense", i, h), ("output.dense", h, i)] {
                put(format!("{p}.{name}.weight"), &[rows, cols]);
                put(format!("{p}.{name}.bias"), &[rows]);
            }
            for name in [BERT_NAMES.attention_norm, "output.LayerNorm"] {
                put(format!("{p}.{name}.weight"), &[h]);
                put(format!("{p}.{name}.bias"), &[h]);
            }
        }
        let vb = VarBuilder::from_tensors(tensors, candle_core::DType::F32, &dev);
        (0..n)
            .map(|layer| {
                let vb = vb.pp(format!("encoder.layer.{layer}"));
                EncoderLayer::load(vb, shape, &BERT_NAMES, Precision::F32).unwrap()
            })
            .collect()
    }

    /// Embeddings of a 40-word vocabulary and 16 positions, BERT style.
    fn embeddings(hidden: usize) -> TokenEmbeddings {
        let dev = candle_core::Device::Cpu;
        let mut tensors = std::collections::HashMap::new();
        for (name, rows, seed) in [
            ("word_embeddings", 40, 3),
            ("position_embeddings", 16, 4),
            ("token_type_embeddings", 2, 5),
        ] {
            let t = Tensor::from_vec(pseudo(rows * hidden, seed), (rows, hidden), &dev).unwrap();
            tensors.insert(format!("{name}.weight"), t);
        }
        for (name, seed) in [("weight", 6), ("bias", 7)] {
            let t = Tensor::from_vec(pseudo(hidden, seed), hidden, &dev).unwrap();
            tensors.insert(format!("LayerNorm.{name}"), t);
        }
        let vb = VarBuilder::from_tensors(tensors, candle_core::DType::F32, &dev);
        let shape = EmbeddingShape {
            vocab: 40,
            positions: 16,
            hidden,
            eps: 1e-12,
            first_position: 0,
            token_types: Some(2),
        };
        TokenEmbeddings::load(vb, shape).unwrap()
    }

    /// Sequences of different lengths encoded together give each the
    /// states it has alone (its own tokens only, no padding), with and
    /// without a bias shared by every sequence; bad input is an error.
    #[test]
    fn a_sequence_in_a_batch_is_the_sequence_alone() {
        let shape = LayerShape {
            hidden: 32,
            heads: 2,
            intermediate: 64,
            eps: 1e-12,
        };
        let (stack, table) = (layers(2, shape), embeddings(32));
        let sequences: [&[u32]; 3] = [&[1, 7, 9, 30, 2], &[1, 2], &[1, 5, 5, 8, 13, 21, 2]];
        let shared = AttentionBias::new(2, 7, |h, i, j| {
            (h as f32 - 0.5) * (j as f32 - i as f32) / 4.0
        });
        for bias in [None, Some(&shared)] {
            let batch = encode(&table, &stack, &sequences, bias).unwrap();
            let mut start = 0;
            for s in sequences {
                let alone = encode(&table, &stack, &[s], bias).unwrap();
                assert_eq!(batch[start..][..alone.len()], alone[..]);
                start += alone.len();
            }
            assert_eq!(start, batch.len());
        }
        // The shared bias changes the states, so it is read.
        assert_ne!(
            encode(&table, &stack, &sequences, None).unwrap(),
            encode(&table, &stack, &sequences, Some(&shared)).unwrap()
        );
        let short = AttentionBias::new(2, 3, |_, _, _| 0.0);
        assert!(encode(&table, &stack, &sequences, Some(&short)).is_err());
        assert!(encode(&table, &stack, &[&[1, 40]], None).is_err());
        assert!(encode(&table, &stack, &[&[1; 17]], None).is_err());
        let ids = Tensor::new(&[[1u32, 2, 0], [3, 4, 5]], &candle_core::Device::Cpu).unwrap();
        let right = Tensor::new(
            &[[1f32, 1.0, 0.0], [1.0, 1.0, 1.0]],
            &candle_core::Device::Cpu,
        );
        assert_eq!(
            real_tokens(&ids, Some(&right.unwrap())).unwrap(),
            vec![vec![1, 2], vec![3, 4, 5]]
        );
        let left = Tensor::new(
            &[[0f32, 1.0, 1.0], [1.0, 1.0, 1.0]],
            &candle_core::Device::Cpu,
        );
        assert!(real_tokens(&ids, Some(&left.unwrap())).is_err());
    }

    /// LayerNorm gives the same bits with the CPU's vectors and without,
    /// for rows of whole and partial vectors, and normalises.
    #[test]
    fn layer_norm_is_the_same_whatever_the_vectors() {
        for h in [384, 40, 7] {
            let norm = Norm {
                weight: pseudo(h, 11),
                bias: pseudo(h, 12),
                eps: 1e-12,
            };
            let (x, residual) = (pseudo(3 * h, 13), pseudo(3 * h, 14));
            let mut vector = x.clone();
            norm.add_and_normalise(&mut vector, &residual);
            let mut scalar = x.clone();
            NormRows {
                norm: &norm,
                rows: &mut scalar,
                residual: Some(&residual),
            }
            .with_simd(pulp::Scalar::new());
            assert_eq!(vector, scalar, "h {h}");
            let plain = Norm {
                weight: vec![1.0; h],
                bias: vec![0.0; h],
                eps: 1e-12,
            };
            let mut row = x[..h].to_vec();
            plain.normalise(&mut row);
            let mean = row.iter().sum::<f32>() / h as f32;
            let var = row.iter().map(|v| v * v).sum::<f32>() / h as f32;
            assert!(
                mean.abs() < 1e-5 && (var - 1.0).abs() < 1e-4,
                "{mean} {var}"
            );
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
