//! The scans behind retrieval: for every row of the latent matrix, its dot
//! products with two query vectors — exactly over the `f32` rows, or
//! estimated from the rows' int8 codes with a bound on each estimate's error.
//!
//! Why two: one query over 100 000 episodes streams 100 MB of `f32` rows, and
//! that scan is bound by memory bandwidth (3.5–10 GB/s for one core on the
//! development VM, so 10–30 ms). The codes are a quarter of the bytes; the
//! estimates only choose which rows to score exactly (`retrieval.rs`).
//!
//! Codes: a unit row x is stored as c = round(x / s), s = max|x_j| / 127, with
//! e = ‖x − s c‖ computed at insertion; the query q likewise in 16 bits
//! (c_q, s_q, e_q). Then x·q = s s_q (c·c_q) + s c·(q − s_q c_q) + (x − s c)·q,
//! so by Cauchy–Schwarz |x·q − s s_q (c·c_q)| ≤ ‖s c‖ e_q + e ‖q‖ ≤
//! (1 + e) e_q + e for unit q, plus a small allowance for the `f32` rounding
//! of both sides.

use pulp::{Simd, WithSimd};

/// Added to every error bound: the `f32` rounding of the exact dot product
/// (256 fused multiply-adds of values ≤ 1) and of the estimate's products.
const ROUNDING_ALLOWANCE: f32 = 1e-4;

/// Writes the code of `x` with `levels` steps each side of zero into `out`
/// (same length): c = round(x / s), s = max|x_j| / levels; returns (s, e)
/// with e = ‖x − s c‖, rounded up. A zero vector has s = 0, c = 0, e = 0.
fn code_into<T>(x: &[f32], out: &mut [T], levels: f32, to: impl Fn(f32) -> T) -> (f32, f32) {
    let max = x.iter().fold(0.0f32, |m, v| m.max(v.abs()));
    let scale = max / levels;
    let mut residual = 0.0f64;
    for (c, v) in out.iter_mut().zip(x) {
        let q = if scale > 0.0 {
            (v / scale).round().clamp(-levels, levels)
        } else {
            0.0
        };
        *c = to(q);
        let r = f64::from(*v) - f64::from(scale) * f64::from(q);
        residual += r * r;
    }
    (scale, residual.sqrt() as f32 * (1.0 + 1e-6))
}

/// Writes a row's int8 code into `codes` (same length): s = max|x_j| / 127;
/// returns (s, e).
pub(crate) fn quantize_into(x: &[f32], codes: &mut [i8]) -> (f32, f32) {
    // In range by the clamp; `as` on a float saturates in any case.
    code_into(x, codes, 127.0, |q| q as i8)
}

/// The bound on |x·q − estimate| for a unit row with residual `row_residual`
/// against a unit query with residual `query_residual`.
pub(crate) fn error_bound(row_residual: f32, query_residual: f32) -> f32 {
    row_residual + (1.0 + row_residual) * query_residual + ROUNDING_ALLOWANCE
}

/// One pass over `dim`-wide rows writing each row's dot products with two
/// queries: rows of `R`, queries of `Q`, sums of `O`.
struct PairScan<'a, R, Q, O> {
    rows: &'a [R],
    dim: usize,
    a: &'a [Q],
    b: &'a [Q],
    out_a: &'a mut [O],
    out_b: &'a mut [O],
}

