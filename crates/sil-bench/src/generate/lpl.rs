//! Long-term preference learning: taught speed words and a taught routine, applied after distractors.

use super::*;

impl<'w> Gen<'w> {
    pub(super) fn lpl(&mut self) -> Option<Vec<Turn>> {
        match self.ph.int(0, 4) {
            0 | 1 => self.speed_preference(true),
            2 => self.speed_preference(false),
            _ => self.taught_routine(true),
        }
    }

    /// Teach a word for a speed, distract, then use the word with a task.
    fn speed_preference(&mut self, fast: bool) -> Option<Vec<Turn>> {
        let r = self.world.robot();
        let (word, meaning, check) = if fast {
            let word = self.ph.pick(&["quick", "hurry", "fast", "quickly", "rush"]);
            let meaning = self.ph.pick(&[
                "move at your fastest speed",
                "go at full speed",
                "drive at maximum speed",
            ]);
            let check = SpeedCheck {
                at_least: Some(round2(0.95 * r.max_linear_speed)),
                at_most: None,
            };
            (word, meaning.to_string(), check)
        } else {
            let word = self.ph.pick(&["slowly", "carefully", "gently"]);
            let v = *self.ph.pick(&[&0.2, &0.25, &0.3]);
            let check = SpeedCheck {
                at_least: None,
                at_most: Some(round2(v + 0.03)),
            };
            (
                word,
                format!("move at {} meters per second", digits(v)),
                check,
            )
        };
        let mut turns = self.teach_then_distract(word, &meaning)?;
        let p = self.other_place(&[]);
        self.truth.navigate(&p.key).then_some(())?;
        let name = self.ph.place(p);
        let say = match self.ph.int(0, 2) {
            0 => format!("go to {name} {word}"),
            1 => format!("{word}, go to {name}"),
            _ => format!("drive to {name} {word}"),
        };
        turns.push(turn(
            say,
            Expect {
                pose: Some(at_place(&p.key)),
                speed: Some(check),
                ..Default::default()
            },
        ));
        Some(turns)
    }
}
