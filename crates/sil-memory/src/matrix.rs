//! The episodes' latents φ(x_i) as one contiguous `f32` matrix, so that a
//! scan over the whole buffer is a tight loop over memory in order.
//!
//! Rows are stored L2-normalised (cosines become dot products) in a ring of
//! `capacity` slots: once full, a new row overwrites the oldest slot. Each
//! row is also kept as an int8 code with its scale and residual (`scan.rs`),
//! which large buffers scan instead of the `f32` rows.

use crate::scan::quantize_into;
use crate::{Error, Result};
use sil_core::EpisodeId;

/// A ring of unit rows with each row's episode id and ρ.
#[derive(Debug, Clone)]
pub struct LatentMatrix {
    dim: usize,
    capacity: usize,
    data: Vec<f32>,
    ids: Vec<EpisodeId>,
    rho: Vec<f32>,
    /// The rows' int8 codes, row-major like `data`.
    codes: Vec<i8>,
    /// Per row: the code's scale and the norm of its rounding residual.
    code_scale: Vec<f32>,
    code_residual: Vec<f32>,
    /// Slot the next row goes to.
    next: usize,
}

impl LatentMatrix {
    /// An empty matrix of `dim`-d rows holding at most `capacity` (≥ 1).
    pub fn new(dim: usize, capacity: usize) -> Self {
        Self {
            dim,
            capacity: capacity.max(1),
            data: Vec::new(),
            ids: Vec::new(),
            rho: Vec::new(),
            codes: Vec::new(),
            code_scale: Vec::new(),
            code_residual: Vec::new(),
            next: 0,
        }
    }

    /// Row dimension.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Rows held.
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    /// Whether no row is held.
    pub fn is_empty(&self) -> bool {
        self.ids.is_empty()
    }

    /// Whether the next push evicts the oldest row.
    pub fn is_full(&self) -> bool {
        self.ids.len() == self.capacity
    }

    /// The id the next push would evict, if full.
    pub fn oldest(&self) -> Option<EpisodeId> {
        self.is_full().then(|| self.ids[self.next])
    }

    /// Checks a vector for this matrix: dimension and finiteness.
    pub fn check(&self, v: &[f32], what: &'static str) -> Result<()> {
        if v.len() != self.dim {
            return Err(Error::Dimension {
                expected: self.dim,
                got: v.len(),
            });
        }
        if v.iter().any(|x| !x.is_finite()) {
            return Err(Error::NotFinite(what));
        }
        Ok(())
    }

    /// Appends a row (normalised here; a zero vector stays zero) and returns
    /// the id it evicted.
    pub fn push(&mut self, id: EpisodeId, latent: &[f32], rho: f32) -> Result<Option<EpisodeId>> {
        self.check(latent, "latent")?;
        let norm = sil_core::vector::norm(latent);
        let scale = if norm > 0.0 { 1.0 / norm } else { 0.0 };
        let slot = self.next;
        let d = self.dim;
        let evicted = if self.is_full() {
            let old = self.ids[slot];
            self.ids[slot] = id;
            self.rho[slot] = rho;
            Some(old)
        } else {
            self.ids.push(id);
            self.rho.push(rho);
            self.data.resize(self.data.len() + d, 0.0);
            self.codes.resize(self.codes.len() + d, 0);
            self.code_scale.push(0.0);
            self.code_residual.push(0.0);
            None
        };
        let row = &mut self.data[slot * d..(slot + 1) * d];
        row.iter_mut().zip(latent).for_each(|(r, x)| *r = x * scale);
        let (s, e) = quantize_into(row, &mut self.codes[slot * d..(slot + 1) * d]);
        self.code_scale[slot] = s;
        self.code_residual[slot] = e;
        self.next = (slot + 1) % self.capacity;
        Ok(evicted)
    }

    /// One row, by slot.
    pub(crate) fn row(&self, slot: usize) -> &[f32] {
        &self.data[slot * self.dim..(slot + 1) * self.dim]
    }

    /// The rows' codes: (codes, scales, residuals), slot order.
    pub(crate) fn codes(&self) -> (&[i8], &[f32], &[f32]) {
        (&self.codes, &self.code_scale, &self.code_residual)
    }

    /// (ids, ρ, rows) as parallel slices, slot order.
    pub(crate) fn parts(&self) -> (&[EpisodeId], &[f32], &[f32]) {
        (&self.ids, &self.rho, &self.data)
    }
}
