//! Schema-constrained decoding: a walker over the plan's JSON Schema that
//! writes the JSON itself — structure is forced, and the model chooses only
//! where the schema leaves a choice: which variant (a token trie over the
//! allowed tags, so only their tokens can be sampled), which optional
//! properties, how many array items, and the characters of numbers and
//! strings (masked to tokens that keep them well-formed). Every output is
//! therefore JSON of the schema's shape; range checks are left to
//! `Plan::validate`.

use crate::{Error, Result};
use rand::rngs::StdRng;
use rand::Rng;
use serde_json::Value;

/// What the decoder needs of a language model.
pub(crate) trait Lm {
    /// Feeds tokens; the next token's logits.
    fn feed(&mut self, tokens: &[u32]) -> Result<Vec<f32>>;
    /// Token ids of a text.
    fn encode(&self, text: &str) -> Result<Vec<u32>>;
}

/// Token classes for masked sampling, computed once per vocabulary.
pub(crate) struct TokenClasses {
    /// Tokens made only of digits, '.', '-'.
    numeric: Vec<(u32, String)>,
    /// Tokens that may stand inside a JSON string (no quote, backslash, control).
    string: Vec<u32>,
    /// Tokens whose text starts with a double quote (ends a string).
    quote: Vec<u32>,
    /// Tokens that start with what may follow a number.
    after_number: Vec<u32>,
    texts: Vec<String>,
}

impl TokenClasses {
    pub(crate) fn new(vocab: &[String]) -> Self {
        let mut c = Self {
            numeric: Vec::new(),
            string: Vec::new(),
            quote: Vec::new(),
            after_number: Vec::new(),
            texts: vocab.to_vec(),
        };
        for (i, t) in vocab.iter().enumerate() {
            let id = i as u32;
            if t.is_empty() || t.starts_with("<|") {
                continue;
            }
            if t.chars()
                .all(|ch| ch.is_ascii_digit() || ch == '.' || ch == '-')
            {
                c.numeric.push((id, t.clone()));
            }
            if t.chars()
                .all(|ch| ch != '"' && ch != '\\' && !ch.is_control())
            {
                c.string.push(id);
            }
            if t.starts_with('"') {
                c.quote.push(id);
            }
            if t.starts_with([',', '}', ']', ' ']) {
                c.after_number.push(id);
            }
        }
        c
    }
}

/// Most characters of a generated string and digits of a number.
const MAX_STRING_CHARS: usize = 40;
const MAX_NUMBER_CHARS: usize = 8;
/// Items of the top-level step list, and of nested lists.
const MAX_STEPS_TOP: usize = 4;
const MAX_STEPS_NESTED: usize = 2;
/// Nesting of steps inside steps (if, repeat, teach_alias).
const MAX_STEP_DEPTH: usize = 1;

/// One constrained generation.
pub(crate) struct Decoder<'a, L: Lm> {
    lm: L,
    root: &'a Value,
    classes: &'a TokenClasses,
    logits: Vec<f32>,
    out: String,
    rng: StdRng,
    temperature: f32,
    logp_sum: f64,
    logp_count: usize,
    budget: usize,
    /// Whether the next value is written after a space (`"key": value`),
    /// as the model's tokenizer would split natural JSON (` "`, ` {`, ` 2`).
    space: bool,
    /// The numbers the person said: a `go_to` takes its x and y from them
    /// (the first two, in order) and is not offered without two of them, so
    /// no coordinate can be invented.
    said: Vec<f64>,
    /// Inside a `go_to` step.
    in_go_to: bool,
}

fn log_softmax_at(logits: &[f32], id: u32) -> f64 {
    let max = logits.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    let sum: f64 = logits.iter().map(|l| ((l - max) as f64).exp()).sum();
    (logits[id as usize] - max) as f64 - sum.ln()
}

impl<'a, L: Lm> Decoder<'a, L> {
    /// A decoder continuing after `logits` (the prompt's last position).
    pub(crate) fn new(
        lm: L,
        logits: Vec<f32>,
        root: &'a Value,
        classes: &'a TokenClasses,
        temperature: f32,
        rng: StdRng,
        said: Vec<f64>,
    ) -> Self {
        Self {
            lm,
            root,
            classes,
            logits,
            out: String::new(),
            rng,
            temperature,
            logp_sum: 0.0,
            logp_count: 0,
            budget: 400,
            space: false,
            said,
            in_go_to: false,
        }
    }

