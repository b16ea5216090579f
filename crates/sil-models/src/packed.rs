//! Weights packed once, at load, for the few-rows products of a turn, and
//! the CPU kernels that multiply them: f32 panels with FMA, and int8 codes;
//! each with AVX2, AVX-512 (with VNNI) and plain Rust kernels that give the
//! same bits.
//!
//! A turn's sentences are short (10–20 tokens), so a linear layer is a few
//! rows times a large weight, and its time is streaming the weight (MPNet:
//! 340 MB of f32 per sentence, `bench/results/embed-profile.md`) and feeding
//! the multiply units, not the arithmetic a general matrix product is
//! tuned for. Both layouts here store a weight as it is read: panels of 16
//! output columns, each panel's values for one input (f32) or one pair of
//! inputs (int8) side by side, so a kernel call reads one contiguous run of
//! memory and keeps the sums of 6 rows × 16 columns in 12 AVX2 registers,
//! or of 12 rows × 16 columns in 12 AVX-512 registers (12 independent
//! chains of fused multiply-adds either way, enough to hide their latency).
//!
//! **f32** ([`PanelWeight`]): `vfmadd231ps` of a broadcast input and the
//! panel's 16 weights (two AVX2 vectors or one AVX-512 vector); the inputs
//! are blocked by 256 so a panel's block stays in L1 for every row block,
//! and the panels start on a cache line (an AVX-512 load never splits).
//!
//! **int8** ([`QuantWeight`]): int8 codes, a quarter of the bytes, with one
//! f32 scale per output column and per group of [`GROUP`] inputs. The group
//! is what makes the path accurate: the weights' quantisation error, not the
//! inputs', is what moves the embeddings, and it shrinks with the group
//! (worst cosine to sentence-transformers over the 64 reference sentences,
//! MPNet / MiniLM: 0.99919 / 0.99901 with groups of 128, 0.99935 / 0.99939
//! with 64, 0.99946 / 0.99952 with 32; keeping one kind of layer in f32
//! instead raised the worse model's cosine less and cost 1.2–2× the bytes
//! of groups of 128, and scales chosen for
//! least squared error instead of the group maximum changed nothing:
//! `bench/results/embed-profile.md`). The inputs are quantised per row
//! (token) to int16, so outlier activations — the reason per-tensor int8
//! destroys MPNet's embeddings — keep 15 bits of range: products of int16
//! inputs and int8 weights are summed exactly in i32 over one group (32
//! products of at most 32767 × 127 < 2³¹ / 32) with `vpmaddwd` (16 products
//! per instruction into 8 i32 lanes; with AVX-512 VNNI `vpdpwssd`, 32
//! products and their sum in one instruction), and the group sums are scaled and added
//! in f32. Every group sum is an exact integer and the f32 steps run in the
//! same order, so the portable kernel gives bit-identical results (tested):
//! the outcome does not depend on the CPU.
//!
//! `unsafe` is confined to this module: the intrinsics need
//! `#[target_feature]` functions, called only after the CPU was asked, and
//! the threads of one product write disjoint columns of one output.

#![allow(unsafe_code)]

use std::ops::Range;
use std::sync::OnceLock;

/// Inputs sharing one weight scale (MPNet's and MiniLM's widths are multiples).
pub const GROUP: usize = 32;
/// Output columns of one vector register (eight f32 or i32 lanes).
const PANEL: usize = 8;
/// Output columns of one kernel call (two AVX2 registers, one AVX-512).
const BLOCK: usize = 2 * PANEL;
/// Inputs of one kernel call (a panel's chunk: 16 KB of f32, 4 KB of int8).
const DEPTH: usize = 256;
/// Rows of one pass of a task's blocks: their sums (12 KB) stay in L1, and a
/// batch streams the weight once per 192 rows.
const TILE: usize = 16 * ROWS;
/// Rows of one kernel call: AVX-512 keeps them in 12 accumulators (+ 1
/// weight + 1 input of the 32 registers), AVX2 runs them as two halves.
const ROWS: usize = 12;
/// Rows of one AVX2 pass (12 accumulators + 2 weights + 1 input = 15 of the
/// 16 registers).
#[cfg(target_arch = "x86_64")]
const AVX2_ROWS: usize = 6;
/// Largest int16 input code (−32768 is never used, so `vpmaddwd` cannot wrap).
const INPUT_MAX: f32 = 32767.0;
/// Largest int8 weight code.
const WEIGHT_MAX: f32 = 127.0;

/// A weight `(out, in)` as int8 codes with per-(column, group) scales, laid
/// out for the kernel: for every panel of 8 output columns and every pair of
/// inputs `(2j, 2j+1)`, 16 codes `w[c][2j], w[c][2j+1]` for `c` in the panel.
pub struct QuantWeight {
    out: usize,
    inp: usize,
    codes: Vec<i8>,
    /// `scales[(panel · groups + group) · 8 + c]`.
    scales: Vec<f32>,
}

impl std::fmt::Debug for QuantWeight {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "QuantWeight({} × {}, int8)", self.out, self.inp)
    }
}

impl QuantWeight {
    /// Quantises a row-major weight of `out` rows and `inp` columns; `None`
    /// when `out` is not a multiple of 16, `inp` not a multiple of
    /// [`GROUP`], the lengths disagree or a weight is not finite.
    pub fn quantize(weight: &[f32], out: usize, inp: usize) -> Option<Self> {
        if out == 0 || inp == 0 || !out.is_multiple_of(BLOCK) || !inp.is_multiple_of(GROUP) {
            return None;
        }
        if weight.len() != out.checked_mul(inp)? || weight.iter().any(|w| !w.is_finite()) {
            return None;
        }
        let groups = inp / GROUP;
        let mut codes = vec![0i8; out * inp];
        let mut scales = vec![0f32; out * groups];
        for (n, row) in weight.chunks_exact(inp).enumerate() {
            let (panel, c) = (n / PANEL, n % PANEL);
            for (g, values) in row.chunks_exact(GROUP).enumerate() {
                let amax = values.iter().fold(0f32, |m, v| m.max(v.abs()));
                let scale = amax / WEIGHT_MAX;
                scales[(panel * groups + g) * PANEL + c] = scale;
                let inv = if scale > 0.0 { 1.0 / scale } else { 0.0 };
                for (i, &v) in values.iter().enumerate() {
                    let k = g * GROUP + i;
                    let at = panel * PANEL * inp + (k / 2) * 2 * PANEL + 2 * c + k % 2;
                    codes[at] = (v * inv).round().clamp(-WEIGHT_MAX, WEIGHT_MAX) as i8;
                }
            }
        }
        Some(Self {
            out,
            inp,
            codes,
            scales,
        })
    }

