#!/usr/bin/env python3
"""Writes english.tsv: the commonest English words with how often they are
used and which parts of speech they can be — the parser's word knowledge
(how informative a word is, whether it can name a thing).

Sources, both real word knowledge and neither hand-written:
- frequency: the `wordfreq` package's English data (Zipf scale: 7 is "the",
  3 a word used once per million words), data CC BY-SA 4.0, by Robyn Speer;
- parts of speech: Princeton WordNet 3.0 as Debian's `wordnet-base` ships it
  (/usr/share/wordnet), with WordNet's own morphology (`morphy`: its
  detachment rules and exception lists), and how often each part of speech
  was used in WordNet's sense-tagged texts (`cntlist.rev`, SemCor counts),
  WordNet licence.

Run (the output is committed; rerun only to change it):
  apt-get install wordnet-base
  python3 -m venv /tmp/wf && /tmp/wf/bin/pip install wordfreq==3.1.1
  /tmp/wf/bin/python crates/sil-lang/lexicon/make_english.py > crates/sil-lang/lexicon/english.tsv
"""
import re
import sys

import wordfreq

WORDNET = "/usr/share/wordnet"
TOP = 40000
POS = {"n": "noun", "v": "verb", "a": "adj", "r": "adv"}
# WordNet's morphy: suffixes detached to find a base form, per part of speech.
DETACH = {
    "n": [("s", ""), ("ses", "s"), ("xes", "x"), ("zes", "z"), ("ches", "ch"),
          ("shes", "sh"), ("men", "man"), ("ies", "y")],
    "v": [("s", ""), ("ies", "y"), ("es", "e"), ("es", ""), ("ed", "e"),
          ("ed", ""), ("ing", "e"), ("ing", "")],
    "a": [("er", ""), ("est", ""), ("er", "e"), ("est", "e")],
    "r": [],
}


def lemmas(pos):
    out = set()
    with open(f"{WORDNET}/index.{POS[pos]}", encoding="latin-1") as f:
        for line in f:
            if not line.startswith(" "):
                out.add(line.split(" ", 1)[0])
    return out


def exceptions(pos):
    out = {}
    with open(f"{WORDNET}/{POS[pos]}.exc", encoding="latin-1") as f:
        for line in f:
            parts = line.split()
            out[parts[0]] = parts[1:]
    return out


def tag_counts():
    """Tagged uses per (lemma, part of speech), from cntlist.rev."""
    kind = {"1": "n", "2": "v", "3": "a", "4": "r", "5": "a"}
    out = {}
    with open(f"{WORDNET}/cntlist.rev", encoding="latin-1") as f:
        for line in f:
            key, _, count = line.split()
            lemma, rest = key.split("%", 1)
            k = (lemma, kind[rest[0]])
            out[k] = out.get(k, 0) + int(count)
    return out


def main():
    index = {p: lemmas(p) for p in POS}
    exc = {p: exceptions(p) for p in POS}
    tags = tag_counts()

    def bases(word, pos):
        """The word's base forms of that part of speech (WordNet's morphy)."""
        out = {word} & index[pos]
        out |= set(exc[pos].get(word, [])) & index[pos]
        for suf, rep in DETACH[pos]:
            if word.endswith(suf) and word[: len(word) - len(suf)] + rep in index[pos]:
                out.add(word[: len(word) - len(suf)] + rep)
        return out

    print("# word\tzipf\tparts of speech it can be, each with its tagged uses (n noun, v verb,")
    print("# a adjective, r adverb; \"n3 v40\": a noun 3 times and a verb 40 times; - none in WordNet)")
    print(f"# the {TOP} commonest words of wordfreq 3.1.1 (English), written by make_english.py")
    for word in wordfreq.top_n_list("en", TOP):
        if not re.fullmatch(r"[a-z]+(?:['-][a-z]+)*", word):
            continue
        zipf = wordfreq.zipf_frequency(word, "en")
        w = word.replace("-", "_")
        parts = []
        for p in POS:
            b = bases(w, p)
            if b:
                parts.append(f"{p}{sum(tags.get((x, p), 0) for x in b)}")
        pos = " ".join(parts) or "-"
        print(f"{word}\t{zipf:.2f}\t{pos}")


if __name__ == "__main__":
    sys.exit(main())