    /// The JSON written so far and the mean log-probability of the sampled tokens.
    pub(crate) fn finish(self) -> (String, f32) {
        let mean = if self.logp_count > 0 {
            self.logp_sum / self.logp_count as f64
        } else {
            0.0
        };
        (self.out, mean as f32)
    }

    fn feed(&mut self, ids: &[u32]) -> Result<()> {
        if ids.is_empty() {
            return Ok(());
        }
        if self.budget < ids.len() {
            return Err(Error::Model(
                "the plan grew past the decoding budget".into(),
            ));
        }
        self.budget -= ids.len();
        self.logits = self.lm.feed(ids)?;
        Ok(())
    }

    /// Writes `text` without a choice.
    fn force(&mut self, text: &str) -> Result<()> {
        let ids = self.lm.encode(text)?;
        self.feed(&ids)?;
        self.out.push_str(text);
        Ok(())
    }

    /// Samples one of `allowed` from softmax(logits / T) (argmax at T ≈ 0).
    fn sample(&mut self, allowed: &[u32]) -> u32 {
        let t = self.temperature;
        let pick = if allowed.len() == 1 {
            allowed[0]
        } else if t.is_nan() || t <= 0.01 {
            *allowed
                .iter()
                .max_by(|a, b| self.logits[**a as usize].total_cmp(&self.logits[**b as usize]))
                .unwrap_or(&allowed[0])
        } else {
            let max = allowed
                .iter()
                .map(|&i| self.logits[i as usize])
                .fold(f32::NEG_INFINITY, f32::max);
            let weights: Vec<f64> = allowed
                .iter()
                .map(|&i| (((self.logits[i as usize] - max) / t) as f64).exp())
                .collect();
            let total: f64 = weights.iter().sum();
            let mut r = self.rng.random::<f64>() * total;
            let mut chosen = allowed[allowed.len() - 1];
            for (id, w) in allowed.iter().zip(&weights) {
                if r < *w {
                    chosen = *id;
                    break;
                }
                r -= w;
            }
            chosen
        };
        if allowed.len() > 1 {
            self.logp_sum += log_softmax_at(&self.logits, pick);
            self.logp_count += 1;
        }
        pick
    }

    /// Chooses one of `options` (prefix-free texts) through a token trie:
    /// only tokens that continue some option can be sampled. Returns its
    /// index, its text written. (Scoring every option's whole sequence on a
    /// fork of the session was tried: 3–4× slower and no better with the
    /// 135M model.)
    fn choose(&mut self, options: &[String]) -> Result<usize> {
        let ids: Vec<Vec<u32>> = options
            .iter()
            .map(|o| self.lm.encode(o))
            .collect::<Result<_>>()?;
        let mut alive: Vec<usize> = (0..options.len()).collect();
        let mut depth = 0;
        loop {
            if let [only] = alive.as_slice() {
                let rest = ids[*only][depth..].to_vec();
                self.feed(&rest)?;
                self.out.push_str(&options[*only]);
                return Ok(*only);
            }
            let mut next: Vec<u32> = alive
                .iter()
                .filter_map(|&i| ids[i].get(depth).copied())
                .collect();
            next.sort_unstable();
            next.dedup();
            if next.is_empty() {
                // Options whose tokens coincide: take the first.
                let first = alive[0];
                self.out.push_str(&options[first]);
                return Ok(first);
            }
            let tok = self.sample(&next);
            self.feed(&[tok])?;
            alive.retain(|&i| ids[i].get(depth) == Some(&tok));
            depth += 1;
        }
    }