    /// Output columns.
    pub fn out_dim(&self) -> usize {
        self.out
    }

    /// Input columns.
    pub fn in_dim(&self) -> usize {
        self.inp
    }

    /// The weight as the kernel sees it (code × scale), for tests.
    #[cfg(test)]
    fn get(&self, row: usize, col: usize) -> f32 {
        let (panel, c) = (row / PANEL, row % PANEL);
        let at = panel * PANEL * self.inp + (col / 2) * 2 * PANEL + 2 * c + col % 2;
        let groups = self.inp / GROUP;
        f32::from(self.codes[at]) * self.scales[(panel * groups + col / GROUP) * PANEL + c]
    }
}

/// Input rows quantised to int16, one scale per row.
struct QuantRows {
    codes: Vec<i16>,
    scales: Vec<f32>,
}

fn quantize_rows(x: &[f32], inp: usize) -> QuantRows {
    pulp::Arch::new().dispatch(QuantizeRows { x, inp })
}

/// [`quantize_rows`] as a pulp operation, compiled for the widest vectors
/// the CPU has (the rounding is `vroundps` there instead of a libm call;
/// each code is the same on every CPU).
struct QuantizeRows<'a> {
    x: &'a [f32],
    inp: usize,
}

impl pulp::WithSimd for QuantizeRows<'_> {
    type Output = QuantRows;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) -> QuantRows {
        let Self { x, inp } = self;
        let mut codes = vec![0i16; x.len()];
        let mut scales = Vec::with_capacity(x.len() / inp);
        for (row, out) in x.chunks_exact(inp).zip(codes.chunks_exact_mut(inp)) {
            // `f32::max` passes over NaN, so finiteness is asked separately.
            let finite = row.iter().all(|v| v.is_finite());
            let amax = row.iter().fold(0f32, |m, v| m.max(v.abs()));
            if amax > 0.0 && finite {
                let inv = INPUT_MAX / amax;
                for (c, &v) in out.iter_mut().zip(row) {
                    *c = (v * inv).round_ties_even().clamp(-INPUT_MAX, INPUT_MAX) as i16;
                }
                scales.push(amax / INPUT_MAX);
            } else {
                // All zero (scale 0 gives zeros) or not finite (NaN
                // propagates as f32 would); the codes stay 0.
                scales.push(if finite { 0.0 } else { f32::NAN });
            }
        }
        QuantRows { codes, scales }
    }
}

/// Which kernel this CPU runs, slowest first (the order `SIL_KERNEL` caps by).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Kernel {
    /// Plain Rust (same results).
    Portable,
    /// AVX2 + FMA intrinsics.
    Avx2,
    /// AVX2 + FMA with AVX-VNNI's `vpdpwssd` on 256-bit registers for int8
    /// (Intel since Alder Lake, AMD since Zen 5); f32 as [`Kernel::Avx2`].
    Avx2Vnni,
    /// AVX-512 F + BW + VNNI intrinsics (Intel since Cascade Lake, AMD since
    /// Zen 4).
    Avx512,
}

/// Environment variable capping the kernel (`portable`, `avx2`, `avx2vnni`,
/// `avx512`): to measure on one machine what CPUs with fewer features get.
pub const SIL_KERNEL: &str = "SIL_KERNEL";

/// The fastest kernel this CPU offers, at most the one `SIL_KERNEL` names
/// (asked once; an unknown name is reported and ignored).
pub fn kernel() -> Kernel {
    static KERNEL: OnceLock<Kernel> = OnceLock::new();
    *KERNEL.get_or_init(|| {
        let cap = match std::env::var(SIL_KERNEL) {
            Err(_) => Kernel::Avx512,
            Ok(name) => match name.trim().to_ascii_lowercase().as_str() {
                "portable" => Kernel::Portable,
                "avx2" => Kernel::Avx2,
                "avx2vnni" => Kernel::Avx2Vnni,
                "avx512" => Kernel::Avx512,
                other => {
                    tracing::warn!(
                        "{SIL_KERNEL}: unknown kernel `{other}` (expected portable, avx2, \
                         avx2vnni or avx512); using the best this CPU has"
                    );
                    Kernel::Avx512
                }
            },
        };
        [Kernel::Avx512, Kernel::Avx2Vnni, Kernel::Avx2]
            .into_iter()
            .find(|&k| k <= cap && runs(k))
            .unwrap_or(Kernel::Portable)
    })
}

/// Whether this CPU has the features of `kernel` (whatever `SIL_KERNEL`
/// says: tests compare the kernels). A CPU with AVX-512 VNNI need not have
/// AVX-VNNI (Cascade Lake, Ice Lake).
fn runs(kernel: Kernel) -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        let avx2 = is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma");
        match kernel {
            Kernel::Portable => true,
            Kernel::Avx2 => avx2,
            Kernel::Avx2Vnni => avx2 && is_x86_feature_detected!("avxvnni"),
            Kernel::Avx512 => {
                avx2 && is_x86_feature_detected!("avx512f")
                    && is_x86_feature_detected!("avx512bw")
                    && is_x86_feature_detected!("avx512vnni")
            }
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        kernel == Kernel::Portable
    }
}

/// `x · Wᵀ` in int8 for `x` of `rows × w.in_dim()` (row-major), then the
/// epilogue, on the caller's rayon pool (the output columns split between
/// its threads).
///
/// # Panics
/// When `x` or `bias` has the wrong length: callers check the shapes.
pub fn matmul(x: &[f32], rows: usize, w: &QuantWeight, epilogue: Epilogue) -> Vec<f32> {
    matmul_with(kernel(), x, rows, w, epilogue)
}

