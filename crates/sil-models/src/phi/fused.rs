//! One training pass of φ on a triplet batch — forward in training mode, L₃
//! and its gradient with respect to every parameter — written for this
//! fixed network instead of recorded by candle's autograd.
//!
//! Why: the online update must take ≤ 10 ms on two cores. candle's backward
//! computes the gradient of both operands of every matmul (including the
//! first layer's 48 × 768 input, which nothing needs), accumulates each
//! gradient into a freshly zeroed tensor and runs some forty small
//! elementwise kernels; that took 9 ms of a 15 ms step here
//! (`bench/results/phi.md`). This pass runs the eight matmuls it needs on
//! candle tensors (gemm) and fuses every elementwise stage into one loop.
//! It is checked against candle's autograd on the same network, dropout
//! mask and batch (`tests::fused_gradients_equal_candle_autograd`).
//!
//! Shapes: rows N = 3B (`[anchors; positives; negatives]`); A₁ = X W₁ᵀ + b₁,
//! R₁ = relu(A₁), Y₁ = γ₁ x̂(R₁) + β₁, D₁ = Y₁ ⊙ mask; A₂ = D₁ W₂ᵀ + b₂,
//! R₂ = relu(A₂), Y₂ = γ₂ x̂(R₂) + β₂; Z = tanh(Y₂ W₃ᵀ + b₃).

use super::network::{Phi, BN_EPS, HIDDEN_1, HIDDEN_2, INPUT_DIM, LATENT_DIM};
use crate::Result;
use candle_core::{Device, Tensor};

/// L₃ of the batch and ∂L₃/∂θ in φ's parameter order.
pub(crate) struct Pass {
    /// The triplet loss.
    pub loss: f32,
    /// Gradients, one per parameter tensor (φ's order).
    pub grads: Vec<Vec<f32>>,
}

/// BatchNorm in training mode over `(rows, n)` row-major `r`: returns x̂ and
/// 1/σ per column, and proposes the batch statistics to `phi`.
fn batch_norm_train(phi: &Phi, layer: usize, r: &[f32], n: usize) -> (Vec<f32>, Vec<f32>) {
    let rows = r.len() / n;
    let mut mean = vec![0.0f32; n];
    for row in r.chunks_exact(n) {
        mean.iter_mut().zip(row).for_each(|(m, x)| *m += x);
    }
    mean.iter_mut().for_each(|m| *m /= rows as f32);
    let mut var = vec![0.0f32; n];
    for row in r.chunks_exact(n) {
        for ((v, x), m) in var.iter_mut().zip(row).zip(&mean) {
            *v += (x - m) * (x - m);
        }
    }
    var.iter_mut().for_each(|v| *v /= rows as f32);
    let inv: Vec<f32> = var
        .iter()
        .map(|v| 1.0 / (v + BN_EPS as f32).sqrt())
        .collect();
    let mut xhat = vec![0.0f32; r.len()];
    for (o, row) in xhat.chunks_exact_mut(n).zip(r.chunks_exact(n)) {
        for (((o, x), m), s) in o.iter_mut().zip(row).zip(&mean).zip(&inv) {
            *o = (x - m) * s;
        }
    }
    phi.propose_batch_stats(layer, mean, &var, rows);
    (xhat, inv)
}

/// Backward of BatchNorm with batch statistics: given ∂L/∂Y, returns
/// ∂L/∂R (before BatchNorm) and accumulates ∂L/∂γ, ∂L/∂β.
fn batch_norm_back(
    dy: &[f32],
    xhat: &[f32],
    inv: &[f32],
    gamma: &[f32],
    n: usize,
    dgamma: &mut [f32],
    dbeta: &mut [f32],
) -> Vec<f32> {
    let rows = (dy.len() / n) as f32;
    let (mut sum_dx, mut sum_dx_xhat) = (vec![0.0f32; n], vec![0.0f32; n]);
    for (d, x) in dy.chunks_exact(n).zip(xhat.chunks_exact(n)) {
        for j in 0..n {
            dgamma[j] += d[j] * x[j];
            dbeta[j] += d[j];
            let dx = d[j] * gamma[j];
            sum_dx[j] += dx;
            sum_dx_xhat[j] += dx * x[j];
        }
    }
    let mut dr = vec![0.0f32; dy.len()];
    for ((o, d), x) in dr
        .chunks_exact_mut(n)
        .zip(dy.chunks_exact(n))
        .zip(xhat.chunks_exact(n))
    {
        for j in 0..n {
            o[j] = inv[j] / rows * (rows * d[j] * gamma[j] - sum_dx[j] - x[j] * sum_dx_xhat[j]);
        }
    }
    dr
}

