//! The executor: runs a checked plan's steps on a [`Robot`], with the
//! agent's world model (map, places, planner) and its own perception map,
//! and collects what happened — what was said, the places entered, the
//! highest speed, the path, what was taught, and why it failed if it did.

use crate::events::{Event, EventSink};
use crate::reply::{place_name, Style};
use crate::robot::{Limits, Robot};
use crate::safety;
use crate::store::AnyStore;
use crate::Refusal;
use sil_core::plan::{Cmp, Condition, PlaceRef, Quantity, Setting, Side, Speed, Step};
use sil_memory::{Memory, TaughtKind, Teach};
use sil_world::perception::SemanticMap;
use sil_world::Motion;
use sil_world::{Outcome, Point, Pose, World};
use std::ops::ControlFlow;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// How far beyond its radius the robot may stop from an object it drives
/// to: it stops at the free point nearest the object, within this.
pub const OBJECT_REACH_M: f64 = 1.0;

/// Motions at least this long (straight-line metres) report their progress.
const PROGRESS_MIN_M: f64 = 8.0;
/// Alias expansions nested deeper than this are refused (an alias that runs itself).
const MAX_ALIAS_DEPTH: usize = 4;

/// Stops a running motion from anywhere (a stop word, Ctrl-C, the server).
#[derive(Debug, Clone, Default)]
pub struct StopHandle(Arc<AtomicBool>);

impl StopHandle {
    /// Asks the current motion to stop.
    pub fn stop(&self) {
        self.0.store(true, Ordering::SeqCst);
    }

    /// Whether a stop was asked for.
    pub fn is_set(&self) -> bool {
        self.0.load(Ordering::SeqCst)
    }

    /// Clears the request (at the start of a turn).
    pub fn clear(&self) {
        self.0.store(false, Ordering::SeqCst);
    }
}

/// What running a plan did.
#[derive(Debug, Clone, Default)]
pub struct Execution {
    /// Everything said, in order.
    pub said: Vec<String>,
    /// Places whose area the robot entered, in order.
    pub visits: Vec<String>,
    /// Highest linear speed reached, m/s.
    pub max_speed_mps: f64,
    /// The path driven (world frame).
    pub path: Vec<Point>,
    /// Taught changes to store with the turn.
    pub teach: Vec<Teach>,
    /// Preference settings taught (key, setting), for the human model.
    pub settings: Vec<(String, Setting)>,
    /// Why the plan failed, if it did.
    pub failure: Option<String>,
    /// Whether a stop interrupted it.
    pub interrupted: bool,
    /// Whether any motion command ran.
    pub moved: bool,
    /// Whether the plan only answered questions or reported.
    pub question_only: bool,
    /// Whether the last thing that happened was a motion nobody reported yet.
    pub unreported_motion: bool,
}

/// The executor's view of one turn.
pub struct Executor<'a> {
    /// The robot.
    pub robot: &'a mut dyn Robot,
    /// The world model: map, places (not its objects, which are ground truth).
    pub world: &'a World,
    /// The agent's own perception map.
    pub seen: &'a mut SemanticMap,
    /// Memory: procedures always; episodes when `episodic`.
    pub memory: &'a Memory<AnyStore>,
    /// Whether episodic memory may be read.
    pub episodic: bool,
    /// The stop request.
    pub stop: &'a StopHandle,
    /// Where events go.
    pub sink: &'a mut dyn EventSink,
    /// Reply style.
    pub style: Style,
    /// The robot's limits.
    pub limits: Limits,
    /// Current speed setting, m/s.
    pub speed_mps: f64,
    /// Pose at the start of the turn ("here").
    pub turn_start: Pose,
    /// The session's start pose ("the start").
    pub session_start: Pose,
    /// Results so far.
    pub out: Execution,
    area: Option<String>,
    depth: usize,
}

