//! Numbered names as people say them: the number of "Lab 2.16", "Room
//! 214" or "Platform 4b" said in pieces — "two fourteen", "two one six",
//! "four bravo" — read as the number the world's name holds. Only a number
//! some name of the world holds is ever put together, so "two fourteen"
//! stays two numbers in a world without a 214.

use super::lexer::Tok;
use std::collections::HashSet;

/// The numbers the world's names hold, as their digits and letters run
/// together ("Lab 2.16" holds "216", "Platform 4b" holds "4b"), and the
/// word before each ("platform" before "1").
#[derive(Debug, Default)]
pub(crate) struct NameNumbers {
    numbers: HashSet<String>,
    after_word: HashSet<(String, String)>,
}

impl NameNumbers {
    /// Adds the numbers of a name.
    pub(crate) fn add(&mut self, name: &str) {
        let lower = name.to_lowercase();
        let words: Vec<&str> = lower
            .split(|c: char| !c.is_alphanumeric())
            .filter(|w| !w.is_empty())
            .collect();
        for pair in words.windows(2) {
            if pair[1].starts_with(|c: char| c.is_ascii_digit()) {
                self.after_word
                    .insert((pair[0].to_string(), pair[1].to_string()));
            }
        }
        self.numbers.extend(numbers_in(name));
    }

    fn holds(&self, n: &str) -> bool {
        self.numbers.contains(n)
    }
}

/// The numbers written in `name`, each with the points or commas between
/// its digit groups taken out and a letter right after it kept: "Lab 2.16"
/// → "216", "Platform 4b" → "4b", "Room 101" → "101".
pub(crate) fn numbers_in(name: &str) -> Vec<String> {
    let chars: Vec<char> = name.to_lowercase().chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        if !chars[i].is_ascii_digit() || (i > 0 && chars[i - 1].is_alphanumeric()) {
            i += 1;
            continue;
        }
        let mut n = String::new();
        while i < chars.len()
            && (chars[i].is_ascii_digit()
                || (matches!(chars[i], '.' | ',')
                    && chars.get(i + 1).is_some_and(char::is_ascii_digit)))
        {
            if chars[i].is_ascii_digit() {
                n.push(chars[i]);
            }
            i += 1;
        }
        // "4b", not "4bis": one letter ending the word.
        let letter = chars.get(i).filter(|c| c.is_alphabetic());
        if let Some(c) = letter.filter(|_| !chars.get(i + 1).is_some_and(|d| d.is_alphanumeric())) {
            n.push(*c);
        }
        out.push(n);
    }
    out
}

/// The digits of a whole number below 1000 as said in a numbered name
/// (`None` for a fraction, a negative or a larger number).
fn digits(t: &Tok) -> Option<String> {
    let v = t.num()?;
    (v.fract() == 0.0 && (0.0..1000.0).contains(&v)).then(|| format!("{v}"))
}

/// The letter a word spells in a name: a single letter, or a word of the
/// radio alphabet ("bravo" is b).
fn letter(t: &Tok) -> Option<char> {
    let w = t.word()?;
    let mut cs = w.chars();
    let first = cs.next().filter(char::is_ascii_alphabetic)?;
    (cs.next().is_none() || super::lexer::SPELLING_ALPHABET.contains(&w)).then_some(first)
}

/// A number word a transcriber wrote as a word that sounds like it, right
/// after a word that a numbered name starts with: "platform won" is
/// platform 1 where the world has a Platform 1.
fn heard_numbers(toks: &mut [Tok], names: &NameNumbers) {
    for i in 1..toks.len() {
        let (Some(before), Some(w)) = (toks[i - 1].word(), toks[i].word()) else {
            continue;
        };
        if let Some(v) = super::lexer::number_homophone(w) {
            if names
                .after_word
                .contains(&(before.to_string(), format!("{v}")))
            {
                toks[i] = Tok::Num(v);
            }
        }
    }
}

