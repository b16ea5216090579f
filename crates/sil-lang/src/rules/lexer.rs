//! From raw text to tokens: lower case, quotes kept as phrases, numbers in
//! digits or words turned into values, units and degree signs split off,
//! politeness dropped and typos corrected against the interpreter's lexicon.

use super::digits::{self, Digits};
use sil_core::numbers;
use std::collections::HashSet;

/// One token of an utterance.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Tok {
    /// A lower-case word.
    Word(String),
    /// A number, from digits or words.
    Num(f64),
    /// Clause punctuation: `,` `;` `.` `?` `!` `:`.
    Punct(char),
    /// A phrase in quotes, as written (lower case).
    Quoted(String),
}

impl Tok {
    pub(crate) fn word(&self) -> Option<&str> {
        match self {
            Tok::Word(w) => Some(w),
            _ => None,
        }
    }

    pub(crate) fn is(&self, w: &str) -> bool {
        self.word() == Some(w)
    }

    pub(crate) fn num(&self) -> Option<f64> {
        match self {
            Tok::Num(v) => Some(*v),
            _ => None,
        }
    }

    /// The token as text (numbers in shortest form).
    pub(crate) fn text(&self) -> String {
        match self {
            Tok::Word(w) => w.clone(),
            Tok::Num(v) => format!("{v}"),
            Tok::Punct(c) => c.to_string(),
            Tok::Quoted(q) => q.clone(),
        }
    }
}

/// Words of the tokens joined by spaces (numbers as digits, punctuation dropped).
pub(crate) fn words(toks: &[Tok]) -> String {
    toks.iter()
        .filter(|t| !matches!(t, Tok::Punct(_)))
        .map(Tok::text)
        .collect::<Vec<_>>()
        .join(" ")
}

/// The value of a word of 0 to 19 ([`sil_core::numbers::UNITS`]); "none"
/// is zero too.
fn unit_value(w: &str) -> Option<f64> {
    if w == "none" {
        return Some(0.0);
    }
    numbers::unit_value(w)
}

/// Whether the lexer itself understands `w` as (part of) a number (such
/// words are kept out of typo correction's reach).
pub(crate) fn is_number_word(w: &str) -> bool {
    numbers::unit_value(w).is_some()
        || numbers::tens_value(w).is_some()
        || w == numbers::HUNDRED
        || numbers::scale_value(w).is_some()
        || OTHER_NUMBER_WORDS.contains(&w)
}