/// The exact scan: `f32` rows, with the widest SIMD the CPU has (pulp picks
/// AVX2/FMA or AVX-512 at run time, SSE2 otherwise).
impl WithSimd for PairScan<'_, f32, f32, f32> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) {
        let (ah, at) = S::as_simd_f32s(self.a);
        let (bh, bt) = S::as_simd_f32s(self.b);
        let rows = self.rows.chunks_exact(self.dim);
        for ((row, oa), ob) in rows.zip(self.out_a.iter_mut()).zip(self.out_b.iter_mut()) {
            let (rh, rt) = S::as_simd_f32s(row);
            let zero = simd.splat_f32s(0.0);
            let (mut a0, mut a1, mut b0, mut b1) = (zero, zero, zero, zero);
            let mut pairs = rh.chunks_exact(2);
            let mut k = 0;
            for r in &mut pairs {
                a0 = simd.mul_add_f32s(r[0], ah[k], a0);
                b0 = simd.mul_add_f32s(r[0], bh[k], b0);
                a1 = simd.mul_add_f32s(r[1], ah[k + 1], a1);
                b1 = simd.mul_add_f32s(r[1], bh[k + 1], b1);
                k += 2;
            }
            for r in pairs.remainder() {
                a0 = simd.mul_add_f32s(*r, ah[k], a0);
                b0 = simd.mul_add_f32s(*r, bh[k], b0);
                k += 1;
            }
            let tail = |q: &[f32]| rt.iter().zip(q).map(|(x, y)| x * y).sum::<f32>();
            *oa = simd.reduce_sum_f32s(simd.add_f32s(a0, a1)) + tail(at);
            *ob = simd.reduce_sum_f32s(simd.add_f32s(b0, b1)) + tail(bt);
        }
    }
}

/// (row · a, row · b) for every `dim`-wide row of `data`, exactly.
pub(crate) fn exact(data: &[f32], dim: usize, a: &[f32], b: &[f32]) -> (Vec<f32>, Vec<f32>) {
    let rows = data.len() / dim.max(1);
    let (mut out_a, mut out_b) = (vec![0.0f32; rows], vec![0.0f32; rows]);
    pulp::Arch::new().dispatch(PairScan {
        rows: data,
        dim,
        a,
        b,
        out_a: &mut out_a,
        out_b: &mut out_b,
    });
    (out_a, out_b)
}

/// A query's code: int16 (s_q = max|q_j| / 32767), so that the query adds
/// almost nothing to an estimate's error (e_q ≈ e / 258) at no extra cost —
/// the int8 row codes are widened to 16 bits for the multiply-add anyway.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct QueryCode {
    pub codes: Vec<i16>,
    pub scale: f32,
    pub residual: f32,
}

/// A query's code.
pub(crate) fn quantize(q: &[f32]) -> QueryCode {
    let mut codes = vec![0i16; q.len()];
    // In range by the clamp; `as` on a float saturates in any case.
    let (scale, residual) = code_into(q, &mut codes, 32767.0, |c| c as i16);
    QueryCode {
        codes,
        scale,
        residual,
    }
}

/// Integer dot products of int8 code rows with two int16 query codes,
/// portable: plain integer loops (exact in i32: |c·c_q| ≤ 127 · 32767 · 256
/// < 2³¹), which LLVM vectorises with 32-bit multiplies.
impl WithSimd for PairScan<'_, i8, i16, i32> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(self, _simd: S) {
        let (a, b) = (&self.a[..self.dim], &self.b[..self.dim]);
        let rows = self.rows.chunks_exact(self.dim);
        for ((row, oa), ob) in rows.zip(self.out_a.iter_mut()).zip(self.out_b.iter_mut()) {
            let (mut sa, mut sb) = (0i32, 0i32);
            for ((c, x), y) in row.iter().zip(a).zip(b) {
                let c = i32::from(*c);
                sa += c * i32::from(*x);
                sb += c * i32::from(*y);
            }
            *oa = sa;
            *ob = sb;
        }
    }
}

/// The same on AVX2, 16 coordinates at a time: sign-extend 16 int8 codes to
/// int16 and multiply-add adjacent pairs with the query's int16 codes into
/// eight int32 sums (`vpmaddwd`) — one instruction where the portable loop
/// needs two 32-bit multiplies, which made it slower than the `f32` scan.
#[cfg(target_arch = "x86_64")]
mod avx2 {
    use core::arch::x86_64::{__m128i, __m256i};
    use pulp::bytemuck::cast;
    use pulp::x86::V3;
    use pulp::{Simd, WithSimd};

