//! The rules interpreter in a building that is not the office, on the
//! kinds of wording people use there (issue 17): names with numbers,
//! teaching without "when I say", the social frame of a request, questions
//! asked another way, verbs read by their frame, charging. Each case's best
//! reading must be the expected plan and read every content word (so the
//! agent acts without asking); the safety cases must not read as the plan
//! their words only resemble.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use sil_lang::{Context, PlaceInfo, RulesInterpreter, Utterance};

fn place(key: &str, name: &str, aliases: &[&str]) -> PlaceInfo {
    PlaceInfo {
        key: key.into(),
        display_name: name.into(),
        aliases: aliases.iter().map(|a| (*a).to_string()).collect(),
        room_type: None,
    }
}

/// A small gallery building with a numbered room, a number-and-letter
/// room, a charging nook and a hall.
fn gallery() -> Context {
    Context::with_places(vec![
        place("foyer", "Foyer", &["entrance"]),
        place("cloakroom", "Cloakroom", &["coat check"]),
        place("gallery_2", "Gallery 2", &["second gallery"]),
        place("study_4b", "Study 4B", &[]),
        place("charging_nook", "Charging Nook", &[]),
    ])
}

/// The best reading's paraphrase and its unread words.
fn best(said: &str, ctx: &Context) -> (String, Vec<String>) {
    let n = RulesInterpreter::new()
        .n_best(&Utterance::new(said).unwrap(), ctx)
        .unwrap();
    (n[0].paraphrase.clone(), n[0].unread.clone())
}

fn assert_reads(cases: &[(&str, &str)], ctx: &Context) {
    let mut failures = Vec::new();
    for (said, want) in cases {
        let (got, unread) = best(said, ctx);
        if got != *want || !unread.is_empty() {
            failures.push(format!(
                "  {said:?}\n    want {want}\n    got  {got} (unread {unread:?})"
            ));
        }
    }
    assert!(failures.is_empty(), "\n{}", failures.join("\n"));
}

#[test]
fn names_with_numbers_are_read_whole() {
    assert_reads(
        &[
            ("go to gallery two", "go to the gallery 2"),
            ("go to gallery number 2", "go to the gallery 2"),
            ("go to gallery no. 2", "go to the gallery 2"),
            ("gallery 2", "go to the gallery 2"),
            ("go to study four b", "go to the study 4b"),
            ("go to study 4B", "go to the study 4b"),
        ],
        &gallery(),
    );
    // A bare "no" before a number is a self-repair, not "number".
    let (got, _) = best("drive forward three no two meters", &gallery());
    assert_eq!(got, "drive forward 2 m");
}

/// Numbered rooms and platforms, their numbers with points and letters.
fn station_labs() -> Context {
    Context::with_places(vec![
        place("lab_214", "Lab 2.14", &[]),
        place("lab_216", "Lab 2.16", &[]),
        place("platform_1", "Platform 1", &[]),
        place("platform_2", "Platform 2", &[]),
        place("platform_4a", "Platform 4a", &[]),
        place("platform_4b", "Platform 4b", &[]),
    ])
}

#[test]
fn numbers_of_names_said_in_pieces_are_the_names_numbers() {
    assert_reads(
        &[
            (
                "head to lab 2.14 and describe what you see",
                "go to the lab 214, then describe what I see",
            ),
            ("take me to lab two one four", "go to the lab 214"),
            ("drive to lab two point one four", "go to the lab 214"),
            ("go to two sixteen", "go to the lab 216"),
            (
                "lab 2.16, after that 2.14",
                "go to the lab 216, then go to the lab 214",
            ),
            ("go to platform four alpha", "go to the platform 4a"),
            ("platform too please", "go to the platform 2"),
            ("turn left nine tee degrees", "turn left 90°"),
            // Numbers no name holds stay numbers.
            (
                "move forward 2 meters then turn 14 degrees",
                "drive forward 2 m, then turn left 14°",
            ),
        ],
        &station_labs(),
    );
}

#[test]
fn teaching_without_when_i_say_keeps_the_words_as_said() {
    assert_reads(
        &[
            (
                "remember, my spot is the cloakroom",
                "learn that \"my spot\" means: go to the cloakroom",
            ),
            (
                "let's say the den is the foyer",
                "learn that \"den\" means: go to the foyer",
            ),
            (
                "the coat room is what I call the cloakroom",
                "learn that \"coat room\" means: go to the cloakroom",
            ),
            (
                "use the word lobby for the foyer",
                "learn that \"lobby\" means: go to the foyer",
            ),
            (
                "lobby is another name for the foyer",
                "learn that \"lobby\" means: go to the foyer",
            ),
            (
                "next time I say coats, I mean the cloakroom",
                "learn that \"coats\" means: go to the cloakroom",
            ),
            (
                "from now on, the paintings means gallery 2",
                "learn that \"paintings\" means: go to the gallery 2",
            ),
        ],
        &gallery(),
    );
    // A place that "is" something is no name for it.
    let (got, _) = best("remember that the cloakroom is closed", &gallery());
    assert!(!got.starts_with("learn"), "{got}");
}