/// Splits text into raw pieces: words, numbers with their decimals, quoted
/// phrases, punctuation; `90°` → `90 degrees`, `2m` → `2 m`.
fn raw_pieces(text: &str) -> Vec<Tok> {
    let text = text
        .to_lowercase()
        .replace(['’', '‘', '`'], "'")
        .replace(['“', '”'], "\"");
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c == '"' || (c == '\'' && (i == 0 || !chars[i - 1].is_alphanumeric())) {
            // A quoted phrase, if it closes.
            if let Some(end) = chars[i + 1..].iter().position(|&d| d == c) {
                let inner: String = chars[i + 1..i + 1 + end].iter().collect();
                let inner = inner.trim().to_string();
                if !inner.is_empty() {
                    out.push(Tok::Quoted(inner));
                }
                i += end + 2;
                continue;
            }
            i += 1;
            continue;
        }
        let negative = c == '-'
            && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit())
            && (i == 0 || chars[i - 1].is_whitespace() || matches!(chars[i - 1], '(' | '[' | ','));
        // ".5 meters": a decimal point that starts a number.
        let leading_point = c == '.'
            && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit())
            && (i == 0 || chars[i - 1].is_whitespace());
        if c.is_ascii_digit() || negative || leading_point {
            let start = i;
            i += 1;
            while i < chars.len()
                && (chars[i].is_ascii_digit()
                    || (matches!(chars[i], '.' | ',')
                        && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit())))
            {
                i += 1;
            }
            let run: String = chars[start..i].iter().collect();
            let s = match digits::read(&run, list_follows(&chars, i)) {
                Digits::Number(s) => s,
                Digits::List(items) => {
                    for (k, item) in items.iter().enumerate() {
                        if k > 0 {
                            out.push(Tok::Punct(','));
                        }
                        match item.parse::<f64>() {
                            Ok(v) if v.is_finite() => out.push(Tok::Num(v)),
                            _ => out.push(Tok::Word(item.clone())),
                        }
                    }
                    continue;
                }
            };
            // Scientific notation: "1.5e1", "1e-9", "2E+3".
            let exp_digits = |j: usize| chars.get(j).is_some_and(|d| d.is_ascii_digit());
            let exponent = i;
            if matches!(chars.get(i), Some('e' | 'E'))
                && (exp_digits(i + 1)
                    || (matches!(chars.get(i + 1), Some('-' | '+')) && exp_digits(i + 2)))
            {
                i += 2;
                while exp_digits(i) {
                    i += 1;
                }
            }
            let s: String = s
                .chars()
                .chain(chars[exponent..i].iter().copied())
                .collect();
            let mut value = s.parse::<f64>().ok();
            // A power: "10^9".
            if chars.get(i) == Some(&'^') && exp_digits(i + 1) {
                let from = i + 1;
                i += 1;
                while exp_digits(i) {
                    i += 1;
                }
                let e: String = chars[from..i].iter().collect();
                value = value.zip(e.parse::<i32>().ok()).map(|(b, e)| b.powi(e));
            }
            // A fraction: "1/2", "3/4"; "1 1/2" adds to the whole number before
            // it. A slash before digits that make no fraction ("1/0") leaves a
            // word no rule reads.
            if chars.get(i) == Some(&'/') && exp_digits(i + 1) {
                match value.and_then(|v| digits::fraction(&chars, i, v)) {
                    Some((v, end)) if v.is_finite() => {
                        i = end;
                        digits::push_fraction(&mut out, v);
                    }
                    _ => {
                        let from = i;
                        i += 1;
                        while exp_digits(i) {
                            i += 1;
                        }
                        let slash: String = chars[from..i].iter().collect();
                        out.push(Tok::Word(format!("{s}{slash}")));
                    }
                }
                continue;
            }
            // A number that does not parse, or overflows, is said as a word
            // that no grammar rule reads (so the clause is refused, never
            // read as another number).
            match value.filter(|v| v.is_finite()) {
                Some(v) => out.push(Tok::Num(v)),
                None => out.push(Tok::Word(s)),
            }
            continue;
        }
        if c == '°' {
            out.push(Tok::Word("degrees".into()));
            i += 1;
            continue;
        }
        if c.is_alphabetic() {
            let start = i;
            while i < chars.len()
                && (chars[i].is_alphanumeric()
                    || (chars[i] == '\'' && chars.get(i + 1).is_some_and(|d| d.is_alphabetic()))
                    || (chars[i] == '-' && chars.get(i + 1).is_some_and(|d| d.is_alphabetic())))
            {
                i += 1;
            }
            let w: String = chars[start..i].iter().collect();
            // "Ms. Ortiz", "Dr. Lang": a title's period ends no clause.
            if TITLES.contains(&w.as_str()) && chars.get(i) == Some(&'.') {
                i += 1;
            }
            push_word(&mut out, &w);
            continue;
        }
        if matches!(c, ',' | ';' | '.' | '?' | '!' | ':') {
            out.push(Tok::Punct(c));
        }
        i += 1;
    }
    out
}

/// Whether another number follows the one that ends at `chars[i]` in a
/// list: `,`, `&`, "and" or "or", then digits ("1,2 and 3").
fn list_follows(chars: &[char], i: usize) -> bool {
    let rest: String = chars[i.min(chars.len())..].iter().take(12).collect();
    let rest = rest.trim_start();
    let after = ["and", "or", ",", "&"]
        .iter()
        .find_map(|sep| rest.strip_prefix(sep));
    after.is_some_and(|a| a.trim_start().starts_with(|c: char| c.is_ascii_digit()))
}

// The vocabulary, from `lexicon/lexer.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/lexer.rs"));

/// Pushes a word, expanding contractions and possessives the grammar reads.
fn push_word(out: &mut Vec<Tok>, w: &str) {
    let expanded: &[&str] = match w {
        "what's" => &["what", "is"],
        "where's" => &["where", "is"],
        "how's" => &["how", "is"],
        "it's" => &["it", "is"],
        "that's" => &["that", "is"],
        "there's" => &["there", "is"],
        "let's" => &["let", "us"],
        "i'd" => &["i", "would"],
        "you'd" => &["you", "would"],
        "we'd" => &["we", "would"],
        "it'd" => &["it", "would"],
        "that'd" => &["that", "would"],
        "you've" => &["you", "have"],
        "i'm" => &["i", "am"],
        "you're" => &["you", "are"],
        "don't" => &["do", "not"],
        "didn't" => &["did", "not"],
        "can't" | "cannot" => &["can", "not"],
        "won't" => &["will", "not"],
        "isn't" => &["is", "not"],
        "wasn't" => &["was", "not"],
        "wouldn't" => &["would", "not"],
        "couldn't" => &["could", "not"],
        "shouldn't" => &["should", "not"],
        "doesn't" => &["does", "not"],
        "aren't" => &["are", "not"],
        "weren't" => &["were", "not"],
        "haven't" => &["have", "not"],
        "i'll" => &["i", "will"],
        "you'll" => &["you", "will"],
        "i've" => &["i", "have"],
        "we're" => &["we", "are"],
        "u-turn" | "uturn" => &["u-turn"],
        "fwd" => &["forward"],
        "bwd" | "bkwd" => &["backward"],
        _ => &[],
    };
    if !expanded.is_empty() {
        out.extend(expanded.iter().map(|w| Tok::Word((*w).into())));
        return;
    }
    // "forty-five" is "forty five".
    if let Some((tens, unit)) = w.split_once('-') {
        if numbers::tens_value(tens).is_some() && unit_value(unit).is_some() {
            out.push(Tok::Word(tens.into()));
            out.push(Tok::Word(unit.into()));
            return;
        }
    }
    let w = w.strip_suffix("'s").unwrap_or(w).replace('\'', "");
    out.push(Tok::Word(w));
}

