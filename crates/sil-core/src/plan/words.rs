//! A plan in English ([`Plan::paraphrase`]).

use super::types::*;

fn num(v: f64) -> String {
    let r = (v * 100.0).round() / 100.0;
    if r.fract() == 0.0 {
        format!("{}", r as i64)
    } else {
        format!("{r}")
    }
}

fn place_words(p: &PlaceRef) -> String {
    match p {
        PlaceRef::Named { name } => format!("the {}", name.replace('_', " ")),
        PlaceRef::TurnStart => "where I am now".into(),
        PlaceRef::SessionStart => "the start".into(),
        PlaceRef::Unresolved { phrase } => format!("\"{phrase}\""),
    }
}

fn speed_words(s: &Speed) -> String {
    match s {
        Speed::Max => "at maximum speed".into(),
        Speed::Normal => "at normal speed".into(),
        Speed::Slow => "slowly".into(),
        Speed::Value { m_s } => format!("at {} m/s", num(*m_s)),
    }
}

fn route_words(from: &Option<PlaceRef>, to: &PlaceRef, round_trip: bool) -> String {
    let from = from
        .as_ref()
        .map(|f| format!(" from {}", place_words(f)))
        .unwrap_or_default();
    let back = if round_trip { " and back" } else { "" };
    format!("{}{from}{back}", place_words(to))
}

fn question_words(q: &Question) -> String {
    match q {
        Question::LastLocation => "tell you the last place I visited".into(),
        Question::LastTask => "tell you the last task I performed".into(),
        Question::WhatSeen { place: None } => "tell you what I have seen".into(),
        Question::WhatSeen { place: Some(p) } => {
            format!("tell you what I saw in {}", place_words(p))
        }
        Question::WasThere { object, place } => {
            format!(
                "tell you whether there was a {object} in {}",
                place_words(place)
            )
        }
        Question::WhereSeen { object } => format!("tell you where I saw a {object}"),
        Question::HowLong {
            from,
            to,
            round_trip,
            speed,
        } => {
            let speed = speed
                .map(|s| format!(" {}", speed_words(&s)))
                .unwrap_or_default();
            format!(
                "tell you how long it takes to {}{speed}",
                route_words(from, to, *round_trip)
            )
        }
        Question::HowFar {
            from,
            to,
            round_trip,
        } => format!(
            "tell you how far it is to {}",
            route_words(from, to, *round_trip)
        ),
        Question::VisibleFrom {
            place,
            target: None,
        } => {
            format!(
                "tell you which places can be seen from {}",
                place_words(place)
            )
        }
        Question::VisibleFrom {
            place,
            target: Some(t),
        } => {
            format!(
                "tell you whether {} can be seen from {}",
                place_words(t),
                place_words(place)
            )
        }
        Question::TypicalObject { room_type } => {
            format!("tell you what a {room_type} usually has")
        }
        Question::WhereAmI => "tell you where I am".into(),
        Question::Facing => "tell you which way I am facing".into(),
    }
}

fn side_words(s: Side) -> &'static str {
    match s {
        Side::Left => "left",
        Side::Right => "right",
    }
}

fn cmp_words(c: Cmp) -> &'static str {
    match c {
        Cmp::Lt => "under",
        Cmp::Le => "at most",
        Cmp::Gt => "over",
        Cmp::Ge => "at least",
    }
}

fn steps_words(steps: &[Step]) -> String {
    steps
        .iter()
        .map(step_words)
        .collect::<Vec<_>>()
        .join(", then ")
}

