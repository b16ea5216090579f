//! One training pass of φ on a triplet batch — forward in training mode, L₃
//! and its gradient with respect to every parameter — written for this
//! fixed network instead of recorded by candle's autograd, on buffers the
//! trainer owns and reuses.
//!
//! Why: the online update must take ≤ 10 ms on two cores. candle's backward
//! computes the gradient of both operands of every matmul (including the
//! first layer's 48 × 768 input, which nothing needs), accumulates each
//! gradient into a freshly zeroed tensor and runs some forty small
//! elementwise kernels; that took 9 ms of a 15 ms step here. A first fused
//! version on candle tensors still allocated ≈ 8 MB per step (≈ 250 page
//! faults) and split its small matmuls across both cores, which made two
//! threads slower than one (`bench/results/phi.md`). This pass runs its
//! eight matmuls with ndarray's `general_mat_mul` (matrixmultiply,
//! single-threaded)
//! into the [`Workspace`]'s buffers, fuses every elementwise stage into one
//! loop and allocates nothing of the batch's size. It is checked against
//! candle's autograd on the same network, dropout mask and batch
//! (`tests::fused_gradients_equal_candle_autograd`).
//!
//! Shapes: rows N = 3B (`[anchors; positives; negatives]`); A₁ = X W₁ᵀ + b₁,
//! R₁ = relu(A₁), Y₁ = γ₁ x̂(R₁) + β₁, D₁ = Y₁ ⊙ mask; A₂ = D₁ W₂ᵀ + b₂,
//! R₂ = relu(A₂), Y₂ = γ₂ x̂(R₂) + β₂; Z = tanh(Y₂ W₃ᵀ + b₃).

use super::network::{Phi, BN_EPS, HIDDEN_1, HIDDEN_2, INPUT_DIM, LATENT_DIM};
use ndarray::linalg::general_mat_mul;
use ndarray::{ArrayView2, ArrayViewMut2};

/// φ's parameter tensors in its order (`Phi::params`), as flat row-major
/// arrays; the gradients use the same layout.
pub(crate) mod index {
    /// l1.weight (512 × 768), l1.bias.
    pub const W1: usize = 0;
    pub const B1: usize = 1;
    /// l2.weight (384 × 512), l2.bias.
    pub const W2: usize = 2;
    pub const B2: usize = 3;
    /// l3.weight (256 × 384), l3.bias.
    pub const W3: usize = 4;
    pub const B3: usize = 5;
    /// bn1.weight (γ₁), bn1.bias (β₁), bn2.weight (γ₂), bn2.bias (β₂).
    pub const G1: usize = 6;
    pub const BE1: usize = 7;
    pub const G2: usize = 8;
    pub const BE2: usize = 9;
}
use index::*;

/// The buffers of one training pass, row-major, kept between steps so that a
/// step allocates nothing of the batch's size (only `resize`, which reuses
/// the capacity once the largest batch has been seen).
#[derive(Debug, Default)]
pub(crate) struct Workspace {
    /// The batch `(N, 768)`: the trainer fills it before the pass.
    pub x: Vec<f32>,
    a1: Vec<f32>,
    xhat1: Vec<f32>,
    inv1: Vec<f32>,
    mask: Vec<f32>,
    d1: Vec<f32>,
    a2: Vec<f32>,
    xhat2: Vec<f32>,
    inv2: Vec<f32>,
    y2: Vec<f32>,
    z: Vec<f32>,
    dz: Vec<f32>,
    dy2: Vec<f32>,
    dd1: Vec<f32>,
    sums: Vec<f32>,
}

/// Sizes `v` to `n` entries, reusing its capacity (contents are overwritten by the caller).
fn fit(v: &mut Vec<f32>, n: usize) -> &mut [f32] {
    v.resize(n, 0.0);
    &mut v[..n]
}

/// A row-major `rows × cols` matrix in a slice, read as it is or transposed.
#[derive(Clone, Copy)]
struct Operand<'a> {
    data: &'a [f32],
    rows: usize,
    cols: usize,
    transposed: bool,
}

