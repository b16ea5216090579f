//! A JSON Schema as a GBNF grammar, the form llama.cpp's servers take as
//! `grammar` to constrain what a model may write.
//!
//! Covers what the plan schema uses (`$ref` to `$defs`, `const`, `enum`,
//! `oneOf`, `anyOf`, objects with `properties` and `required`, arrays with
//! `items`, `minItems` and `maxItems`, strings, numbers, integers,
//! booleans, null). Ranges (`minimum`, `maximum`) and string formats are
//! left to `Plan::validate`, as with the other forms of structured output.
//! An object's properties are written in one order: constant ones (a
//! variant's tag) first, then the required ones, then the optional ones,
//! each optional one present or not. Array lengths above
//! [`MAX_REPEATS`] are bounded by it (a plan of 64 steps is not written
//! one item at a time in a grammar).

use serde_json::Value;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// The most items of an array the grammar spells out.
pub const MAX_REPEATS: u64 = 16;

/// The primitives every grammar ends in.
const PRIMITIVES: &str = r#"ws ::= [ \t\n]?
string ::= "\"" ( [^"\\\x7F\x00-\x1F] | "\\" ( ["\\/bfnrt] | "u" [0-9a-fA-F] [0-9a-fA-F] [0-9a-fA-F] [0-9a-fA-F] ) )* "\""
integer ::= "-"? ( "0" | [1-9] [0-9]* )
number ::= integer ( "." [0-9]+ )? ( [eE] [-+]? [0-9]+ )?
boolean ::= "true" | "false"
null ::= "null"
"#;

/// `schema` (with its `$defs`) as a GBNF grammar whose `root` rule is the
/// schema itself.
pub fn gbnf(schema: &Value) -> String {
    let mut g = Grammar {
        root: schema,
        rules: BTreeMap::new(),
        inline: 0,
    };
    let root = g.rule_for(schema);
    let mut out = format!("root ::= ws {root} ws\n");
    for (name, body) in &g.rules {
        let _ = writeln!(out, "{name} ::= {body}");
    }
    out.push_str(PRIMITIVES);
    out
}

struct Grammar<'a> {
    root: &'a Value,
    /// Rule name → its body.
    rules: BTreeMap<String, String>,
    /// Names given to inline sub-schemas so far.
    inline: usize,
}

/// `s` as a GBNF string literal.
fn literal(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A JSON value, written as the literal text of its JSON.
fn json_literal(v: &Value) -> String {
    literal(&v.to_string())
}

/// A `$defs` name as a rule name (letters, digits and dashes).
fn rule_name(name: &str) -> String {
    let mut out = String::from("def-");
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else {
            out.push('-');
        }
    }
    out
}

impl<'a> Grammar<'a> {
    /// The name of a rule for `schema`, defining it (and what it uses) when
    /// it is new.
    fn rule_for(&mut self, schema: &'a Value) -> String {
        if let Some(r) = schema.get("$ref").and_then(Value::as_str) {
            let def = r.rsplit('/').next().unwrap_or("");
            let name = rule_name(def);
            if !self.rules.contains_key(&name) {
                // Reserved first: a recursive definition refers to itself.
                self.rules.insert(name.clone(), String::new());
                let target = self
                    .root
                    .get("$defs")
                    .and_then(|d| d.get(def))
                    .unwrap_or(&Value::Null);
                let body = self.body(target);
                self.rules.insert(name.clone(), body);
            }
            return name;
        }
        let body = self.body(schema);
        if !body.contains(' ') && !body.contains('|') {
            return body;
        }
        self.inline += 1;
        let name = format!("part-{}", self.inline);
        self.rules.insert(name.clone(), body);
        name
    }

    /// The right-hand side of a rule for `schema`.
    fn body(&mut self, schema: &'a Value) -> String {
        if schema.get("$ref").is_some() {
            return self.rule_for(schema);
        }
        if let Some(c) = schema.get("const") {
            return json_literal(c);
        }
        if let Some(values) = schema.get("enum").and_then(Value::as_array) {
            return alternatives(values.iter().map(json_literal));
        }
        for key in ["oneOf", "anyOf"] {
            if let Some(variants) = schema.get(key).and_then(Value::as_array) {
                let names: Vec<String> = variants.iter().map(|v| self.rule_for(v)).collect();
                return alternatives(names.into_iter());
            }
        }
        match schema.get("type") {
            Some(Value::String(t)) => self.typed(t, schema),
            Some(Value::Array(ts)) => {
                let names: Vec<String> = ts
                    .iter()
                    .filter_map(Value::as_str)
                    .map(|t| {
                        let body = self.typed(t, schema);
                        self.named(body)
                    })
                    .collect();
                alternatives(names.into_iter())
            }
            // No type: any JSON value this grammar can write.
            _ => "( string | number | boolean | null )".into(),
        }
    }

    /// `body` as a rule of its own when it is more than one symbol.
    fn named(&mut self, body: String) -> String {
        if !body.contains(' ') {
            return body;
        }
        self.inline += 1;
        let name = format!("part-{}", self.inline);
        self.rules.insert(name.clone(), body);
        name
    }

    fn typed(&mut self, t: &str, schema: &'a Value) -> String {
        match t {
            "object" => self.object(schema),
            "array" => self.array(schema),
            "string" => "string".into(),
            "integer" => "integer".into(),
            "number" => "number".into(),
            "boolean" => "boolean".into(),
            _ => "null".into(),
        }
    }