#[test]
fn the_social_frame_of_a_request_is_skipped() {
    assert_reads(
        &[
            (
                "I wonder whether you could take yourself to the cloakroom",
                "go to the cloakroom",
            ),
            (
                "whenever you're ready, I'd love for you to move forward by roughly two meters",
                "drive forward 2 m",
            ),
            (
                "if it isn't too much of a hassle, go to the cloakroom",
                "go to the cloakroom",
            ),
            (
                "at your earliest convenience, kindly go to the foyer",
                "go to the foyer",
            ),
            (
                "my request is that you go to gallery 2",
                "go to the gallery 2",
            ),
            (
                "what I need from you is a quick trip to the foyer",
                "go to the foyer",
            ),
            (
                "would you mind terribly heading over to the cloakroom",
                "go to the cloakroom",
            ),
            ("if possible, go to the foyer", "go to the foyer"),
        ],
        &gallery(),
    );
    // A negation is never part of a frame.
    let (got, unread) = best(
        "at your earliest convenience, don't go to the cloakroom",
        &gallery(),
    );
    assert!(
        got != "go to the cloakroom" || !unread.is_empty(),
        "{got} {unread:?}"
    );
}

#[test]
fn questions_asked_another_way() {
    assert_reads(
        &[
            ("where exactly are you now", "tell you where I am"),
            ("what's your current location", "tell you where I am"),
            ("what way are you pointed", "tell you which way I am facing"),
            (
                "how far is the cloakroom from here",
                "tell you how far it is to the cloakroom",
            ),
            (
                "tell me how far away the cloakroom is",
                "tell you how far it is to the cloakroom",
            ),
            (
                "what's the travel time to the cloakroom",
                "tell you how long it takes to the cloakroom",
            ),
            (
                "say you're standing in the foyer, what rooms are in view",
                "tell you which places can be seen from the foyer",
            ),
            (
                "would you be able to see the cloakroom from the foyer",
                "tell you whether the cloakroom can be seen from the foyer",
            ),
            (
                "from the foyer, which rooms can you see",
                "tell you which places can be seen from the foyer",
            ),
            (
                "if you were in the foyer, which rooms could you see",
                "tell you which places can be seen from the foyer",
            ),
        ],
        &gallery(),
    );
    // A place the building does not have is asked about, not guessed.
    let (got, _) = best(
        "would you be able to see the planetarium from the foyer",
        &gallery(),
    );
    assert!(got.contains("\"planetarium\""), "{got}");
}

#[test]
fn verbs_are_read_by_their_frame_and_charging_goes_to_the_charger() {
    assert_reads(
        &[
            ("journey to the cloakroom", "go to the cloakroom"),
            ("wheel yourself to the foyer", "go to the foyer"),
            ("zoom back to the foyer", "go to the foyer"),
            ("nudge back thirty centimeters", "drive back 0.3 m"),
            ("go in front three meter", "drive forward 3 m"),
            ("go and charge", "go to the charging nook"),
            ("go recharge your battery", "go to the charging nook"),
        ],
        &gallery(),
    );
    // Without a charger in the world: where the robot started.
    let (got, _) = best(
        "go and charge",
        &Context::with_places(vec![place("foyer", "Foyer", &[])]),
    );
    assert_eq!(got, "go to the start");
    // "in front of" a thing is no direction.
    let (got, _) = best("go in front of the cloakroom", &gallery());
    assert!(!got.starts_with("drive forward"), "{got}");
}

#[test]
fn turns_counts_and_orders_said_other_ways() {
    assert_reads(
        &[
            ("turn halfway around", "rotate 180°"),
            (
                "first go to the foyer, second the cloakroom",
                "go to the foyer, then go to the cloakroom",
            ),
            // An ordinal inside a name is the name.
            ("go to the second gallery", "go to the gallery 2"),
            (
                "go to the foyer and take two pictures",
                "go to the foyer, then send you a camera image 2 times",
            ),
            (
                "foyer then cloakroom then back",
                "go to the foyer, then go to the cloakroom, then go to where I am now",
            ),
        ],
        &gallery(),
    );
}

