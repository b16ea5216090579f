//! A deterministic embedder for other crates' unit tests (feature `test-utils`).

use crate::{Embedder, Embedding, Result};

/// Embeds text by hashing its lower-cased words into buckets (a bag of words),
/// then L2-normalising. Sentences that share words get a positive cosine;
/// the same text always gets the same vector. It knows nothing of meaning:
/// use it only where a test needs *some* stable embedding, never to test
/// anything semantic.
#[derive(Debug, Clone)]
pub struct HashEmbedder {
    dim: usize,
}

impl HashEmbedder {
    /// An embedder of dimension `dim` (at least 1).
    pub fn new(dim: usize) -> Self {
        Self { dim: dim.max(1) }
    }

    fn embed_text(&self, text: &str) -> Result<Embedding> {
        let mut v = vec![0.0f32; self.dim];
        for word in text
            .split(|c: char| !c.is_alphanumeric())
            .filter(|w| !w.is_empty())
        {
            let h = fnv1a(&word.to_lowercase());
            let bucket = (h % self.dim as u64) as usize;
            let sign = if (h >> 63) == 0 { 1.0 } else { -1.0 };
            v[bucket] += sign;
        }
        let n = crate::embedding::dot(&v, &v).sqrt();
        if n > 0.0 {
            v.iter_mut().for_each(|x| *x /= n);
        } else {
            v[0] = 1.0;
        }
        Embedding::new(v)
    }
}

fn fnv1a(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

impl Embedder for HashEmbedder {
    fn embed(&self, texts: &[&str]) -> Result<Vec<Embedding>> {
        texts.iter().map(|t| self.embed_text(t)).collect()
    }

    fn dim(&self) -> usize {
        self.dim
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_text_same_vector_and_shared_words_are_similar() {
        let e = HashEmbedder::new(64);
        let a = e.embed_one("go to the kitchen").unwrap();
        let b = e.embed_one("Go to the KITCHEN").unwrap();
        let c = e.embed_one("kitchen please").unwrap();
        assert_eq!(a, b);
        assert!((a.norm() - 1.0).abs() < 1e-6);
        assert!(a.cosine(&c).unwrap() > 0.0);
        assert_eq!(e.embed_one("").unwrap().dim(), 64);
    }
}
