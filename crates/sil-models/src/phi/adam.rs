//! Adam fused with the EWC proximal step, per parameter tensor, in one pass
//! over its arrays with the widest SIMD the CPU has (pulp picks AVX-512,
//! AVX2/FMA or SSE2 at run time).
//!
//! Why: the step touches φ's ≈ 690 000 parameters six arrays at a time (θ,
//! m, v, ∂L/∂θ, and the EWC sums S, T), so it is bound by memory traffic and
//! by whether the loop vectorises. Written as plain loops, the penalty's sum
//! and the proximal division kept LLVM from vectorising it on the default
//! x86-64 target (scalar `sqrtss`/`divss`, 4–5 ms of a 7 ms step here); the
//! same arithmetic on pulp's SIMD types reads each array once.
//!
//! Per coordinate, with g the gradient and p = ηλ:
//! m ← β₁m + (1 − β₁)g, v ← β₂v + (1 − β₂)g², θ′ = θ − η̂ m/(√v·c₂ + ε),
//! then θ ← (θ′ + pT)/(1 + pS) and the penalty term (Sθ − 2T)θ at the old θ.

use pulp::{Simd, WithSimd};

/// Adam's constants for one step: β₁, β₂, η/(1 − β₁ᵗ), 1/√(1 − β₂ᵗ), ε.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AdamStep {
    pub b1: f32,
    pub b2: f32,
    pub rate: f32,
    pub inv_sqrt_bc2: f32,
    pub eps: f32,
}

impl AdamStep {
    /// Adam for one coordinate (the tail of a tensor); returns θ′.
    fn scalar(&self, theta: f32, m: &mut f32, v: &mut f32, g: f32) -> f32 {
        *m = self.b1 * *m + (1.0 - self.b1) * g;
        *v = self.b2 * *v + (1.0 - self.b2) * g * g;
        theta - self.rate * *m / (v.sqrt() * self.inv_sqrt_bc2 + self.eps)
    }
}

/// The EWC sums of one tensor and the pull p = ηλ of the proximal step.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Proximal<'a> {
    /// S = Σ_k F_k.
    pub s: &'a [f32],
    /// T = Σ_k F_k θ*_k.
    pub t: &'a [f32],
    /// p = ηλ.
    pub pull: f32,
}

struct Kernel<'a> {
    theta: &'a mut [f32],
    m: &'a mut [f32],
    v: &'a mut [f32],
    g: &'a [f32],
    step: AdamStep,
    prox: Option<Proximal<'a>>,
}

impl WithSimd for Kernel<'_> {
    type Output = f64;

    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) -> f64 {
        let n = self.theta.len();
        let k = self.step;
        let (xs, xt) = S::as_mut_simd_f32s(self.theta);
        let (ms, mt) = S::as_mut_simd_f32s(&mut self.m[..n]);
        let (vs, vt) = S::as_mut_simd_f32s(&mut self.v[..n]);
        let (gs, gt) = S::as_simd_f32s(&self.g[..n]);
        let b1 = simd.splat_f32s(k.b1);
        let b1c = simd.splat_f32s(1.0 - k.b1);
        let b2 = simd.splat_f32s(k.b2);
        let b2c = simd.splat_f32s(1.0 - k.b2);
        let rate = simd.splat_f32s(k.rate);
        let bc2 = simd.splat_f32s(k.inv_sqrt_bc2);
        let eps = simd.splat_f32s(k.eps);
        let adam = |x: S::f32s, m: &mut S::f32s, v: &mut S::f32s, g: S::f32s| {
            *m = simd.mul_add_f32s(b1, *m, simd.mul_f32s(b1c, g));
            *v = simd.mul_add_f32s(b2, *v, simd.mul_f32s(b2c, simd.mul_f32s(g, g)));
            let denom = simd.mul_add_f32s(simd.sqrt_f32s(*v), bc2, eps);
            simd.sub_f32s(x, simd.div_f32s(simd.mul_f32s(rate, *m), denom))
        };
        let Some(p) = self.prox else {
            for (((x, m), v), g) in xs.iter_mut().zip(ms).zip(vs).zip(gs) {
                *x = adam(*x, m, v, *g);
            }
            for (((x, m), v), g) in xt.iter_mut().zip(mt).zip(vt).zip(gt) {
                *x = k.scalar(*x, m, v, *g);
            }
            return 0.0;
        };
        let (ss, st) = S::as_simd_f32s(&p.s[..n]);
        let (ts, tt) = S::as_simd_f32s(&p.t[..n]);
        let pull = simd.splat_f32s(p.pull);
        let one = simd.splat_f32s(1.0);
        let two = simd.splat_f32s(2.0);
        let mut lanes = simd.splat_f32s(0.0);
        for (((((x, m), v), g), s), t) in xs.iter_mut().zip(ms).zip(vs).zip(gs).zip(ss).zip(ts) {
            let term = simd.sub_f32s(simd.mul_f32s(*s, *x), simd.mul_f32s(two, *t));
            lanes = simd.mul_add_f32s(term, *x, lanes);
            let stepped = adam(*x, m, v, *g);
            *x = simd.div_f32s(
                simd.mul_add_f32s(pull, *t, stepped),
                simd.mul_add_f32s(pull, *s, one),
            );
        }
        let mut penalty = f64::from(simd.reduce_sum_f32s(lanes));
        for (((((x, m), v), g), s), t) in xt.iter_mut().zip(mt).zip(vt).zip(gt).zip(st).zip(tt) {
            penalty += f64::from((s * *x - 2.0 * t) * *x);
            let stepped = k.scalar(*x, m, v, *g);
            *x = (stepped + p.pull * t) / (1.0 + p.pull * s);
        }
        penalty
    }
}