/// Replaces number words by values: "twenty five" → 25, "one and a half" →
/// 1.5, "one point five" → 1.5, "half a" → 0.5, "a quarter" → 0.25,
/// "a hundred" → 100; "a meter and a half" becomes 1.5 with the unit kept.
fn fold_numbers(mut toks: Vec<Tok>) -> Vec<Tok> {
    // "a hundred" is "one hundred".
    for i in 0..toks.len().saturating_sub(1) {
        if matches!(toks[i].word(), Some("a" | "an")) && toks[i + 1].is("hundred") {
            toks[i] = Tok::Word("one".into());
        }
    }
    let mut out: Vec<Tok> = Vec::with_capacity(toks.len());
    let mut i = 0;
    let word = |i: usize| toks.get(i).and_then(Tok::word).unwrap_or("");
    while i < toks.len() {
        let w = word(i);
        // "half a (meter)" / "half of a"
        if w == "half" && !matches!(out.last(), Some(Tok::Num(_))) {
            let mut j = i + 1;
            if word(j) == "of" {
                j += 1;
            }
            if matches!(word(j), "a" | "an") {
                j += 1;
            }
            out.push(Tok::Num(0.5));
            i = j;
            continue;
        }
        if w == "quarter" && matches!(out.last(), Some(Tok::Word(a)) if a == "a") {
            out.pop();
            let mut j = i + 1;
            if word(j) == "of" {
                j += 1;
            }
            if matches!(word(j), "a" | "an") {
                j += 1;
            }
            out.push(Tok::Num(0.25));
            i = j;
            continue;
        }
        let start_value = unit_value(w)
            .or_else(|| numbers::tens_value(w))
            .or_else(|| (w == "hundred").then_some(100.0));
        let Some(mut value) = start_value.or_else(|| toks[i].num()) else {
            out.push(toks[i].clone());
            i += 1;
            continue;
        };
        let from_words = start_value.is_some();
        let mut j = i + 1;
        // How angles are said: "one eighty", "three sixty", "two seventy five".
        let digit = unit_value(w).filter(|u| (1.0..10.0).contains(u));
        // How room numbers are said: "two oh four", "one zero one" (204, 101).
        let zero = matches!(word(j), "oh" | "o" | "zero");
        let last = unit_value(word(j + 1)).filter(|u| (0.0..10.0).contains(u));
        if let (Some(d), true, Some(u)) = (digit, zero, last) {
            out.push(Tok::Num(d * 100.0 + u));
            i = j + 2;
            continue;
        }
        if let (Some(d), Some(tens)) = (digit, numbers::tens_value(word(j))) {
            value = d * 100.0 + tens;
            j += 1;
            if let Some(u) = unit_value(word(j)).filter(|u| (1.0..10.0).contains(u)) {
                value += u;
                j += 1;
            }
            out.push(Tok::Num(value));
            i = j;
            continue;
        }
        if from_words {
            (value, j) = spelled_rest(&toks, w, value, j);
        }
        // "one half", "three quarters", "two thirds": a count of parts.
        if let Some(part) = part_value(word(j)) {
            value *= part;
            j += 1;
        }
        // "one and a half", "2 and a half", "one and one half", "1 and 1/2"
        if word(j) == "and" && value.fract() == 0.0 {
            let part = if matches!(word(j + 1), "a" | "an" | "one") {
                part_value(word(j + 2)).filter(|p| *p < 1.0).map(|p| (p, 3))
            } else {
                toks.get(j + 1)
                    .and_then(Tok::num)
                    .filter(|f| *f > 0.0 && *f < 1.0)
                    .map(|f| (f, 2))
            };
            if let Some((p, n)) = part {
                value += p;
                j += n;
            }
        }
        // "one thousand million": scales multiply.
        while let Some(scale) = numbers::scale_value(word(j)) {
            value *= scale;
            j += 1;
        }
        out.push(Tok::Num(value));
        i = j;
    }
    units_in_parts(compound_distances(signed_numbers(out)))
}

