//! The forms of structured output servers accept, the request body of
//! each, and which one each server took, remembered for the process.

use crate::Sampling;
use serde_json::{json, Value};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Instant;

/// How structured output is asked for: the forms servers accept.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StructuredOutput {
    /// OpenAI's `response_format: {"type": "json_schema", …}` (OpenAI,
    /// vLLM, llama.cpp's own server, Ollama ≥ 0.5).
    Schema,
    /// `{"type": "json_object", "schema": …}`: llama-cpp-python's server,
    /// which answers HTTP 500 to the first.
    ObjectWithSchema,
    /// A GBNF `grammar` generated from the schema: llama.cpp's servers.
    Grammar,
    /// Plain `{"type": "json_object"}`, the schema in the prompt only.
    Object,
}

impl StructuredOutput {
    /// The order a new server is asked in.
    pub(crate) const ORDER: [StructuredOutput; 4] = [
        StructuredOutput::Schema,
        StructuredOutput::ObjectWithSchema,
        StructuredOutput::Grammar,
        StructuredOutput::Object,
    ];

    /// Its name in settings and reports ("json_schema", …).
    pub fn name(self) -> &'static str {
        match self {
            Self::Schema => "json_schema",
            Self::ObjectWithSchema => "json_object+schema",
            Self::Grammar => "grammar",
            Self::Object => "json_object",
        }
    }

    /// The form named `name` (see [`StructuredOutput::name`]).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ORDER.into_iter().find(|d| d.name() == name.trim())
    }

    /// The form tried after this one is refused.
    pub(crate) fn next(self) -> Option<Self> {
        let i = Self::ORDER.iter().position(|d| *d == self)?;
        Self::ORDER.get(i + 1).copied()
    }
}

/// What a request asks besides its dialect.
pub(crate) struct Request<'a> {
    pub(crate) model: &'a str,
    pub(crate) messages: &'a [Value],
    pub(crate) sampling: Sampling,
    pub(crate) max_tokens: u32,
    /// The plan's JSON Schema.
    pub(crate) schema: &'a Value,
    /// The same schema as GBNF.
    pub(crate) grammar: &'a str,
}

/// The chat-completions body of `r` in `dialect`.
pub(crate) fn body(r: &Request<'_>, dialect: StructuredOutput) -> Value {
    let mut body = json!({
        "model": r.model,
        "messages": r.messages,
        "temperature": r.sampling.temperature,
        "seed": r.sampling.seed % (1 << 31),
        "max_tokens": r.max_tokens,
    });
    match dialect {
        StructuredOutput::Schema => {
            body["response_format"] = json!({
                "type": "json_schema",
                "json_schema": {"name": "plan", "schema": r.schema}
            });
        }
        StructuredOutput::ObjectWithSchema => {
            body["response_format"] = json!({"type": "json_object", "schema": r.schema});
        }
        StructuredOutput::Grammar => body["grammar"] = json!(r.grammar),
        StructuredOutput::Object => body["response_format"] = json!({"type": "json_object"}),
    }
    body
}

/// Whether an HTTP failure (`status`, body `text`) is a refusal of the
/// request's form of structured output rather than a failure of the
/// server: llama-cpp-python answers an unknown `response_format` with 500,
/// others with 400 or 422 naming the field.
pub(crate) fn is_refusal(status: u16, text: &str) -> bool {
    let about_format = ["response_format", "json_schema", "schema", "grammar"]
        .iter()
        .any(|w| text.contains(w));
    status == 500 || (matches!(status, 400 | 422) && about_format)
}

/// The form a server took, found once per server and process: every
/// interpreter and ensemble member asking the same base URL shares it, and
/// while one request finds it the others wait, so a server refuses a form
/// at most once.
#[derive(Debug, Default)]
pub(crate) struct Known(Mutex<Entry>);

/// What is known of one server.
#[derive(Debug, Default)]
pub(crate) struct Entry {
    /// The form it takes, once found.
    pub(crate) form: Option<StructuredOutput>,
    /// When a request finding the form last failed (not refused), and
    /// why: the requests that waited meanwhile fail with it instead of
    /// asking a server that is down one after another.
    pub(crate) failed: Option<(Instant, String)>,
}