fn step_words(s: &Step) -> String {
    match s {
        Step::Forward { distance_m } => format!("drive forward {} m", num(*distance_m)),
        Step::Backward { distance_m } => format!("drive back {} m", num(*distance_m)),
        Step::Turn { side, angle_deg } => {
            format!("turn {} {}°", side_words(*side), num(*angle_deg))
        }
        Step::Rotate { angle_deg } => format!("rotate {}°", num(*angle_deg)),
        Step::Navigate { to } => format!("go to {}", place_words(to)),
        Step::GoTo { x, y, .. } => format!("go to x = {} m, y = {} m", num(*x), num(*y)),
        Step::MoveToObject { object } => format!("go to the {}", object.replace('_', " ")),
        Step::Arc {
            radius_m,
            angle_deg,
            side,
        } => format!(
            "drive a {}° arc of radius {} m to the {}",
            num(*angle_deg),
            num(*radius_m),
            side_words(*side)
        ),
        Step::SendImage => "send you a camera image".into(),
        Step::DescribeSurroundings => "describe what I see".into(),
        Step::ReportCoordinates => "tell you my coordinates".into(),
        Step::ReportOrientation => "tell you my heading".into(),
        Step::Stop => "stop".into(),
        Step::SetSpeed { speed } => format!("move {}", speed_words(speed)),
        Step::If {
            condition,
            then,
            otherwise,
        } => {
            let test = match condition {
                Condition::Compare {
                    quantity,
                    cmp,
                    value,
                } => match quantity {
                    Quantity::TravelTime {
                        from,
                        to,
                        round_trip,
                        speed,
                    } => format!(
                        "the trip to {} {} takes {} {} s",
                        route_words(from, to, *round_trip),
                        speed_words(speed),
                        cmp_words(*cmp),
                        num(*value)
                    ),
                    Quantity::Distance {
                        from,
                        to,
                        round_trip,
                    } => format!(
                        "the way to {} is {} {} m",
                        route_words(from, to, *round_trip),
                        cmp_words(*cmp),
                        num(*value)
                    ),
                    Quantity::RouteTime { round_trip, speed } => format!(
                        "the route{} {} takes {} {} s",
                        if *round_trip { " there and back" } else { "" },
                        speed_words(speed),
                        cmp_words(*cmp),
                        num(*value)
                    ),
                    Quantity::RouteLength { round_trip } => format!(
                        "the route{} is {} {} m",
                        if *round_trip { " there and back" } else { "" },
                        cmp_words(*cmp),
                        num(*value)
                    ),
                },
                Condition::Seen { object, place } => match place {
                    Some(p) => format!("I have seen a {object} in {}", place_words(p)),
                    None => format!("I have seen a {object}"),
                },
            };
            if otherwise.is_empty() {
                format!("if {test}, {}", steps_words(then))
            } else {
                format!(
                    "if {test}, {}; otherwise {}",
                    steps_words(then),
                    steps_words(otherwise)
                )
            }
        }
        Step::Repeat { times, steps } => {
            format!("{} {times} times", steps_words(steps))
        }
        Step::Answer { question } => question_words(question),
        Step::TeachAlias { phrase, plan } => {
            format!("learn that \"{phrase}\" means: {}", steps_words(plan))
        }
        Step::TeachPreference { key, setting } => {
            let what = match setting {
                Setting::Speed { speed } => format!("moving {}", speed_words(speed)),
                Setting::Confirm { on: true } => "asking before risky actions".into(),
                Setting::Confirm { on: false } => "not asking before risky actions".into(),
                Setting::Replies { terse: true } => "short replies".into(),
                Setting::Replies { terse: false } => "detailed replies".into(),
            };
            format!("learn that \"{key}\" means {what}")
        }
        Step::Forget { phrase } => format!("forget \"{phrase}\""),
        Step::RunAlias { phrase } => format!("do \"{phrase}\""),
        Step::Clarify { slot, about } => {
            let what = match slot {
                Slot::Intent => "what to do",
                Slot::Destination => "where to go",
                Slot::Parameters => "how far, how much or how fast",
                Slot::Object => "which object",
            };
            format!("ask you {what} (\"{about}\")")
        }
    }
}

impl Plan {
    /// A one-line English paraphrase ("go to the kitchen, then go to where I
    /// am now"): the clarification options and the text the ensemble embeds
    /// to measure disagreement. Equal plans give equal paraphrases.
    pub fn paraphrase(&self) -> String {
        steps_words(&self.steps)
    }
}
