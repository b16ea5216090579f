//! Matching spoken names against known ones (places, objects, taught
//! phrases) in the way people say them.
//!
//! Names compare after normalisation: lower case, possessive `'s` dropped,
//! punctuation and `_` turned into spaces, articles ("the", "a", "an")
//! dropped (a last "a" is a letter: "Aisle A"), a title before a name and a
//! noun dropped ("Ms. Ortiz's Office" = "Ortiz office") — so "the
//! Professor's office" = "professor office" = `professor_office`. Anything else is scored by string similarity and
//! returned as ranked candidates: ambiguity is information for a
//! clarification question, not an error.

/// Titles written before a person's name.
pub const TITLES: &[&str] = &[
    "mr",
    "ms",
    "mrs",
    "miss",
    "dr",
    "prof",
    "mx",
    "professor",
    "doctor",
    "mister",
];

/// Words that name the same kind of room in building names ("the women's
/// bathroom" is the "Women's Restroom"), and plurals said without their
/// apostrophe ("mens room"), each group's first word standing for all.
const SYNONYMS: &[&[&str]] = &[
    &[
        "restroom", "bathroom", "toilet", "toilets", "washroom", "lavatory", "wc",
    ],
    &["lab", "laboratory"],
    &["men", "mens"],
    &["women", "womens"],
    &["children", "childrens"],
];

/// The word standing for `w`'s group of `SYNONYMS` (`w` itself if none).
pub fn canonical_word(w: &str) -> &str {
    SYNONYMS.iter().find(|g| g.contains(&w)).map_or(w, |g| g[0])
}

/// The words of `SYNONYMS` that name what `w` names, `w` among them.
pub fn word_synonyms(w: &str) -> &[&str] {
    SYNONYMS
        .iter()
        .find(|g| g.contains(&w))
        .copied()
        .unwrap_or(&[])
}

/// Normalises a spoken or written name (see the module docs).
pub fn normalize_name(name: &str) -> String {
    let lower = name.to_lowercase().replace(['’', '`'], "'");
    let words: Vec<String> = lower
        .split(|c: char| c.is_whitespace() || c == '_' || c == '-')
        .map(|raw| {
            let w = raw.strip_suffix("'s").unwrap_or(raw);
            w.chars()
                .filter(|c| c.is_alphanumeric())
                .collect::<String>()
        })
        .filter(|w| !w.is_empty())
        .collect();
    let n = words.len();
    let content: Vec<&str> = words
        .iter()
        .enumerate()
        // A last "a" is a letter ("Aisle A"), not an article; a title
        // before a name and a noun is how the name is written, not said
        // ("Ms. Ortiz's Office" is "Ortiz's office"; "prof office" keeps it).
        .filter(|(i, w)| {
            let article = matches!(w.as_str(), "the" | "a" | "an") && *i + 1 < n;
            let title = TITLES.contains(&w.as_str()) && *i + 2 < n;
            // "Gallery number 2", "room no. 101": the number is the name.
            let numbered = matches!(w.as_str(), "number" | "no" | "nr" | "num")
                && words
                    .get(*i + 1)
                    .is_some_and(|next| next.starts_with(|c: char| c.is_ascii_digit()));
            !article && !title && !numbered
        })
        .map(|(_, w)| w.as_str())
        .collect();
    // A name made only of articles ("a") keeps them.
    if content.is_empty() {
        return words.join(" ");
    }
    // "three a" is "3a" ("Study Room 3A"): a number and a letter, one word.
    let mut out: Vec<String> = Vec::with_capacity(content.len());
    for w in content {
        let letter = w.len() == 1 && w.chars().all(|c| c.is_ascii_lowercase());
        match out.last_mut() {
            Some(prev) if letter && prev.chars().all(|c| c.is_ascii_digit()) => prev.push_str(w),
            _ => out.push(w.to_string()),
        }
    }
    out.join(" ")
}

/// Whether two normalised names are the same name, spaces aside ("work
/// shop" is "workshop", as a transcriber may split or join a word) and
/// words of one meaning in building names aside ("bathroom", "restroom").
pub fn same_name(a: &str, b: &str) -> bool {
    let canonical = |s: &str| {
        s.split(' ')
            .map(canonical_word)
            .collect::<Vec<_>>()
            .join(" ")
    };
    a == b || a.replace(' ', "") == b.replace(' ', "") || canonical(a) == canonical(b)
}