/// The rest of a number said in words from `w` at token `j - 1` with
/// `value` so far: "twenty *five*", "two *hundred and six*", "one *point
/// five*"; the value and the index after it.
fn spelled_rest(toks: &[Tok], w: &str, mut value: f64, mut j: usize) -> (f64, usize) {
    let word = |i: usize| toks.get(i).and_then(Tok::word).unwrap_or("");
    if numbers::tens_value(w).is_some() {
        if let Some(u) = unit_value(word(j)).filter(|u| *u > 0.0 && *u < 10.0) {
            value += u;
            j += 1;
        }
    }
    if word(j) == "hundred" {
        value *= 100.0;
        j += 1;
        let mut k = j;
        if word(k) == "and" {
            k += 1;
        }
        let rest = unit_value(word(k)).or_else(|| numbers::tens_value(word(k)));
        if let Some(r) = rest {
            value += r;
            j = k + 1;
            if let Some(u) = unit_value(word(j)).filter(|u| *u > 0.0 && *u < 10.0) {
                if r >= 20.0 {
                    value += u;
                    j += 1;
                }
            }
        }
    }
    // "two point five", and "two comma five" as people with a decimal
    // comma say it.
    if matches!(word(j), "point" | "comma") {
        let mut digits = String::new();
        let mut k = j + 1;
        while let Some(d) = unit_value(word(k)).filter(|d| *d < 10.0) {
            digits.push_str(&format!("{}", d as u32));
            k += 1;
        }
        if let Ok(frac) = format!("0.{digits}").parse::<f64>() {
            if !digits.is_empty() {
                value += frac;
                j = k;
            }
        }
    }
    (value, j)
}

/// "a meter and a half" as 1.5 meters, and "3/4 of a meter" as 0.75 meters.
fn units_in_parts(mut out: Vec<Tok>) -> Vec<Tok> {
    // "a full meter", "a whole turn": the unit itself.
    let mut k = 0;
    while k + 2 < out.len() {
        let article = matches!(out[k].word(), Some("a" | "an" | "one"));
        let whole = matches!(
            out[k + 1].word(),
            Some("full" | "whole" | "complete" | "entire")
        );
        if article && whole && out[k + 2].word().is_some_and(is_unit_word) {
            out.remove(k + 1);
        }
        k += 1;
    }
    // "a metre and a quarter", "two meters and a half": a unit, then "and"
    // and a part of it.
    let mut k = 0;
    while k + 3 < out.len() {
        let whole = whole_units(&out[k]);
        let unit = out[k + 1].word().is_some_and(is_unit_word);
        let article = usize::from(out[k + 3].is("a"));
        let part = match out.get(k + 3 + article) {
            Some(Tok::Num(p)) if *p > 0.0 && *p < 1.0 => Some(*p),
            Some(t) if t.is("half") => Some(0.5),
            _ => None,
        };
        if let (Some(w), true, true, Some(p)) = (whole, unit, out[k + 2].is("and"), part) {
            out[k] = Tok::Num(w + p);
            out.drain(k + 2..k + 4 + article);
        }
        k += 1;
    }
    // "a metre fifty", "one metre twenty", "five foot six": a length said
    // as metres and centimetres, or feet and inches (nothing follows the
    // second number but the end, a mark or another word than a unit).
    let mut k = 0;
    while k + 2 < out.len() {
        let whole = whole_units(&out[k]);
        let per = match out[k + 1].word() {
            Some("m" | "meter" | "meters" | "metre" | "metres") => 100.0,
            Some("foot" | "feet" | "ft") => 12.0,
            _ => 0.0,
        };
        let rest = match out[k + 2] {
            Tok::Num(r) if r.fract() == 0.0 && r >= 1.0 && r < per => Some(r),
            _ => None,
        };
        let ends = out.get(k + 3).is_none_or(|t| {
            !t.word()
                .is_some_and(|w| is_unit_word(w) || matches!(w, "times" | "time" | "x"))
        });
        if let (Some(w), Some(r), true) = (whole, rest, ends) {
            out[k] = Tok::Num(w + r / per);
            out.remove(k + 2);
        }
        k += 1;
    }
    // "3/4 of a meter", "three quarters of a meter": a part of a unit.
    let mut k = 0;
    while k + 2 < out.len() {
        let part = matches!(out[k], Tok::Num(v) if v > 0.0 && v < 1.0);
        let article = usize::from(matches!(out[k + 2].word(), Some("a" | "an")));
        let unit = out
            .get(k + 2 + article)
            .and_then(Tok::word)
            .is_some_and(is_unit_word);
        if part && out[k + 1].is("of") && unit {
            out.drain(k + 1..k + 2 + article);
        }
        k += 1;
    }
    out
}

/// How many whole units a token before a unit says: a whole number, or 1
/// for "a" or "an".
fn whole_units(t: &Tok) -> Option<f64> {
    match t {
        Tok::Num(v) if v.fract() == 0.0 => Some(*v),
        Tok::Word(a) if a == "a" || a == "an" => Some(1.0),
        _ => None,
    }
}

/// The value of one part named by a word ("half", "quarters", "thirds").
fn part_value(w: &str) -> Option<f64> {
    Some(match w {
        "half" | "halves" => 0.5,
        "quarter" | "quarters" => 0.25,
        // Not "third": after a number it is more often an ordinal.
        "thirds" => 1.0 / 3.0,
        _ => return None,
    })
}