    fn resolve<'s>(&self, schema: &'s Value) -> &'s Value
    where
        'a: 's,
    {
        match schema.get("$ref").and_then(Value::as_str) {
            Some(r) => {
                let name = r.rsplit('/').next().unwrap_or("");
                self.root
                    .get("$defs")
                    .and_then(|d| d.get(name))
                    .unwrap_or(schema)
            }
            None => schema,
        }
    }

    /// Writes a value of `schema`.
    pub(crate) fn value(&mut self, schema: &'a Value, depth: usize) -> Result<()> {
        let schema = self.resolve(schema);
        if let Some(c) = schema.get("const") {
            let sp = self.lead();
            return self.force(&format!("{sp}{c}"));
        }
        if let Some(variants) = schema.get("oneOf").and_then(Value::as_array) {
            return self.one_of(variants, depth);
        }
        if let Some(any) = schema.get("anyOf").and_then(Value::as_array) {
            let branch = any
                .iter()
                .find(|b| b.get("type").and_then(Value::as_str) != Some("null"));
            return match branch {
                Some(b) => self.value(b, depth),
                None => {
                    let sp = self.lead();
                    self.force(&format!("{sp}null"))
                }
            };
        }
        let sp = self.lead();
        if let Some(values) = schema.get("enum").and_then(Value::as_array) {
            let options: Vec<String> = values.iter().map(|v| format!("{sp}{v}")).collect();
            return self.choose(&options).map(|_| ());
        }
        match schema.get("type").and_then(Value::as_str) {
            Some("object") => {
                self.force(&format!("{sp}{{"))?;
                self.object_rest(schema, None, true, depth)
            }
            Some("array") => {
                self.force(&format!("{sp}["))?;
                self.array(schema, depth)
            }
            Some("number") | Some("integer") => {
                if !sp.is_empty() {
                    self.force(sp)?;
                }
                self.number(schema.get("type").and_then(Value::as_str) == Some("number"))
            }
            Some("boolean") => self
                .choose(&[format!("{sp}true"), format!("{sp}false")])
                .map(|_| ()),
            Some("string") => {
                self.force(&format!("{sp}\""))?;
                self.string()?;
                self.force("\"")
            }
            _ => self.force(&format!("{sp}null")),
        }
    }

    /// The space owed before the next value, if any.
    fn lead(&mut self) -> &'static str {
        if std::mem::take(&mut self.space) {
            " "
        } else {
            ""
        }
    }

    fn one_of(&mut self, variants: &'a [Value], depth: usize) -> Result<()> {
        let sp = self.lead();
        if variants.iter().all(|v| v.get("const").is_some()) {
            let options: Vec<String> = variants
                .iter()
                .map(|v| format!("{sp}{}", v["const"]))
                .collect();
            return self.choose(&options).map(|_| ());
        }
        // Tagged objects: the tag is the property holding a constant.
        let tag_of = |v: &Value| -> Option<(String, String)> {
            v.get("properties")?.as_object()?.iter().find_map(|(k, p)| {
                p.get("const")
                    .and_then(Value::as_str)
                    .map(|c| (k.clone(), c.to_string()))
            })
        };
        let recursive = |v: &Value| v.to_string().contains("#/$defs/Step");
        let allowed: Vec<&Value> = variants
            .iter()
            .filter(|v| tag_of(v).is_some() && (depth < MAX_STEP_DEPTH || !recursive(v)))
            .filter(|v| self.said.len() >= 2 || tag_of(v).is_none_or(|(_, c)| c != "go_to"))
            .collect();
        let Some((tag, _)) = allowed.first().and_then(|v| tag_of(v)) else {
            return Err(Error::Model("a oneOf without tagged variants".into()));
        };
        self.force(&format!("{sp}{{\"{tag}\":"))?;
        let options: Vec<String> = allowed
            .iter()
            .filter_map(|v| tag_of(v))
            .map(|(_, c)| format!(" \"{c}\""))
            .collect();
        let i = self.choose(&options)?;
        let variant = allowed[i];
        let nested = if recursive(variant) { depth + 1 } else { depth };
        let go_to = tag_of(variant).is_some_and(|(_, c)| c == "go_to");
        let outer = std::mem::replace(&mut self.in_go_to, go_to);
        let r = self.object_rest(variant, Some(&tag), false, nested);
        self.in_go_to = outer;
        r
    }

    fn object_rest(
        &mut self,
        schema: &'a Value,
        skip: Option<&str>,
        first: bool,
        depth: usize,
    ) -> Result<()> {
        let (props, required) = crate::providers::object_fields(schema);
        let mut sep = if first { "" } else { ", " };
        for (name, p) in props {
            if Some(name.as_str()) == skip || !required.contains(&name.as_str()) {
                continue;
            }
            self.force(&format!("{sep}\"{name}\":"))?;
            self.space = true;
            let said = match name.as_str() {
                "x" if self.in_go_to => self.said.first().copied(),
                "y" if self.in_go_to => self.said.get(1).copied(),
                _ => None,
            };
            match said {
                Some(v) => {
                    let sp = self.lead();
                    self.force(&format!("{sp}{v}"))?;
                }
                None => self.value(p, depth)?,
            }
            sep = ", ";
        }
        let mut optional: Vec<(&String, &'a Value)> = props
            .iter()
            .filter(|(n, _)| Some(n.as_str()) != skip && !required.contains(&n.as_str()))
            .collect();
        while !optional.is_empty() {
            let mut options: Vec<String> = optional
                .iter()
                .map(|(n, _)| format!("{sep}\"{n}\":"))
                .collect();
            options.push("}".into());
            let i = self.choose(&options)?;
            if i == optional.len() {
                return Ok(());
            }
            let (_, p) = optional[i];
            self.space = true;
            self.value(p, depth)?;
            optional.drain(..=i);
            sep = ", ";
        }
        self.force("}")
    }

    fn array(&mut self, schema: &'a Value, depth: usize) -> Result<()> {
        let items = schema.get("items").unwrap_or(&Value::Null);
        let min = schema.get("minItems").and_then(Value::as_u64).unwrap_or(0) as usize;
        let cap = if depth == 0 {
            MAX_STEPS_TOP
        } else {
            MAX_STEPS_NESTED
        };
        let max = schema
            .get("maxItems")
            .and_then(Value::as_u64)
            .map_or(cap, |m| (m as usize).min(cap))
            .max(min.min(cap));
        let mut n = 0;
        loop {
            if n >= max {
                break;
            }
            if n >= min {
                let go_on = if n == 0 { "{" } else { "," };
                if self.choose_peek(&["]".to_string(), go_on.to_string()])? == 0 {
                    break;
                }
            }
            if n > 0 {
                self.force(",")?;
                self.space = true;
            }
            self.value(items, depth)?;
            n += 1;
        }
        self.force("]")
    }

    /// Like `choose`, but only decides: nothing is written or fed.
    fn choose_peek(&mut self, options: &[String]) -> Result<usize> {
        let firsts: Vec<u32> = options
            .iter()
            .map(|o| {
                self.lm
                    .encode(o)
                    .map(|ids| ids.first().copied().unwrap_or(0))
            })
            .collect::<Result<_>>()?;
        let tok = self.sample(&firsts);
        Ok(firsts.iter().position(|f| *f == tok).unwrap_or(0))
    }

    fn number(&mut self, fractional: bool) -> Result<()> {
        let mut text = String::new();
        loop {
            let numeric: Vec<u32> = self
                .classes
                .numeric
                .iter()
                .filter(|(_, t)| {
                    let candidate = format!("{text}{t}");
                    well_formed_number(&candidate, fractional)
                })
                .map(|(id, _)| *id)
                .collect();
            let can_end = well_formed_number(&text, fractional)
                && !text.is_empty()
                && !text.ends_with(['.', '-']);
            let mut allowed = numeric.clone();
            if can_end {
                allowed.extend_from_slice(&self.classes.after_number);
            }
            if allowed.is_empty() {
                break;
            }
            let tok = self.sample(&allowed);
            if !numeric.contains(&tok) {
                break;
            }
            self.feed(&[tok])?;
            text.push_str(&self.classes.texts[tok as usize]);
        }
        if text.is_empty() || text.ends_with(['.', '-']) {
            // Nothing sensible came: a neutral number.
            let fill = if text.ends_with('.') { "0" } else { "1" };
            self.force(fill)?;
            text.push_str(fill);
        }
        self.out.push_str(&text);
        Ok(())
    }

    fn string(&mut self) -> Result<()> {
        let mut text = String::new();
        loop {
            let mut allowed: Vec<u32> = Vec::new();
            if text.chars().count() < MAX_STRING_CHARS {
                allowed.extend_from_slice(&self.classes.string);
            }
            if !text.trim().is_empty() {
                allowed.extend_from_slice(&self.classes.quote);
            }
            if allowed.is_empty() {
                break;
            }
            let tok = self.sample(&allowed);
            if self.classes.texts[tok as usize].starts_with('"') {
                break;
            }
            self.feed(&[tok])?;
            text.push_str(&self.classes.texts[tok as usize]);
        }
        if text.trim().is_empty() {
            self.force("unknown")?;
            text = "unknown".into();
        }
        self.out.push_str(&text);
        Ok(())
    }
}

/// A prefix of a JSON number of at most [`MAX_NUMBER_CHARS`] characters.
fn well_formed_number(s: &str, fractional: bool) -> bool {
    if s.len() > MAX_NUMBER_CHARS {
        return false;
    }
    let body = s.strip_prefix('-').unwrap_or(s);
    if body.contains('-') {
        return false;
    }
    let dots = body.matches('.').count();
    if dots > usize::from(fractional) || body.starts_with('.') {
        return false;
    }
    // No leading zeros ("007").
    !(body.len() > 1 && body.starts_with('0') && !body.starts_with("0."))
}
