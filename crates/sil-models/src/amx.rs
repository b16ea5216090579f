//! bf16 matrix products on Intel AMX tiles, for the encoders' linear layers.
//!
//! MPNet's turn latency is bound by its 72 linear layers: f32 weights
//! streamed from memory for short inputs, the AVX-512 FMA rate for long ones
//! (`bench/results/embed-profile.md`). CPUs with AMX (Xeon 4th generation and
//! later) multiply bf16 tiles at roughly 16× that rate, and bf16 weights are
//! half the bytes. This module packs a weight once, at load, into the tile
//! layout and computes `x · Wᵀ + b` with f32 accumulation; the inputs are
//! rounded to bf16 (8 significant bits) on the way in. The embeddings stay
//! within cosine 0.99995 of sentence-transformers' (against 0.999999 in
//! f32) but single components move by up to ~2·10⁻³
//! (`tests/reference_embeddings.rs`), which is why [`crate::Precision`]
//! makes it a setting.
//!
//! The tile instructions have no stable Rust intrinsics, so they are written
//! as inline assembly (one of the three modules with `unsafe` code, with
//! `packed` and `team`). Nothing else in the program uses the tile
//! registers, so their state stays ours between the `asm!` blocks of one
//! thread.

#![allow(unsafe_code)]

use std::sync::OnceLock;

/// Rows of a tile and f32 columns of an accumulator tile.
const TILE: usize = 16;
/// Inner-dimension values of one tile product (16 pairs of bf16).
pub const STEP: usize = 32;
/// Output columns of one task of the kernel (two accumulator tiles).
const BLOCK: usize = 2 * TILE;

/// 64 bytes: one row of a tile (32 bf16 values).
#[repr(C, align(64))]
#[derive(Clone, Copy)]
struct Line([u16; STEP]);

/// A weight `(out, in)` rounded to bf16 and laid out as AMX B tiles: for
/// every block of 16 output columns and every 32 inputs, 16 lines of 16
/// `(w[c][2i], w[c][2i+1])` pairs.
pub struct PackedWeight {
    out: usize,
    inp: usize,
    lines: Vec<Line>,
}

impl std::fmt::Debug for PackedWeight {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "PackedWeight({} × {}, bf16)", self.out, self.inp)
    }
}

impl PackedWeight {
    /// Packs a row-major weight of `out` rows and `inp` columns; `None` when a
    /// dimension is not a multiple of 32 or the lengths disagree.
    pub fn pack(weight: &[f32], out: usize, inp: usize) -> Option<Self> {
        if out == 0 || inp == 0 || !out.is_multiple_of(BLOCK) || !inp.is_multiple_of(STEP) {
            return None;
        }
        if weight.len() != out.checked_mul(inp)? {
            return None;
        }
        let steps = inp / STEP;
        let mut lines = vec![Line([0; STEP]); out / TILE * steps * TILE];
        for (block, chunk) in lines.chunks_exact_mut(steps * TILE).enumerate() {
            for (p, line) in chunk.iter_mut().enumerate() {
                // Line p of the block holds inputs 2p and 2p + 1 (p counts pairs).
                for j in 0..TILE {
                    let row = &weight[(block * TILE + j) * inp..][..inp];
                    line.0[2 * j] = to_bf16(row[2 * p]);
                    line.0[2 * j + 1] = to_bf16(row[2 * p + 1]);
                }
            }
        }
        Some(Self { out, inp, lines })
    }

    /// Output columns.
    pub fn out_dim(&self) -> usize {
        self.out
    }

    /// Input columns.
    pub fn in_dim(&self) -> usize {
        self.inp
    }

    /// The bf16 weight `w[row][col]`, as an f32 (for tests of the layout).
    #[cfg(test)]
    pub fn get(&self, row: usize, col: usize) -> f32 {
        let steps = self.inp / STEP;
        let line = &self.lines[(row / TILE) * steps * TILE + col / 2];
        from_bf16(line.0[2 * (row % TILE) + col % 2])
    }
}