/// "minus forty five" is −45.
fn signed_numbers(toks: Vec<Tok>) -> Vec<Tok> {
    let mut out: Vec<Tok> = Vec::with_capacity(toks.len());
    for t in toks {
        match (out.last(), &t) {
            (Some(Tok::Word(w)), Tok::Num(v)) if matches!(w.as_str(), "minus" | "negative") => {
                let v = -*v;
                out.pop();
                out.push(Tok::Num(v));
            }
            _ => out.push(t),
        }
    }
    out
}

/// "two feet six inches", "1 m and 20 cm": one distance, in metres.
fn compound_distances(toks: Vec<Tok>) -> Vec<Tok> {
    let mut out: Vec<Tok> = Vec::with_capacity(toks.len());
    let mut i = 0;
    while i < toks.len() {
        let unit_at = |k: usize| toks.get(k).and_then(Tok::word).and_then(distance_unit);
        if let (Some(a), Some(ua)) = (toks[i].num(), unit_at(i + 1)) {
            let k = if toks.get(i + 2).is_some_and(|t| t.is("and")) {
                i + 3
            } else {
                i + 2
            };
            if let (Some(b), Some(ub)) = (toks.get(k).and_then(Tok::num), unit_at(k + 1)) {
                if same_system(ua, ub) && ub < ua && b >= 0.0 && a >= 0.0 {
                    out.push(Tok::Num(a * ua + b * ub));
                    out.push(Tok::Word("m".into()));
                    i = k + 2;
                    continue;
                }
            }
        }
        out.push(toks[i].clone());
        i += 1;
    }
    out
}

/// Whether two distance units (metres per unit) belong to one system: feet
/// and inches add up, metres and feet are two amounts.
fn same_system(a: f64, b: f64) -> bool {
    let imperial = |u: f64| {
        [0.0254, 0.3048, 0.9144]
            .iter()
            .any(|x| (x - u).abs() < 1e-12)
    };
    imperial(a) == imperial(b)
}

/// Whether `w` is a unit of distance, angle, time or speed.
pub(crate) fn is_unit_word(w: &str) -> bool {
    distance_unit(w).is_some()
        || angle_unit(w)
        || time_unit(w).is_some()
        || SPEED_UNITS.contains(&w)
}

/// The value of `w` in a list of words with values.
/// The number a word that sounds like a number word stands for ("won": 1).
pub(crate) fn number_homophone(w: &str) -> Option<f64> {
    value_in(NUMBER_HOMOPHONES, w)
}

fn value_in(list: &[(&str, f64)], w: &str) -> Option<f64> {
    list.iter().find(|(u, _)| *u == w).map(|(_, v)| *v)
}

/// Metres per unit of distance ([`DISTANCE_UNITS`]).
pub(crate) fn distance_unit(w: &str) -> Option<f64> {
    value_in(DISTANCE_UNITS, w)
}

/// Whether `w` names degrees.
pub(crate) fn angle_unit(w: &str) -> bool {
    ANGLE_UNITS.contains(&w)
}

/// Seconds per unit of time ([`TIME_UNITS`]).
pub(crate) fn time_unit(w: &str) -> Option<f64> {
    value_in(TIME_UNITS, w)
}

/// The words typo correction may map an unknown word to.
pub(crate) struct Lexicon {
    words: HashSet<String>,
    by_len: Vec<Vec<String>>,
    /// Names of places, said as one word ("roboticslab"), and their words.
    joined: std::collections::HashMap<String, Vec<String>>,
    /// Names of places, for hearing them through speech errors.
    names: super::sounds::Names,
    /// The numbers in names of places, for hearing them said in pieces.
    name_numbers: super::numbered::NameNumbers,
}