/// [`matmul`] with a chosen kernel (tests compare them); a kernel the CPU
/// cannot run falls back to the portable one.
pub fn matmul_with(
    kernel: Kernel,
    x: &[f32],
    rows: usize,
    w: &QuantWeight,
    epilogue: Epilogue,
) -> Vec<f32> {
    assert_eq!(x.len(), rows * w.inp, "input length");
    if let Some(b) = epilogue.bias {
        assert_eq!(b.len(), w.out, "bias length");
    }
    let a = quantize_rows(x, w.inp);
    tiled_product(
        rows,
        w.out,
        w.inp,
        1,
        epilogue,
        |r0, take, block, depth, acc| match (kernel, &mut acc[0]) {
            // SAFETY (both): the CPU has the kernel's features (asked in
            // `kernel()`); the kernel reads rows r0..r0+take of `a` (inside
            // it: `take` was cut to the rows left), inputs `depth` (whole
            // groups: DEPTH and `w.inp` are multiples of GROUP) and the two
            // panels of `block` (< out / 16).
            #[cfg(target_arch = "x86_64")]
            (Kernel::Avx512, acc) if runs(Kernel::Avx512) => unsafe {
                avx512::block(&a, r0, take, w, block, depth, acc)
            },
            #[cfg(target_arch = "x86_64")]
            (Kernel::Avx2Vnni, acc) if runs(Kernel::Avx2Vnni) => unsafe {
                avx2::block(&a, r0, take, w, block, depth, acc, true)
            },
            #[cfg(target_arch = "x86_64")]
            (Kernel::Avx2 | Kernel::Avx2Vnni, acc) if runs(Kernel::Avx2) => unsafe {
                avx2::block(&a, r0, take, w, block, depth, acc, false)
            },
            (_, acc) => portable_block(&a, r0, take, w, block, depth, acc),
        },
        |r, values| {
            let s = a.scales[r];
            for v in values {
                *v *= s;
            }
        },
    )
}

/// What is applied to a product's outputs, block by block while they are in
/// cache: the bias, then optionally exact GELU.
#[derive(Debug, Clone, Copy, Default)]
pub struct Epilogue<'a> {
    /// Added to every row.
    pub bias: Option<&'a [f32]>,
    /// `x/2 · (1 + erf(x/√2))` after the bias.
    pub gelu: bool,
}

impl Epilogue<'_> {
    /// Applies to `values`, the output columns `cols` of one row.
    #[inline(always)]
    fn apply(&self, values: &mut [f32], cols: Range<usize>) {
        if let Some(b) = self.bias {
            for (v, &bv) in values.iter_mut().zip(&b[cols]) {
                *v += bv;
            }
        }
        if self.gelu {
            for v in values.iter_mut() {
                *v = gelu(*v);
            }
        }
    }
}

/// The epilogue of one row's columns, a pulp operation: compiled for the
/// widest vectors the CPU has (GELU's erf vectorises; each value's
/// arithmetic is the same on every CPU).
struct EpilogueRow<'a> {
    epilogue: Epilogue<'a>,
    values: &'a mut [f32],
    cols: Range<usize>,
}

impl pulp::WithSimd for EpilogueRow<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) {
        self.epilogue.apply(self.values, self.cols);
    }
}

/// Exact GELU with [`crate::encoder::erf`].
#[inline(always)]
pub fn gelu(v: f32) -> f32 {
    0.5 * v * (1.0 + crate::encoder::erf(v * std::f32::consts::FRAC_1_SQRT_2))
}

/// One kernel call's sums: up to [`ROWS`] rows × one 16-column block.
type Sums = [[f32; BLOCK]; ROWS];

/// The output `rows × out` of a product over `inp` inputs, its 16-column
/// blocks split between the threads of the caller's rayon pool.
///
/// Each task walks tile by tile of [`TILE`] rows, its blocks `group` at a
/// time (neighbours, summed by one kernel call: the inputs it loads serve
/// them all) and each group chunk by chunk of [`DEPTH`] inputs: the panels'
/// chunk stays in L1 while the tile's rows pass over it, the tile's sums
/// stay in L1 until the group is done, and a batch streams the weight once
/// per tile (the tile's inputs come from L2 or L3). `step(r0, take, block,
/// depth, sums)` adds the products of rows `r0 .. r0 + take`, inputs `depth`
/// and blocks `block ..` (one per element of `sums`, at most `group`) to
/// `sums` (chunk after chunk, so the sums run in the same order for every
/// batch size and group); `finish(row, values)` then scales a row's
/// finished columns, and the epilogue follows.
fn tiled_product(
    rows: usize,
    out: usize,
    inp: usize,
    group: usize,
    epilogue: Epilogue,
    step: impl Fn(usize, usize, usize, Range<usize>, &mut [Sums]) + Sync,
    finish: impl Fn(usize, &mut [f32]) + Sync,
) -> Vec<f32> {
    let mut y = vec![0f32; rows * out];
    let blocks = out / BLOCK;
    let groups = blocks.div_ceil(group);
    let tasks = crate::team::width().clamp(1, groups.max(1));
    let out_addr = y.as_mut_ptr() as usize;
    let run = |task: usize| {
        let first = (groups * task / tasks) * group;
        let range = first..((groups * (task + 1) / tasks) * group).min(blocks);
        let cols = range.start * BLOCK..range.end * BLOCK;
        // SAFETY: `y` holds `rows × out` values and outlives the tasks (the
        // scope below ends before it is used again); a task makes slices of
        // its own columns only (`cols` of one row), so no value is reachable
        // from two tasks, and it holds one such slice at a time.
        let row = |r: usize| unsafe {
            std::slice::from_raw_parts_mut(
                (out_addr as *mut f32).add(r * out + cols.start),
                cols.len(),
            )
        };
        let mut sums = vec![[[0f32; BLOCK]; ROWS]; rows.min(TILE).div_ceil(ROWS) * group];
        for t0 in (0..rows).step_by(TILE) {
            let t1 = (t0 + TILE).min(rows);
            for block in range.clone().step_by(group) {
                let width = group.min(range.end - block);
                let tile = &mut sums[..(t1 - t0).div_ceil(ROWS) * width];
                tile.fill([[0f32; BLOCK]; ROWS]);
                for k0 in (0..inp).step_by(DEPTH) {
                    let depth = k0..(k0 + DEPTH).min(inp);
                    for (rb, acc) in tile.chunks_exact_mut(width).enumerate() {
                        let r0 = t0 + rb * ROWS;
                        step(r0, ROWS.min(t1 - r0), block, depth.clone(), acc);
                    }
                }
                let at = block * BLOCK - cols.start;
                for (rb, acc) in tile.chunks_exact(width).enumerate() {
                    let r0 = t0 + rb * ROWS;
                    for (g, acc) in acc.iter().enumerate() {
                        for (r, s) in acc.iter().enumerate().take(ROWS.min(t1 - r0)) {
                            row(r0 + r)[at + g * BLOCK..][..BLOCK].copy_from_slice(s);
                        }
                    }
                }
            }
        }
        let arch = pulp::Arch::new();
        for r in 0..rows {
            let values = row(r);
            finish(r, values);
            arch.dispatch(EpilogueRow {
                epilogue,
                values,
                cols: cols.clone(),
            });
        }
    };
    crate::team::for_each_task(tasks, run);
    y
}