    /// Coordinates per step.
    pub const STEP: usize = 16;

    pub struct MaddScan<'a> {
        pub v3: V3,
        pub scan: super::PairScan<'a, i8, i16, i32>,
    }

    fn words(q: &[i16]) -> Vec<__m256i> {
        q.chunks_exact(STEP)
            .map(|c| {
                let mut w = [0i16; STEP];
                w.copy_from_slice(c);
                cast::<[i16; STEP], __m256i>(w)
            })
            .collect()
    }

    impl WithSimd for MaddScan<'_> {
        type Output = ();

        #[inline(always)]
        fn with_simd<S: Simd>(self, _simd: S) {
            let (v, s) = (self.v3, self.scan);
            let (qa, qb) = (words(s.a), words(s.b));
            let rows = s.rows.chunks_exact(s.dim);
            for ((row, oa), ob) in rows.zip(s.out_a.iter_mut()).zip(s.out_b.iter_mut()) {
                let (mut sa, mut sb) = (cast::<[i32; 8], __m256i>([0; 8]), cast([0i32; 8]));
                for ((c, x), y) in row.chunks_exact(STEP).zip(&qa).zip(&qb) {
                    let mut bytes = [0i8; STEP];
                    bytes.copy_from_slice(c);
                    let w = v
                        .avx2
                        ._mm256_cvtepi8_epi16(cast::<[i8; STEP], __m128i>(bytes));
                    sa = v.avx2._mm256_add_epi32(sa, v.avx2._mm256_madd_epi16(w, *x));
                    sb = v.avx2._mm256_add_epi32(sb, v.avx2._mm256_madd_epi16(w, *y));
                }
                *oa = cast::<__m256i, [i32; 8]>(sa).iter().sum();
                *ob = cast::<__m256i, [i32; 8]>(sb).iter().sum();
            }
        }
    }
}

/// c·c_a and c·c_b for every code row, on AVX2 where the CPU has it and the
/// dimension is a multiple of 16, portably otherwise (same integers).
fn code_dots(codes: &[i8], dim: usize, a: &[i16], b: &[i16], out_a: &mut [i32], out_b: &mut [i32]) {
    let scan = PairScan {
        rows: codes,
        dim,
        a,
        b,
        out_a,
        out_b,
    };
    #[cfg(target_arch = "x86_64")]
    if dim.is_multiple_of(avx2::STEP) {
        if let Some(v3) = pulp::x86::V3::try_new() {
            return <pulp::x86::V3 as Simd>::vectorize(v3, avx2::MaddScan { v3, scan });
        }
    }
    pulp::Arch::new().dispatch(scan);
}