impl<'a> Operand<'a> {
    fn new(data: &'a [f32], rows: usize, cols: usize) -> Self {
        debug_assert_eq!(data.len(), rows * cols);
        Self {
            data,
            rows,
            cols,
            transposed: false,
        }
    }

    fn t(self) -> Self {
        Self {
            transposed: !self.transposed,
            ..self
        }
    }

    fn view(self) -> ArrayView2<'a, f32> {
        let view = ArrayView2::from_shape((self.rows, self.cols), self.data)
            .unwrap_or_else(|_| unreachable!("operand lengths are fixed by φ's shapes"));
        if self.transposed {
            view.reversed_axes()
        } else {
            view
        }
    }
}

/// `out = a · b`, `out` row-major with a's rows and b's columns.
fn matmul(out: &mut [f32], a: Operand<'_>, b: Operand<'_>) {
    let (a, b) = (a.view(), b.view());
    let (m, n) = (a.nrows(), b.ncols());
    let mut c = ArrayViewMut2::from_shape((m, n), &mut out[..m * n])
        .unwrap_or_else(|_| unreachable!("output lengths are fixed by φ's shapes"));
    general_mat_mul(1.0, &a, &b, 0.0, &mut c);
}

/// BatchNorm in training mode over `(rows, n)` row-major `r`: writes x̂ and
/// 1/σ per column, and proposes the batch statistics to `phi`.
fn batch_norm_train(
    phi: &Phi,
    layer: usize,
    r: &[f32],
    n: usize,
    xhat: &mut [f32],
    inv: &mut [f32],
) {
    let rows = r.len() / n;
    let mut mean = vec![0.0f32; n];
    for row in r.chunks_exact(n) {
        mean.iter_mut().zip(row).for_each(|(m, x)| *m += x);
    }
    mean.iter_mut().for_each(|m| *m /= rows as f32);
    let var = &mut inv[..n];
    var.fill(0.0);
    for row in r.chunks_exact(n) {
        for ((v, x), m) in var.iter_mut().zip(row).zip(&mean) {
            *v += (x - m) * (x - m);
        }
    }
    var.iter_mut().for_each(|v| *v /= rows as f32);
    phi.propose_batch_stats(layer, mean.clone(), var, rows);
    inv.iter_mut()
        .for_each(|v| *v = 1.0 / (*v + BN_EPS as f32).sqrt());
    for (o, row) in xhat.chunks_exact_mut(n).zip(r.chunks_exact(n)) {
        for (((o, x), m), s) in o.iter_mut().zip(row).zip(&mean).zip(inv.iter()) {
            *o = (x - m) * s;
        }
    }
}

/// Backward of BatchNorm with batch statistics and of the relu before it:
/// turns ∂L/∂Y in `d` into ∂L/∂A (before the relu, zero where `a` ≤ 0) in
/// place and writes ∂L/∂γ, ∂L/∂β. `sums` is scratch of 2n.
#[allow(clippy::too_many_arguments)]
fn batch_norm_relu_back(
    d: &mut [f32],
    xhat: &[f32],
    a: &[f32],
    inv: &[f32],
    gamma: &[f32],
    dgamma: &mut [f32],
    dbeta: &mut [f32],
    sums: &mut Vec<f32>,
) {
    let n = gamma.len();
    let rows = (d.len() / n) as f32;
    let (sum_dx, sum_dx_xhat) = fit(sums, 2 * n).split_at_mut(n);
    sum_dx.fill(0.0);
    sum_dx_xhat.fill(0.0);
    dgamma.fill(0.0);
    dbeta.fill(0.0);
    for (d, x) in d.chunks_exact(n).zip(xhat.chunks_exact(n)) {
        for j in 0..n {
            dgamma[j] += d[j] * x[j];
            dbeta[j] += d[j];
            let dx = d[j] * gamma[j];
            sum_dx[j] += dx;
            sum_dx_xhat[j] += dx * x[j];
        }
    }
    for ((d, x), a) in d
        .chunks_exact_mut(n)
        .zip(xhat.chunks_exact(n))
        .zip(a.chunks_exact(n))
    {
        for j in 0..n {
            let dr = inv[j] / rows * (rows * d[j] * gamma[j] - sum_dx[j] - x[j] * sum_dx_xhat[j]);
            d[j] = if a[j] > 0.0 { dr } else { 0.0 };
        }
    }
}