/// The portable kernel: group sums in i32, scaled into f32 with a fused
/// multiply-add in the order the AVX2 kernel uses.
fn portable_block(
    a: &QuantRows,
    r0: usize,
    take: usize,
    w: &QuantWeight,
    block: usize,
    depth: Range<usize>,
    acc: &mut Sums,
) {
    let inp = w.inp;
    let groups = inp / GROUP;
    for (r, out) in acc.iter_mut().enumerate().take(take) {
        let x = &a.codes[(r0 + r) * inp..][..inp];
        for (half, lanes) in out.chunks_exact_mut(PANEL).enumerate() {
            let panel = 2 * block + half;
            let codes = &w.codes[panel * PANEL * inp..][..PANEL * inp];
            for g in depth.start / GROUP..depth.end / GROUP {
                let scales = &w.scales[(panel * groups + g) * PANEL..][..PANEL];
                for (c, lane) in lanes.iter_mut().enumerate() {
                    let mut sum = 0i32;
                    for j in g * GROUP / 2..(g + 1) * GROUP / 2 {
                        let wj = &codes[j * 2 * PANEL + 2 * c..];
                        sum += i32::from(x[2 * j]) * i32::from(wj[0])
                            + i32::from(x[2 * j + 1]) * i32::from(wj[1]);
                    }
                    *lane = (sum as f32).mul_add(scales[c], *lane);
                }
            }
        }
    }
}

/// A weight `(out, in)` in f32, laid out for the kernel: for every panel of
/// 16 output columns and every input `k`, the 16 values `w[c][k]`, from a
/// cache line's start.
pub struct PanelWeight {
    out: usize,
    inp: usize,
    /// The panels from `values[start]` on, the 64-byte aligned place of the
    /// buffer (which is never resized, so it does not move).
    values: Vec<f32>,
    start: usize,
}

impl std::fmt::Debug for PanelWeight {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "PanelWeight({} × {}, f32)", self.out, self.inp)
    }
}

impl PanelWeight {
    /// Packs a row-major weight of `out` rows and `inp` columns; `None` when
    /// `out` is not a multiple of 16 or the lengths disagree.
    pub fn pack(weight: &[f32], out: usize, inp: usize) -> Option<Self> {
        if out == 0
            || inp == 0
            || !out.is_multiple_of(BLOCK)
            || weight.len() != out.checked_mul(inp)?
        {
            return None;
        }
        const LINE: usize = 64 / std::mem::size_of::<f32>();
        let mut values = vec![0f32; out * inp + LINE - 1];
        let start = values.as_ptr().align_offset(64).min(LINE - 1);
        let panels = &mut values[start..][..out * inp];
        for (n, row) in weight.chunks_exact(inp).enumerate() {
            let (block, c) = (n / BLOCK, n % BLOCK);
            for (k, &v) in row.iter().enumerate() {
                panels[(block * inp + k) * BLOCK + c] = v;
            }
        }
        Some(Self {
            out,
            inp,
            values,
            start,
        })
    }

    /// The packed values.
    fn panels(&self) -> &[f32] {
        &self.values[self.start..][..self.out * self.inp]
    }

    /// Output columns.
    pub fn out_dim(&self) -> usize {
        self.out
    }

    /// Input columns.
    pub fn in_dim(&self) -> usize {
        self.inp
    }
}

/// `x · Wᵀ` in f32 for `x` of `rows × w.in_dim()` (row-major), then the
/// epilogue, on the caller's rayon pool (the output columns split between
/// its threads).
///
/// # Panics
/// When `x` or `bias` has the wrong length: callers check the shapes.
pub fn matmul_f32(x: &[f32], rows: usize, w: &PanelWeight, epilogue: Epilogue) -> Vec<f32> {
    matmul_f32_with(kernel(), x, rows, w, epilogue)
}

/// [`matmul_f32`] with a chosen kernel (tests compare them).
pub fn matmul_f32_with(
    kernel: Kernel,
    x: &[f32],
    rows: usize,
    w: &PanelWeight,
    epilogue: Epilogue,
) -> Vec<f32> {
    assert_eq!(x.len(), rows * w.inp, "input length");
    if let Some(b) = epilogue.bias {
        assert_eq!(b.len(), w.out, "bias length");
    }
    // AVX-512 sums two blocks a call (24 of its 32 registers); AVX2 has
    // room for one.
    let wide = kernel == Kernel::Avx512 && runs(Kernel::Avx512);
    tiled_product(
        rows,
        w.out,
        w.inp,
        if wide { 2 } else { 1 },
        epilogue,
        |r0, take, block, depth, acc| match acc {
            // SAFETY (all): the CPU has the kernel's features (asked in
            // `kernel()`); rows r0..r0+take of `x` exist (take was cut to
            // the rows left), depth.end ≤ w.inp and the blocks summed are
            // < w.out / 16.
            #[cfg(target_arch = "x86_64")]
            [first, second] if wide => unsafe {
                avx512::pair_rows(x, r0, take, w, block, depth, first, second)
            },
            acc => {
                for (g, acc) in acc.iter_mut().enumerate() {
                    let (block, depth) = (block + g, depth.clone());
                    match kernel {
                        #[cfg(target_arch = "x86_64")]
                        Kernel::Avx512 if runs(Kernel::Avx512) => unsafe {
                            avx512::panel_rows(x, r0, take, w, block, depth, acc)
                        },
                        #[cfg(target_arch = "x86_64")]
                        Kernel::Avx2 | Kernel::Avx2Vnni if runs(Kernel::Avx2) => unsafe {
                            avx2::panel_rows(x, r0, take, w, block, depth, acc)
                        },
                        _ => portable_panel(x, r0, take, w, block, depth, acc),
                    }
                }
            }
        },
        |_, _| {},
    )
}

/// The portable f32 kernel: the same sums, accumulated in the same order.
fn portable_panel(
    x: &[f32],
    r0: usize,
    take: usize,
    w: &PanelWeight,
    block: usize,
    depth: Range<usize>,
    acc: &mut Sums,
) {
    let panel = &w.panels()[block * w.inp * BLOCK..][..w.inp * BLOCK];
    for (r, sums) in acc.iter_mut().enumerate().take(take) {
        let row = &x[(r0 + r) * w.inp..][..w.inp];
        for k in depth.clone() {
            let values = &panel[k * BLOCK..][..BLOCK];
            for (s, &v) in sums.iter_mut().zip(values) {
                *s = row[k].mul_add(v, *s);
            }
        }
    }
}