/// f32 → bf16 with round-to-nearest-even (NaN stays NaN).
pub fn to_bf16(v: f32) -> u16 {
    let bits = v.to_bits();
    if bits & 0x7fff_ffff > 0x7f80_0000 {
        return ((bits >> 16) | 0x40) as u16;
    }
    let rounded = bits.wrapping_add(0x7fff + ((bits >> 16) & 1));
    (rounded >> 16) as u16
}

/// bf16 → f32 (exact).
#[cfg(test)]
pub fn from_bf16(v: u16) -> f32 {
    f32::from_bits(u32::from(v) << 16)
}

/// Whether this CPU has AMX-BF16 and the kernel lets this process use the
/// tile registers (asked once).
pub fn available() -> bool {
    static AVAILABLE: OnceLock<bool> = OnceLock::new();
    *AVAILABLE.get_or_init(tiles::enable)
}

/// `x · Wᵀ + b` for `x` of `rows × w.in_dim()` (row-major), on the rayon pool
/// the caller runs in (the output columns are split between its threads).
///
/// # Panics
/// When [`available`] is false or `x` or `bias` has the wrong length: callers
/// check both when they choose this path.
pub fn matmul(x: &[f32], rows: usize, w: &PackedWeight, bias: Option<&[f32]>) -> Vec<f32> {
    assert!(available(), "AMX tiles are not available");
    assert_eq!(x.len(), rows * w.inp, "input length");
    if let Some(b) = bias {
        assert_eq!(b.len(), w.out, "bias length");
    }
    let padded = rows.div_ceil(TILE) * TILE;
    // Taken out of the thread's slot, not borrowed: while this thread waits
    // for its tasks, rayon may run another product on it.
    let mut a = INPUT.take();
    a.clear();
    a.extend(x.iter().map(|&v| to_bf16(v)));
    a.resize(padded * w.inp, 0);
    let y = product(&a, rows, padded, w, bias);
    INPUT.set(a);
    y
}

thread_local! {
    /// The bf16 input rows of the calling thread's last product, kept for
    /// the next one: fresh buffers for batch activations were paid for in
    /// page faults. With the output left unzeroed (the tiles write all of
    /// it), MPNet batch throughput rose 39–52 % (`embed-profile.md`).
    static INPUT: std::cell::Cell<Vec<u16>> = const { std::cell::Cell::new(Vec::new()) };
}

/// The product of the bf16 rows `a` (`padded` of them, `rows` real), for
/// [`matmul`], which has checked AMX and the lengths.
fn product(
    a: &[u16],
    rows: usize,
    padded: usize,
    w: &PackedWeight,
    bias: Option<&[f32]>,
) -> Vec<f32> {
    debug_assert!(available() && a.len() == padded * w.inp && padded.is_multiple_of(TILE));
    let mut y: Vec<f32> = Vec::with_capacity(padded * w.out);
    let blocks = w.out / BLOCK;
    let tasks = crate::team::width().clamp(1, blocks);
    let out_addr = y.as_mut_ptr() as usize;
    let run = |task: usize| {
        let range = (blocks * task / tasks)..(blocks * (task + 1) / tasks);
        // SAFETY: `available()` holds and `a` holds `padded` rows of
        // `w.inp` bf16 values (`matmul` checked and built them); `y` has
        // room for `padded` rows of `w.out` f32 values, so every tile load
        // and store stays inside the two; the tasks write disjoint column
        // ranges of `y`, which outlives them.
        unsafe { tiles::columns(a, padded, w, range, out_addr as *mut f32) }
    };
    crate::team::for_each_task(tasks, run);
    // SAFETY: the tasks above stored every one of the `padded · w.out`
    // values (all row tiles of every 32-column block, the blocks covering
    // all columns), and f32 has no invalid bit patterns.
    unsafe { y.set_len(padded * w.out) };
    y.truncate(rows * w.out);
    if let Some(b) = bias {
        for row in y.chunks_exact_mut(w.out) {
            for (v, &bv) in row.iter_mut().zip(b) {
                *v += bv;
            }
        }
    }
    y
}