/// Column sums of `(rows, n)` row-major `x` into `out` (n entries).
fn column_sums(x: &[f32], out: &mut [f32]) {
    let n = out.len();
    out.fill(0.0);
    for row in x.chunks_exact(n) {
        out.iter_mut().zip(row).for_each(|(o, v)| *o += v);
    }
}

/// Adds `bias` to every row of `a` (pre-activation A), in place.
fn add_bias(a: &mut [f32], bias: &[f32]) {
    for row in a.chunks_exact_mut(bias.len()) {
        row.iter_mut().zip(bias).for_each(|(x, b)| *x += b);
    }
}

/// One training pass over `work.x` `(3B, 768)` holding B triplets, with the
/// parameters `theta` (φ's order); writes ∂L₃/∂θ into `grads` (same shapes)
/// and returns L₃. The batch statistics are proposed to `phi`, and its
/// dropout mask drawn from `phi`'s RNG.
pub(crate) fn triplet_pass(
    phi: &Phi,
    theta: &[Vec<f32>],
    work: &mut Workspace,
    triplets: usize,
    margin: f32,
    grads: &mut [Vec<f32>],
) -> f32 {
    let rows = 3 * triplets;
    let w = &mut *work;
    let x = &w.x[..rows * INPUT_DIM];
    let (g1, be1, g2, be2) = (&theta[G1], &theta[BE1], &theta[G2], &theta[BE2]);

    // Forward. A₁ and A₂ are kept (the relu's gradient needs their sign);
    // R = relu(A) is only read by BatchNorm, so it is written into the
    // buffer of the layer's output, which then overwrites it.
    let a1 = fit(&mut w.a1, rows * HIDDEN_1);
    matmul(
        a1,
        Operand::new(x, rows, INPUT_DIM),
        Operand::new(&theta[W1], HIDDEN_1, INPUT_DIM).t(),
    );
    add_bias(a1, &theta[B1]);
    let d1 = fit(&mut w.d1, rows * HIDDEN_1);
    d1.iter_mut()
        .zip(a1.iter())
        .for_each(|(r, a)| *r = a.max(0.0));
    let xhat1 = fit(&mut w.xhat1, rows * HIDDEN_1);
    batch_norm_train(phi, 0, d1, HIDDEN_1, xhat1, fit(&mut w.inv1, HIDDEN_1));
    let mask = fit(&mut w.mask, rows * HIDDEN_1);
    phi.fill_dropout_mask(mask);
    for ((row, xrow), mrow) in d1
        .chunks_exact_mut(HIDDEN_1)
        .zip(xhat1.chunks_exact(HIDDEN_1))
        .zip(mask.chunks_exact(HIDDEN_1))
    {
        for j in 0..HIDDEN_1 {
            row[j] = (g1[j] * xrow[j] + be1[j]) * mrow[j];
        }
    }
    let d1 = &*d1;

    let a2 = fit(&mut w.a2, rows * HIDDEN_2);
    matmul(
        a2,
        Operand::new(d1, rows, HIDDEN_1),
        Operand::new(&theta[W2], HIDDEN_2, HIDDEN_1).t(),
    );
    add_bias(a2, &theta[B2]);
    let y2 = fit(&mut w.y2, rows * HIDDEN_2);
    y2.iter_mut()
        .zip(a2.iter())
        .for_each(|(r, a)| *r = a.max(0.0));
    let xhat2 = fit(&mut w.xhat2, rows * HIDDEN_2);
    batch_norm_train(phi, 1, y2, HIDDEN_2, xhat2, fit(&mut w.inv2, HIDDEN_2));
    for (row, xrow) in y2
        .chunks_exact_mut(HIDDEN_2)
        .zip(xhat2.chunks_exact(HIDDEN_2))
    {
        for j in 0..HIDDEN_2 {
            row[j] = g2[j] * xrow[j] + be2[j];
        }
    }
    let z = fit(&mut w.z, rows * LATENT_DIM);
    matmul(
        z,
        Operand::new(y2, rows, HIDDEN_2),
        Operand::new(&theta[W3], LATENT_DIM, HIDDEN_2).t(),
    );
    for row in z.chunks_exact_mut(LATENT_DIM) {
        row.iter_mut()
            .zip(&theta[B3])
            .for_each(|(x, b)| *x = (*x + b).tanh());
    }

    // L₃ and ∂L₃/∂Z.
    let zr = |i: usize| &z[i * LATENT_DIM..(i + 1) * LATENT_DIM];
    let dz = fit(&mut w.dz, rows * LATENT_DIM);
    dz.fill(0.0);
    let mut loss = 0.0f32;
    let c = 2.0 / triplets as f32;
    for b in 0..triplets {
        let (za, zp, zn) = (zr(b), zr(triplets + b), zr(2 * triplets + b));
        let d_ap: f32 = za.iter().zip(zp).map(|(a, p)| (a - p) * (a - p)).sum();
        let d_an: f32 = za.iter().zip(zn).map(|(a, n)| (a - n) * (a - n)).sum();
        let h = d_ap - d_an + margin;
        if h > 0.0 {
            loss += h;
            for j in 0..LATENT_DIM {
                let (a, p, n) = (za[j], zp[j], zn[j]);
                dz[b * LATENT_DIM + j] += c * (n - p);
                dz[(triplets + b) * LATENT_DIM + j] -= c * (a - p);
                dz[(2 * triplets + b) * LATENT_DIM + j] += c * (a - n);
            }
        }
    }
    loss /= triplets as f32;

    // Backward through tanh and layer 3.
    dz.iter_mut()
        .zip(z.iter())
        .for_each(|(d, z)| *d *= 1.0 - z * z);
    let da3 = Operand::new(dz, rows, LATENT_DIM);
    column_sums(dz, &mut grads[B3]);
    matmul(&mut grads[W3], da3.t(), Operand::new(y2, rows, HIDDEN_2));
    let dy2 = fit(&mut w.dy2, rows * HIDDEN_2);
    matmul(dy2, da3, Operand::new(&theta[W3], LATENT_DIM, HIDDEN_2));

    // BatchNorm 2, relu, layer 2.
    let (dg2, db2n) = pair_mut(grads, G2, BE2);
    batch_norm_relu_back(dy2, xhat2, a2, &w.inv2, g2, dg2, db2n, &mut w.sums);
    let da2 = Operand::new(dy2, rows, HIDDEN_2);
    column_sums(dy2, &mut grads[B2]);
    matmul(&mut grads[W2], da2.t(), Operand::new(d1, rows, HIDDEN_1));
    let dd1 = fit(&mut w.dd1, rows * HIDDEN_1);
    matmul(dd1, da2, Operand::new(&theta[W2], HIDDEN_2, HIDDEN_1));

    // Dropout, BatchNorm 1, relu, layer 1 (no gradient for the input).
    dd1.iter_mut().zip(mask.iter()).for_each(|(d, m)| *d *= m);
    let (dg1, db1n) = pair_mut(grads, G1, BE1);
    batch_norm_relu_back(dd1, xhat1, a1, &w.inv1, g1, dg1, db1n, &mut w.sums);
    column_sums(dd1, &mut grads[B1]);
    matmul(
        &mut grads[W1],
        Operand::new(dd1, rows, HIDDEN_1).t(),
        Operand::new(x, rows, INPUT_DIM),
    );
    loss
}

