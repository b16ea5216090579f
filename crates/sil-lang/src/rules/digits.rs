//! Numbers written in digits, as people write them: a decimal point or a
//! decimal comma, thousands separators, fractions, exponents.
//!
//! A comma between digits (no space) is read by the shape of the digits
//! around it:
//!
//! | written | read | why |
//! |---|---|---|
//! | `1,5` `2,50` `0,500` `12,25` | 1.5, 2.5, 0.5, 12.25 | one comma, not three digits after it (or a leading `0`): a decimal comma |
//! | `1,500` `12,000` | 1500, 12000 | three digits after a group of 1–3: a thousands separator, and [`european_reading`] offers the decimal reading beside it |
//! | `1,500,000` `1,500.5` | 1500000, 1500.5 | several groups, or a decimal point after them: thousands only |
//! | `1.500,5` | 1500.5 | points between groups of three, then a comma: the European form |
//! | `1,2 and 3`, `1,5,2`, `1, 5` | 1 , 2 … | a list (another number follows with `and`/`or`/`,`; several commas that are not groups of three; a space after the comma) |
//!
//! A fraction `a/b` with digits on both sides (`1/2`, `3/4`) is a/b; a
//! whole number just before it adds (`1 1/2` is 1.5); `x/0` is no number.

use super::lexer::Tok;

/// How a run of digits with commas and points is read.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Digits {
    /// One number, written plainly for `f64` parsing (`1500.5`).
    Number(String),
    /// Numbers in a list, separated by commas.
    List(Vec<String>),
}

/// Whether `group` is one to three digits that a thousands group can lead.
fn leads_thousands(group: &str) -> bool {
    (1..=3).contains(&group.len()) && !group.starts_with('0')
}

/// Whether every group in `groups` has exactly three digits.
fn all_thousands(groups: &[&str]) -> bool {
    !groups.is_empty() && groups.iter().all(|g| g.len() == 3)
}

/// Reads a run of digits, `,` and `.` (each separator between digits, as
/// the lexer collects it); `list_follows` says whether another number
/// follows it in a list ("1,2 and 3").
pub(crate) fn read(run: &str, list_follows: bool) -> Digits {
    if !run.contains(',') {
        return Digits::Number(run.to_string());
    }
    let (int, decimals) = match run.split_once('.') {
        // "1,500.5": a decimal point after the groups.
        Some((int, dec)) if int.contains(',') && !dec.contains(['.', ',']) => (int, Some(dec)),
        Some(_) => return european(run),
        None => (run, None),
    };
    let groups: Vec<&str> = int.split(',').collect();
    let (first, rest) = (groups[0], &groups[1..]);
    if leads_thousands(first) && all_thousands(rest) {
        let mut s = groups.concat();
        if let Some(d) = decimals {
            s = format!("{s}.{d}");
        }
        return Digits::Number(s);
    }
    if decimals.is_none() && groups.len() == 2 && !list_follows {
        return Digits::Number(format!("{first}.{}", groups[1]));
    }
    list(run)
}

/// "1.500,5": points between groups of three, then a decimal comma.
fn european(run: &str) -> Digits {
    if let Some((int, dec)) = run.rsplit_once(',') {
        let groups: Vec<&str> = int.split('.').collect();
        if !dec.contains('.') && leads_thousands(groups[0]) && all_thousands(&groups[1..]) {
            return Digits::Number(format!("{}.{dec}", groups.concat()));
        }
    }
    list(run)
}

fn list(run: &str) -> Digits {
    Digits::List(run.split(',').map(str::to_string).collect())
}