#[cfg(target_arch = "x86_64")]
mod tiles {
    use super::{Line, PackedWeight, BLOCK, STEP, TILE};
    use std::arch::asm;
    use std::ops::Range;

    /// `arch_prctl` request for permission to use an extended state component.
    const ARCH_REQ_XCOMP_PERM: libc::c_int = 0x1023;
    /// The XSAVE component of the tile data.
    const XFEATURE_XTILEDATA: libc::c_ulong = 18;

    /// The CPU reports AMX-TILE and AMX-BF16 and Linux grants the tile state.
    pub(super) fn enable() -> bool {
        let leaf = std::arch::x86_64::__cpuid_count(7, 0);
        let amx_bf16 = leaf.edx & (1 << 22) != 0;
        let amx_tile = leaf.edx & (1 << 24) != 0;
        if !(amx_bf16 && amx_tile) {
            return false;
        }
        // SAFETY: a plain system call with integer arguments; it fails
        // cleanly on kernels or hypervisors without AMX support.
        let rc = unsafe {
            libc::syscall(
                libc::SYS_arch_prctl,
                ARCH_REQ_XCOMP_PERM,
                XFEATURE_XTILEDATA,
            )
        };
        rc == 0
    }

    /// Palette 1 with all eight tiles 16 rows × 64 bytes: 0–3 accumulate
    /// (2 × 2 blocks of 16 × 16 f32), 4–5 hold input rows, 6–7 weight columns.
    #[repr(C, align(64))]
    struct Config {
        palette: u8,
        start_row: u8,
        reserved: [u8; 14],
        colsb: [u16; 16],
        rows: [u8; 16],
    }

    const CONFIG: Config = {
        let mut colsb = [0u16; 16];
        let mut rows = [0u8; 16];
        let mut t = 0;
        while t < 8 {
            colsb[t] = 64;
            rows[t] = TILE as u8;
            t += 1;
        }
        Config {
            palette: 1,
            start_row: 0,
            reserved: [0; 14],
            colsb,
            rows,
        }
    };

    /// Output columns `range` (in blocks of 32) of `y = a · Wᵀ` for all
    /// `padded` rows of `a`.
    ///
    /// # Safety
    /// AMX must be enabled for the process; `a` must hold `padded · w.inp`
    /// values (`padded` a multiple of 16), `y` must point to `padded · w.out`
    /// writable f32 values that no one else touches in these columns, and
    /// `range` must lie within `w.out / 32`.
    pub(super) unsafe fn columns(
        a: &[u16],
        padded: usize,
        w: &PackedWeight,
        range: Range<usize>,
        y: *mut f32,
    ) {
        debug_assert!(a.len() == padded * w.inp && padded.is_multiple_of(TILE));
        debug_assert!(range.end * BLOCK <= w.out);
        let steps = w.inp / STEP;
        let a_stride = w.inp * 2;
        let y_stride = w.out * 4;
        asm!("ldtilecfg [{}]", in(reg) &CONFIG, options(nostack, readonly, preserves_flags));
        for block in range {
            // The two 16-column blocks of weight lines this task reads.
            let b0: *const Line = w.lines.as_ptr().add(2 * block * steps * TILE);
            let b1: *const Line = b0.add(steps * TILE);
            let mut row = 0;
            while row < padded {
                let two = padded - row >= 2 * TILE;
                let a0 = a.as_ptr().add(row * w.inp);
                let y0 = y.add(row * w.out + block * BLOCK);
                if two {
                    rows::<true>(a0, a_stride, b0, b1, steps, y0, y_stride);
                    row += 2 * TILE;
                } else {
                    rows::<false>(a0, a_stride, b0, b1, steps, y0, y_stride);
                    row += TILE;
                }
            }
        }
        asm!("tilerelease", options(nostack, nomem, preserves_flags));
    }