impl Lexicon {
    /// A lexicon of the grammar's words and the context's names.
    pub(crate) fn new<'a>(words: impl IntoIterator<Item = &'a str>) -> Self {
        let mut set = HashSet::new();
        for w in words {
            for part in w.split(|c: char| !c.is_alphanumeric()) {
                if !part.is_empty() {
                    set.insert(part.to_lowercase());
                }
            }
        }
        let mut by_len: Vec<Vec<String>> = vec![Vec::new(); 32];
        let mut sorted: Vec<&String> = set.iter().collect();
        sorted.sort();
        for w in sorted {
            let n = w.chars().count().min(31);
            by_len[n].push(w.clone());
        }
        Self {
            words: set,
            by_len,
            joined: std::collections::HashMap::new(),
            names: super::sounds::Names::default(),
            name_numbers: super::numbered::NameNumbers::default(),
        }
    }

    /// The lexicon with `names` (of places) whose words a transcriber may
    /// split elsewhere ("the robotic slab", "the elevate or").
    pub(crate) fn with_names<'a>(mut self, names: impl IntoIterator<Item = &'a str>) -> Self {
        for n in names {
            self.names.add(n);
            self.name_numbers.add(n);
            let lower = n.to_lowercase();
            let all: Vec<&str> = lower
                .split(|c: char| !c.is_alphanumeric())
                .filter(|p| !p.is_empty())
                .collect();
            // A possessive's "s" is no word of the name ("Professor's
            // Office"), though it is heard ("dean soffice").
            let parts: Vec<String> = all
                .iter()
                .filter(|p| **p != "s")
                .map(|p| p.to_string())
                .collect();
            if !parts.is_empty() {
                self.joined.insert(all.concat(), parts.clone());
                self.joined.insert(parts.concat(), parts);
            }
        }
        self
    }

    /// The words of the place name two words said one after the other make
    /// when joined (within one edit for a name of 8 letters or more split
    /// into a word and a short known one), where one of them is no known word ("robotic" + "slab" is "robotics lab",
    /// "elevate" + "or" is "elevator").
    fn resplit(&self, a: &str, b: &str) -> Option<&[String]> {
        if self.contains(a) && self.contains(b) {
            return None;
        }
        let said = format!("{a}{b}");
        if let Some(ws) = self.joined.get(&said) {
            return Some(ws);
        }
        // A sound said twice where a long name was split into a word and a
        // short one ("elevate or"): one edit.
        let short = |w: &str| w.len() <= 3 && self.contains(w);
        if !(short(a) || short(b)) {
            return None;
        }
        self.joined
            .iter()
            .filter(|(j, _)| j.len() >= 8 && strsim::damerau_levenshtein(j, &said) == 1)
            .min_by(|x, y| x.0.cmp(y.0))
            .map(|(_, ws)| ws.as_slice())
    }

    /// Whether `w` is known.
    pub(crate) fn contains(&self, w: &str) -> bool {
        self.words.contains(w)
    }

    /// The known word closest to `w` within one edit (two for words of 8
    /// letters or more), or `None` when `w` is short (under 5 letters: "sing"
    /// is no typo of "sink"), known, or nothing is close enough. Among equally
    /// close words one with the same first letter wins (people rarely mistype
    /// the first letter: "foward" is "forward", not "toward"). Never one of
    /// [`NEVER_GUESSED`]. A real English word (one the dictionary, WordNet,
    /// knows: "freezer", "mother") is only ever corrected into another form
    /// of a word of a place's name, which the world needs ("toilets" into
    /// "toilet"; "train" never into "trail").
    pub(crate) fn correct(&self, w: &str) -> Option<&str> {
        let n = w.chars().count();
        if n < 5 || self.contains(w) || !w.chars().all(char::is_alphabetic) {
            return None;
        }
        let real = crate::english::lookup(w).is_some_and(|e| e.in_dictionary());
        let max_edits = if n >= 8 { 2 } else { 1 };
        let first = w.chars().next();
        let mut best: Option<(usize, &str)> = None;
        for len in n.saturating_sub(max_edits)..=(n + max_edits).min(31) {
            for cand in &self.by_len[len] {
                // A real word is no typo: at most another form of a word of
                // a name ("toilets", "robotic"), never another word ("train"
                // is no "trail", "sending" no "vending").
                let form = cand.starts_with(w) || w.starts_with(cand.as_str());
                if NEVER_GUESSED.contains(&cand.as_str())
                    || (real && !(self.names.has_word(cand) && form))
                {
                    continue;
                }
                let d = strsim::damerau_levenshtein(w, cand);
                if d > max_edits {
                    continue;
                }
                let cost = 2 * d + usize::from(cand.chars().next() != first);
                if best.is_none_or(|(bc, _)| cost < bc) {
                    best = Some((cost, cand));
                }
            }
        }
        best.map(|(_, c)| c)
    }
}

/// Units a number word is heard before, for [`homophones`] (not "in",
/// "s", "m" or "steps": "to in", "for s" are no amounts).
fn is_spoken_unit(w: &str) -> bool {
    !matches!(w, "in" | "s" | "h" | "m" | "min" | "step" | "steps")
        && (distance_unit(w).is_some() || angle_unit(w) || time_unit(w).is_some())
}

