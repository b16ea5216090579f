//! Any OpenAI-compatible chat-completions server (OpenAI, Ollama,
//! llama.cpp, vLLM, DeepSeek, …).
//!
//! Settings come from [`OpenAiConfig`], with environment overrides
//! [`SIL_LLM_URL`], [`SIL_LLM_MODEL`], [`SIL_LLM_API_KEY`] (or
//! `OPENAI_API_KEY`) and [`SIL_LLM_TIMEOUT_S`]. The API key is sent as a
//! bearer token and never printed (`Debug` shows `***`).
//!
//! Structured output: servers speak different dialects, tried in this
//! order and remembered once one works — OpenAI's
//! `response_format: {"type": "json_schema", …}`; llama.cpp's
//! `{"type": "json_object", "schema": …}` (llama-cpp-python answers HTTP 500
//! to the first); plain `{"type": "json_object"}`. Whatever the dialect,
//! the answer is validated against the schema; an invalid one is re-asked
//! once, then it is an error.

mod client;

pub use client::OpenAiInterpreter;

use std::time::Duration;

/// Base URL of the server (e.g. `http://127.0.0.1:8080/v1`).
pub const SIL_LLM_URL: &str = "SIL_LLM_URL";
/// Model name.
pub const SIL_LLM_MODEL: &str = "SIL_LLM_MODEL";
/// API key (falls back to `OPENAI_API_KEY`).
pub const SIL_LLM_API_KEY: &str = "SIL_LLM_API_KEY";
/// Request timeout in seconds.
pub const SIL_LLM_TIMEOUT_S: &str = "SIL_LLM_TIMEOUT_S";

/// How to reach the server.
#[derive(Clone)]
pub struct OpenAiConfig {
    /// Base URL up to and including `/v1`.
    pub base_url: String,
    /// Model name.
    pub model: String,
    /// Bearer token, if the server needs one.
    pub api_key: Option<String>,
    /// Timeout of one request.
    pub timeout: Duration,
    /// Attempts after the first for connection failures, timeouts, 429 and 5xx.
    pub retries: u32,
    /// Wait before the first retry; doubled for each further one.
    pub backoff: Duration,
    /// Most tokens in an answer.
    pub max_tokens: u32,
}

impl std::fmt::Debug for OpenAiConfig {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("OpenAiConfig")
            .field("base_url", &self.base_url)
            .field("model", &self.model)
            .field("api_key", &self.api_key.as_ref().map(|_| "***"))
            .field("timeout", &self.timeout)
            .field("retries", &self.retries)
            .field("backoff", &self.backoff)
            .field("max_tokens", &self.max_tokens)
            .finish()
    }
}

impl Default for OpenAiConfig {
    fn default() -> Self {
        Self {
            base_url: "https://api.openai.com/v1".into(),
            model: "gpt-4o".into(),
            api_key: None,
            timeout: Duration::from_secs(30),
            retries: 2,
            backoff: Duration::from_millis(500),
            max_tokens: 512,
        }
    }
}

impl OpenAiConfig {
    /// The defaults with the environment's overrides applied.
    pub fn from_env() -> Self {
        let mut c = Self::default();
        let var = |k: &str| std::env::var(k).ok().filter(|v| !v.trim().is_empty());
        if let Some(u) = var(SIL_LLM_URL) {
            c.base_url = u.trim_end_matches('/').to_string();
        }
        if let Some(m) = var(SIL_LLM_MODEL) {
            c.model = m;
        }
        c.api_key = var(SIL_LLM_API_KEY).or_else(|| var("OPENAI_API_KEY"));
        if let Some(t) = var(SIL_LLM_TIMEOUT_S).and_then(|t| t.parse::<f64>().ok()) {
            if t.is_finite() && t > 0.0 {
                c.timeout = Duration::from_secs_f64(t);
            }
        }
        c
    }
}