/// Two distinct entries of `v`, mutably (`i < j`).
fn pair_mut(v: &mut [Vec<f32>], i: usize, j: usize) -> (&mut [f32], &mut [f32]) {
    let (left, right) = v.split_at_mut(j);
    (left[i].as_mut_slice(), right[0].as_mut_slice())
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::{Device, Tensor};
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    fn vec_of(t: &Tensor) -> Vec<f32> {
        t.flatten_all().unwrap().to_vec1::<f32>().unwrap()
    }

    #[test]
    fn fused_gradients_equal_candle_autograd() {
        let b = 6;
        let mut rng = StdRng::seed_from_u64(3);
        let rows: Vec<f32> = (0..3 * b * INPUT_DIM)
            .map(|_| rng.random_range(-0.1f32..0.1))
            .collect();
        let x = Tensor::from_slice(&rows, (3 * b, INPUT_DIM), &Device::Cpu).unwrap();
        // Two identical networks: the same seed draws the same dropout masks.
        let (fused_phi, candle_phi) = (Phi::new(5).unwrap(), Phi::new(5).unwrap());
        let params = |phi: &Phi| -> Vec<Vec<f32>> {
            phi.params()
                .iter()
                .map(|(_, v)| vec_of(v.as_tensor()))
                .collect()
        };
        // A pass on a larger batch of another network first: what it leaves
        // in the reused buffers must not leak into the next result.
        let mut work = Workspace {
            x: (0..3 * (b + 2) * INPUT_DIM)
                .map(|_| rng.random_range(-1.0f32..1.0))
                .collect(),
            ..Workspace::default()
        };
        let other = Phi::new(9).unwrap();
        let mut grads: Vec<Vec<f32>> = params(&other);
        triplet_pass(&other, &params(&other), &mut work, b + 2, 1.0, &mut grads);
        work.x = rows;
        let loss = triplet_pass(
            &fused_phi,
            &params(&fused_phi),
            &mut work,
            b,
            1.0,
            &mut grads,
        );

        let z = candle_phi.forward_t(&x, true).unwrap();
        let (a, p, n) = (
            z.narrow(0, 0, b).unwrap(),
            z.narrow(0, b, b).unwrap(),
            z.narrow(0, 2 * b, b).unwrap(),
        );
        let d_ap = (&a - &p).unwrap().sqr().unwrap().sum(1).unwrap();
        let d_an = (&a - &n).unwrap().sqr().unwrap().sum(1).unwrap();
        let loss_t = ((d_ap - d_an).unwrap() + 1.0)
            .unwrap()
            .relu()
            .unwrap()
            .mean_all()
            .unwrap();
        let expected = loss_t.to_scalar::<f32>().unwrap();
        assert!(expected > 0.0);
        assert!(
            (loss - expected).abs() <= 1e-4 * expected.max(1.0),
            "{loss} vs {expected}"
        );
        let autograd = loss_t.backward().unwrap();
        for ((name, var), ours) in candle_phi.params().iter().zip(&grads) {
            let theirs = vec_of(autograd.get(var.as_tensor()).unwrap());
            assert_eq!(theirs.len(), ours.len(), "{name}");
            let scale = theirs.iter().fold(0.0f32, |m, v| m.max(v.abs()));
            let worst = theirs
                .iter()
                .zip(ours)
                .fold(0.0f32, |m, (t, o)| m.max((t - o).abs()));
            assert!(
                worst <= 1e-3 * scale.max(1e-6),
                "{name}: max difference {worst} at scale {scale}"
            );
        }
        assert_eq!(
            fused_phi.batch_norm_stats(),
            candle_phi.batch_norm_stats(),
            "nothing committed yet"
        );
        fused_phi.commit_batch_stats();
        candle_phi.commit_batch_stats();
        for ((m1, v1), (m2, v2)) in fused_phi
            .batch_norm_stats()
            .iter()
            .zip(candle_phi.batch_norm_stats().iter())
        {
            for (x, y) in m1.iter().zip(m2).chain(v1.iter().zip(v2)) {
                assert!((x - y).abs() <= 1e-5 * y.abs().max(1.0), "{x} vs {y}");
            }
        }
    }
}