/// What a transcriber writes for words that sound alike, put back: a
/// number word before a unit ("go forward to meters", "move for meters",
/// "won meter"; not after a number: "two to three meters" is a range),
/// "write" for "right", "too" before an article for "to", "take a
/// pitcher" for a picture.
fn homophones(toks: &mut [Tok]) {
    for i in 0..toks.len() {
        // "take a pitcher": a picture taken.
        let taken = i >= 2
            && toks[i - 1].word().is_some_and(|w| matches!(w, "a" | "the"))
            && toks[i - 2]
                .word()
                .is_some_and(|w| matches!(w, "take" | "snap" | "send" | "grab"));
        let next = toks.get(i + 1).and_then(Tok::word).map(str::to_string);
        let next = next.as_deref();
        let after_number = i > 0
            && (toks[i - 1].num().is_some() || toks[i - 1].word().is_some_and(is_number_word));
        let Tok::Word(w) = &mut toks[i] else {
            continue;
        };
        let before_unit = next.is_some_and(is_spoken_unit) && !after_number;
        if let Some(v) = number_homophone(w).filter(|_| before_unit) {
            *w = numbers::UNITS[v as usize].to_string();
            continue;
        }
        let heard = match w.as_str() {
            "write" | "rite" | "wright" => "right",
            "pitcher" | "pitchur" if taken => "picture",
            "too" | "two" if next.is_some_and(|n| matches!(n, "the" | "a" | "an")) => "to",
            _ => continue,
        };
        *w = heard.to_string();
    }
}

/// Words a transcriber writes as two, put back: "for word" is "forward",
/// "back words" "backwards", "a head" "ahead".
fn split_homophones(toks: &mut Vec<Tok>) {
    let mut i = 0;
    while i + 1 < toks.len() {
        let one = match (toks[i].word(), toks[i + 1].word()) {
            (Some("for" | "four"), Some("word" | "ward")) => Some("forward"),
            (Some("back"), Some("words" | "word")) => Some("backwards"),
            (Some("a"), Some("head")) => Some("ahead"),
            _ => None,
        };
        if let Some(w) = one {
            toks.splice(i..i + 2, [Tok::Word(w.into())]);
        }
        i += 1;
    }
}

/// A place's name a transcriber split in another place put back ("go to
/// the robotic slab" for "the robotics lab"; see [`Lexicon::resplit`]).
fn resplit_names(toks: &mut Vec<Tok>, lexicon: &Lexicon) {
    let mut i = 0;
    while i + 1 < toks.len() {
        let words = match (&toks[i], &toks[i + 1]) {
            (Tok::Word(a), Tok::Word(b)) => lexicon.resplit(a, b).map(<[String]>::to_vec),
            _ => None,
        };
        match words {
            Some(ws) => {
                let n = ws.len();
                toks.splice(i..i + 2, ws.into_iter().map(Tok::Word));
                i += n;
            }
            None => i += 1,
        }
    }
}

/// The words of `text` that typo correction changes, as (corrected, said)
/// pairs: a taught phrase keeps the words as said ("the statues", not "the
/// statue").
pub(crate) fn corrections(text: &str, lexicon: &Lexicon) -> Vec<(String, String)> {
    raw_pieces(text)
        .into_iter()
        .filter_map(|t| match t {
            Tok::Word(w) if !is_number_word(&w) => {
                lexicon.correct(&w).map(|c| (c.to_string(), w.clone()))
            }
            _ => None,
        })
        .collect()
}

