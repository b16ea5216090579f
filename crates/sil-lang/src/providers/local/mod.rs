//! SmolLM2-135M-Instruct on the CPU (DESIGN.md §7) with schema-constrained
//! decoding (`grammar`): every answer is JSON of the plan schema; the
//! members of an ensemble share the prompt's KV cache and differ in their
//! temperature and seed.
//!
//! The prompt is shorter than the network providers' (no schema digest:
//! the decoder enforces the schema), so that the 135M model spends its
//! context on the world and the examples.

mod grammar;

use crate::{Candidate, Context, Error, Interpreter, Result, Sampling, Utterance};
use grammar::{Decoder, Lm, TokenClasses};
use rand::SeedableRng;
use serde_json::Value;
use sil_core::plan::plan_schema;
use sil_models::smollm::{LlmSession, LocalLlm};
use std::sync::{Arc, Mutex};

/// The local LLM as an interpreter.
pub struct LocalInterpreter {
    llm: Arc<LocalLlm>,
    schema: Value,
    classes: TokenClasses,
    /// The last prompt and the session that has read it (members of one
    /// ensemble reuse it).
    prompt_cache: Mutex<Option<(String, LlmSession, Vec<f32>)>>,
}

struct SessionLm<'a> {
    session: LlmSession,
    llm: &'a LocalLlm,
}

impl Lm for SessionLm<'_> {
    fn feed(&mut self, tokens: &[u32]) -> Result<Vec<f32>> {
        self.session
            .feed(tokens)
            .map_err(|e| Error::Model(e.to_string()))
    }

    fn encode(&self, text: &str) -> Result<Vec<u32>> {
        self.llm
            .encode(text)
            .map_err(|e| Error::Model(e.to_string()))
    }
}

/// The chat prompt (SmolLM2's ChatML template) up to the answer's first
/// characters, which the decoder writes.
fn prompt(ctx: &Context, utterance: &str) -> String {
    let mut system = String::from(
        "You turn a command to a mobile robot into a JSON plan. Places are referred to by key.\n\
         \"here\" is {\"ref\": \"turn_start\"}; home or the start is {\"ref\": \"session_start\"}; \
         an unknown place is {\"ref\": \"unresolved\", \"phrase\": …}.\nPlaces: ",
    );
    let places: Vec<String> = ctx
        .places
        .iter()
        .map(|p| {
            let mut names = vec![p.display_name.clone()];
            names.extend(p.aliases.iter().cloned());
            format!("{} ({})", p.key, names.join(", "))
        })
        .collect();
    system.push_str(&places.join("; "));
    if !ctx.recent_places.is_empty() {
        system.push_str(&format!(
            "\nRecently mentioned: {}",
            ctx.recent_places.join(", ")
        ));
    }
    // Worked examples as earlier turns of the chat: small models follow
    // demonstrated turns far better than instructions.
    let examples = [
        (
            "go to the kitchen",
            r#"{"steps": [{"op": "navigate", "to": {"ref": "named", "name": "kitchen"}}]}"#,
        ),
        (
            "turn right 45 degrees, then move forward 2 m",
            r#"{"steps": [{"op": "turn", "side": "right", "angle_deg": 45}, {"op": "forward", "distance_m": 2}]}"#,
        ),
        (
            "what was the last place you visited?",
            r#"{"steps": [{"op": "answer", "question": {"question": "last_location"}}]}"#,
        ),
        ("take a picture", r#"{"steps": [{"op": "send_image"}]}"#),
    ];
    let utterance: String = utterance
        .chars()
        .filter(|c| *c != '<' && *c != '>')
        .collect();
    let mut out = format!("<|im_start|>system\n{system}<|im_end|>\n");
    for (say, plan) in examples {
        out.push_str(&format!(
            "<|im_start|>user\n{say}<|im_end|>\n<|im_start|>assistant\n{plan}<|im_end|>\n"
        ));
    }
    out.push_str(&format!(
        "<|im_start|>user\n{utterance}<|im_end|>\n<|im_start|>assistant\n"
    ));
    out
}

impl LocalInterpreter {
    /// An interpreter over a loaded model.
    pub fn new(llm: Arc<LocalLlm>) -> Self {
        let classes = TokenClasses::new(llm.vocab());
        Self {
            llm,
            schema: plan_schema(),
            classes,
            prompt_cache: Mutex::new(None),
        }
    }

    /// Loads SmolLM2 from the model store (fetching it when missing).
    pub fn from_store(store: &sil_models::ModelStore) -> Result<Self> {
        let llm = LocalLlm::from_store(store).map_err(|e| Error::Model(e.to_string()))?;
        Ok(Self::new(Arc::new(llm)))
    }

    /// A session that has read `text`, and the logits after it.
    fn primed(&self, text: &str) -> Result<(LlmSession, Vec<f32>)> {
        let mut cache = self
            .prompt_cache
            .lock()
            .map_err(|_| Error::Model("prompt cache poisoned".into()))?;
        if let Some((p, s, l)) = cache.as_ref() {
            if p == text {
                return Ok((s.clone(), l.clone()));
            }
        }
        let ids = self
            .llm
            .encode(text)
            .map_err(|e| Error::Model(e.to_string()))?;
        let mut session = self.llm.session();
        let logits = session
            .feed(&ids)
            .map_err(|e| Error::Model(e.to_string()))?;
        *cache = Some((text.to_string(), session.clone(), logits.clone()));
        Ok((session, logits))
    }

    /// One constrained generation: the JSON and its mean log-probability.
    pub fn generate(
        &self,
        x: &Utterance,
        ctx: &Context,
        sampling: Sampling,
    ) -> Result<(String, f32)> {
        let (session, logits) = self.primed(&prompt(ctx, x.text()))?;
        let lm = SessionLm {
            session,
            llm: &self.llm,
        };
        let rng = rand::rngs::StdRng::seed_from_u64(sampling.seed);
        let said = crate::rules::numbers_in(x.text());
        let mut d = Decoder::new(
            lm,
            logits,
            &self.schema,
            &self.classes,
            sampling.temperature,
            rng,
            said,
        );
        d.value(&self.schema, 0)?;
        Ok(d.finish())
    }
}

impl Interpreter for LocalInterpreter {
    fn name(&self) -> String {
        "local:smollm2".into()
    }

    fn interpret(&self, x: &Utterance, ctx: &Context, sampling: Sampling) -> Result<Candidate> {
        let mut reason = String::new();
        // A schema-shaped answer can still fail a range check: draw once more.
        for attempt in 0..2u64 {
            let s = Sampling {
                seed: sampling
                    .seed
                    .wrapping_add(attempt.wrapping_mul(0x9E37_79B9)),
                temperature: if attempt == 0 {
                    sampling.temperature
                } else {
                    sampling.temperature.max(0.7)
                },
            };
            let (json, score) = self.generate(x, ctx, s)?;
            match super::accept(&json, x.text(), ctx) {
                Ok(plan) => return Ok(Candidate::new(plan, score)),
                Err(e) => reason = format!("{e} in {json}"),
            }
        }
        Err(Error::InvalidAnswer {
            backend: self.name(),
            attempts: 2,
            detail: reason,
        })
    }
}
