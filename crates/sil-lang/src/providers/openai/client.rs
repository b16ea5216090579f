//! The chat-completions client and its `Interpreter`.

use super::breaker::Breaker;
use super::dialect::{self, Known, Request, StructuredOutput};
use super::OpenAiConfig;
use crate::providers::accept;
use crate::providers::prompt::{extract_json, reask_message, system_prompt, user_message};
use crate::{Candidate, Context, Error, Interpreter, Result, Sampling, Utterance};
use serde_json::{json, Value};
use sil_core::plan::plan_schema;
use std::sync::Arc;
use std::time::{Duration, Instant};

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
    /// The schema as GBNF, for servers that take a `grammar`.
    grammar: String,
    /// The form of structured output the server takes, shared by every
    /// interpreter of the process asking the same server.
    known: Arc<Known>,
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
        let schema = plan_schema();
        Ok(Self {
            breaker: Breaker::new(config.cooldown, config.cooldown.saturating_mul(10)),
            known: Known::of(&config.base_url),
            grammar: super::gbnf::gbnf(&schema),
            schema,
            config,
            agent,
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

    fn request(
        &self,
        messages: &[Value],
        sampling: Sampling,
        dialect: StructuredOutput,
    ) -> Result<Reply> {
        let request = Request {
            model: &self.config.model,
            messages,
            sampling,
            max_tokens: self.config.max_tokens,
            schema: &self.schema,
            grammar: &self.grammar,
        };
        let (status, text) = self.post(&dialect::body(&request, dialect))?;
        if !(200..300).contains(&status) {
            let detail: String = text.chars().take(300).collect();
            if dialect::is_refusal(status, &text) && dialect.next().is_some() {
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

    /// One chat completion in the server's form of structured output. The
    /// first request to a server finds the form, trying
    /// [`StructuredOutput::ORDER`], while every other request to it waits;
    /// a refused form is no failure of the server (the breaker never hears
    /// of it).
    fn chat(&self, messages: &[Value], sampling: Sampling) -> Result<String> {
        // A form the server took before that now fails is a failure of
        // the server (an HTTP 500 there is no refusal).
        let in_form = |d: StructuredOutput| match self.request(messages, sampling, d)? {
            Reply::Content(c) => Ok(c),
            Reply::DialectRefused(why) => Err(self.backend(why)),
        };
        let form = self.config.structured_output.or(self.known.lock().form);
        if let Some(d) = form {
            return in_form(d);
        }
        let waited_from = Instant::now();
        let mut entry = self.known.lock();
        if let Some((at, why)) = &entry.failed {
            if *at >= waited_from {
                // The request that held the entry found the server failing.
                return Err(self.backend(why.clone()));
            }
        }
        if let Some(d) = entry.form {
            // Found by another request meanwhile.
            drop(entry);
            return in_form(d);
        }
        let mut dialect = StructuredOutput::ORDER[0];
        loop {
            let reply = match self.request(messages, sampling, dialect) {
                Ok(r) => r,
                Err(e) => {
                    let why = match &e {
                        Error::Backend { detail, .. } => detail.clone(),
                        other => other.to_string(),
                    };
                    entry.failed = Some((Instant::now(), why));
                    return Err(e);
                }
            };
            match reply {
                Reply::Content(c) => {
                    entry.form = Some(dialect);
                    entry.failed = None;
                    return Ok(c);
                }
                Reply::DialectRefused(why) => {
                    let Some(next) = dialect.next() else {
                        return Err(self.backend(why));
                    };
                    tracing::info!(
                        "LLM server refused {} structured output ({why}); trying {}",
                        dialect.name(),
                        next.name()
                    );
                    dialect = next;
                }
            }
        }
    }

    /// The form of structured output in use: the configured one, or the
    /// one the server took, once known.
    pub fn structured_output(&self) -> Option<StructuredOutput> {
        self.config.structured_output.or(self.known.lock().form)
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