/// Steps ahead of the int8 weight a kernel reads whose line it asks for
/// (16 bytes of each panel a step): the first row block of a tile reads the
/// weight from memory, faster when asked for early (MPNet int8, one
/// sentence: 9.0 → 7.5 ms on AMD Zen 5).
#[cfg(target_arch = "x86_64")]
const AHEAD: usize = 64;
/// The same for f32, a whole line a step (MPNet f32: 15.9 → 10.1 ms).
#[cfg(target_arch = "x86_64")]
const F32_AHEAD: usize = 32;

/// Asks for the cache line at `p` (never faults, whatever `p` is).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn prefetch<T>(p: *const T) {
    use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
    // SAFETY: a prefetch is a hint (SSE, on every x86-64): it reads nothing
    // the program sees and does not fault on any address.
    unsafe { _mm_prefetch::<_MM_HINT_T0>(p.cast()) }
}

/// What an int8 kernel call reads: the two panels of a block and the rows'
/// codes from their first.
#[cfg(target_arch = "x86_64")]
struct Operands {
    inp: usize,
    groups: usize,
    p0: usize,
    p1: usize,
    w0: *const i8,
    w1: *const i8,
    x: *const i16,
}

#[cfg(target_arch = "x86_64")]
impl Operands {
    /// Block `block`'s panels and row `r0`'s codes (`block < w.out / 16`,
    /// row `r0` of `a` exists: the kernels' callers check).
    fn of(a: &QuantRows, r0: usize, w: &QuantWeight, block: usize) -> Self {
        let inp = w.inp;
        let (p0, p1) = (2 * block, 2 * block + 1);
        Self {
            inp,
            groups: inp / GROUP,
            p0,
            p1,
            w0: w.codes[p0 * PANEL * inp..].as_ptr(),
            w1: w.codes[p1 * PANEL * inp..].as_ptr(),
            x: a.codes[r0 * inp..].as_ptr(),
        }
    }
}

/// `$f::<R>(args)` with the row count `$take` as the constant `R`, one of
/// `$n …` or else `$last`.
#[cfg(target_arch = "x86_64")]
macro_rules! with_rows {
    ($take:expr, $f:ident $args:tt, [$($n:literal)*], $last:literal) => {
        match $take {
            $($n => $f::<$n> $args,)*
            _ => $f::<$last> $args,
        }
    };
    ($take:expr, $f:ident::<_, $extra:tt> $args:tt, [$($n:literal)*], $last:literal) => {
        match $take {
            $($n => $f::<$n, $extra> $args,)*
            _ => $f::<$last, $extra> $args,
        }
    };
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::{
        prefetch, Operands, PanelWeight, QuantRows, QuantWeight, Range, Sums, AHEAD, AVX2_ROWS,
        BLOCK, F32_AHEAD, GROUP, PANEL,
    };
    use std::arch::x86_64::*;

    /// The AVX2 kernel of [`super::matmul_with`]: adds the group sums of
    /// inputs `depth` of rows `r0 .. r0 + take` times panel `block`, scaled,
    /// to `acc`, six rows at a time; with `vnni`, each pair's products and
    /// their sum in one AVX-VNNI `vpdpwssd`.
    ///
    /// # Safety
    /// The CPU must have AVX2 and FMA, and AVX-VNNI if `vnni`; `take ≤
    /// ROWS`, rows `r0..r0+take` of `a` exist, `depth` is whole groups of
    /// at most `w.inp` inputs and `block < w.out / 16`.
    #[allow(clippy::too_many_arguments)]
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn block(
        a: &QuantRows,
        r0: usize,
        take: usize,
        w: &QuantWeight,
        block: usize,
        depth: Range<usize>,
        acc: &mut Sums,
        vnni: bool,
    ) {
        for (half, acc) in acc[..take].chunks_mut(AVX2_ROWS).enumerate() {
            let r0 = r0 + half * AVX2_ROWS;
            let depth = depth.clone();
            if vnni {
                with_rows!(acc.len(), rows::<_, true>(a, r0, w, block, depth, acc), [1 2 3 4 5], 6)
            } else {
                with_rows!(acc.len(), rows::<_, false>(a, r0, w, block, depth, acc), [1 2 3 4 5], 6)
            }
        }
    }

    /// `acc + Σ a·b` over each 32-bit lane's two int16 pairs, as one
    /// AVX-VNNI `{vex} vpdpwssd` (see [`super::avx512`]'s for why it is
    /// written out).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn dpwssd(acc: __m256i, a: __m256i, b: __m256i) -> __m256i {
        let mut acc = acc;
        // SAFETY: a register-only instruction of AVX-VNNI, which the
        // callers ask for before they choose this kernel.
        std::arch::asm!(
            "{{vex}} vpdpwssd {acc}, {a}, {b}",
            acc = inout(ymm_reg) acc,
            a = in(ymm_reg) a,
            b = in(ymm_reg) b,
            options(pure, nomem, nostack),
        );
        acc
    }

    #[target_feature(enable = "avx2,fma")]
    unsafe fn rows<const R: usize, const VNNI: bool>(
        a: &QuantRows,
        r0: usize,
        w: &QuantWeight,
        block: usize,
        depth: Range<usize>,
        acc: &mut [[f32; BLOCK]],
    ) {
        let Operands {
            inp,
            groups,
            p0,
            p1,
            w0,
            w1,
            x,
        } = Operands::of(a, r0, w, block);
        let mut total = [[_mm256_setzero_ps(); 2]; R];
        for (t, a) in total.iter_mut().zip(acc.iter()) {
            t[0] = _mm256_loadu_ps(a.as_ptr());
            t[1] = _mm256_loadu_ps(a.as_ptr().add(PANEL));
        }
        for g in depth.start / GROUP..depth.end / GROUP {
            let mut sum = [[_mm256_setzero_si256(); 2]; R];
            for j in g * GROUP / 2..(g + 1) * GROUP / 2 {
                prefetch(w0.wrapping_add((j + AHEAD) * 2 * PANEL));
                prefetch(w1.wrapping_add((j + AHEAD) * 2 * PANEL));
                let c0 = _mm256_cvtepi8_epi16(_mm_loadu_si128(w0.add(j * 2 * PANEL).cast()));
                let c1 = _mm256_cvtepi8_epi16(_mm_loadu_si128(w1.add(j * 2 * PANEL).cast()));
                for (r, s) in sum.iter_mut().enumerate() {
                    let pair = x.add(r * inp + 2 * j).cast::<i32>().read_unaligned();
                    let v = _mm256_set1_epi32(pair);
                    if VNNI {
                        s[0] = dpwssd(s[0], v, c0);
                        s[1] = dpwssd(s[1], v, c1);
                    } else {
                        s[0] = _mm256_add_epi32(s[0], _mm256_madd_epi16(v, c0));
                        s[1] = _mm256_add_epi32(s[1], _mm256_madd_epi16(v, c1));
                    }
                }
            }
            let s0 = _mm256_loadu_ps(w.scales.as_ptr().add((p0 * groups + g) * PANEL));
            let s1 = _mm256_loadu_ps(w.scales.as_ptr().add((p1 * groups + g) * PANEL));
            for (t, s) in total.iter_mut().zip(&sum) {
                t[0] = _mm256_fmadd_ps(_mm256_cvtepi32_ps(s[0]), s0, t[0]);
                t[1] = _mm256_fmadd_ps(_mm256_cvtepi32_ps(s[1]), s1, t[1]);
            }
        }
        for (out, t) in acc.iter_mut().zip(&total) {
            _mm256_storeu_ps(out.as_mut_ptr(), t[0]);
            _mm256_storeu_ps(out.as_mut_ptr().add(PANEL), t[1]);
        }
    }

    /// The AVX2 kernel of [`super::matmul_f32_with`]: adds inputs `depth` of
    /// rows `r0 .. r0 + take` times panel `block` to `acc`, six rows at a time.
    ///
    /// # Safety
    /// The CPU must have AVX2 and FMA; `take ≤ ROWS`, rows `r0..r0+take` of
    /// `x` (`w.inp` wide) exist, `depth.end ≤ w.inp` and `block < w.out / 16`.
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn panel_rows(
        x: &[f32],
        r0: usize,
        take: usize,
        w: &PanelWeight,
        block: usize,
        depth: Range<usize>,
        acc: &mut Sums,
    ) {
        for (half, acc) in acc[..take].chunks_mut(AVX2_ROWS).enumerate() {
            let r0 = r0 + half * AVX2_ROWS;
            with_rows!(acc.len(), f32_rows(x, r0, w, block, depth.clone(), acc), [1 2 3 4 5], 6)
        }
    }

    #[target_feature(enable = "avx2,fma")]
    unsafe fn f32_rows<const R: usize>(
        x: &[f32],
        r0: usize,
        w: &PanelWeight,
        block: usize,
        depth: Range<usize>,
        acc: &mut [[f32; BLOCK]],
    ) {
        let inp = w.inp;
        let panel = w.panels().as_ptr().add(block * inp * BLOCK);
        let x = x.as_ptr().add(r0 * inp);
        let mut t = [[_mm256_setzero_ps(); 2]; R];
        for (t, a) in t.iter_mut().zip(acc.iter()) {
            t[0] = _mm256_loadu_ps(a.as_ptr());
            t[1] = _mm256_loadu_ps(a.as_ptr().add(PANEL));
        }
        for k in depth {
            prefetch(panel.wrapping_add((k + F32_AHEAD) * BLOCK));
            let v0 = _mm256_loadu_ps(panel.add(k * BLOCK));
            let v1 = _mm256_loadu_ps(panel.add(k * BLOCK + PANEL));
            for (r, t) in t.iter_mut().enumerate() {
                let a = _mm256_broadcast_ss(&*x.add(r * inp + k));
                t[0] = _mm256_fmadd_ps(a, v0, t[0]);
                t[1] = _mm256_fmadd_ps(a, v1, t[1]);
            }
        }
        for (a, t) in acc.iter_mut().zip(&t) {
            _mm256_storeu_ps(a.as_mut_ptr(), t[0]);
            _mm256_storeu_ps(a.as_mut_ptr().add(PANEL), t[1]);
        }
    }
}