/// The text with each number that may be either thousands or a decimal
/// comma (`1,500`: a single comma before three digits) written in its
/// decimal reading (`1.500`), when there is one: the other way to read the
/// utterance, beside the thousands reading the lexer takes.
pub(crate) fn european_reading(text: &str) -> Option<String> {
    let chars: Vec<char> = text.chars().collect();
    let digit = |j: usize| chars.get(j).is_some_and(|c| c.is_ascii_digit());
    let mut out = String::with_capacity(text.len());
    let mut changed = false;
    let mut i = 0;
    while i < chars.len() {
        if !digit(i) || (i > 0 && (digit(i - 1) || matches!(chars[i - 1], '.' | ','))) {
            out.push(chars[i]);
            i += 1;
            continue;
        }
        let start = i;
        while digit(i) || (matches!(chars.get(i), Some('.' | ',')) && digit(i + 1)) {
            i += 1;
        }
        let run: String = chars[start..i].iter().collect();
        let ambiguous = match run.split_once(',') {
            Some((a, b)) => {
                leads_thousands(a) && b.len() == 3 && b.chars().all(|c| c.is_ascii_digit())
            }
            None => false,
        };
        if ambiguous {
            out.push_str(&run.replace(',', "."));
            changed = true;
        } else {
            out.push_str(&run);
        }
    }
    changed.then_some(out)
}

/// A fraction `numerator/denominator` at `chars[i..]` (`/` at `i`), with
/// where it ends: None unless digits follow the slash and they are not 0.
pub(crate) fn fraction(chars: &[char], i: usize, numerator: f64) -> Option<(f64, usize)> {
    if chars.get(i) != Some(&'/') {
        return None;
    }
    let mut j = i + 1;
    while chars.get(j).is_some_and(|c| c.is_ascii_digit()) {
        j += 1;
    }
    let den: String = chars[i + 1..j].iter().collect();
    let den = den.parse::<f64>().ok().filter(|d| *d > 0.0)?;
    Some((numerator / den, j))
}

/// Adds a proper fraction to a whole number just before it ("1 1/2").
pub(crate) fn push_fraction(out: &mut Vec<Tok>, value: f64) {
    if value < 1.0 {
        if let Some(Tok::Num(whole)) = out.last_mut() {
            if whole.fract() == 0.0 && *whole >= 0.0 {
                *whole += value;
                return;
            }
        }
    }
    out.push(Tok::Num(value));
}

#[cfg(test)]
mod tests {
    use super::*;

    fn number(run: &str) -> String {
        match read(run, false) {
            Digits::Number(s) => s,
            Digits::List(l) => panic!("{run} read as a list {l:?}"),
        }
    }

    #[test]
    fn commas_by_the_shape_of_the_digits() {
        assert_eq!(number("1,5"), "1.5");
        assert_eq!(number("2,50"), "2.50");
        assert_eq!(number("0,500"), "0.500");
        assert_eq!(number("12,25"), "12.25");
        assert_eq!(number("1,500"), "1500");
        assert_eq!(number("1,500,000"), "1500000");
        assert_eq!(number("1,500.5"), "1500.5");
        assert_eq!(number("1.500,5"), "1500.5");
        assert_eq!(number("2.5"), "2.5");
        assert_eq!(
            read("1,5,2", false),
            Digits::List(vec!["1".into(), "5".into(), "2".into()])
        );
        assert_eq!(
            read("1,2", true),
            Digits::List(vec!["1".into(), "2".into()])
        );
        assert!(matches!(read("1.5,2", false), Digits::List(_)));
    }

    #[test]
    fn only_a_comma_before_three_digits_has_a_second_reading() {
        assert_eq!(
            european_reading("go forward 1,500 meters").as_deref(),
            Some("go forward 1.500 meters")
        );
        assert_eq!(european_reading("go forward 1,5 meters"), None);
        assert_eq!(european_reading("go 1,500,000 m"), None);
        assert_eq!(european_reading("go 1,500.5 m"), None);
        assert_eq!(european_reading("room 0,500"), None);
    }

    #[test]
    fn fractions() {
        let chars: Vec<char> = "/2 meter".chars().collect();
        assert_eq!(fraction(&chars, 0, 1.0), Some((0.5, 2)));
        let zero: Vec<char> = "/0".chars().collect();
        assert_eq!(fraction(&zero, 0, 1.0), None);
        let mut out = vec![Tok::Num(1.0)];
        push_fraction(&mut out, 0.5);
        assert_eq!(out, vec![Tok::Num(1.5)]);
        let mut out = vec![Tok::Num(1.5)];
        push_fraction(&mut out, 0.5);
        assert_eq!(out, vec![Tok::Num(1.5), Tok::Num(0.5)]);
    }
}
