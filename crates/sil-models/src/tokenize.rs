//! Tokenization as sentence-transformers does it: the model's `tokenizer.json`
//! with its baked-in `Fixed(128)` padding removed and truncation set to the
//! model's `max_seq_length` (both files ship `truncation: 128`, which would cut
//! long sentences wrongly).

use crate::{Error, Result};
use std::path::Path;
use tokenizers::{Tokenizer, TruncationParams};

/// A tokenizer that yields unpadded token ids truncated to `max_seq_length`
/// (special tokens included).
pub struct SentenceTokenizer {
    inner: Tokenizer,
    max_seq_length: usize,
}

impl std::fmt::Debug for SentenceTokenizer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SentenceTokenizer")
            .field("max_seq_length", &self.max_seq_length)
            .finish_non_exhaustive()
    }
}

impl SentenceTokenizer {
    /// Loads `tokenizer.json`, truncating at `max_seq_length` and never padding.
    pub fn from_file(path: &Path, max_seq_length: usize) -> Result<Self> {
        let mut inner = Tokenizer::from_file(path).map_err(|e| Error::BadModelFile {
            path: path.to_path_buf(),
            detail: e.to_string(),
        })?;
        inner
            .with_truncation(Some(TruncationParams {
                max_length: max_seq_length,
                ..Default::default()
            }))
            .map_err(|e| Error::Tokenizer(e.to_string()))?;
        inner.with_padding(None);
        Ok(Self {
            inner,
            max_seq_length,
        })
    }

    /// The truncation length, special tokens included.
    pub fn max_seq_length(&self) -> usize {
        self.max_seq_length
    }

    /// Token ids of each text, with the model's special tokens.
    pub fn encode_batch(&self, texts: &[&str]) -> Result<Vec<Vec<u32>>> {
        texts
            .iter()
            .map(|t| {
                self.inner
                    .encode(*t, true)
                    .map(|e| e.get_ids().to_vec())
                    .map_err(|e| Error::Tokenizer(e.to_string()))
            })
            .collect()
    }
}