/// The AVX-512 kernels: the AVX2 kernels' arithmetic, in the same order, on
/// registers of 16 lanes (one per column of a block) and twice as many of
/// them, so all 12 rows of a call are summed at once.
#[cfg(target_arch = "x86_64")]
mod avx512 {
    use super::{
        prefetch, Operands, PanelWeight, QuantRows, QuantWeight, Range, Sums, AHEAD, BLOCK,
        F32_AHEAD, GROUP, PANEL,
    };
    use std::arch::x86_64::*;

    /// The AVX-512 kernel of [`super::matmul_with`] (see [`super::avx2::block`]).
    ///
    /// # Safety
    /// The CPU must have AVX-512 F, BW and VNNI; `take ≤ ROWS`, rows
    /// `r0..r0+take` of `a` exist, `depth` is whole groups of at most
    /// `w.inp` inputs and `block < w.out / 16`.
    #[target_feature(enable = "avx512f,avx512bw,avx512vnni")]
    pub unsafe fn block(
        a: &QuantRows,
        r0: usize,
        take: usize,
        w: &QuantWeight,
        block: usize,
        depth: Range<usize>,
        acc: &mut Sums,
    ) {
        let acc = &mut acc[..take];
        with_rows!(take, rows(a, r0, w, block, depth, acc), [1 2 3 4 5 6 7 8 9 10 11], 12)
    }