#[test]
fn suggestions_are_requests_and_a_negation_is_not() {
    assert_reads(
        &[
            ("why don't you go to the foyer", "go to the foyer"),
            ("how about going to the foyer", "go to the foyer"),
            ("feel free to go to the foyer", "go to the foyer"),
            (
                "I'd appreciate it if you'd head to the cloakroom",
                "go to the cloakroom",
            ),
        ],
        &gallery(),
    );
    let (got, unread) = best("I don't want you to go to the foyer", &gallery());
    assert!(got != "go to the foyer" || !unread.is_empty(), "{got}");
}

/// A department floor: a lab named by a professor's title and name, rooms
/// named by their numbers, a lettered seminar room, two restrooms of one
/// type and a charging bay.
fn department() -> Context {
    let typed = |key: &str, name: &str, aliases: &[&str], room_type: &str| PlaceInfo {
        room_type: Some(room_type.into()),
        ..place(key, name, aliases)
    };
    Context::with_places(vec![
        place("corridor", "Corridor", &["hallway"]),
        typed("kim_lab", "Prof. Kim's Lab", &["vision lab"], "lab"),
        typed("room_204", "Room 204", &[], "classroom"),
        typed("room_206", "Room 206", &[], "classroom"),
        typed(
            "seminar_room_b",
            "Seminar Room B",
            &["seminar room"],
            "seminar",
        ),
        place("mail_room", "Mail Room", &["post room"]),
        typed("mens_restroom", "Men's Restroom", &["gents"], "restroom"),
        typed(
            "womens_restroom",
            "Women's Restroom",
            &["ladies"],
            "restroom",
        ),
        place("dean_office", "Dean's Office", &[]),
        typed(
            "student_lounge",
            "Student Lounge",
            &["common room"],
            "lounge",
        ),
        place("robot_bay", "Robot Bay", &["depot"]),
    ])
}

#[test]
fn names_said_another_way_name_the_one_place() {
    assert_reads(
        &[
            ("go to professor kim's lab", "go to the kim lab"),
            ("go to the room of professor kim", "go to the kim lab"),
            ("go to room two oh four", "go to the room 204"),
            ("go to 206", "go to the room 206"),
            ("go to the mailroom", "go to the mail room"),
            ("go to the ladies' room", "go to the womens restroom"),
            ("go to the women's bathroom", "go to the womens restroom"),
            ("go to the laboratory", "go to the kim lab"),
        ],
        &department(),
    );
    // Another letter is another room, not a typo of "Seminar Room B".
    for said in ["go to seminar room a", "go to seminar room c"] {
        let (got, _) = best(said, &department());
        assert_ne!(got, "go to the seminar room b", "{said}");
    }
    // A room word after words two places share names neither.
    let (got, _) = best("go to the restroom", &department());
    assert_ne!(got, "go to the mens restroom");
}

#[test]
fn frames_tags_and_hedges_around_a_request_are_skipped() {
    assert_reads(
        &[
            (
                "I've got a small favour to ask: please go over to the mail room",
                "go to the mail room",
            ),
            (
                "Could you be a dear and take a photo for me, please?",
                "send you a camera image",
            ),
            (
                "Right, listen, I'm going to need you to go to the dean's office, okay?",
                "go to the dean office",
            ),
            (
                "OK so basically the plan is that you go to room 204",
                "go to the room 204",
            ),
            (
                "Do you think you could go forward, say, two meters or so?",
                "drive forward 2 m",
            ),
            ("make a beeline for the mail room", "go to the mail room"),
            ("park yourself in the robot bay", "go to the robot bay"),
            ("grab a shot of the room", "send you a camera image"),
            ("show me what you see", "send you a camera image"),
        ],
        &department(),
    );
}

#[test]
fn a_hesitation_between_commas_repairs_and_a_bare_is_names() {
    assert_reads(
        &[
            (
                "go to the gents, er, the ladies",
                "go to the womens restroom",
            ),
            ("turn left, wait, no, right", "turn right 90°"),
            (
                "the boss's office is the dean's office",
                "learn that \"boss office\" means: go to the dean office",
            ),
        ],
        &department(),
    );
    // Where to go is no name ("the next stop is …" is the retrieval
    // parser's to read as going).
    let (got, _) = best("the next stop is the mail room", &department());
    assert!(!got.starts_with("learn"), "{got}");
    // A hesitation before a conjunction goes on with the command.
    let (got, _) = best(
        "drive forward two meters, um, and then turn left",
        &department(),
    );
    assert_eq!(got, "drive forward 2 m, then turn left 90°");
}

