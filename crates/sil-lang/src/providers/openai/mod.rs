//! Any OpenAI-compatible chat-completions server (OpenAI, Ollama,
//! llama.cpp, vLLM, DeepSeek, …).
//!
//! Settings come from [`OpenAiConfig`], with environment overrides
//! [`SIL_LLM_URL`], [`SIL_LLM_MODEL`], [`SIL_LLM_API_KEY`] (or
//! `OPENAI_API_KEY`), [`SIL_LLM_TIMEOUT_S`], [`SIL_LLM_COOLDOWN_S`] and
//! [`SIL_LLM_STRUCTURED_OUTPUT`]. The
//! API key is sent as a bearer token and never printed (`Debug` shows `***`).
//!
//! Sized for a turn: connecting may take 3 s and an answer 20 s (an 8B model
//! on a laptop GPU answers a plan in a few seconds). Only failures that may
//! pass at once are retried (a refused or reset connection, HTTP 429, 502,
//! 503, 504) — never a timeout, which would cost the turn its time again.
//! A server that failed is skipped for 30 s, doubled for each further
//! failure up to 5 min, and then probed by one request (a circuit breaker):
//! meanwhile the rules interpreter answers at once, and the interpretation
//! says so.
//!
//! Structured output: servers accept different forms, tried in this order
//! the first time a process asks a server and remembered for that server
//! (every interpreter and ensemble member asking it shares what was found;
//! the others wait while the first request finds it, so a form is refused
//! at most once per server): OpenAI's `response_format: {"type":
//! "json_schema", …}` (OpenAI, vLLM, llama.cpp's server, Ollama ≥ 0.5);
//! llama-cpp-python's `{"type": "json_object", "schema": …}` (it answers
//! HTTP 500 to the first); a GBNF `grammar` generated from the plan schema
//! (llama.cpp's servers); plain `{"type": "json_object"}`. A refused form
//! is not a failure of the server: the circuit breaker counts only
//! failures of a request in a form the server takes. Whatever the form,
//! the answer is validated against the schema; an invalid one is re-asked
//! once, then it is an error. (Ollama's native `format` field belongs to
//! its own `/api/chat`, which this client does not speak; its
//! OpenAI-compatible endpoint takes `json_schema`.)

mod breaker;
mod client;
mod dialect;
mod gbnf;

pub use client::OpenAiInterpreter;
pub use dialect::StructuredOutput;

use std::time::Duration;

/// Base URL of the server (e.g. `http://127.0.0.1:8080/v1`).
pub const SIL_LLM_URL: &str = "SIL_LLM_URL";
/// Model name.
pub const SIL_LLM_MODEL: &str = "SIL_LLM_MODEL";
/// API key (falls back to `OPENAI_API_KEY`).
pub const SIL_LLM_API_KEY: &str = "SIL_LLM_API_KEY";
/// Timeout of an answer in seconds.
pub const SIL_LLM_TIMEOUT_S: &str = "SIL_LLM_TIMEOUT_S";
/// Seconds a server that failed is skipped before it is asked again.
pub const SIL_LLM_COOLDOWN_S: &str = "SIL_LLM_COOLDOWN_S";
/// The form of structured output to use ([`StructuredOutput::name`]),
/// instead of finding the one the server takes.
pub const SIL_LLM_STRUCTURED_OUTPUT: &str = "SIL_LLM_STRUCTURED_OUTPUT";

/// How to reach the server.
#[derive(Clone)]
pub struct OpenAiConfig {
    /// Base URL up to and including `/v1`.
    pub base_url: String,
    /// Model name.
    pub model: String,
    /// Bearer token, if the server needs one.
    pub api_key: Option<String>,
    /// Timeout of one answer, from sending the request to its last byte.
    pub timeout: Duration,
    /// Timeout of connecting to the server.
    pub connect_timeout: Duration,
    /// Attempts after the first for refused or reset connections, 429,
    /// 502, 503 and 504 (never for a timeout).
    pub retries: u32,
    /// How long a server that failed is skipped (doubled for each further
    /// failure, at most 10×).
    pub cooldown: Duration,
    /// Wait before the first retry; doubled for each further one.
    pub backoff: Duration,
    /// Most tokens in an answer.
    pub max_tokens: u32,
    /// The form of structured output to ask in; `None` (the default):
    /// the one the server takes, found on the first request.
    pub structured_output: Option<StructuredOutput>,
}

impl std::fmt::Debug for OpenAiConfig {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("OpenAiConfig")
            .field("base_url", &self.base_url)
            .field("model", &self.model)
            .field("api_key", &self.api_key.as_ref().map(|_| "***"))
            .field("timeout", &self.timeout)
            .field("connect_timeout", &self.connect_timeout)
            .field("retries", &self.retries)
            .field("cooldown", &self.cooldown)
            .field("backoff", &self.backoff)
            .field("max_tokens", &self.max_tokens)
            .field("structured_output", &self.structured_output)
            .finish()
    }
}

impl Default for OpenAiConfig {
    fn default() -> Self {
        Self {
            base_url: "https://api.openai.com/v1".into(),
            model: "gpt-4o".into(),
            api_key: None,
            timeout: Duration::from_secs(20),
            connect_timeout: Duration::from_secs(3),
            retries: 2,
            cooldown: Duration::from_secs(30),
            backoff: Duration::from_millis(500),
            max_tokens: 512,
            structured_output: None,
        }
    }
}

impl OpenAiConfig {
    /// The defaults with the environment's overrides applied.
    pub fn from_env() -> Self {
        Self::default().overridden_by_env()
    }

    /// These settings with the environment's `SIL_LLM_*` variables (and
    /// `OPENAI_API_KEY`) in place of any that are set: the environment
    /// overrides a configuration file.
    pub fn overridden_by_env(self) -> Self {
        let mut c = self;
        let var = |k: &str| std::env::var(k).ok().filter(|v| !v.trim().is_empty());
        if let Some(u) = var(SIL_LLM_URL) {
            c.base_url = u.trim_end_matches('/').to_string();
        }
        if let Some(m) = var(SIL_LLM_MODEL) {
            c.model = m;
        }
        if let Some(key) = var(SIL_LLM_API_KEY).or_else(|| var("OPENAI_API_KEY")) {
            c.api_key = Some(key);
        }
        let seconds = |k: &str| {
            var(k)
                .and_then(|t| t.parse::<f64>().ok())
                .filter(|t| t.is_finite() && *t > 0.0 && *t < 1e6)
                .map(Duration::from_secs_f64)
        };
        if let Some(t) = seconds(SIL_LLM_TIMEOUT_S) {
            c.timeout = t;
        }
        if let Some(t) = seconds(SIL_LLM_COOLDOWN_S) {
            c.cooldown = t;
        }
        if let Some(form) = var(SIL_LLM_STRUCTURED_OUTPUT) {
            match StructuredOutput::from_name(&form) {
                Some(f) => c.structured_output = Some(f),
                None => tracing::warn!(
                    "{SIL_LLM_STRUCTURED_OUTPUT}={form:?} is no form of structured output (json_schema, json_object+schema, grammar, json_object); the server's own is found instead"
                ),
            }
        }
        c
    }
}