    /// 16 rows (`TWO` false) or 32 rows (`TWO` true) × 32 columns: two or
    /// four accumulators over the inner dimension, stored into `y`.
    #[inline(always)]
    unsafe fn rows<const TWO: bool>(
        a: *const u16,
        a_stride: usize,
        b0: *const Line,
        b1: *const Line,
        steps: usize,
        y: *mut f32,
        y_stride: usize,
    ) {
        asm!(
            "tilezero tmm0",
            "tilezero tmm1",
            options(nostack, nomem, preserves_flags)
        );
        if TWO {
            asm!(
                "tilezero tmm2",
                "tilezero tmm3",
                options(nostack, nomem, preserves_flags)
            );
        }
        for s in 0..steps {
            asm!(
                "tileloadd tmm6, [{b0} + {sb}*1]",
                "tileloadd tmm7, [{b1} + {sb}*1]",
                "tileloadd tmm4, [{a0} + {sa}*1]",
                "tdpbf16ps tmm0, tmm4, tmm6",
                "tdpbf16ps tmm1, tmm4, tmm7",
                a0 = in(reg) a.add(s * STEP),
                b0 = in(reg) b0.add(s * TILE),
                b1 = in(reg) b1.add(s * TILE),
                sa = in(reg) a_stride,
                sb = in(reg) 64usize,
                options(nostack, readonly, preserves_flags)
            );
            if TWO {
                let a1 = a.add(TILE * a_stride / 2 + s * STEP);
                asm!(
                    "tileloadd tmm5, [{a1} + {sa}*1]",
                    "tdpbf16ps tmm2, tmm5, tmm6",
                    "tdpbf16ps tmm3, tmm5, tmm7",
                    a1 = in(reg) a1,
                    sa = in(reg) a_stride,
                    options(nostack, readonly, preserves_flags)
                );
            }
        }
        asm!(
            "tilestored [{y0} + {sy}*1], tmm0",
            "tilestored [{y0r} + {sy}*1], tmm1",
            y0 = in(reg) y,
            y0r = in(reg) y.add(TILE),
            sy = in(reg) y_stride,
            options(nostack, preserves_flags)
        );
        if TWO {
            let y1 = y.add(TILE * y_stride / 4);
            asm!(
                "tilestored [{y1} + {sy}*1], tmm2",
                "tilestored [{y1r} + {sy}*1], tmm3",
                y1 = in(reg) y1,
                y1r = in(reg) y1.add(TILE),
                sy = in(reg) y_stride,
                options(nostack, preserves_flags)
            );
        }
    }
}

#[cfg(not(target_arch = "x86_64"))]
mod tiles {
    use super::PackedWeight;
    use std::ops::Range;

    /// No AMX off x86-64.
    pub(super) fn enable() -> bool {
        false
    }