/// Estimates s s_q (c·c_q) of (row · a, row · b) for every row from the
/// rows' codes (`codes`, `scales`) and the queries' codes; |exact − estimate|
/// ≤ `error_bound(row residual, query residual)` for unit rows and queries.
pub(crate) fn estimated(
    codes: &[i8],
    scales: &[f32],
    dim: usize,
    a: &QueryCode,
    b: &QueryCode,
) -> (Vec<f32>, Vec<f32>) {
    let rows = scales.len();
    let (mut da, mut db) = (vec![0i32; rows], vec![0i32; rows]);
    code_dots(codes, dim, &a.codes, &b.codes, &mut da, &mut db);
    let est = |dots: Vec<i32>, q: &QueryCode| -> Vec<f32> {
        dots.into_iter()
            .zip(scales)
            .map(|(d, s)| s * q.scale * d as f32)
            .collect()
    };
    (est(da, a), est(db, b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    fn unit(rng: &mut StdRng, d: usize) -> Vec<f32> {
        let v: Vec<f32> = (0..d).map(|_| rng.random_range(-1.0f32..1.0)).collect();
        let n = v.iter().map(|x| x * x).sum::<f32>().sqrt();
        v.into_iter().map(|x| x / n).collect()
    }

    #[test]
    fn estimates_stay_within_their_bounds() {
        let mut rng = StdRng::seed_from_u64(4);
        let d = 256;
        let rows: Vec<Vec<f32>> = (0..500)
            .map(|i| {
                // Some rows peaked on one coordinate, one zero row.
                let mut r = unit(&mut rng, d);
                if i % 50 == 1 {
                    r.iter_mut().for_each(|x| *x *= 0.01);
                    r[i % d] = 1.0;
                    let n = r.iter().map(|x| x * x).sum::<f32>().sqrt();
                    r.iter_mut().for_each(|x| *x /= n);
                }
                if i == 7 {
                    r.fill(0.0);
                }
                r
            })
            .collect();
        let data: Vec<f32> = rows.concat();
        let mut codes = vec![0i8; data.len()];
        let coded: Vec<(f32, f32)> = rows
            .iter()
            .zip(codes.chunks_exact_mut(d))
            .map(|(r, c)| quantize_into(r, c))
            .collect();
        let scales: Vec<f32> = coded.iter().map(|c| c.0).collect();
        let (qa, qb) = (unit(&mut rng, d), unit(&mut rng, d));
        let (ca, cb) = (quantize(&qa), quantize(&qb));
        let (ea, eb) = exact(&data, d, &qa, &qb);
        let (sa, sb) = estimated(&codes, &scales, d, &ca, &cb);
        // The portable integer loop gives the same integers as the AVX2 one.
        let (mut pa, mut pb) = (vec![0i32; rows.len()], vec![0i32; rows.len()]);
        pulp::Arch::new().dispatch(PairScan {
            rows: &codes[..],
            dim: d,
            a: &ca.codes,
            b: &cb.codes,
            out_a: &mut pa,
            out_b: &mut pb,
        });
        let (mut fa, mut fb) = (vec![0i32; rows.len()], vec![0i32; rows.len()]);
        code_dots(&codes, d, &ca.codes, &cb.codes, &mut fa, &mut fb);
        assert_eq!((pa, pb), (fa, fb));
        let mut worst = 0.0f32;
        for i in 0..rows.len() {
            let (ba, bb) = (
                error_bound(coded[i].1, ca.residual),
                error_bound(coded[i].1, cb.residual),
            );
            assert!((ea[i] - sa[i]).abs() <= ba, "row {i}: a");
            assert!((eb[i] - sb[i]).abs() <= bb, "row {i}: b");
            worst = worst.max((ea[i] - sa[i]).abs());
        }
        assert_eq!((sa[7], coded[7].1), (0.0, 0.0), "a zero row");
        // The estimates are useful: far inside the bound's scale.
        assert!(worst < 0.003, "worst error {worst}");
    }

    #[test]
    fn codes_round_trip_within_the_residual() {
        let mut rng = StdRng::seed_from_u64(5);
        let x = unit(&mut rng, 256);
        let mut row = vec![0i8; 256];
        let (s, e) = quantize_into(&x, &mut row);
        assert!(row.iter().any(|v| v.unsigned_abs() == 127));
        let r = x
            .iter()
            .zip(&row)
            .map(|(v, c)| (v - s * f32::from(*c)).powi(2))
            .sum::<f32>()
            .sqrt();
        assert!(r <= e && e < 0.02, "{r} vs {e}");
        let mut zero = vec![5i8; 4];
        assert_eq!(quantize_into(&[0.0; 4], &mut zero), (0.0, 0.0));
        assert_eq!(zero, vec![0; 4]);
        let q = quantize(&x);
        assert!(q.codes.iter().any(|v| v.unsigned_abs() == 32767));
        let r16 = x
            .iter()
            .zip(&q.codes)
            .map(|(v, c)| (v - q.scale * f32::from(*c)).powi(2))
            .sum::<f32>()
            .sqrt();
        assert!(
            r16 <= q.residual && q.residual < e / 100.0,
            "{r16} vs {}",
            q.residual
        );
        assert_eq!(quantize(&[0.0; 3]).codes, vec![0; 3]);
    }
}
