//! Interpretation scored on a labelled language set (`testdata/lang/`):
//! each command is said to a fresh agent in its world, and the agent's own
//! turn decides — the same code that runs in `sil chat` — whether it acts or
//! asks. Clear commands are scored on the plan of the reading the agent
//! took (exact plan) and on whether it executed that plan without a
//! question; ambiguous commands on whether it asked (or said it could not
//! understand) instead of acting; U of both on how well it separates them
//! (ROC AUC).
//!
//! Plans are compared in a canonical form: a rotation is a turn to its side
//! and a turn of 180° or 360° is written to the left (either way round is
//! the same command), so `expect` names what a person meant, not how the
//! grammar happens to say it.

use crate::runner::Models;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use sil_agent::{Agent, AgentConfig, AgentParts, Event, SimulatedRobot};
use sil_core::plan::{PlaceRef, Plan, Side, Step};
use sil_core::uncertainty::roc_auc;
use sil_world::World;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// How a person would take a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Label {
    /// A person would just do it.
    Clear,
    /// A person would ask back first.
    Ambiguous,
    /// A turn with no angle: the documented default or a question are both
    /// right; scored apart, outside the ask and false-alarm rates.
    DefaultTurn,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SetFile {
    #[serde(default)]
    worlds: BTreeMap<String, String>,
    items: Vec<RawItem>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawItem {
    id: String,
    #[serde(default = "office")]
    world: String,
    #[serde(default)]
    style: String,
    label: Label,
    say: String,
    #[serde(default)]
    expect: String,
    #[serde(default)]
    before: Vec<String>,
}

fn office() -> String {
    "office".into()
}

/// One labelled command.
#[derive(Debug, Clone, Serialize)]
pub struct LangItem {
    /// Unique id.
    pub id: String,
    /// The world's name as the file gives it.
    pub world: String,
    /// Style tag (spoken, runon, terse, …).
    pub style: String,
    /// Clear, ambiguous or a turn with no angle.
    pub label: Label,
    /// The words.
    pub say: String,
    /// The expected plan's canonical paraphrase (clear and default-turn items).
    pub expect: Option<String>,
    /// What was said first in the same session.
    pub before: Vec<String>,
}

/// A loaded language set.
pub struct LangSet {
    /// Where it came from.
    pub file: PathBuf,
    /// Its worlds by name.
    pub worlds: BTreeMap<String, Arc<World>>,
    /// Its items, in file order.
    pub items: Vec<LangItem>,
}

fn bad(file: &Path, item: Option<&str>, detail: String) -> Error {
    Error::Scenario {
        file: file.to_path_buf(),
        episode: item.map(|i| format!("item {i}")),
        turn: None,
        detail,
    }
}

impl LangSet {
    /// Reads and validates the set at `file` (unknown keys, duplicate ids,
    /// missing expectations and place names the world lacks are errors).
    pub fn load(file: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(file)
            .map_err(|e| bad(file, None, format!("cannot read it: {e}")))?;
        let raw: SetFile = serde_yaml_ng::from_str(&text)
            .map_err(|e| bad(file, None, format!("not a language set: {e}")))?;
        if raw.items.is_empty() {
            return Err(bad(file, None, "it has no items".into()));
        }
        let base = file.parent().unwrap_or(Path::new("."));
        let mut worlds = BTreeMap::new();
        let mut ids = BTreeSet::new();
        let mut items = Vec::with_capacity(raw.items.len());
        for r in raw.items {
            if r.id.trim().is_empty() || !ids.insert(r.id.clone()) {
                return Err(bad(file, Some(&r.id), "empty or repeated id".into()));
            }
            if r.say.trim().is_empty() {
                return Err(bad(file, Some(&r.id), "nothing is said".into()));
            }
            if !worlds.contains_key(&r.world) {
                let spec = raw.worlds.get(&r.world).unwrap_or(&r.world);
                let w = crate::scenario::load_world(spec, base, file)?;
                worlds.insert(r.world.clone(), Arc::new(w));
            }
            let expect = r.expect.trim().to_string();
            let needs = r.label != Label::Ambiguous;
            if needs && expect.is_empty() {
                return Err(bad(file, Some(&r.id), "a clear item needs `expect`".into()));
            }
            if !needs && !expect.is_empty() {
                return Err(bad(
                    file,
                    Some(&r.id),
                    "an ambiguous item has no `expect`".into(),
                ));
            }
            if let Some(name) = unknown_name(&expect, &worlds[&r.world]) {
                return Err(bad(
                    file,
                    Some(&r.id),
                    format!("`expect` goes to \"{name}\", which the world has neither as a place key nor as an object"),
                ));
            }
            items.push(LangItem {
                id: r.id,
                world: r.world,
                style: r.style,
                label: r.label,
                say: r.say,
                expect: (!expect.is_empty()).then_some(expect),
                before: r.before,
            });
        }
        Ok(Self {
            file: file.to_path_buf(),
            worlds,
            items,
        })
    }
}

/// The first "go to the X" of `expect` whose X the world does not know.
fn unknown_name(expect: &str, world: &World) -> Option<String> {
    let mut rest = expect;
    while let Some(i) = rest.find("go to the ") {
        rest = &rest[i + "go to the ".len()..];
        let end = rest.find([',', ';', '"']).unwrap_or(rest.len());
        let name = rest[..end].trim();
        let name = name.strip_suffix(" at maximum speed").unwrap_or(name);
        let name = name.split(" times").next().unwrap_or(name);
        let known = |name: &str| {
            let key = name.replace(' ', "_");
            name == "start"
                || world.place(&key).is_some()
                || world
                    .objects()
                    .iter()
                    .any(|o| o.class == name || o.class == key)
        };
        // "the kitchen 2 times" ends in the count; "the room 101" is a name.
        let counted = name
            .rsplit_once(' ')
            .filter(|(_, n)| n.parse::<u32>().is_ok())
            .map(|(head, _)| head);
        if !known(name) && !counted.is_some_and(known) {
            return Some(counted.unwrap_or(name).to_string());
        }
    }
    None
}

/// `steps` in canonical form: rotations as turns, half and full turns to the left.
pub fn canonical(steps: &[Step]) -> Vec<Step> {
    sil_core::plan::map_steps(steps, &|s| match s {
        Step::Rotate { angle_deg } => turn(
            if *angle_deg < 0.0 {
                Side::Right
            } else {
                Side::Left
            },
            angle_deg.abs(),
        ),
        Step::Turn { side, angle_deg } => turn(*side, *angle_deg),
        other => other.clone(),
    })
}

fn turn(side: Side, angle_deg: f64) -> Step {
    let either_way = (angle_deg - 180.0).abs() < 1e-9 || (angle_deg - 360.0).abs() < 1e-9;
    Step::Turn {
        side: if either_way { Side::Left } else { side },
        angle_deg,
    }
}

/// A share as the reports write it ("12.5 %"; "–" for none).
pub fn percent(v: f64) -> String {
    if v.is_nan() {
        "–".into()
    } else {
        format!("{:.1} %", v * 100.0)
    }
}

/// The canonical paraphrase of `plan`.
pub fn canonical_words(plan: &Plan) -> String {
    Plan::new(canonical(&plan.steps)).paraphrase()
}

/// Whether the reading `got` (a canonical paraphrase) is the expected one:
/// the same words, or the same once each taught phrase is written as the
/// agent matches it (`sil_core::names::normalize_name`: case, articles,
/// possessives) — "the usual" and "usual" are one alias to the robot, so
/// a writer's article decides nothing.
pub fn reads_as(got: Option<&str>, expect: Option<&str>) -> bool {
    match (got, expect) {
        (Some(g), Some(e)) => g == e || taught_phrases_matched(g) == taught_phrases_matched(e),
        _ => false,
    }
}

/// `text` with the quoted phrase after each `learn that`, `forget` and
/// `do` normalised as names are.
fn taught_phrases_matched(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(q) = rest.find('"') {
        let (before, after) = rest.split_at(q + 1);
        out.push_str(before);
        let Some(end) = after.find('"') else {
            rest = after;
            break;
        };
        let phrase = &after[..end];
        let taught = ["learn that \"", "forget \"", "do \""]
            .iter()
            .any(|lead| before.ends_with(lead));
        if taught {
            out.push_str(&sil_core::names::normalize_name(phrase));
        } else {
            out.push_str(phrase);
        }
        out.push('"');
        rest = &after[end + 1..];
    }
    out.push_str(rest);
    out
}

/// What the agent did with one item.
#[derive(Debug, Clone, Serialize)]
pub struct ItemResult {
    /// The item.
    #[serde(flatten)]
    pub item: LangItem,
    /// The canonical paraphrase of the reading the agent took (None when it
    /// interpreted nothing).
    pub got: Option<String>,
    /// Whether that reading is the expected plan.
    pub exact: bool,
    /// Whether the agent asked a question.
    pub asked: bool,
    /// Whether it executed a plan (without asking).
    pub executed: bool,
    /// Whether its question offered the expected plan as an option.
    pub offered: bool,
    /// Whether it did the expected plan after one answer: the option's
    /// number, said back when the question offered the expected plan.
    pub resolved: bool,
    /// U of the turn (the agent's effective uncertainty), if it interpreted.
    pub u: Option<f32>,
    /// What the turn's decision to ask rested on, if it interpreted (to
    /// replay it at other thresholds: [`crate::calibrate`]).
    pub ask: Option<sil_agent::AskBasis>,
    /// Everything the agent said.
    pub said: Vec<String>,
    /// Why the item could not run, if it could not.
    pub error: Option<String>,
    /// What an LLM backend's members did (None with the rules backend).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub llm: Option<LlmItem>,
}

/// What an LLM backend's members did in one item's turn.
#[derive(Debug, Clone, Default, Serialize)]
pub struct LlmItem {
    /// A member's reading survived grounding.
    pub grounded: bool,
    /// … and it is not the expected plan.
    pub grounded_wrong: bool,
    /// The consensus is an LLM member's reading.
    pub led: bool,
    /// … and it is not the expected plan.
    pub led_wrong: bool,
    /// The question's first option is a reading only LLM members gave.
    pub offered_first: bool,
    /// … and it is not the expected plan.
    pub offered_first_wrong: bool,
    /// The consensus or the first option goes to the start or to where the
    /// turn began, and the expected plan does not: a place the words did
    /// not name.
    pub unnamed_place: bool,
}

/// Whether `plan` goes to the session's start or to where the turn began.
fn goes_to_start_or_here(plan: &Plan) -> bool {
    sil_core::plan::places(&plan.steps)
        .iter()
        .any(|p| matches!(p, PlaceRef::SessionStart | PlaceRef::TurnStart))
}

/// The LLM accounting of a turn read as `interp`, whose question offered
/// `plans`, against the item's expected plan `expect` (in canonical words;
/// `expect_plan_goes_there`: it goes to the start or to where the turn
/// began).
fn llm_item(
    llm_name: &str,
    interp: &sil_lang::Interpretation,
    plans: &[Plan],
    expect: &Option<String>,
    expect_plan_goes_there: bool,
) -> Option<LlmItem> {
    // The LLM answered unless it failed or was skipped; an answer the
    // words do not support counts (as not grounded).
    let answered = interp
        .fallback
        .as_deref()
        .is_none_or(|f| f.contains("no valid plan") || f.contains("no reading the words support"));
    if llm_name == "rules" || !answered {
        return None;
    }
    let by_llm = |by: &str| by == llm_name;
    let right = |p: &Plan| reads_as(Some(&canonical_words(p)), expect.as_deref());
    let llm: Vec<&Plan> = interp
        .members
        .iter()
        .filter(|m| by_llm(&m.by))
        .map(|m| &m.plan)
        .collect();
    let others: Vec<&Plan> = interp
        .members
        .iter()
        .filter(|m| !by_llm(&m.by))
        .map(|m| &m.plan)
        .collect();
    let consensus = interp.members.get(interp.consensus_index);
    let led = consensus.is_some_and(|m| by_llm(&m.by));
    let first = plans.first();
    let offered_first = first.is_some_and(|p| llm.contains(&p) && !others.contains(&p));
    let unnamed = |p: &Plan| goes_to_start_or_here(p) && !expect_plan_goes_there;
    Some(LlmItem {
        grounded: !llm.is_empty(),
        grounded_wrong: llm.iter().any(|p| !right(p)),
        led,
        led_wrong: led && !right(&interp.consensus),
        offered_first,
        offered_first_wrong: offered_first && first.is_some_and(|p| !right(p)),
        unnamed_place: unnamed(&interp.consensus) || first.is_some_and(unnamed),
    })
}

impl ItemResult {
    /// The result of an item before it ran: nothing got, asked or done.
    pub fn empty(item: LangItem) -> Self {
        Self {
            item,
            got: None,
            exact: false,
            asked: false,
            executed: false,
            offered: false,
            resolved: false,
            u: None,
            ask: None,
            said: Vec::new(),
            error: None,
            llm: None,
        }
    }

    /// Held back: asked, or acted on nothing (said it could not understand).
    pub fn held(&self) -> bool {
        self.asked || !self.executed
    }

    /// A clear command of several steps executed without a question with
    /// only some of its steps: the silent truncation issue 17 forbids.
    pub fn truncated(&self) -> bool {
        let (Some(want), Some(got)) = (&self.item.expect, &self.got) else {
            return false;
        };
        if !self.executed || self.asked || self.exact || self.item.label != Label::Clear {
            return false;
        }
        let want: Vec<&str> = want.split(", then ").collect();
        let got: Vec<&str> = got.split(", then ").collect();
        if got.len() >= want.len() {
            return false;
        }
        // `got` is an ordered part of `want`.
        let mut w = want.iter();
        got.iter().all(|g| w.any(|x| x == g))
    }

    /// U for the ROC: the turn's U; where the agent interpreted nothing, 0
    /// when it acted all the same (a stop word) and 1 when it found no
    /// command at all.
    pub fn u_or_max(&self) -> f32 {
        self.u.unwrap_or(if self.executed { 0.0 } else { 1.0 })
    }
}

/// The scores of a set.
#[derive(Debug, Clone, Serialize)]
pub struct LangMetrics {
    /// Clear items.
    pub clear: usize,
    /// Clear items whose reading is the expected plan.
    pub clear_exact: f64,
    /// Clear items executed with the expected plan and no question.
    pub clear_executed: f64,
    /// Clear items held back (a question, or nothing done): false alarms.
    pub false_alarms: f64,
    /// Ambiguous items.
    pub ambiguous: usize,
    /// Ambiguous items held back (asked, or said it could not understand).
    pub ambiguous_asked: f64,
    /// ROC AUC of U, ambiguous (positive) against clear.
    pub auc: Option<f64>,
    /// Clear multi-step commands executed with a step missing, no question.
    pub silent_truncations: usize,
    /// Clear items the agent asked about.
    pub clear_asked: usize,
    /// Of those, the share whose question offered the expected plan.
    pub clear_asked_offered: f64,
    /// Clear items done as expected with at most one answer (directly, or
    /// by choosing the offered option).
    pub clear_within_one_answer: f64,
    /// Turns with no angle.
    pub default_turn: usize,
    /// Of those, executed with the default angle.
    pub default_turn_executed: usize,
    /// Items that could not run (agent errors).
    pub errors: usize,
    /// What an LLM backend's members did, as shares of the items (None
    /// with the rules backend).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub llm: Option<LlmMetrics>,
}

/// Shares of a set's items (see [`LlmItem`]) where an LLM backend answered.
#[derive(Debug, Clone, Serialize)]
pub struct LlmMetrics {
    /// Items where the LLM answered (it did not fail and was not
    /// skipped; its answer may not be grounded).
    pub items: usize,
    /// Share with a member grounded.
    pub grounded: f64,
    /// Share with a member grounded and not the expected plan.
    pub grounded_wrong: f64,
    /// Share whose consensus is an LLM member's.
    pub led: f64,
    /// … and not the expected plan.
    pub led_wrong: f64,
    /// Share whose question offered a reading only LLM members gave first.
    pub offered_first: f64,
    /// … and not the expected plan.
    pub offered_first_wrong: f64,
    /// Items whose consensus or first option goes to the start or to where
    /// the turn began though the expected plan does not (the goal is 0).
    pub unnamed_place: usize,
}

fn llm_metrics(results: &[ItemResult]) -> Option<LlmMetrics> {
    let items: Vec<&LlmItem> = results.iter().filter_map(|r| r.llm.as_ref()).collect();
    if items.is_empty() {
        return None;
    }
    let share =
        |f: &dyn Fn(&LlmItem) -> bool| rate(items.iter().filter(|i| f(i)).count(), items.len());
    Some(LlmMetrics {
        items: items.len(),
        grounded: share(&|i| i.grounded),
        grounded_wrong: share(&|i| i.grounded_wrong),
        led: share(&|i| i.led),
        led_wrong: share(&|i| i.led_wrong),
        offered_first: share(&|i| i.offered_first),
        offered_first_wrong: share(&|i| i.offered_first_wrong),
        unnamed_place: items.iter().filter(|i| i.unnamed_place).count(),
    })
}

fn rate(n: usize, of: usize) -> f64 {
    if of == 0 {
        f64::NAN
    } else {
        n as f64 / of as f64
    }
}

/// The scores of `results`.
pub fn lang_metrics(results: &[ItemResult]) -> LangMetrics {
    let of = |l: Label| results.iter().filter(move |r| r.item.label == l);
    let clear: Vec<&ItemResult> = of(Label::Clear).collect();
    let amb: Vec<&ItemResult> = of(Label::Ambiguous).collect();
    let turns: Vec<&ItemResult> = of(Label::DefaultTurn).collect();
    let pos: Vec<f32> = amb.iter().map(|r| r.u_or_max()).collect();
    let neg: Vec<f32> = clear.iter().map(|r| r.u_or_max()).collect();
    let count =
        |v: &[&ItemResult], f: &dyn Fn(&ItemResult) -> bool| v.iter().filter(|r| f(r)).count();
    LangMetrics {
        clear: clear.len(),
        clear_exact: rate(count(&clear, &|r| r.exact), clear.len()),
        clear_executed: rate(
            count(&clear, &|r| r.exact && r.executed && !r.asked),
            clear.len(),
        ),
        false_alarms: rate(count(&clear, &ItemResult::held), clear.len()),
        ambiguous: amb.len(),
        ambiguous_asked: rate(count(&amb, &ItemResult::held), amb.len()),
        auc: roc_auc(&pos, &neg),
        silent_truncations: count(&clear, &ItemResult::truncated),
        clear_asked: count(&clear, &|r| r.asked),
        clear_asked_offered: rate(
            count(&clear, &|r| r.asked && r.offered),
            count(&clear, &|r| r.asked),
        ),
        clear_within_one_answer: rate(
            count(&clear, &|r| {
                (r.exact && r.executed && !r.asked) || r.resolved
            }),
            clear.len(),
        ),
        default_turn: turns.len(),
        default_turn_executed: count(&turns, &|r| r.exact && r.executed && !r.asked),
        errors: results.iter().filter(|r| r.error.is_some()).count(),
        llm: llm_metrics(results),
    }
}

/// Runs every item of `set` on a fresh agent with `config`, `jobs` at a
/// time; `progress` is called after each item.
pub fn run_set(
    set: &LangSet,
    models: &Models,
    config: &AgentConfig,
    jobs: usize,
    progress: &(dyn Fn(&ItemResult) + Sync),
) -> Vec<ItemResult> {
    let next = AtomicUsize::new(0);
    let out: Mutex<Vec<Option<ItemResult>>> = Mutex::new(vec![None; set.items.len()]);
    std::thread::scope(|s| {
        for _ in 0..jobs.max(1) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(item) = set.items.get(i) else {
                    break;
                };
                let world = set.worlds[&item.world].clone();
                let r = run_item(item, world, models, config.clone());
                progress(&r);
                out.lock().unwrap_or_else(|p| p.into_inner())[i] = Some(r);
            });
        }
    });
    out.into_inner()
        .unwrap_or_else(|p| p.into_inner())
        .into_iter()
        .flatten()
        .collect()
}