    #[target_feature(enable = "avx512f,avx512bw,avx512vnni")]
    unsafe fn rows<const R: usize>(
        a: &QuantRows,
        r0: usize,
        w: &QuantWeight,
        block: usize,
        depth: Range<usize>,
        acc: &mut [[f32; BLOCK]],
    ) {
        let Operands {
            inp,
            groups,
            p0,
            p1,
            w0,
            w1,
            x,
        } = Operands::of(a, r0, w, block);
        let mut total = [_mm512_setzero_ps(); R];
        for (t, a) in total.iter_mut().zip(acc.iter()) {
            *t = _mm512_loadu_ps(a.as_ptr());
        }
        for g in depth.start / GROUP..depth.end / GROUP {
            let mut sum = [_mm512_setzero_si512(); R];
            for j in g * GROUP / 2..(g + 1) * GROUP / 2 {
                // Lanes 0–15: the pair's codes of panel p0's 8 columns, 16–31: p1's.
                prefetch(w0.wrapping_add((j + AHEAD) * 2 * PANEL));
                prefetch(w1.wrapping_add((j + AHEAD) * 2 * PANEL));
                let c0 = _mm_loadu_si128(w0.add(j * 2 * PANEL).cast());
                let c1 = _mm_loadu_si128(w1.add(j * 2 * PANEL).cast());
                let c = _mm512_cvtepi8_epi16(_mm256_inserti128_si256::<1>(
                    _mm256_castsi128_si256(c0),
                    c1,
                ));
                for (r, s) in sum.iter_mut().enumerate() {
                    let pair = x.add(r * inp + 2 * j).cast::<i32>().read_unaligned();
                    *s = dpwssd(*s, _mm512_set1_epi32(pair), c);
                }
            }
            let s0 = _mm256_loadu_pd(w.scales.as_ptr().add((p0 * groups + g) * PANEL).cast());
            let s1 = _mm256_loadu_pd(w.scales.as_ptr().add((p1 * groups + g) * PANEL).cast());
            let scale = _mm512_castpd_ps(_mm512_insertf64x4::<1>(_mm512_castpd256_pd512(s0), s1));
            for (t, s) in total.iter_mut().zip(&sum) {
                *t = _mm512_fmadd_ps(_mm512_cvtepi32_ps(*s), scale, *t);
            }
        }
        for (out, t) in acc.iter_mut().zip(&total) {
            _mm512_storeu_ps(out.as_mut_ptr(), *t);
        }
    }

    /// `acc + Σ a·b` over each 32-bit lane's two int16 pairs: one
    /// `vpdpwssd`. Written out because LLVM's generic x86-64 tuning splits
    /// `_mm512_dpwssd_epi32` into `vpmaddwd` + `vpaddd`, which halves the
    /// products a cycle (seen in `perf annotate` on an AMD Zen 5).
    #[inline]
    #[target_feature(enable = "avx512f,avx512bw,avx512vnni")]
    unsafe fn dpwssd(acc: __m512i, a: __m512i, b: __m512i) -> __m512i {
        let mut acc = acc;
        // SAFETY: a register-only instruction of AVX-512 VNNI, which the
        // callers' target features include.
        std::arch::asm!(
            "vpdpwssd {acc}, {a}, {b}",
            acc = inout(zmm_reg) acc,
            a = in(zmm_reg) a,
            b = in(zmm_reg) b,
            options(pure, nomem, nostack),
        );
        acc
    }

    /// The AVX-512 kernel of [`super::matmul_f32_with`] (see
    /// [`super::avx2::panel_rows`]).
    ///
    /// # Safety
    /// The CPU must have AVX-512 F, BW and VNNI (asked together);
    /// `take ≤ ROWS`, rows `r0..r0+take` of `x` (`w.inp` wide) exist, `depth.end ≤ w.inp` and `block < w.out / 16`.
    #[target_feature(enable = "avx512f,avx512bw,avx512vnni")]
    pub unsafe fn panel_rows(
        x: &[f32],
        r0: usize,
        take: usize,
        w: &PanelWeight,
        block: usize,
        depth: Range<usize>,
        acc: &mut Sums,
    ) {
        let acc = &mut acc[..take];
        with_rows!(take, f32_rows(x, r0, w, block, depth, acc), [1 2 3 4 5 6 7 8 9 10 11], 12)
    }

    /// [`panel_rows`] for blocks `block` and `block + 1` at once (12 rows ×
    /// 32 columns in 24 registers: an input loaded once serves two blocks),
    /// each sum in the same order as there.
    ///
    /// # Safety
    /// As [`panel_rows`], and `block + 1 < w.out / 16`.
    #[allow(clippy::too_many_arguments)]
    #[target_feature(enable = "avx512f,avx512bw,avx512vnni")]
    pub unsafe fn pair_rows(
        x: &[f32],
        r0: usize,
        take: usize,
        w: &PanelWeight,
        block: usize,
        depth: Range<usize>,
        first: &mut Sums,
        second: &mut Sums,
    ) {
        let acc = (&mut first[..take], &mut second[..take]);
        with_rows!(take, f32_pair_rows(x, r0, w, block, depth, acc), [1 2 3 4 5 6 7 8 9 10 11], 12)
    }

    #[target_feature(enable = "avx512f,avx512bw,avx512vnni")]
    unsafe fn f32_pair_rows<const R: usize>(
        x: &[f32],
        r0: usize,
        w: &PanelWeight,
        block: usize,
        depth: Range<usize>,
        acc: (&mut [[f32; BLOCK]], &mut [[f32; BLOCK]]),
    ) {
        let inp = w.inp;
        let p0 = w.panels().as_ptr().add(block * inp * BLOCK);
        let p1 = p0.add(inp * BLOCK);
        let x = x.as_ptr().add(r0 * inp);
        let mut t = [[_mm512_setzero_ps(); 2]; R];
        for (t, (a0, a1)) in t.iter_mut().zip(acc.0.iter().zip(acc.1.iter())) {
            t[0] = _mm512_loadu_ps(a0.as_ptr());
            t[1] = _mm512_loadu_ps(a1.as_ptr());
        }
        for k in depth {
            prefetch(p0.wrapping_add((k + F32_AHEAD) * BLOCK));
            prefetch(p1.wrapping_add((k + F32_AHEAD) * BLOCK));
            let v0 = _mm512_loadu_ps(p0.add(k * BLOCK));
            let v1 = _mm512_loadu_ps(p1.add(k * BLOCK));
            for (r, t) in t.iter_mut().enumerate() {
                let a = _mm512_set1_ps(*x.add(r * inp + k));
                t[0] = _mm512_fmadd_ps(a, v0, t[0]);
                t[1] = _mm512_fmadd_ps(a, v1, t[1]);
            }
        }
        for (t, (a0, a1)) in t.iter().zip(acc.0.iter_mut().zip(acc.1.iter_mut())) {
            _mm512_storeu_ps(a0.as_mut_ptr(), t[0]);
            _mm512_storeu_ps(a1.as_mut_ptr(), t[1]);
        }
    }