/// Similarity of two normalised names in [0, 1]: 1 only when they are
/// the same name ([`same_name`]); otherwise the best of Jaro–Winkler, normalised Levenshtein and a
/// word-overlap score ("lab" against "robotics lab"), capped at 0.99.
pub fn name_similarity(a: &str, b: &str) -> f64 {
    if same_name(a, b) {
        return 1.0;
    }
    let chars = strsim::jaro_winkler(a, b).max(strsim::normalized_levenshtein(a, b));
    let wa: Vec<&str> = a.split(' ').collect();
    let wb: Vec<&str> = b.split(' ').collect();
    // A letter or number that tells rooms apart ("Seminar Room B", "Room
    // 204") is no typo: the same words with another one (or with one the
    // name lacks) are another name.
    let split = |ws: &[&str]| -> (Vec<String>, Vec<String>) {
        let n = ws.len();
        let mut designators = Vec::new();
        let mut rest = Vec::new();
        for (i, w) in ws.iter().enumerate() {
            let letter =
                i + 1 == n && n > 1 && w.len() == 1 && w.chars().all(|c| c.is_ascii_alphabetic());
            if letter || w.chars().any(|c| c.is_ascii_digit()) {
                designators.push(w.to_string());
            } else {
                rest.push(w.to_string());
            }
        }
        (designators, rest)
    };
    let may_have_one = a.bytes().any(|c| c.is_ascii_digit())
        || (wa.len() > 1 && wa.last().is_some_and(|w| w.len() == 1));
    let other_designator = may_have_one && {
        let ((da, ra), (db, rb)) = (split(&wa), split(&wb));
        !da.is_empty()
            && da != db
            && (db.is_empty() || da.len() == db.len())
            && rb.iter().all(|w| ra.contains(w))
    };
    let shared = wa.iter().filter(|w| wb.contains(w)).count() as f64;
    let overlap = if shared > 0.0 {
        0.9 * shared / wa.len().max(wb.len()) as f64 + 0.05
    } else {
        0.0
    };
    let score = chars.max(overlap).min(0.99);
    if other_designator {
        score.min(DESIGNATOR_MISMATCH)
    } else {
        score
    }
}

/// The highest similarity of names that differ in a letter or number that
/// tells rooms apart.
const DESIGNATOR_MISMATCH: f64 = 0.6;

/// A candidate for a spoken name.
#[derive(Debug, Clone, PartialEq)]
pub struct NameMatch {
    /// The key of the entry that matched.
    pub key: String,
    /// Similarity in [0, 1]; 1 is an exact match after normalisation.
    pub score: f64,
    /// The name of the entry that matched best.
    pub matched: String,
}

/// Ranks entries `(key, names)` by how well one of their names matches
/// `query`, best first (ties by key), keeping those scoring at least `min_score`.
pub fn rank_names<'a, I, N>(entries: I, query: &str, min_score: f64) -> Vec<NameMatch>
where
    I: IntoIterator<Item = (&'a str, N)>,
    N: IntoIterator<Item = &'a str>,
{
    let q = normalize_name(query);
    if q.is_empty() {
        return Vec::new();
    }
    let mut out: Vec<NameMatch> = entries
        .into_iter()
        .filter_map(|(key, names)| {
            names
                .into_iter()
                .map(|n| (name_similarity(&q, &normalize_name(n)), n))
                .max_by(|a, b| a.0.total_cmp(&b.0))
                .map(|(score, n)| NameMatch {
                    key: key.to_string(),
                    score,
                    matched: n.to_string(),
                })
        })
        .filter(|m| m.score >= min_score)
        .collect();
    out.sort_by(|a, b| b.score.total_cmp(&a.score).then_with(|| a.key.cmp(&b.key)));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalisation_and_ranking() {
        assert_eq!(
            normalize_name("The Professor's Office!"),
            "professor office"
        );
        assert_eq!(normalize_name("a"), "a");
        assert_eq!(normalize_name("Aisle A"), "aisle a");
        assert_eq!(normalize_name("go to the aisle"), "go to aisle");
        assert_eq!(normalize_name("Ms. Ortiz's Office"), "ortiz office");
        assert_eq!(normalize_name("prof office"), "prof office");
        assert_eq!(normalize_name("Lab 2B"), "lab 2b");
        assert_eq!(normalize_name("lab 2 b"), "lab 2b");
        assert_eq!(normalize_name("lab number 2"), "lab 2");
        assert_eq!(normalize_name("room no. 101"), "room 101");
        assert_eq!(normalize_name("professor kim's lab"), "kim lab");
        assert_eq!(normalize_name("the professor's office"), "professor office");
        assert!(same_name("women bathroom", "womens restroom"));
        assert!(same_name("laboratory", "lab"));
        assert!(!same_name("women bathroom", "men restroom"));
        assert!(name_similarity("seminar room a", "seminar room b") <= 0.6);
        assert!(name_similarity("seminar room a", "seminar room") <= 0.6);
        assert!(name_similarity("seminar room a", "seminar") <= 0.6);
        assert!(name_similarity("seminar room", "seminar room b") > 0.8);
        assert!(name_similarity("toilet i guess", "toilet") > 0.6);
        assert!(name_similarity("gallery 1 and gallery 2", "gallery 1") > 0.6);
        let entries = [
            ("kitchen", vec!["kitchen", "coffee room"]),
            ("robotics_lab", vec!["robotics_lab", "Robotics Lab", "lab"]),
        ];
        let it = || entries.iter().map(|(k, n)| (*k, n.iter().copied()));
        assert_eq!(rank_names(it(), "the lab", 0.5)[0].score, 1.0);
        let typo = rank_names(it(), "kitchn", 0.5);
        assert_eq!(typo[0].key, "kitchen");
        assert!(typo[0].score > 0.8 && typo[0].score < 1.0);
        assert!(rank_names(it(), "  ", 0.0).is_empty());
    }
}
