//! What the interpreters are told: the world's places, the objects the
//! robot has perceived (never the world's object list), where it is, the
//! dialogue's referents, the previous plan, taught aliases and preferences,
//! the person's learned nicknames as names of their places and objects,
//! recalled episodes and C_ctx's similarity.

use crate::nicknames::{Standing, Target};
use crate::store::AnyStore;
use sil_core::plan::{Plan, Setting, Step};
use sil_lang::{Context, ObjectAlias, PastCommand, PlaceInfo, TaughtAlias, TaughtPreference};
use sil_memory::Memory;
use sil_world::perception::SemanticMap;
use sil_world::World;

/// Recent episodes quoted to LLM interpreters.
const MEMORY_LINES: usize = 5;
/// Newest successful commands given to the retrieval parser.
const PAST_COMMANDS: usize = 200;

/// The interpreter's view of a world's places (the one conversion).
pub fn places_of(world: &World) -> Vec<PlaceInfo> {
    world
        .places()
        .iter()
        .map(|p| PlaceInfo {
            key: p.key.clone(),
            display_name: p.display_name.clone(),
            aliases: p.aliases.clone(),
            room_type: p.room_type.clone(),
        })
        .collect()
}

/// What a context is built from.
pub struct ContextInputs<'a> {
    /// The world model.
    pub world: &'a World,
    /// The agent's perception map.
    pub seen: &'a SemanticMap,
    /// The memory.
    pub memory: &'a Memory<AnyStore>,
    /// The place the robot is in.
    pub here: Option<String>,
    /// The dialogue's places, newest first.
    pub recent_places: &'a [String],
    /// The places the robot went to, newest first.
    pub visited_places: &'a [String],
    /// The previous plan.
    pub last_plan: Option<&'a Plan>,
    /// Whether episodes may be quoted.
    pub episodic: bool,
    /// Whether taught preferences count.
    pub preferences: bool,
    /// Whether the person's learned nicknames count.
    pub nicknames: bool,
    /// max_i S_s for C_ctx.
    pub max_similarity: Option<f32>,
}

/// The interpreter context of one turn.
pub fn build_context(i: ContextInputs<'_>) -> Context {
    let mut places = places_of(i.world);
    // The person's learned nicknames that may be used without asking are
    // names of their places and objects, for every interpreter alike.
    let mut object_aliases = Vec::new();
    let trusted = crate::nicknames::nicknames(i.memory, i.world)
        .into_iter()
        .filter(|n| i.nicknames && n.standing == Standing::Trusted);
    for n in trusted {
        match n.target {
            Target::Place(key) => {
                if let Some(p) = places.iter_mut().find(|p| p.key == key) {
                    p.aliases.push(n.phrase);
                }
            }
            Target::Object(class) => object_aliases.push(ObjectAlias {
                phrase: n.phrase,
                class,
            }),
        }
    }
    let mut ctx = Context::with_places(places);
    ctx.object_aliases = object_aliases;
    let mut objects: Vec<String> = i.seen.tracks().iter().map(|t| t.class.clone()).collect();
    objects.sort();
    objects.dedup();
    ctx.objects = objects;
    ctx.current_place = i.here;
    ctx.recent_places = i.recent_places.to_vec();
    ctx.visited_places = i.visited_places.to_vec();
    ctx.last_plan = i.last_plan.cloned();
    ctx.aliases = i
        .memory
        .procedures()
        .current
        .values()
        .filter_map(|t| {
            let steps: Vec<Step> = serde_json::from_value(t.value.clone()).ok()?;
            Some(TaughtAlias {
                phrase: t.key.clone(),
                plan: Plan { steps },
            })
        })
        .collect();
    if i.preferences {
        ctx.preferences = i
            .memory
            .preferences()
            .current
            .values()
            .filter_map(|t| {
                let setting: Setting = serde_json::from_value(t.value.clone()).ok()?;
                Some(TaughtPreference {
                    key: t.key.clone(),
                    setting,
                })
            })
            .collect();
    }
    if i.episodic {
        ctx.memory = i
            .memory
            .episodes()
            .rev()
            .take(MEMORY_LINES)
            .map(|(_, e)| {
                let verdict = if e.success { "done" } else { "failed" };
                format!("\"{}\" → {} ({verdict})", e.input, e.response)
            })
            .collect();
        ctx.max_similarity = i.max_similarity;
        ctx.past_commands = past_commands(i.memory);
    }
    ctx
}

/// The user's commands that worked and were not corrected, newest first,
/// with the plans they meant (a clarified command with the option chosen):
/// the retrieval parser's own exemplars.
fn past_commands(memory: &Memory<AnyStore>) -> Vec<PastCommand> {
    memory
        .episodes()
        .rev()
        .filter(|(_, e)| e.success)
        .filter_map(|(_, e)| {
            let Plan { steps } = serde_json::from_value(e.context.plan.clone()?).ok()?;
            let teaches = steps.iter().any(|s| {
                matches!(
                    s,
                    Step::Clarify { .. }
                        | Step::TeachAlias { .. }
                        | Step::TeachPreference { .. }
                        | Step::Forget { .. }
                )
            });
            (!teaches && !steps.is_empty()).then(|| PastCommand {
                said: e.input.clone(),
                plan: Plan { steps },
            })
        })
        .take(PAST_COMMANDS)
        .collect()
}