    #[target_feature(enable = "avx512f,avx512bw,avx512vnni")]
    unsafe fn f32_rows<const R: usize>(
        x: &[f32],
        r0: usize,
        w: &PanelWeight,
        block: usize,
        depth: Range<usize>,
        acc: &mut [[f32; BLOCK]],
    ) {
        let inp = w.inp;
        let panel = w.panels().as_ptr().add(block * inp * BLOCK);
        let x = x.as_ptr().add(r0 * inp);
        let mut t = [_mm512_setzero_ps(); R];
        for (t, a) in t.iter_mut().zip(acc.iter()) {
            *t = _mm512_loadu_ps(a.as_ptr());
        }
        for k in depth {
            prefetch(panel.wrapping_add((k + F32_AHEAD) * BLOCK));
            let v = _mm512_loadu_ps(panel.add(k * BLOCK));
            for (r, t) in t.iter_mut().enumerate() {
                *t = _mm512_fmadd_ps(_mm512_set1_ps(*x.add(r * inp + k)), v, *t);
            }
        }
        for (a, t) in acc.iter_mut().zip(&t) {
            _mm512_storeu_ps(a.as_mut_ptr(), *t);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bias(b: &[f32]) -> Epilogue<'_> {
        Epilogue {
            bias: Some(b),
            gelu: false,
        }
    }

    fn pseudo(n: usize, seed: u32) -> Vec<f32> {
        let mut s = seed;
        (0..n)
            .map(|_| {
                s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                (s >> 8) as f32 / (1 << 24) as f32 * 2.0 - 1.0
            })
            .collect()
    }

    /// The packed codes and scales give back the weight within half a step
    /// of its group's scale.
    #[test]
    fn quantised_weights_are_within_half_a_step() {
        let (out, inp) = (32, 256);
        let mut w = pseudo(out * inp, 7);
        w[5 * inp + 3] = 40.0; // an outlier spoils only its own group
        let q = QuantWeight::quantize(&w, out, inp).unwrap();
        for n in 0..out {
            for k in 0..inp {
                let group = &w[n * inp + k / GROUP * GROUP..][..GROUP];
                let step = group.iter().fold(0f32, |m, v| m.max(v.abs())) / 127.0;
                assert!((q.get(n, k) - w[n * inp + k]).abs() <= step / 2.0 + 1e-6);
            }
        }
        assert!((q.get(5, 200) - w[5 * inp + 200]).abs() < 0.01);
        assert!(QuantWeight::quantize(&w[..out * inp - 1], out, inp - 1).is_none());
        assert!(QuantWeight::quantize(&w[..8 * inp], 8, inp).is_none());
    }

    /// Every kernel gives the same bits, for every row count of the blocking,
    /// and agree with the f32 product within the quantisation error.
    #[test]
    fn kernels_agree_bit_for_bit_and_with_f32() {
        let (out, inp) = (48, 384);
        let w = pseudo(out * inp, 1);
        let b = pseudo(out, 2);
        let q = QuantWeight::quantize(&w, out, inp).unwrap();
        for rows in [1, 5, 6, 7, 11, 12, 13, 25, 200] {
            let mut x = pseudo(rows * inp, 3 + rows as u32);
            x[inp / 2] = 30.0; // an outlier activation in the first row
            let slow = matmul_with(Kernel::Portable, &x, rows, &q, bias(&b));
            let fast = matmul_with(Kernel::Avx2, &x, rows, &q, bias(&b));
            assert_eq!(fast, slow, "{rows} rows, AVX2");
            let fast = matmul_with(Kernel::Avx2Vnni, &x, rows, &q, bias(&b));
            assert_eq!(fast, slow, "{rows} rows, AVX-VNNI");
            let fast = matmul_with(Kernel::Avx512, &x, rows, &q, bias(&b));
            assert_eq!(fast, slow, "{rows} rows, AVX-512");
            for r in 0..rows {
                let xr = &x[r * inp..][..inp];
                // Each input is off by at most half its row's step, each
                // weight by half its group's: the sum is off by at most
                // Σ |x|·δw + |w|·δx + δw·δx (plus f32 rounding).
                let dx = xr.iter().fold(0f32, |m, v| m.max(v.abs())) / 32767.0 / 2.0;
                for n in 0..out {
                    let wn = &w[n * inp..][..inp];
                    let (mut exact, mut bound) = (0f64, 1e-4);
                    for (k, (&xv, &wv)) in xr.iter().zip(wn).enumerate() {
                        let group = &wn[k / GROUP * GROUP..][..GROUP];
                        let dw = group.iter().fold(0f32, |m, v| m.max(v.abs())) / 127.0 / 2.0;
                        exact += f64::from(xv) * f64::from(wv);
                        bound += f64::from(xv.abs() * dw + wv.abs() * dx + dw * dx);
                    }
                    let got = f64::from(fast[r * out + n] - b[n]);
                    assert!(
                        (got - exact).abs() <= bound,
                        "{r},{n}: {got} vs {exact} (bound {bound})"
                    );
                }
            }
        }
    }

    /// The f32 kernels agree with each other and with a plain product, for
    /// every row count of the blocking and depths that are not multiples of 256.
    #[test]
    fn f32_panels_agree_with_the_plain_product() {
        // 64 columns: two pairs of blocks; 48: a pair and a block alone.
        for out in [64, 48] {
            f32_panels_agree_for(out);
        }
    }

    fn f32_panels_agree_for(out: usize) {
        let inp = 600;
        let w = pseudo(out * inp, 4);
        let b = pseudo(out, 5);
        let p = PanelWeight::pack(&w, out, inp).unwrap();
        assert!(PanelWeight::pack(&w[..8 * inp], 8, inp).is_none());
        for rows in [1, 6, 7, 11, 12, 13, 25, 200] {
            let x = pseudo(rows * inp, 6 + rows as u32);
            let slow = matmul_f32_with(Kernel::Portable, &x, rows, &p, bias(&b));
            let fast = matmul_f32_with(Kernel::Avx2, &x, rows, &p, bias(&b));
            assert_eq!(fast, slow, "{rows} rows, AVX2");
            let fast = matmul_f32_with(Kernel::Avx512, &x, rows, &p, bias(&b));
            assert_eq!(fast, slow, "{rows} rows, AVX-512");
            for r in 0..rows {
                for n in 0..out {
                    let exact: f32 = (0..inp).map(|k| x[r * inp + k] * w[n * inp + k]).sum();
                    let got = fast[r * out + n] - b[n];
                    assert!((got - exact).abs() < 1e-4, "{r},{n}: {got} vs {exact}");
                }
            }
        }
    }

    #[test]
    fn zero_and_non_finite_rows() {
        let (out, inp) = (16, 128);
        let q = QuantWeight::quantize(&pseudo(out * inp, 9), out, inp).unwrap();
        let mut x = vec![0f32; 2 * inp];
        x[inp] = f32::NAN;
        let y = matmul(&x, 2, &q, Epilogue::default());
        assert!(y[..out].iter().all(|&v| v == 0.0));
        assert!(y[out..].iter().all(|v| v.is_nan()));
    }
}