/// Tokenizes `text`: pieces, numbers folded, typos corrected against `lexicon`.
pub(crate) fn tokenize(text: &str, lexicon: &Lexicon) -> Vec<Tok> {
    let mut raw = raw_pieces(text);
    homophones(&mut raw);
    split_homophones(&mut raw);
    resplit_names(&mut raw, lexicon);
    let known = |w: &str| lexicon.contains(w) || crate::english::lookup(w).is_some();
    super::sounds::restore_names(&mut raw, &lexicon.names, &known);
    super::sounds::restore_split_numbers(&mut raw);
    let mut pieces: Vec<Tok> = raw
        .into_iter()
        .map(|t| match t {
            Tok::Word(w) if !is_number_word(&w) => match lexicon.correct(&w) {
                Some(c) => Tok::Word(c.to_string()),
                None => Tok::Word(w),
            },
            other => other,
        })
        .collect();
    // "no. 2", "nr. 3": "number", whose dot ends no clause (a bare "no"
    // before a number is a self-repair: "three no two meters").
    let mut i = 1;
    while i + 1 < pieces.len() {
        let abbreviation = pieces[i - 1]
            .word()
            .is_some_and(|w| matches!(w, "no" | "nr" | "num"));
        if abbreviation && pieces[i] == Tok::Punct('.') && pieces[i + 1].num().is_some() {
            pieces[i - 1] = Tok::Word("number".into());
            pieces.remove(i);
        }
        i += 1;
    }
    // A name that starts with a number ("the 3d printer"), one word again.
    let mut i = 0;
    while i + 1 < pieces.len() {
        let joined = match (&pieces[i], &pieces[i + 1]) {
            (Tok::Num(v), Tok::Word(w)) if v.fract() == 0.0 && *v >= 0.0 => {
                Some(format!("{v}{w}")).filter(|j| lexicon.contains(j))
            }
            _ => None,
        };
        match joined {
            Some(j) => {
                pieces[i] = Tok::Word(j);
                pieces.remove(i + 1);
            }
            None => i += 1,
        }
    }
    let mut toks = fold_numbers(pieces);
    super::numbered::join_name_numbers(&mut toks, &lexicon.name_numbers);
    toks
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// `s` tokenized against a small lexicon of the grammar's words.
    pub(crate) fn toks(s: &str) -> Vec<Tok> {
        tokenize(
            s,
            &Lexicon::new([
                "forward", "toward", "meter", "meters", "kitchen", "degrees", "sink",
            ]),
        )
    }

    fn nums(s: &str) -> Vec<f64> {
        toks(s).iter().filter_map(Tok::num).collect()
    }

    #[test]
    fn a_real_word_is_corrected_only_into_another_form_of_a_name() {
        let lexicon = Lexicon::new(["toilet", "paper", "trail", "vending", "machine"])
            .with_names(["Toilet", "Paper Trail", "Vending machine"]);
        let said = |s: &str| words(&tokenize(s, &lexicon));
        assert_eq!(said("is my train"), "is my train");
        assert_eq!(said("the sending machine"), "the sending machine");
        assert_eq!(said("go to the toilets"), "go to the toilet");
        // A word that is no English word is still a typo.
        assert_eq!(said("go to the toilett"), "go to the toilet");
    }

    #[test]
    fn words_that_sound_alike_are_put_back() {
        assert_eq!(nums("go forward to meters"), [2.0]);
        assert_eq!(nums("move for meters"), [4.0]);
        assert_eq!(nums("drive forward won meter"), [1.0]);
        // After a number, "to" is a range.
        assert_eq!(nums("two to three meters"), [2.0, 3.0]);
        assert_eq!(nums("go to the kitchen for me"), Vec::<f64>::new());
        assert!(toks("turn write").contains(&Tok::Word("right".into())));
        assert_eq!(toks("go too the kitchen")[1], Tok::Word("to".into()));
    }

    #[test]
    fn numbers_in_digits_and_words() {
        assert_eq!(nums("move 1.5 m"), [1.5]);
        assert_eq!(nums("twenty five degrees"), [25.0]);
        assert_eq!(nums("forty-five degrees"), [45.0]);
        assert_eq!(nums("one hundred and thirty-five degrees"), [135.0]);
        assert_eq!(nums("one and a half meters"), [1.5]);
        assert_eq!(nums("one point five meters"), [1.5]);
        assert_eq!(nums("half a meter"), [0.5]);
        assert_eq!(nums("a hundred and twenty cm"), [120.0]);
        assert_eq!(nums("two hundred fifty"), [250.0]);
        assert_eq!(nums("room two oh four"), [204.0]);
        assert_eq!(nums("one zero one"), [101.0]);
        assert_eq!(nums("turn -30 degrees"), [-30.0]);
        assert_eq!(nums("a quarter of a meter"), [0.25]);
        assert_eq!(words(&toks("a meter and a half")), "1.5 meter");
        assert_eq!(words(&toks("a metre and a quarter")), "1.25 metre");
        assert_eq!(words(&toks("two meters and a half")), "2.5 meters");
        assert_eq!(
            words(&toks("forward a metre fifty and turn")),
            "forward 1.5 metre and turn"
        );
        assert_eq!(words(&toks("one metre twenty")), "1.2 metre");
        assert_eq!(words(&toks("a full meter")), "a meter");
        assert_eq!(nums("go back zero comma five meter"), [0.5]);
        assert_eq!(nums("two comma five meter"), [2.5]);
        assert_eq!(words(&toks("five foot six")), "5.5 foot");
        assert_eq!(words(&toks("two meters 3 times")), "2 meters 3 times");
        assert_eq!(
            words(&toks("two meters 150 degrees")),
            "2 meters 150 degrees"
        );
        assert_eq!(words(&toks("turn 90° left")), "turn 90 degrees left");
        assert_eq!(words(&toks("2m then 50cm")), "2 m then 50 cm");
    }

    #[test]
    fn quotes_contractions_and_typos() {
        let t = toks("When I say 'patrol now', go to the kitchn");
        assert!(t.contains(&Tok::Quoted("patrol now".into())), "{t:?}");
        assert!(t.contains(&Tok::Word("kitchen".into())), "{t:?}");
        assert_eq!(
            words(&toks("what's the professor's office")),
            "what is the professor office"
        );
        assert_eq!(
            words(&toks("move foward 2 meterss")),
            "move forward 2 meters"
        );
        assert_eq!(words(&toks("sing a song")), "sing a song");
    }

    #[test]
    fn a_name_that_starts_with_a_number_stays_one_word() {
        let lex = Lexicon::new(["3d_printer", "meters"]);
        assert_eq!(
            words(&tokenize("go to the 3d printer", &lex)),
            "go to the 3d printer"
        );
        assert_eq!(words(&tokenize("drive 3m", &lex)), "drive 3 m");
        assert_eq!(
            words(&tokenize("drive 3 d", &Lexicon::new([]))),
            "drive 3 d"
        );
    }
}