impl<'a> Executor<'a> {
    /// An executor for one turn.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        robot: &'a mut dyn Robot,
        world: &'a World,
        seen: &'a mut SemanticMap,
        memory: &'a Memory<AnyStore>,
        episodic: bool,
        stop: &'a StopHandle,
        sink: &'a mut dyn EventSink,
        style: Style,
    ) -> Self {
        let limits = robot.limits();
        let turn_start = robot.pose();
        let area = area_of(world, turn_start.point());
        Self {
            speed_mps: limits.default_linear_mps,
            session_start: world.robot().start,
            turn_start,
            limits,
            robot,
            world,
            seen,
            memory,
            episodic,
            stop,
            sink,
            style,
            out: Execution {
                question_only: true,
                ..Execution::default()
            },
            area,
            depth: 0,
        }
    }

    /// Says `text` (a reply event, kept for the episode's response).
    pub fn say(&mut self, text: impl Into<String>) {
        let text = text.into();
        self.out.unreported_motion = false;
        self.out.said.push(text.clone());
        self.sink.emit(Event::reply(text));
    }

    fn fail(&mut self, why: impl Into<String>) {
        let why = why.into();
        self.say(why.clone());
        self.out.failure = Some(why);
    }

    /// Runs `steps` in order; stops at the first failure or interruption.
    pub fn run(&mut self, steps: &[Step]) {
        for step in steps {
            if self.out.failure.is_some() || self.out.interrupted {
                return;
            }
            self.step(step);
        }
    }

    /// Feeds what the robot perceived into the agent's map.
    pub fn absorb_perception(&mut self) {
        for o in self.robot.perceive() {
            self.seen.update(&o.measurements, o.t_s, self.world);
        }
    }

    fn step(&mut self, step: &Step) {
        if !matches!(
            step,
            Step::Answer { .. }
                | Step::ReportCoordinates
                | Step::ReportOrientation
                | Step::DescribeSurroundings
                | Step::SendImage
        ) {
            self.out.question_only = false;
        }
        match step {
            Step::Forward { distance_m } => self.straight(*distance_m),
            Step::Backward { distance_m } => self.straight(-*distance_m),
            Step::Turn { side, angle_deg } => {
                let sign = if *side == Side::Left { 1.0 } else { -1.0 };
                self.motion(
                    Motion::Rotate {
                        angle_rad: sign * angle_deg.to_radians(),
                    },
                    None,
                );
            }
            Step::Rotate { angle_deg } => self.motion(
                Motion::Rotate {
                    angle_rad: angle_deg.to_radians(),
                },
                None,
            ),
            Step::Navigate { to } => match self.resolve_goal(to) {
                Ok((goal, name, heading)) => {
                    self.navigate(goal, &name);
                    if let Some(yaw) = heading {
                        self.face(yaw);
                    }
                }
                Err(why) => self.fail(why),
            },
            Step::GoTo { x, y, .. } => {
                let goal = Point::new(*x, *y);
                match safety::check_target(self.world, goal, self.limits.radius_m) {
                    Ok(()) => self.navigate(goal, &format!("({x:.2}, {y:.2})")),
                    Err(why) => self.fail(why),
                }
            }
            Step::MoveToObject { object } => self.move_to_object(object),
            Step::Arc {
                radius_m,
                angle_deg,
                side,
            } => {
                let sign = if *side == Side::Left { 1.0 } else { -1.0 };
                let angle_rad = sign * angle_deg.to_radians();
                let pose = self.robot.pose();
                match safety::check_arc(self.world, pose, *radius_m, angle_rad) {
                    Ok(()) => self.motion(
                        Motion::Arc {
                            radius_m: *radius_m,
                            angle_rad,
                            speed_mps: self.speed_mps,
                        },
                        None,
                    ),
                    Err(why) => self.fail(why),
                }
            }
            Step::SendImage => self.send_image(),
            Step::DescribeSurroundings => self.describe(),
            Step::ReportCoordinates => {
                let p = self.robot.pose();
                self.say(format!(
                    "I'm at x = {:.2} m, y = {:.2} m.",
                    crate::answers::metres(p.x),
                    crate::answers::metres(p.y)
                ));
            }
            Step::ReportOrientation => {
                let p = self.robot.pose();
                self.say(format!("I'm facing {:.0}°.", p.yaw.to_degrees()));
            }
            Step::Stop => {
                self.robot.stop();
                self.say("Stopped.");
            }
            Step::SetSpeed { speed } => {
                let (v, note) = safety::clamp_speed(self.speed_of(speed), &self.limits);
                self.speed_mps = v;
                if let Some(note) = note {
                    self.say(note);
                }
            }
            Step::If {
                condition,
                then,
                otherwise,
            } => match self.condition(condition, then) {
                Ok(holds) => {
                    let branch = if holds { then } else { otherwise };
                    self.run(branch);
                }
                Err(why) => self.fail(why),
            },
            Step::Repeat { times, steps } => {
                for _ in 0..*times {
                    self.run(steps);
                }
            }
            Step::Answer { question } => {
                let answer = self.answer(question);
                self.say(answer);
            }
            Step::TeachAlias { phrase, plan } => {
                let value = serde_json::to_value(plan).unwrap_or_default();
                let meaning = sil_core::Plan {
                    steps: plan.clone(),
                }
                .paraphrase();
                self.out.teach.push(Teach::Define {
                    kind: TaughtKind::Procedure,
                    phrase: phrase.clone(),
                    value,
                    // The agent knows who read the words so.
                    origin: None,
                });
                self.say(format!("Got it: \"{phrase}\" means {meaning}."));
            }
            Step::TeachPreference { key, setting } => {
                self.out.teach.push(Teach::Define {
                    kind: TaughtKind::Preference,
                    phrase: key.clone(),
                    value: serde_json::to_value(setting).unwrap_or_default(),
                    origin: None,
                });
                self.out.settings.push((key.clone(), setting.clone()));
                self.say(format!(
                    "Noted: \"{key}\" means {}.",
                    setting_words(setting)
                ));
            }
            Step::Forget { phrase } => self.forget(phrase),
            Step::RunAlias { phrase } => self.run_alias(phrase),
            Step::Clarify { about, .. } => {
                // Clarifications are asked before execution; one inside a
                // branch that was taken means the plan cannot go on.
                self.fail(format!("I'm not sure what you mean by \"{about}\"."));
            }
        }
    }

    /// m/s for a speed word.
    pub fn speed_of(&self, s: &Speed) -> f64 {
        match s {
            Speed::Max => self.limits.max_linear_mps,
            Speed::Normal => self.limits.default_linear_mps,
            Speed::Slow => (0.5 * self.limits.default_linear_mps).max(0.05),
            Speed::Value { m_s } => *m_s,
        }
    }

    /// A place reference as a point and a name to say.
    pub fn resolve(&self, p: &PlaceRef) -> Result<(Point, String), Refusal> {
        match p {
            PlaceRef::Named { name } => self
                .named_place(name)
                .map(|pl| (pl.position, place_name(pl))),
            PlaceRef::TurnStart => Ok((
                self.turn_start.point(),
                "the spot where you asked".to_string(),
            )),
            PlaceRef::SessionStart => Ok((self.session_start.point(), "the start".to_string())),
            PlaceRef::Unresolved { phrase } => {
                Err(Refusal(format!("I don't know where \"{phrase}\" is.")))
            }
        }
    }

    /// The world's place a plan names: by key, else by its best spoken match.
    fn named_place(&self, name: &str) -> Result<&'a sil_world::Place, Refusal> {
        self.world
            .place(name)
            .or_else(|| {
                self.world
                    .find_places(name, sil_world::PLACE_NAME_SCORE)
                    .first()
                    .and_then(|m| self.world.place(&m.key))
            })
            .ok_or_else(|| Refusal(format!("I don't know a place called \"{name}\".")))
    }

    /// Where driving to a place reference ends: for a named place, its
    /// position or the reachable point within its radius the world chose
    /// ([`World::goal_of`]); the heading to end at, if the place has one.
    pub fn resolve_goal(&self, p: &PlaceRef) -> Result<(Point, String, Option<f64>), Refusal> {
        let PlaceRef::Named { name } = p else {
            let (position, name) = self.resolve(p)?;
            return Ok((position, name, None));
        };
        let place = self.named_place(name)?;
        let name = place_name(place);
        let goal = self
            .world
            .goal_of(place)
            .map_err(|why| Refusal(format!("I can't get to {name}: {why}.")))?;
        Ok((goal, name, place.yaw_deg.map(f64::to_radians)))
    }

    fn straight(&mut self, distance_m: f64) {
        let pose = self.robot.pose();
        if let Err(why) = safety::check_straight(self.world, pose, distance_m) {
            self.fail(why);
            return;
        }
        let what = if distance_m >= 0.0 { "forward" } else { "back" };
        self.motion(
            Motion::Straight {
                distance_m,
                speed_mps: self.speed_mps,
            },
            Some(format!("moving {what} {:.2} m", distance_m.abs())),
        );
    }

    /// Turns in place to heading `yaw` (radians) after an arrival, unless
    /// the arrival failed or was interrupted.
    fn face(&mut self, yaw: f64) {
        if self.out.failure.is_some() || self.out.interrupted {
            return;
        }
        let turn = sil_world::normalize_angle(yaw - self.robot.pose().yaw);
        if turn.abs() > 1f64.to_radians() {
            self.motion(Motion::Rotate { angle_rad: turn }, None);
        }
    }

    fn navigate(&mut self, goal: Point, name: &str) {
        let from = self.robot.pose().point();
        if from.distance(goal) <= 0.1 {
            self.say(format!("I'm already at {name}."));
            return;
        }
        let before = self.out.failure.is_none();
        self.motion(
            Motion::NavigateTo {
                goal,
                speed_mps: self.speed_mps,
            },
            Some(format!("on my way to {name}")),
        );
        if before && self.out.failure.is_none() && !self.out.interrupted {
            let text = match self.style {
                Style::Terse => format!("At {name}."),
                Style::Normal => format!("I'm at {name}."),
            };
            self.say(text);
        }
    }

    fn move_to_object(&mut self, object: &str) {
        let here = self.robot.pose().point();
        let tracks = self.seen.tracks();
        // Objects of that class; only with none seen, of a class that
        // resembles it (a misspelling), never another class beside it
        // ("3d_printer" is not the "printer").
        let exact = |t: &&sil_world::perception::Track| {
            sil_core::names::normalize_name(&t.class) == sil_core::names::normalize_name(object)
        };
        let similar = |t: &&sil_world::perception::Track| {
            sil_core::names::name_similarity(&t.class, object) >= 0.85
        };
        let any_exact = tracks.iter().any(|t| exact(&t));
        let track = tracks
            .iter()
            .filter(|t| if any_exact { exact(t) } else { similar(t) })
            .min_by(|a, b| {
                let da = Point::new(a.position[0], a.position[1]).distance(here);
                let db = Point::new(b.position[0], b.position[1]).distance(here);
                da.total_cmp(&db)
            })
            .map(|t| {
                let class = t.class.replace('_', " ");
                (class, Point::new(t.position[0], t.position[1]))
            });
        let Some((class, target)) = track else {
            self.fail(format!(
                "I haven't seen a {} yet, so I can't go to one.",
                object.replace('_', " ")
            ));
            return;
        };
        self.motion(
            Motion::Approach {
                target,
                within_m: self.limits.radius_m + OBJECT_REACH_M,
                speed_mps: self.speed_mps,
            },
            Some(format!("going to the {class}")),
        );
        if self.out.failure.is_none() && !self.out.interrupted {
            self.say(format!("I'm next to the {class}."));
        }
    }

    /// Runs one motion command, with progress, visits, speed and path bookkeeping.
    fn motion(&mut self, command: Motion, label: Option<String>) {
        self.out.moved = true;
        let total = match &command {
            Motion::NavigateTo { goal, .. } => Some(self.robot.pose().point().distance(*goal)),
            Motion::Straight { distance_m, .. } => Some(distance_m.abs()),
            _ => None,
        };
        let mut visits = Vec::new();
        let mut path = Vec::new();
        let mut max_speed = self.out.max_speed_mps;
        let mut area = self.area.clone();
        let report_progress = self.style == Style::Normal;
        let mut next_report = 0.25;
        let mut driven = 0.0;
        let mut last: Option<Point> = None;
        let stop = self.stop.clone();
        let world = self.world;
        let sink = &mut *self.sink;
        let report = self.robot.execute(&command, &mut |s| {
            let p = Point::new(s.x, s.y);
            if let Some(l) = last {
                driven += l.distance(p);
            }
            last = Some(p);
            path.push(p);
            max_speed = f64::max(max_speed, s.v.abs());
            let now = area_of(world, p);
            if now != area {
                if let Some(k) = &now {
                    visits.push(k.clone());
                }
                area = now;
            }
            if let (Some(total), Some(label)) = (total, &label) {
                if report_progress
                    && total >= PROGRESS_MIN_M
                    && driven / total >= next_report
                    && next_report < 1.0
                {
                    sink.emit(Event::Progress {
                        text: format!(
                            "{label}: {:.0}% ({driven:.1} of {total:.1} m)",
                            next_report * 100.0
                        ),
                        fraction: Some(next_report),
                    });
                    next_report += 0.25;
                }
            }
            if stop.is_set() {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        });
        self.area = area;
        self.out.visits.extend(visits);
        self.out.path.extend(path);
        self.out.max_speed_mps = max_speed;
        let pose = self.robot.pose();
        self.sink.emit(Event::Pose {
            x: pose.x,
            y: pose.y,
            yaw_deg: pose.yaw.to_degrees(),
        });
        self.absorb_perception();
        let what = label.unwrap_or_else(|| "moving".into());
        match report {
            Ok(r) => match r.outcome {
                Outcome::Completed => self.out.unreported_motion = true,
                Outcome::Blocked { obstacle } => {
                    let thing =
                        if self.world.map().cell_at(obstacle) == Some(sil_world::Cell::Unknown) {
                            "unexplored space"
                        } else {
                            "an obstacle"
                        };
                    self.fail(format!(
                        "I stopped after {:.2} m while {what}: {thing} at ({:.2}, {:.2}) is in the way.",
                        r.distance_m, obstacle.x, obstacle.y
                    ))
                }
                Outcome::Stopped => {
                    self.out.interrupted = true;
                    self.say(format!(
                        "Stopped after {:.2} m, as you asked.",
                        r.distance_m
                    ));
                }
            },
            Err(e) => self.fail(format!("I couldn't do that ({what}): {e}.")),
        }
    }

    /// Whether `c` holds; `guarded` are the steps it guards (their route is
    /// what a route quantity measures).
    fn condition(&mut self, c: &Condition, guarded: &[Step]) -> Result<bool, Refusal> {
        match c {
            Condition::Compare {
                quantity,
                cmp,
                value,
            } => {
                let (q, words) = self.quantity(quantity, guarded)?;
                let holds = match cmp {
                    Cmp::Lt => q < *value,
                    Cmp::Le => q <= *value,
                    Cmp::Gt => q > *value,
                    Cmp::Ge => q >= *value,
                };
                let verdict = if holds { "so yes" } else { "so no" };
                self.say(crate::reply::capitalised(&format!("{words}; {verdict}.")));
                Ok(holds)
            }
            Condition::Seen { object, place } => {
                let key = match place {
                    Some(p) => Some(self.place_key(p)?),
                    None => None,
                };
                let seen = self.seen.tracks().iter().any(|t| {
                    sil_core::names::name_similarity(&t.class, object) >= 0.85
                        && key.as_ref().is_none_or(|k| t.place.as_ref() == Some(k))
                });
                Ok(seen)
            }
        }
    }

    /// The world key of a place reference (for perception queries).
    pub fn place_key(&self, p: &PlaceRef) -> Result<String, Refusal> {
        let (point, _) = self.resolve(p)?;
        self.world
            .place_of(point)
            .map(|pl| pl.key.clone())
            .ok_or_else(|| Refusal("this world has no places".into()))
    }

    /// A computed quantity and the sentence that reports it; `guarded` are
    /// the steps whose route a route quantity measures.
    pub fn quantity(&self, q: &Quantity, guarded: &[Step]) -> Result<(f64, String), Refusal> {
        match q {
            Quantity::RouteTime { round_trip, speed } => {
                let (metres, through) = self.steps_route(guarded, *round_trip)?;
                let v = safety::clamp_speed(self.speed_of(speed), &self.limits).0;
                let t = metres / v;
                Ok((
                    t,
                    format!(
                        "the route {through} is {metres:.1} m; at {v:.1} m/s that takes {t:.0} s"
                    ),
                ))
            }
            Quantity::RouteLength { round_trip } => {
                let (metres, through) = self.steps_route(guarded, *round_trip)?;
                Ok((metres, format!("the route {through} is {metres:.1} m")))
            }
            Quantity::TravelTime {
                from,
                to,
                round_trip,
                speed,
            } => {
                let (metres, name) = self.route(from.as_ref(), to, *round_trip)?;
                let v = safety::clamp_speed(self.speed_of(speed), &self.limits).0;
                let t = metres / v;
                let trip = if *round_trip {
                    "the round trip to"
                } else {
                    "the way to"
                };
                Ok((
                    t,
                    format!("{trip} {name} is {metres:.1} m; at {v:.1} m/s that takes {t:.0} s"),
                ))
            }
            Quantity::Distance {
                from,
                to,
                round_trip,
            } => {
                let (metres, name) = self.route(from.as_ref(), to, *round_trip)?;
                let trip = if *round_trip {
                    "the round trip to"
                } else {
                    "the way to"
                };
                Ok((metres, format!("{trip} {name} is {metres:.1} m")))
            }
        }
    }

    /// Length of the planned route through the places of `steps` in order
    /// (and back to the robot's pose for a round trip), and its words.
    pub fn steps_route(&self, steps: &[Step], round_trip: bool) -> Result<(f64, String), Refusal> {
        let mut points: Vec<(Point, String)> = Vec::new();
        for s in steps {
            match s {
                Step::Navigate { to } => {
                    let (goal, name, _) = self.resolve_goal(to)?;
                    points.push((goal, name))
                }
                Step::GoTo { x, y, .. } => {
                    points.push((Point::new(*x, *y), format!("({x:.1}, {y:.1})")))
                }
                _ => {}
            }
        }
        if points.is_empty() {
            return Err(Refusal(
                "there is no route to measure in what I should do".into(),
            ));
        }
        let start = self.robot.pose().point();
        let mut at = start;
        let mut metres = 0.0;
        let legs = points
            .iter()
            .map(|(p, _)| *p)
            .chain(round_trip.then_some(start))
            .collect::<Vec<_>>();
        for p in legs {
            let path =
                sil_world::plan(self.world.map(), at, p, self.limits.radius_m).map_err(|e| {
                    Refusal(format!(
                        "I can't find a way to ({:.2}, {:.2}): {e}",
                        p.x, p.y
                    ))
                })?;
            metres += path.length_m;
            at = p;
        }
        let names: Vec<String> = points.into_iter().map(|(_, n)| n).collect();
        let back = if round_trip { " and back" } else { "" };
        Ok((
            metres,
            format!("through {}{back}", crate::reply::list_words(&names)),
        ))
    }

    /// Length of the planned route (doubled for a round trip) and the destination's name.
    pub fn route(
        &self,
        from: Option<&PlaceRef>,
        to: &PlaceRef,
        round_trip: bool,
    ) -> Result<(f64, String), Refusal> {
        let start = match from {
            Some(p) => self.resolve(p)?.0,
            None => self.robot.pose().point(),
        };
        let (goal, name, _) = self.resolve_goal(to)?;
        let path = sil_world::plan(self.world.map(), start, goal, self.limits.radius_m)
            .map_err(|e| Refusal(format!("I can't find a way to {name}: {e}")))?;
        let factor = if round_trip { 2.0 } else { 1.0 };
        Ok((path.length_m * factor, name))
    }

    fn forget(&mut self, phrase: &str) {
        let mut any = false;
        for kind in [
            TaughtKind::Procedure,
            TaughtKind::Preference,
            TaughtKind::Learned,
        ] {
            if self.memory.table(kind).get(phrase).is_some() {
                any = true;
                self.out.teach.push(Teach::Forget {
                    kind,
                    phrase: phrase.to_string(),
                });
            }
        }
        if any {
            self.say(format!("Forgotten: \"{phrase}\"."));
        } else {
            self.fail(format!(
                "I wasn't taught \"{phrase}\", so there is nothing to forget."
            ));
        }
    }

    fn run_alias(&mut self, phrase: &str) {
        let taught = self
            .memory
            .procedures()
            .get(phrase)
            .map(|t| t.value.clone());
        let Some(value) = taught else {
            self.fail(format!(
                "I don't know what \"{phrase}\" means yet; you can teach me (\"{phrase} means …\")."
            ));
            return;
        };
        let steps: Vec<Step> = match serde_json::from_value(value) {
            Ok(s) => s,
            Err(e) => {
                self.fail(format!(
                    "What I learned for \"{phrase}\" is unreadable: {e}."
                ));
                return;
            }
        };
        if self.depth >= MAX_ALIAS_DEPTH {
            self.fail(format!("\"{phrase}\" refers to itself too deeply to run."));
            return;
        }
        self.depth += 1;
        self.run(&steps);
        self.depth -= 1;
    }
}

/// The place whose area (radius) contains `p`, if any.
pub fn area_of(world: &World, p: Point) -> Option<String> {
    world
        .places()
        .iter()
        .filter(|pl| pl.position.distance(p) <= pl.radius)
        .min_by(|a, b| a.position.distance(p).total_cmp(&b.position.distance(p)))
        .map(|pl| pl.key.clone())
}

/// A setting in words.
pub fn setting_words(s: &Setting) -> String {
    match s {
        Setting::Speed { speed } => match speed {
            Speed::Max => "the fastest speed".into(),
            Speed::Normal => "normal speed".into(),
            Speed::Slow => "slow speed".into(),
            Speed::Value { m_s } => format!("{m_s} m/s"),
        },
        Setting::Confirm { on: true } => "asking before risky actions".into(),
        Setting::Confirm { on: false } => "not asking before risky actions".into(),
        Setting::Replies { terse: true } => "short replies".into(),
        Setting::Replies { terse: false } => "full replies".into(),
    }
}