#[test]
fn what_to_do_instead_stays_and_hesitations_before_a_comma_go() {
    assert_reads(
        &[
            (
                "don't go to the corridor, go to the mail room",
                "go to the mail room",
            ),
            (
                "go to the mail room, not the corridor",
                "go to the mail room",
            ),
            (
                "go to the mail room instead of the robot bay",
                "go to the mail room",
            ),
            ("turn right, not left", "turn right 90°"),
            ("stay where you are", "stop"),
            ("wait here until I come back", "stop"),
            (
                "don't go to the corridor, go to the mail room instead",
                "go to the mail room",
            ),
            ("wait in the lounge", "go to the student lounge"),
            (
                "go to the mail room before it closes",
                "go to the mail room",
            ),
            ("go to the mail rooms", "go to the mail room"),
            ("keep going forward two meters", "drive forward 2 m"),
            (
                "open your camera and take a picture",
                "send you a camera image",
            ),
            ("wait, go to the mail room", "go to the mail room"),
            (
                "let me think, go to the dean's office",
                "go to the dean office",
            ),
            (
                "go to the mail room when you're ready",
                "go to the mail room",
            ),
            ("go to the mail room when possible", "go to the mail room"),
            ("go to the lounge", "go to the student lounge"),
        ],
        &department(),
    );
}

/// Whether the best reading leaves words unread or asks (the agent asks).
fn asks(said: &str, ctx: &Context) -> bool {
    let n = RulesInterpreter::new()
        .n_best(&Utterance::new(said).unwrap(), ctx)
        .unwrap();
    !n[0].unread.is_empty()
        || n[0]
            .plan
            .steps
            .iter()
            .any(|s| matches!(s, sil_core::plan::Step::Clarify { .. }))
}

#[test]
fn what_the_robot_cannot_check_or_do_is_not_read_away() {
    let ctx = department();
    for said in [
        "go to the mail room when the post has arrived",
        "go to the lounge once everyone has left",
        "go to the dean's office as soon as the meeting ends",
        "go to the office across the hall",
        "go to the room between the mail room and the lounge",
        "go to the last classroom",
        "go to my office",
        "bring me a coffee from the lounge",
        "carry this box to the robot bay",
        "don't go to the corridor",
        "go to the mail room, not now",
    ] {
        assert!(asks(said, &ctx), "{said:?} reads without a question");
    }
}

#[test]
fn asides_around_a_request_are_not_read_as_part_of_it() {
    assert_reads(
        &[
            (
                "Could you go to the mail room? I left my phone there.",
                "go to the mail room",
            ),
            (
                "Good morning! Could you start by going to the corridor?",
                "go to the corridor",
            ),
            (
                "We're doing an inventory count, so please turn left",
                "turn left 90°",
            ),
            (
                "Hey, I know you're probably busy, but can you pop over to the dean's office?",
                "go to the dean office",
            ),
            (
                "Thanks so much for earlier. Now could you go to the mail room?",
                "go to the mail room",
            ),
            (
                "Morning! The mail is late. Could you go to the dean's office?",
                "go to the dean office",
            ),
            (
                "Okay robot, listen carefully: go to the mail room",
                "go to the mail room",
            ),
            (
                "Honestly, the best thing would be for you to go to the lounge",
                "go to the student lounge",
            ),
            (
                "Don't worry about the rest, just go to the mail room",
                "go to the mail room",
            ),
            (
                "Would you be so kind as to take a photo of what's in front of you?",
                "send you a camera image",
            ),
        ],
        &department(),
    );
    // What the robot must heed stays, and is asked about.
    let ctx = department();
    for said in [
        "The corridor is wet. Go to the mail room.",
        "Once you're there, take a picture. First, go to the mail room.",
    ] {
        assert!(asks(said, &ctx), "{said:?} reads without a question");
    }
}

#[test]
fn a_name_a_transcriber_split_elsewhere_is_put_back() {
    let mut ctx = department();
    ctx.places.push(place("robotics_lab", "Robotics Lab", &[]));
    ctx.places.push(place("elevator", "Elevator", &[]));
    assert_reads(
        &[
            ("go to the robotic slab", "go to the robotics lab"),
            ("go to the elevate or", "go to the elevator"),
            ("go to the dean soffice", "go to the dean office"),
            (
                "go to the mail room and take a pitcher",
                "go to the mail room, then send you a camera image",
            ),
            // Known words stay as said.
            ("go in to the mail room", "go to the mail room"),
        ],
        &ctx,
    );
}