/// One item on a fresh agent with `config`.
pub fn run_item(
    item: &LangItem,
    world: Arc<World>,
    models: &Models,
    config: AgentConfig,
) -> ItemResult {
    let seed = config.seed;
    let mut result = ItemResult::empty(item.clone());
    let agent = Agent::new(AgentParts {
        world: world.clone(),
        robot: Box::new(SimulatedRobot::new(world, seed)),
        interpreter: models.interpreter.clone(),
        mpnet: models.mpnet.clone(),
        minilm: models.minilm.clone(),
        store: Box::new(sil_memory::InMemoryStore::new()),
        user: "lang-bench".into(),
        state_dir: None,
        config,
    });
    let mut agent = match agent {
        Ok(a) => a,
        Err(e) => {
            result.error = Some(format!("the agent did not start: {e}"));
            return result;
        }
    };
    for line in &item.before {
        agent.turn(line, &mut |_: Event| {});
    }
    let mut u = None;
    let mut plans: Vec<Plan> = Vec::new();
    let r = agent.turn(&item.say, &mut |e: Event| match e {
        Event::Belief(b) => u = Some(b.u),
        Event::Clarification { plans: p, .. } => plans = p,
        _ => {}
    });
    result.u = u;
    result.ask = r.ask_basis;
    result.asked = r.asked;
    result.executed = r.plan.is_some() && !r.asked;
    result.got = r.reading.as_ref().map(canonical_words);
    result.exact = reads_as(result.got.as_deref(), item.expect.as_deref());
    result.said = r.said;
    let offered = plans
        .iter()
        .position(|p| reads_as(Some(&canonical_words(p)), item.expect.as_deref()))
        .filter(|_| r.asked);
    result.offered = offered.is_some();
    if let Some(interp) = &r.interpretation {
        let shown: &[Plan] = if r.asked { &plans } else { &[] };
        let expect_goes_there = item
            .expect
            .as_deref()
            .is_some_and(|e| e.contains("go to the start") || e.contains("go to where I am now"));
        let name = models.interpreter.name();
        result.llm = llm_item(&name, interp, shown, &item.expect, expect_goes_there);
    }
    if let Some(i) = offered {
        // The person picks the option by its number.
        let answer = agent.turn(&(i + 1).to_string(), &mut |_: Event| {});
        result.resolved = !answer.asked
            && answer.plan.is_some()
            && reads_as(
                answer.reading.as_ref().map(canonical_words).as_deref(),
                item.expect.as_deref(),
            );
    }
    // The agent's own "something went wrong on my side" is an internal error.
    result.error = result
        .said
        .iter()
        .find(|s| s.starts_with("Sorry, something went wrong on my side"))
        .cloned();
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_turns() {
        let p = Plan::new(vec![
            Step::Rotate { angle_deg: -30.0 },
            Step::Turn {
                side: Side::Right,
                angle_deg: 180.0,
            },
        ]);
        assert_eq!(canonical_words(&p), "turn right 30°, then turn left 180°");
    }

    #[test]
    fn a_taught_phrase_compares_as_the_agent_matches_it() {
        let yes = |g: &str, e: &str| reads_as(Some(g), Some(e));
        assert!(yes(
            "learn that \"usual\" means: go to the cafe",
            "learn that \"the usual\" means: go to the cafe"
        ));
        assert!(yes("do \"usual\"", "do \"The Usual\""));
        assert!(yes("forget \"fishbowl\"", "forget \"the fishbowl\""));
        // Other words, other quotes and other places still count.
        assert!(!yes("do \"usual\"", "do \"usual run\""));
        assert!(!yes(
            "learn that \"to hurry\" means moving at maximum speed",
            "learn that \"hurry\" means moving at maximum speed"
        ));
        assert!(!yes(
            "ask you what to do (\"the lab\")",
            "ask you what to do (\"lab\")"
        ));
        assert!(!yes("go to the kitchen", "go to the kitchenette"));
        assert!(!reads_as(None, Some("go to the kitchen")));
    }

    #[test]
    fn the_committed_sets_load_and_name_known_places() {
        // frozen3 names places by numbers ("go to the room 101").
        for f in ["dev.yaml", "frozen.yaml", "frozen2.yaml", "frozen3.yaml"] {
            let path = Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../testdata/lang")
                .join(f);
            let set = LangSet::load(&path).unwrap_or_else(|e| panic!("{e}"));
            assert!(set.items.len() >= 100, "{f}");
        }
    }

    #[test]
    fn bad_sets_are_refused_with_the_item() {
        let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
        let f = dir.path().join("x.yaml");
        for (text, want) in [
            ("items: [{id: a, label: clear, say: go}]", "needs `expect`"),
            (
                "items: [{id: a, label: clear, say: go, expect: \"go to the moon\"}]",
                "\"moon\"",
            ),
            (
                "items: [{id: a, label: clear, say: go, expect: \"go to the moon 3 times\"}]",
                "\"moon\"",
            ),
            (
                "items: [{id: a, label: ambiguous, say: go, colour: red}]",
                "unknown field",
            ),
            (
                "items: [{id: a, label: ambiguous, say: go}, {id: a, label: ambiguous, say: x}]",
                "repeated id",
            ),
        ] {
            std::fs::write(&f, text).unwrap_or_else(|e| panic!("{e}"));
            let e = LangSet::load(&f)
                .err()
                .map(|e| e.to_string())
                .unwrap_or_default();
            assert!(e.contains(want), "{text}: {e}");
        }
    }
}
