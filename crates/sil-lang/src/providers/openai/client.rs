//! The chat-completions client and its `Interpreter`.

use super::breaker::Breaker;
use super::OpenAiConfig;
use crate::providers::accept;
use crate::providers::prompt::{extract_json, reask_message, system_prompt, user_message};
use crate::{Candidate, Context, Error, Interpreter, Result, Sampling, Utterance};
use serde_json::{json, Value};
use sil_core::plan::plan_schema;
use std::sync::atomic::{AtomicU8, Ordering};
use std::time::Duration;

/// How structured output is asked for (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Dialect {
    Schema = 0,
    ObjectWithSchema = 1,
    Object = 2,
}

impl Dialect {
    fn from_u8(v: u8) -> Self {
        match v {
            0 => Self::Schema,
            1 => Self::ObjectWithSchema,
            _ => Self::Object,
        }
    }

    fn next(self) -> Option<Self> {
        match self {
            Self::Schema => Some(Self::ObjectWithSchema),
            Self::ObjectWithSchema => Some(Self::Object),
            Self::Object => None,
        }
    }

    fn response_format(self, schema: &Value) -> Value {
        match self {
            Self::Schema => json!({
                "type": "json_schema",
                "json_schema": {"name": "plan", "schema": schema}
            }),
            Self::ObjectWithSchema => json!({"type": "json_object", "schema": schema}),
            Self::Object => json!({"type": "json_object"}),
        }
    }
}

/// What one request gave.
enum Reply {
    Content(String),
    /// The server refused this dialect's `response_format`.
    DialectRefused(String),
}

/// An interpreter backed by an OpenAI-compatible chat-completions server.
pub struct OpenAiInterpreter {
    config: OpenAiConfig,
    agent: ureq::Agent,
    schema: Value,
    dialect: AtomicU8,
    breaker: Breaker,
}

impl std::fmt::Debug for OpenAiInterpreter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("OpenAiInterpreter")
            .field("config", &self.config)
            .finish_non_exhaustive()
    }
}

impl OpenAiInterpreter {
    /// A client for `config` (no request is made yet).
    pub fn new(config: OpenAiConfig) -> Result<Self> {
        if config.base_url.trim().is_empty() || config.model.trim().is_empty() {
            return Err(Error::Config(
                "the LLM server needs a base URL and a model name".into(),
            ));
        }
        // HTTPS through rustls on ring; a provider installed earlier stays.
        // rustls deprecates ring's provider for lacking post-quantum key
        // exchange; aws-lc-rs, which has it, needs cmake to build.
        #[allow(deprecated)]
        let _ = rustls::crypto::ring::default_provider().install_default();
        let tls = ureq::tls::TlsConfig::builder()
            .provider(ureq::tls::TlsProvider::Rustls)
            .root_certs(ureq::tls::RootCerts::WebPki)
            .build();
        let agent: ureq::Agent = ureq::Agent::config_builder()
            .timeout_connect(Some(config.connect_timeout))
            .timeout_global(Some(config.timeout + config.connect_timeout))
            .http_status_as_error(false)
            .tls_config(tls)
            .build()
            .into();
        Ok(Self {
            breaker: Breaker::new(config.cooldown, config.cooldown.saturating_mul(10)),
            config,
            agent,
            schema: plan_schema(),
            dialect: AtomicU8::new(Dialect::Schema as u8),
        })
    }

    /// The configuration.
    pub fn config(&self) -> &OpenAiConfig {
        &self.config
    }

    fn backend(&self, detail: impl Into<String>) -> Error {
        Error::Backend {
            backend: self.name(),
            detail: detail.into(),
        }
    }

    /// One POST with retries and exponential back-off for failures that may pass.
    fn post(&self, body: &Value) -> Result<(u16, String)> {
        let url = format!(
            "{}/chat/completions",
            self.config.base_url.trim_end_matches('/')
        );
        let mut wait = self.config.backoff;
        let mut attempt = 0;
        loop {
            let mut req = self
                .agent
                .post(&url)
                .header("Content-Type", "application/json");
            if let Some(key) = &self.config.api_key {
                req = req.header("Authorization", &format!("Bearer {key}"));
            }
            let outcome = req.send_json(body).and_then(|mut r| {
                let status = r.status().as_u16();
                // A body cut short (a timeout while it trickles) is a failure.
                let text = r.body_mut().read_to_string()?;
                Ok((status, text))
            });
            let transient = match &outcome {
                Ok((status, _)) => matches!(status, 429 | 502 | 503 | 504),
                // A timeout would cost the turn its time again.
                Err(ureq::Error::Timeout(_)) => false,
                Err(_) => true,
            };
            if !transient || attempt >= self.config.retries {
                return outcome.map_err(|e| self.backend(format!("{url}: {e}")));
            }
            attempt += 1;
            tracing::debug!("LLM request failed (attempt {attempt}); retrying in {wait:?}");
            std::thread::sleep(wait);
            wait = wait.saturating_mul(2).min(Duration::from_secs(8));
        }
    }