    fn object(&mut self, schema: &'a Value) -> String {
        let (props, required) = crate::providers::object_fields(schema);
        let pair = |g: &mut Self, name: &str, p: &'a Value| {
            let value = g.rule_for(p);
            format!("{} ws \":\" ws {value}", literal(&format!("\"{name}\"")))
        };
        let mut fixed: Vec<String> = Vec::new();
        let constant = |p: &Value| p.get("const").is_some();
        for (name, p) in props.iter().filter(|(_, p)| constant(p)) {
            if required.contains(&name.as_str()) {
                fixed.push(pair(self, name, p));
            }
        }
        for (name, p) in props.iter().filter(|(_, p)| !constant(p)) {
            if required.contains(&name.as_str()) {
                fixed.push(pair(self, name, p));
            }
        }
        let optional: Vec<String> = props
            .iter()
            .filter(|(n, _)| !required.contains(&n.as_str()))
            .map(|(n, p)| pair(self, n, p))
            .collect();
        let comma = " ws \",\" ws ";
        let mut inside = fixed.join(comma);
        if fixed.is_empty() {
            // Any one optional property may come first, the later ones after it.
            let starts: Vec<String> = (0..optional.len())
                .map(|i| {
                    let rest: String = optional[i + 1..]
                        .iter()
                        .map(|o| format!(" ({comma}{o})?"))
                        .collect();
                    format!("{}{rest}", optional[i])
                })
                .collect();
            if !starts.is_empty() {
                inside = format!("( {} )?", starts.join(" | "));
            }
        } else {
            for o in &optional {
                let _ = write!(inside, " ({comma}{o})?");
            }
        }
        if inside.is_empty() {
            "\"{\" ws \"}\"".into()
        } else {
            format!("\"{{\" ws {inside} ws \"}}\"")
        }
    }

    fn array(&mut self, schema: &'a Value) -> String {
        let item = match schema.get("items") {
            Some(items) => self.rule_for(items),
            None => "( string | number | boolean | null )".into(),
        };
        let min = schema.get("minItems").and_then(Value::as_u64).unwrap_or(0);
        let max = schema
            .get("maxItems")
            .and_then(Value::as_u64)
            .unwrap_or(MAX_REPEATS)
            .clamp(min.max(1), MAX_REPEATS.max(min));
        let next = format!("ws \",\" ws {item}");
        let mut inner = String::new();
        for i in 0..max {
            match i {
                0 => inner.push_str(&item),
                _ if i < min => {
                    let _ = write!(inner, " {next}");
                }
                _ => {
                    let _ = write!(inner, " ({next}");
                }
            }
        }
        let open = max.saturating_sub(min.max(1));
        inner.push_str(&")?".repeat(open as usize));
        if min == 0 {
            format!("\"[\" ws ( {inner} )? ws \"]\"")
        } else {
            format!("\"[\" ws {inner} ws \"]\"")
        }
    }
}

/// `a | b | …`, bracketed when there are several.
fn alternatives(options: impl Iterator<Item = String>) -> String {
    let options: Vec<String> = options.collect();
    match options.len() {
        0 => "null".into(),
        1 => options.into_iter().next().unwrap_or_default(),
        _ => format!("( {} )", options.join(" | ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn a_tagged_variant_writes_its_tag_first_and_optional_fields_may_be_left_out() {
        let schema = json!({
            "type": "object",
            "required": ["steps"],
            "properties": {"steps": {"type": "array", "minItems": 1, "maxItems": 2,
                "items": {"$ref": "#/$defs/Step"}}},
            "$defs": {"Step": {"oneOf": [
                {"type": "object", "required": ["skill", "distance_m"], "properties": {
                    "distance_m": {"type": "number"}, "skill": {"const": "forward"}}},
                {"type": "object", "required": ["skill"], "properties": {
                    "skill": {"const": "repeat"}, "times": {"type": "integer"},
                    "steps": {"type": "array", "items": {"$ref": "#/$defs/Step"}}}}
            ]}}
        });
        let g = gbnf(&schema);
        assert!(g.starts_with("root ::= ws part-"), "{g}");
        assert!(
            g.contains(
                r#""\"skill\"" ws ":" ws "\"forward\"" ws "," ws "\"distance_m\"" ws ":" ws number"#
            ),
            "{g}"
        );
        assert!(
            g.contains(r#"( ws "," ws "\"steps\"" ws ":" ws part-"#),
            "{g}"
        );
        // Recursive: a step's steps are steps.
        assert!(g.contains("def-step ::= ( part-"), "{g}");
        // One or two steps at the top.
        assert!(
            g.contains(r#""[" ws def-step (ws "," ws def-step)? ws "]""#),
            "{g}"
        );
        for rule in g.lines() {
            assert!(rule.contains(" ::= "), "{rule}");
        }
    }

    #[test]
    fn the_plan_schema_has_a_rule_for_every_definition() {
        let schema = sil_core::plan::plan_schema();
        let g = gbnf(&schema);
        for def in schema["$defs"].as_object().unwrap().keys() {
            assert!(g.contains(&format!("{} ::= ", rule_name(def))), "{def}");
        }
        // Every symbol used is defined.
        let defined: Vec<&str> = g.lines().filter_map(|l| l.split(" ::= ").next()).collect();
        for line in g.lines() {
            let rhs = line.split(" ::= ").nth(1).unwrap_or("");
            let no_strings = rhs
                .split('"')
                .enumerate()
                .filter(|(i, _)| i % 2 == 0)
                .map(|(_, s)| s)
                .collect::<String>();
            for sym in no_strings.split(|c: char| !(c.is_ascii_alphanumeric() || c == '-')) {
                let is_rule = sym.starts_with("def-") || sym.starts_with("part-");
                if is_rule {
                    assert!(defined.contains(&sym), "{sym} in {line}");
                }
            }
        }
    }
}