/// Puts the numbers of numbered names back together where they were said
/// in pieces: two to four numbers in a row ("two one six", "two fourteen"),
/// a letter or radio-alphabet word after them ("four bravo"), whose digits
/// run together are a number `names` holds. The longest run wins; a number
/// alone is left as it is.
pub(crate) fn join_name_numbers(toks: &mut Vec<Tok>, names: &NameNumbers) {
    heard_numbers(toks, names);
    let mut i = 0;
    while i < toks.len() {
        let Some(first) = digits(&toks[i]) else {
            i += 1;
            continue;
        };
        let mut best: Option<(usize, String)> = None;
        let mut said = first;
        let mut j = i + 1;
        loop {
            if let Some(c) = toks.get(j).and_then(letter) {
                let with = format!("{said}{c}");
                if names.holds(&with) {
                    best = Some((j + 1, with));
                }
            }
            if j - i > 1 && names.holds(&said) {
                best = Some((j, said.clone()));
            }
            match toks.get(j).and_then(digits) {
                Some(d) if j - i < 4 => {
                    said.push_str(&d);
                    j += 1;
                }
                _ => break,
            }
        }
        match best {
            Some((end, n)) => {
                let tok = match n.parse::<f64>() {
                    Ok(v) => Tok::Num(v),
                    Err(_) => Tok::Word(n),
                };
                toks.splice(i..end, [tok]);
                i += 1;
            }
            None => i += 1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(ns: &[&str]) -> NameNumbers {
        let mut out = NameNumbers::default();
        for n in ns {
            out.add(n);
        }
        out
    }

    fn joined(toks: &[Tok], ns: &[&str]) -> Vec<Tok> {
        let mut t = toks.to_vec();
        join_name_numbers(&mut t, &names(ns));
        t
    }

    fn w(s: &str) -> Tok {
        Tok::Word(s.into())
    }

    #[test]
    fn the_numbers_a_name_holds() {
        assert_eq!(numbers_in("Lab 2.16"), ["216"]);
        assert_eq!(numbers_in("Platform 4b"), ["4b"]);
        assert_eq!(numbers_in("Room 101, wing 3"), ["101", "3"]);
        assert_eq!(numbers_in("Studio 4bis"), ["4"]);
        assert_eq!(numbers_in("B2 store"), Vec::<String>::new());
    }

    #[test]
    fn a_number_said_in_pieces_is_the_names_number() {
        let labs = ["Lab 2.14", "Lab 2.16"];
        assert_eq!(
            joined(&[w("go"), Tok::Num(2.0), Tok::Num(14.0)], &labs),
            [w("go"), Tok::Num(214.0)]
        );
        assert_eq!(
            joined(
                &[Tok::Num(2.0), Tok::Num(1.0), Tok::Num(6.0), w("then")],
                &labs
            ),
            [Tok::Num(216.0), w("then")]
        );
        assert_eq!(
            joined(
                &[Tok::Num(4.0), w("bravo")],
                &["Platform 4a", "Platform 4b"]
            ),
            [w("4b")]
        );
        assert_eq!(
            joined(&[Tok::Num(4.0), w("b")], &["Platform 4b"]),
            [w("4b")]
        );
    }

    #[test]
    fn numbers_no_name_holds_stay_apart() {
        let labs = ["Lab 2.14"];
        let two = [Tok::Num(2.0), Tok::Num(15.0)];
        assert_eq!(joined(&two, &labs), two);
        let far = [Tok::Num(2.0), w("meters"), Tok::Num(14.0)];
        assert_eq!(joined(&far, &labs), far);
        // A number alone is no piece.
        assert_eq!(joined(&[Tok::Num(214.0)], &labs), [Tok::Num(214.0)]);
        // "four bravo" only where a name holds 4b; "delta" is a word.
        let radio = [Tok::Num(4.0), w("bravo")];
        assert_eq!(joined(&radio, &["Platform 4a"]), radio);
    }

    #[test]
    fn a_number_heard_as_a_word_after_a_names_word() {
        let platforms = ["Platform 1", "Platform 2"];
        assert_eq!(
            joined(&[w("platform"), w("won")], &platforms),
            [w("platform"), Tok::Num(1.0)]
        );
        assert_eq!(
            joined(&[w("platform"), w("too")], &platforms),
            [w("platform"), Tok::Num(2.0)]
        );
        // Only after the name's own word, and only its numbers.
        let trip = [w("go"), w("to"), w("platform"), w("for")];
        assert_eq!(joined(&trip, &platforms), trip);
    }
}
