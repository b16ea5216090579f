//! `sil embed`: sentences in (one per line), JSON lines out.

use super::{load_embedder, EmbedModel};
use anyhow::{Context, Result};
use clap::Args;
use serde::Serialize;
use std::io::{Read, Write};
use std::path::PathBuf;

/// Arguments of `sil embed`.
#[derive(Debug, Args)]
pub struct EmbedArgs {
    /// Which embedding model.
    #[arg(long, value_enum, default_value = "mpnet")]
    model: EmbedModel,
    /// Read sentences from this file instead of standard input.
    #[arg(long)]
    file: Option<PathBuf>,
    /// Also print the token ids fed to the transformer.
    #[arg(long)]
    ids: bool,
}

#[derive(Serialize)]
struct Line<'a> {
    text: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    input_ids: Option<&'a [u32]>,
    embedding: &'a [f32],
}

/// Splits input into lines (a final newline ends the last line, `\r\n` counts
/// as a newline), refusing invalid UTF-8 with the line number.
pub fn split_lines(bytes: &[u8]) -> Result<Vec<&str>> {
    let body = bytes.strip_suffix(b"\n").unwrap_or(bytes);
    if bytes.is_empty() {
        return Ok(Vec::new());
    }
    body.split(|&b| b == b'\n')
        .enumerate()
        .map(|(i, line)| {
            let line = line.strip_suffix(b"\r").unwrap_or(line);
            std::str::from_utf8(line).map_err(|e| {
                anyhow::anyhow!(
                    "line {} is not valid UTF-8 (byte {} of the line)",
                    i + 1,
                    e.valid_up_to() + 1
                )
            })
        })
        .collect()
}

/// Sentences embedded per call, so huge inputs stream out in pieces.
const CHUNK: usize = 256;

/// Runs `sil embed`.
pub fn run(args: EmbedArgs) -> Result<()> {
    let mut bytes = Vec::new();
    match &args.file {
        Some(path) => {
            bytes =
                std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
        }
        None => {
            std::io::stdin()
                .read_to_end(&mut bytes)
                .context("cannot read standard input")?;
        }
    }
    let lines = split_lines(&bytes)?;
    let store = sil_models::ModelStore::from_env()?;
    let embedder = load_embedder(args.model, &store)?;
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    for chunk in lines.chunks(CHUNK) {
        let embeddings = embedder.embed(chunk)?;
        let ids = if args.ids {
            Some(embedder.token_ids(chunk)?)
        } else {
            None
        };
        for (i, (text, e)) in chunk.iter().zip(&embeddings).enumerate() {
            let line = Line {
                text,
                input_ids: ids.as_ref().map(|ids| ids[i].as_slice()),
                embedding: e.as_slice(),
            };
            serde_json::to_writer(&mut out, &line)?;
            out.write_all(b"\n")?;
        }
    }
    out.flush()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_split_and_invalid_utf8_names_the_line() {
        assert_eq!(split_lines(b"a\nb\r\n").unwrap(), vec!["a", "b"]);
        assert_eq!(split_lines(b"a\n\nb").unwrap(), vec!["a", "", "b"]);
        assert!(split_lines(b"").unwrap().is_empty());
        assert_eq!(split_lines(b"\n").unwrap(), vec![""]);
        let err = split_lines(b"ok\nfine\nbad \xff here\n").unwrap_err();
        assert!(err.to_string().contains("line 3"), "{err}");
    }
}