/// One Adam step of one tensor, followed by the EWC proximal step when
/// `prox` is given; returns Σ_j (S_j θ_j − 2 T_j) θ_j at the parameters
/// before the step (0 without `prox`). All slices have θ's length.
pub(crate) fn adam_step(
    theta: &mut [f32],
    m: &mut [f32],
    v: &mut [f32],
    g: &[f32],
    step: AdamStep,
    prox: Option<Proximal<'_>>,
) -> f64 {
    pulp::Arch::new().dispatch(Kernel {
        theta,
        m,
        v,
        g,
        step,
        prox,
    })
}

struct Finite<'a>(&'a [f32]);

impl WithSimd for Finite<'_> {
    type Output = bool;

    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) -> bool {
        // 0·x is 0 for every finite x and NaN for NaN and ±∞.
        let (head, tail) = S::as_simd_f32s(self.0);
        let zero = simd.splat_f32s(0.0);
        let acc = head
            .iter()
            .fold(zero, |acc, x| simd.mul_add_f32s(*x, zero, acc));
        simd.reduce_sum_f32s(acc) == 0.0 && tail.iter().all(|x| x.is_finite())
    }
}

/// Whether every value of `x` is finite (one vectorised pass, no early exit).
pub(crate) fn all_finite(x: &[f32]) -> bool {
    pulp::Arch::new().dispatch(Finite(x))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn step() -> AdamStep {
        AdamStep {
            b1: 0.9,
            b2: 0.999,
            rate: 1e-3 / 0.1,
            inv_sqrt_bc2: 1.0 / 0.001f32.sqrt(),
            eps: 1e-8,
        }
    }

    /// The textbook per-coordinate update in f64, for comparison.
    fn reference(x: f32, m: f32, v: f32, g: f32, s: f32, t: f32, pull: f32) -> (f64, f64) {
        let k = step();
        let (x, g) = (f64::from(x), f64::from(g));
        let m = f64::from(k.b1) * f64::from(m) + (1.0 - f64::from(k.b1)) * g;
        let v = f64::from(k.b2) * f64::from(v) + (1.0 - f64::from(k.b2)) * g * g;
        let stepped =
            x - f64::from(k.rate) * m / (v.sqrt() * f64::from(k.inv_sqrt_bc2) + f64::from(k.eps));
        let (s, t, p) = (f64::from(s), f64::from(t), f64::from(pull));
        ((stepped + p * t) / (1.0 + p * s), (s * x - 2.0 * t) * x)
    }

    #[test]
    fn simd_step_matches_the_textbook_update_including_the_tail() {
        // 37 coordinates: whole SIMD chunks and a scalar tail on every CPU.
        let n = 37;
        let f = |i: usize, a: f32, b: f32| a + b * ((i * 7919 % 101) as f32 / 101.0 - 0.5);
        let theta: Vec<f32> = (0..n).map(|i| f(i, 0.0, 2.0)).collect();
        let m: Vec<f32> = (0..n).map(|i| f(i, 0.0, 0.1)).collect();
        let v: Vec<f32> = (0..n).map(|i| f(i, 0.05, 0.02)).collect();
        let g: Vec<f32> = (0..n).map(|i| f(i + 3, 0.0, 1.0)).collect();
        let s: Vec<f32> = (0..n).map(|i| f(i + 5, 1.0, 1.5)).collect();
        let t: Vec<f32> = (0..n).map(|i| f(i + 9, 0.0, 1.0)).collect();
        let (mut th, mut mm, mut vv) = (theta.clone(), m.clone(), v.clone());
        let prox = Proximal {
            s: &s,
            t: &t,
            pull: 2.0,
        };
        let penalty = adam_step(&mut th, &mut mm, &mut vv, &g, step(), Some(prox));
        let mut expected_penalty = 0.0;
        for i in 0..n {
            let (x, term) = reference(theta[i], m[i], v[i], g[i], s[i], t[i], 2.0);
            expected_penalty += term;
            assert!(
                (f64::from(th[i]) - x).abs() <= 1e-5 * x.abs().max(1.0),
                "θ[{i}]"
            );
        }
        assert!((penalty - expected_penalty).abs() <= 1e-4 * expected_penalty.abs().max(1.0));

        // Without EWC: plain Adam, and no penalty.
        let (mut th, mut mm, mut vv) = (theta.clone(), m.clone(), v.clone());
        assert_eq!(adam_step(&mut th, &mut mm, &mut vv, &g, step(), None), 0.0);
        for i in 0..n {
            let (x, _) = reference(theta[i], m[i], v[i], g[i], 0.0, 0.0, 0.0);
            assert!(
                (f64::from(th[i]) - x).abs() <= 1e-5 * x.abs().max(1.0),
                "θ[{i}]"
            );
        }
    }

    #[test]
    fn finiteness_is_checked_everywhere() {
        let mut x = vec![0.5f32; 37];
        assert!(all_finite(&x));
        assert!(all_finite(&[]));
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            for at in [0, 17, 36] {
                x[at] = bad;
                assert!(!all_finite(&x), "{bad} at {at}");
                x[at] = 0.5;
            }
        }
        assert!(all_finite(&[f32::MAX, f32::MIN, f32::MIN_POSITIVE / 2.0]));
    }
}
