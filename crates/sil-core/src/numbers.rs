//! English number words: the one table that the parser reads numbers
//! with (`sil-lang`'s lexer) and the bench's phrasing writes them with.

/// 0 to 19 in words, by value.
pub const UNITS: [&str; 20] = [
    "zero",
    "one",
    "two",
    "three",
    "four",
    "five",
    "six",
    "seven",
    "eight",
    "nine",
    "ten",
    "eleven",
    "twelve",
    "thirteen",
    "fourteen",
    "fifteen",
    "sixteen",
    "seventeen",
    "eighteen",
    "nineteen",
];

/// The tens in words, by the tens digit (`TENS[2]` is "twenty"); 0 and 10
/// have no word here.
pub const TENS: [&str; 10] = [
    "", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety",
];

/// "hundred", the one scale below a thousand.
pub const HUNDRED: &str = "hundred";

/// The scale words above a hundred and their factors.
pub const SCALES: [(&str, f64); 3] = [("thousand", 1e3), ("million", 1e6), ("billion", 1e9)];

/// The value of a word of [`UNITS`] ("seven" → 7).
pub fn unit_value(w: &str) -> Option<f64> {
    UNITS.iter().position(|u| *u == w).map(|i| i as f64)
}

/// The value of a word of [`TENS`] ("forty" → 40).
pub fn tens_value(w: &str) -> Option<f64> {
    TENS.iter()
        .position(|t| !t.is_empty() && *t == w)
        .map(|i| (i * 10) as f64)
}

/// The factor of a scale word of [`SCALES`] ("thousand" → 1000).
pub fn scale_value(w: &str) -> Option<f64> {
    SCALES.iter().find(|(s, _)| *s == w).map(|(_, f)| *f)
}

/// A whole number below 1000 in words ("one hundred and twenty",
/// "forty-five").
pub fn number_words(n: u32) -> String {
    let unit = |i: u32| UNITS[i as usize % UNITS.len()];
    match n {
        0..=19 => unit(n).to_string(),
        20..=99 => {
            let (t, u) = (n / 10, n % 10);
            if u == 0 {
                TENS[t as usize].to_string()
            } else {
                format!("{}-{}", TENS[t as usize], unit(u))
            }
        }
        _ => {
            let (h, rest) = (n / 100, n % 100);
            if rest == 0 {
                format!("{} {HUNDRED}", unit(h))
            } else {
                format!("{} {HUNDRED} and {}", unit(h), number_words(rest))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_and_values_agree_both_ways() {
        for n in 0..1000u32 {
            let words = number_words(n);
            assert!(!words.is_empty(), "{n}");
        }
        for (i, w) in UNITS.iter().enumerate() {
            assert_eq!(unit_value(w), Some(i as f64));
        }
        assert_eq!(tens_value("ninety"), Some(90.0));
        assert_eq!(tens_value(""), None);
        assert_eq!(scale_value("million"), Some(1e6));
        assert_eq!(number_words(7), "seven");
        assert_eq!(number_words(45), "forty-five");
        assert_eq!(number_words(120), "one hundred and twenty");
        assert_eq!(number_words(300), "three hundred");
    }

    #[test]
    fn every_word_is_lower_case_and_unique() {
        let all: Vec<&str> = UNITS
            .iter()
            .chain(TENS.iter().filter(|t| !t.is_empty()))
            .copied()
            .chain([HUNDRED])
            .chain(SCALES.iter().map(|(s, _)| *s))
            .collect();
        for w in &all {
            assert_eq!(*w, w.to_lowercase());
            assert_eq!(all.iter().filter(|x| *x == w).count(), 1, "{w}");
        }
    }
}