    fn request(&self, messages: &[Value], sampling: Sampling, dialect: Dialect) -> Result<Reply> {
        let body = json!({
            "model": self.config.model,
            "messages": messages,
            "temperature": sampling.temperature,
            "seed": sampling.seed % (1 << 31),
            "max_tokens": self.config.max_tokens,
            "response_format": dialect.response_format(&self.schema),
        });
        let (status, text) = self.post(&body)?;
        if !(200..300).contains(&status) {
            let detail: String = text.chars().take(300).collect();
            let about_format = ["response_format", "json_schema", "schema", "grammar"]
                .iter()
                .any(|w| text.contains(w));
            let refused = status == 500 || (matches!(status, 400 | 422) && about_format);
            if refused && dialect.next().is_some() {
                return Ok(Reply::DialectRefused(format!("HTTP {status}: {detail}")));
            }
            return Err(self.backend(format!("HTTP {status}: {detail}")));
        }
        let v: Value = serde_json::from_str(&text)
            .map_err(|e| self.backend(format!("the answer is not JSON ({e})")))?;
        let content = v["choices"][0]["message"]["content"]
            .as_str()
            .ok_or_else(|| self.backend("the answer has no choices[0].message.content"))?;
        Ok(Reply::Content(content.to_string()))
    }

    /// One chat completion, finding the server's structured-output dialect on first use.
    fn chat(&self, messages: &[Value], sampling: Sampling) -> Result<String> {
        let mut dialect = Dialect::from_u8(self.dialect.load(Ordering::Relaxed));
        loop {
            match self.request(messages, sampling, dialect)? {
                Reply::Content(c) => {
                    self.dialect.store(dialect as u8, Ordering::Relaxed);
                    return Ok(c);
                }
                Reply::DialectRefused(why) => {
                    let Some(next) = dialect.next() else {
                        return Err(self.backend(why));
                    };
                    tracing::info!(
                        "LLM server refused {dialect:?} structured output ({why}); trying {next:?}"
                    );
                    dialect = next;
                }
            }
        }
    }

    /// The dialect in use ("json_schema", "json_object+schema", "json_object").
    pub fn dialect(&self) -> &'static str {
        match Dialect::from_u8(self.dialect.load(Ordering::Relaxed)) {
            Dialect::Schema => "json_schema",
            Dialect::ObjectWithSchema => "json_object+schema",
            Dialect::Object => "json_object",
        }
    }
}

impl Interpreter for OpenAiInterpreter {
    fn name(&self) -> String {
        format!("openai:{}", self.config.model)
    }

    fn interpret(&self, x: &Utterance, ctx: &Context, sampling: Sampling) -> Result<Candidate> {
        self.breaker
            .admit()
            .map_err(|why| self.backend(why.to_string()))?;
        let answer = self.ask(x, ctx, sampling);
        match &answer {
            Err(Error::Backend { detail, .. }) => self.breaker.failure(detail),
            _ => self.breaker.success(),
        }
        answer
    }

    fn is_remote(&self) -> bool {
        true
    }
}

impl OpenAiInterpreter {
    /// Asks for a plan, and once more with the reason when the answer is
    /// not a valid, grounded plan.
    fn ask(&self, x: &Utterance, ctx: &Context, sampling: Sampling) -> Result<Candidate> {
        let mut messages = vec![
            json!({"role": "system", "content": system_prompt(ctx, &self.schema)}),
            json!({"role": "user", "content": user_message(x.text())}),
        ];
        let mut reason = String::new();
        for attempt in 1..=2u32 {
            let answer = self.chat(&messages, sampling)?;
            match accept(extract_json(&answer), x.text(), ctx) {
                Ok(plan) => return Ok(Candidate::new(plan, 0.0)),
                Err(e) => {
                    reason = e.to_string();
                    tracing::debug!("invalid plan from the LLM (attempt {attempt}): {reason}");
                    messages.push(json!({"role": "assistant", "content": answer}));
                    messages.push(json!({"role": "user", "content": reask_message(&reason)}));
                }
            }
        }
        Err(Error::InvalidAnswer {
            backend: self.name(),
            attempts: 2,
            detail: reason,
        })
    }
}