    /// Never called: [`super::available`] is false.
    pub(super) unsafe fn columns(
        _a: &[u16],
        _padded: usize,
        _w: &PackedWeight,
        _range: Range<usize>,
        _y: *mut f32,
    ) {
        unreachable!("AMX is x86-64 only")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn weight(out: usize, inp: usize) -> Vec<f32> {
        (0..out * inp)
            .map(|i| ((i * 7919 % 2003) as f32 / 1001.0) - 1.0)
            .collect()
    }

    #[test]
    fn bf16_rounds_to_nearest_even_and_keeps_nan() {
        assert_eq!(to_bf16(1.0), 0x3f80);
        assert_eq!(from_bf16(to_bf16(-2.5)), -2.5);
        // 1 + 2^-8 is halfway between 1 and 1 + 2^-7: ties go to even (1).
        assert_eq!(from_bf16(to_bf16(1.0 + 1.0 / 256.0)), 1.0);
        assert_eq!(from_bf16(to_bf16(1.0 + 3.0 / 256.0)), 1.0 + 4.0 / 256.0);
        assert!(from_bf16(to_bf16(f32::NAN)).is_nan());
        assert!(from_bf16(to_bf16(f32::from_bits(0x7f80_0001))).is_nan());
        assert_eq!(from_bf16(to_bf16(f32::INFINITY)), f32::INFINITY);
    }

    #[test]
    fn packing_keeps_every_weight_in_its_place() {
        let (out, inp) = (64, 96);
        let w = weight(out, inp);
        let p = PackedWeight::pack(&w, out, inp).unwrap();
        for r in 0..out {
            for c in 0..inp {
                assert_eq!(p.get(r, c), from_bf16(to_bf16(w[r * inp + c])), "{r},{c}");
            }
        }
    }

    #[test]
    fn shapes_the_tiles_cannot_take_are_refused() {
        assert!(PackedWeight::pack(&weight(48, 64), 48, 64).is_none());
        assert!(PackedWeight::pack(&weight(64, 40), 64, 40).is_none());
        assert!(PackedWeight::pack(&weight(64, 64)[..100], 64, 64).is_none());
        assert!(PackedWeight::pack(&[], 0, 0).is_none());
    }

    /// The tile product equals the same bf16 inputs multiplied in f64, for
    /// row counts that use both kernels and partial tiles, on one and two
    /// threads. Runs where the CPU has AMX (the project's 2-core VM has it).
    #[test]
    fn tile_product_matches_bf16_reference() {
        if !available() {
            eprintln!("AMX not available on this CPU: tile product not exercised");
            return;
        }
        let (out, inp) = (96, 128);
        let w = weight(out, inp);
        let p = PackedWeight::pack(&w, out, inp).unwrap();
        let bias: Vec<f32> = (0..out).map(|i| i as f32 * 0.01).collect();
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            for rows in [1, 15, 16, 17, 33, 48, 50] {
                let x: Vec<f32> = (0..rows * inp)
                    .map(|i| ((i * 104_729 % 1009) as f32 / 500.0) - 1.0)
                    .collect();
                let y = pool.install(|| matmul(&x, rows, &p, Some(&bias)));
                assert_eq!(y.len(), rows * out);
                for r in 0..rows {
                    for c in 0..out {
                        let exact: f64 = (0..inp)
                            .map(|k| {
                                f64::from(from_bf16(to_bf16(x[r * inp + k])))
                                    * f64::from(p.get(c, k))
                            })
                            .sum::<f64>()
                            + f64::from(bias[c]);
                        let got = f64::from(y[r * out + c]);
                        assert!(
                            (got - exact).abs() <= 1e-4 * (1.0 + exact.abs()),
                            "threads {threads} rows {rows} ({r},{c}): {got} vs {exact}"
                        );
                    }
                }
            }
        }
    }

    /// Products running at once on one pool (a thread waiting for its own
    /// tasks may be handed another product) give the results they give alone.
    #[test]
    fn concurrent_products_share_the_pool_safely() {
        if !available() {
            eprintln!("AMX not available on this CPU: tile product not exercised");
            return;
        }
        use rayon::prelude::*;
        let (out, inp) = (64, 96);
        let p = PackedWeight::pack(&weight(out, inp), out, inp).unwrap();
        let inputs: Vec<(usize, Vec<f32>)> = (1..40)
            .map(|rows| {
                let x = (0..rows * inp)
                    .map(|i| ((i * 13 + rows) % 29) as f32 / 29.0)
                    .collect();
                (rows, x)
            })
            .collect();
        let alone: Vec<Vec<f32>> = inputs
            .iter()
            .map(|(r, x)| matmul(x, *r, &p, None))
            .collect();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        for _ in 0..5 {
            let together: Vec<Vec<f32>> = pool.install(|| {
                inputs
                    .par_iter()
                    .map(|(r, x)| matmul(x, *r, &p, None))
                    .collect()
            });
            assert_eq!(together, alone);
        }
    }
}