impl Known {
    /// The entry of the server at `base_url`.
    pub(crate) fn of(base_url: &str) -> Arc<Known> {
        static SERVERS: OnceLock<Mutex<HashMap<String, Arc<Known>>>> = OnceLock::new();
        let mut servers = SERVERS
            .get_or_init(Default::default)
            .lock()
            .unwrap_or_else(|e| e.into_inner());
        servers
            .entry(base_url.trim_end_matches('/').to_string())
            .or_default()
            .clone()
    }

    /// The server's entry, locked.
    pub(crate) fn lock(&self) -> std::sync::MutexGuard<'_, Entry> {
        self.0.lock().unwrap_or_else(|e| e.into_inner())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request<'a>(messages: &'a [Value], schema: &'a Value) -> Request<'a> {
        Request {
            model: "qwen",
            messages,
            sampling: Sampling {
                temperature: 0.3,
                seed: (1 << 31) + 7,
            },
            max_tokens: 256,
            schema,
            grammar: "root ::= \"{}\"",
        }
    }

    #[test]
    fn each_form_of_structured_output_has_its_own_request_body() {
        let messages = [json!({"role": "user", "content": "go to the kitchen"})];
        let schema = json!({"type": "object"});
        let r = request(&messages, &schema);
        let common = |b: &Value| {
            assert_eq!(b["model"], "qwen");
            assert_eq!(b["messages"], json!(messages));
            assert_eq!(b["seed"], 7);
            assert_eq!(b["max_tokens"], 256);
            assert!((b["temperature"].as_f64().unwrap() - 0.3).abs() < 1e-6);
        };
        let b = body(&r, StructuredOutput::Schema);
        common(&b);
        assert_eq!(
            b["response_format"],
            json!({"type": "json_schema", "json_schema": {"name": "plan", "schema": schema}})
        );
        assert!(b.get("grammar").is_none());
        let b = body(&r, StructuredOutput::ObjectWithSchema);
        common(&b);
        assert_eq!(
            b["response_format"],
            json!({"type": "json_object", "schema": schema})
        );
        let b = body(&r, StructuredOutput::Grammar);
        common(&b);
        assert_eq!(b["grammar"], "root ::= \"{}\"");
        assert!(b.get("response_format").is_none());
        let b = body(&r, StructuredOutput::Object);
        common(&b);
        assert_eq!(b["response_format"], json!({"type": "json_object"}));
    }

    #[test]
    fn forms_are_tried_in_order_and_a_refusal_is_told_from_a_failure() {
        let mut d = StructuredOutput::ORDER[0];
        let mut names = vec![d.name()];
        while let Some(n) = d.next() {
            names.push(n.name());
            d = n;
        }
        assert_eq!(
            names,
            [
                "json_schema",
                "json_object+schema",
                "grammar",
                "json_object"
            ]
        );
        for d in StructuredOutput::ORDER {
            assert_eq!(StructuredOutput::from_name(d.name()), Some(d));
        }
        assert_eq!(StructuredOutput::from_name("gbnf"), None);
        assert!(is_refusal(500, "Internal Server Error"));
        assert!(is_refusal(
            400,
            "{\"error\": \"response_format.type must be text or json_object\"}"
        ));
        assert!(!is_refusal(400, "{\"error\": \"context length exceeded\"}"));
        assert!(!is_refusal(
            401,
            "invalid api key, see response_format docs"
        ));
    }

    #[test]
    fn one_entry_per_server_whatever_the_trailing_slash() {
        let a = Known::of("http://127.0.0.1:1/v1");
        let b = Known::of("http://127.0.0.1:1/v1/");
        a.lock().form = Some(StructuredOutput::Grammar);
        assert_eq!(b.lock().form, Some(StructuredOutput::Grammar));
        assert_eq!(Known::of("http://127.0.0.1:2/v1").lock().form, None);
    }
}