fn vec_of(t: &Tensor) -> Result<Vec<f32>> {
    Ok(t.flatten_all()?.to_vec1::<f32>()?)
}

fn tensor(v: Vec<f32>, rows: usize, cols: usize) -> Result<Tensor> {
    Ok(Tensor::from_vec(v, (rows, cols), &Device::Cpu)?)
}

/// Column sums of `(rows, n)` row-major `x`.
fn column_sums(x: &[f32], n: usize) -> Vec<f32> {
    let mut out = vec![0.0f32; n];
    for row in x.chunks_exact(n) {
        out.iter_mut().zip(row).for_each(|(o, v)| *o += v);
    }
    out
}

/// `x + bias` per row, then relu; returns (pre-activation, activation).
fn bias_relu(mut a: Vec<f32>, bias: &[f32]) -> (Vec<f32>, Vec<f32>) {
    let n = bias.len();
    for row in a.chunks_exact_mut(n) {
        row.iter_mut().zip(bias).for_each(|(x, b)| *x += b);
    }
    let r = a.iter().map(|x| x.max(0.0)).collect();
    (a, r)
}

/// One training pass over `x` `(3B, 768)` holding B triplets.
pub(crate) fn triplet_pass(phi: &Phi, x: &Tensor, triplets: usize, margin: f32) -> Result<Pass> {
    let rows = 3 * triplets;
    let p = |name: &str| phi.tensor(name);
    let v = |name: &str| -> Result<Vec<f32>> { vec_of(phi.tensor(name)?) };
    let (w1, w2, w3) = (p("l1.weight")?, p("l2.weight")?, p("l3.weight")?);
    let (g1, be1, g2, be2) = (
        v("bn1.weight")?,
        v("bn1.bias")?,
        v("bn2.weight")?,
        v("bn2.bias")?,
    );

    // Forward.
    let (a1, r1) = bias_relu(vec_of(&x.matmul(&w1.t()?)?)?, &v("l1.bias")?);
    let (xhat1, inv1) = batch_norm_train(phi, 0, &r1, HIDDEN_1);
    let mask = phi.dropout_mask(rows * HIDDEN_1);
    let mut d1 = xhat1.clone();
    for (row, mrow) in d1
        .chunks_exact_mut(HIDDEN_1)
        .zip(mask.chunks_exact(HIDDEN_1))
    {
        for j in 0..HIDDEN_1 {
            row[j] = (g1[j] * row[j] + be1[j]) * mrow[j];
        }
    }
    let d1 = tensor(d1, rows, HIDDEN_1)?;
    let (a2, r2) = bias_relu(vec_of(&d1.matmul(&w2.t()?)?)?, &v("l2.bias")?);
    let (xhat2, inv2) = batch_norm_train(phi, 1, &r2, HIDDEN_2);
    let mut y2 = xhat2.clone();
    for row in y2.chunks_exact_mut(HIDDEN_2) {
        for j in 0..HIDDEN_2 {
            row[j] = g2[j] * row[j] + be2[j];
        }
    }
    let y2 = tensor(y2, rows, HIDDEN_2)?;
    let b3 = v("l3.bias")?;
    let mut z = vec_of(&y2.matmul(&w3.t()?)?)?;
    for row in z.chunks_exact_mut(LATENT_DIM) {
        row.iter_mut()
            .zip(&b3)
            .for_each(|(x, b)| *x = (*x + b).tanh());
    }

    // L₃ and ∂L₃/∂Z.
    let zr = |i: usize| &z[i * LATENT_DIM..(i + 1) * LATENT_DIM];
    let mut dz = vec![0.0f32; z.len()];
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
    for (d, z) in dz.iter_mut().zip(&z) {
        *d *= 1.0 - z * z;
    }
    let db3 = column_sums(&dz, LATENT_DIM);
    let da3 = tensor(dz, rows, LATENT_DIM)?;
    let dw3 = vec_of(&da3.t()?.matmul(&y2)?)?;
    let dy2 = vec_of(&da3.matmul(w3)?)?;

    // BatchNorm 2, relu, layer 2.
    let (mut dg2, mut db2n) = (vec![0.0f32; HIDDEN_2], vec![0.0f32; HIDDEN_2]);
    let mut da2 = batch_norm_back(&dy2, &xhat2, &inv2, &g2, HIDDEN_2, &mut dg2, &mut db2n);
    da2.iter_mut()
        .zip(&a2)
        .for_each(|(d, a)| *d = if *a > 0.0 { *d } else { 0.0 });
    let db2 = column_sums(&da2, HIDDEN_2);
    let da2 = tensor(da2, rows, HIDDEN_2)?;
    let dw2 = vec_of(&da2.t()?.matmul(&d1)?)?;
    let mut dd1 = vec_of(&da2.matmul(w2)?)?;

    // Dropout, BatchNorm 1, relu, layer 1 (no gradient for the input).
    dd1.iter_mut().zip(&mask).for_each(|(d, m)| *d *= m);
    let (mut dg1, mut db1n) = (vec![0.0f32; HIDDEN_1], vec![0.0f32; HIDDEN_1]);
    let mut da1 = batch_norm_back(&dd1, &xhat1, &inv1, &g1, HIDDEN_1, &mut dg1, &mut db1n);
    da1.iter_mut()
        .zip(&a1)
        .for_each(|(d, a)| *d = if *a > 0.0 { *d } else { 0.0 });
    let db1 = column_sums(&da1, HIDDEN_1);
    let da1 = tensor(da1, rows, HIDDEN_1)?;
    let dw1 = vec_of(&da1.t()?.matmul(x)?)?;
    debug_assert_eq!(dw1.len(), HIDDEN_1 * INPUT_DIM);

    Ok(Pass {
        loss,
        grads: vec![dw1, db1, dw2, db2, dw3, db3, dg1, db1n, dg2, db2n],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    #[test]
    fn fused_gradients_equal_candle_autograd() {
        let b = 6;
        let mut rng = StdRng::seed_from_u64(3);
        let rows: Vec<f32> = (0..3 * b * INPUT_DIM)
            .map(|_| rng.random_range(-0.1f32..0.1))
            .collect();
        let x = Tensor::from_vec(rows, (3 * b, INPUT_DIM), &Device::Cpu).unwrap();
        // Two identical networks: the same seed draws the same dropout masks.
        let (fused_phi, candle_phi) = (Phi::new(5).unwrap(), Phi::new(5).unwrap());
        let pass = triplet_pass(&fused_phi, &x, b, 1.0).unwrap();

        let z = candle_phi.forward_t(&x, true).unwrap();
        let (a, p, n) = (
            z.narrow(0, 0, b).unwrap(),
            z.narrow(0, b, b).unwrap(),
            z.narrow(0, 2 * b, b).unwrap(),
        );
        let d_ap = (&a - &p).unwrap().sqr().unwrap().sum(1).unwrap();
        let d_an = (&a - &n).unwrap().sqr().unwrap().sum(1).unwrap();
        let loss = ((d_ap - d_an).unwrap() + 1.0)
            .unwrap()
            .relu()
            .unwrap()
            .mean_all()
            .unwrap();
        let expected = loss.to_scalar::<f32>().unwrap();
        assert!(expected > 0.0);
        assert!(
            (pass.loss - expected).abs() <= 1e-4 * expected.max(1.0),
            "{} vs {expected}",
            pass.loss
        );
        let grads = loss.backward().unwrap();
        for ((name, var), ours) in candle_phi.params().iter().zip(&pass.grads) {
            let theirs = vec_of(grads.get(var.as_tensor()).unwrap()).unwrap();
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
