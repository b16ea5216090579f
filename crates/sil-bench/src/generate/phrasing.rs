//! Ways of saying things: a seeded choice among templates, place names
//! through their display names and aliases, numbers as digits or words,
//! units spelled several ways, and polite wrappers.

use rand::rngs::StdRng;
use rand::Rng;
use sil_world::Place;

/// A seeded chooser of wordings.
pub struct Phrasing {
    rng: StdRng,
}

use sil_core::numbers::number_words;

/// A number as digits, without a trailing ".0".
pub fn digits(x: f64) -> String {
    let r = (x * 100.0).round() / 100.0;
    if r.fract() == 0.0 {
        format!("{r:.0}")
    } else {
        format!("{r}")
    }
}

impl Phrasing {
    /// A chooser seeded with `rng`.
    pub fn new(rng: StdRng) -> Self {
        Self { rng }
    }

    /// One of `options`.
    pub fn pick<'a, T: ?Sized>(&mut self, options: &[&'a T]) -> &'a T {
        options[self.rng.random_range(0..options.len())]
    }

    /// An index into a list of `len` items (`len` > 0).
    pub fn index(&mut self, len: usize) -> usize {
        self.int(0, len as u32 - 1) as usize
    }

    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.rng.random_bool(p.clamp(0.0, 1.0))
    }

    /// A whole number in `lo..=hi`.
    pub fn int(&mut self, lo: u32, hi: u32) -> u32 {
        self.rng.random_range(lo..=hi)
    }

    /// A place as people say it: "the kitchen", "the coffee room".
    pub fn place(&mut self, p: &Place) -> String {
        let mut names: Vec<String> = vec![p.display_name.to_lowercase()];
        names.extend(p.aliases.iter().map(|a| a.to_lowercase()));
        let name = names[self.rng.random_range(0..names.len())].clone();
        format!("the {name}")
    }

    /// A number: digits, or words for whole numbers and halves.
    pub fn number(&mut self, x: f64) -> String {
        let whole = x.fract() == 0.0 && (0.0..1000.0).contains(&x);
        let half = (x.fract() - 0.5).abs() < 1e-9 && (1.0..20.0).contains(&x);
        if whole && self.chance(0.4) {
            number_words(x as u32)
        } else if half && self.chance(0.4) {
            format!("{} and a half", number_words(x.trunc() as u32))
        } else {
            digits(x)
        }
    }

    /// A distance: "2 meters", "two metres", "1.5 m", "50 centimeters".
    pub fn distance(&mut self, m: f64) -> String {
        if m < 1.0 && self.chance(0.5) {
            let cm = (m * 100.0).round();
            let unit = self.pick(&["centimeters", "cm", "centimetres"]);
            return format!("{} {unit}", self.number(cm));
        }
        let n = self.number(m);
        let plural = m != 1.0;
        let unit = match self.int(0, 2) {
            0 => "m".to_string(),
            1 => if plural { "meters" } else { "meter" }.to_string(),
            _ => if plural { "metres" } else { "metre" }.to_string(),
        };
        format!("{n} {unit}")
    }

    /// An angle: "90 degrees", "ninety degrees", "45°".
    pub fn angle(&mut self, deg: f64) -> String {
        match self.int(0, 2) {
            0 => format!("{}°", digits(deg)),
            _ => format!("{} degrees", self.number(deg)),
        }
    }

    /// A command wrapped the way people ask: "please …", "could you …".
    pub fn polite(&mut self, command: &str) -> String {
        match self.int(0, 7) {
            0 => format!("please {command}"),
            1 => format!("could you {command}?"),
            2 => format!("can you {command}"),
            3 => format!("{command}, please"),
            4 => format!("hey robot, {command}"),
            5 => format!("I want you to {command}"),
            _ => command.to_string(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_as_words() {
        assert_eq!(number_words(7), "seven");
        assert_eq!(number_words(45), "forty-five");
        assert_eq!(number_words(90), "ninety");
        assert_eq!(number_words(120), "one hundred and twenty");
        assert_eq!(number_words(180), "one hundred and eighty");
        assert_eq!(digits(1.5), "1.5");
        assert_eq!(digits(2.0), "2");
    }
}
