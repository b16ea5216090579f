//! Stage iv: the robot executes the chosen plan and the agent replies.

use super::resolution::Lesson;
use super::{Agent, TurnReport};
use crate::clarify::{ClarOption, Pending};
use crate::events::EventSink;
use crate::execute::{area_of, Execution, Executor};
use crate::reply::Style;
use crate::timing::{Stage, StageTimes};
use crate::Result;
use sil_core::plan::Setting;
use sil_core::OutcomeStatus;
use std::time::Instant;

impl Agent {
    /// Executes `option` for the command in `p`, replies and learns.
    pub(super) fn act(
        &mut self,
        p: &Pending,
        mut option: ClarOption,
        clarified: bool,
        sink: &mut dyn EventSink,
        times: &mut StageTimes,
    ) -> Result<TurnReport> {
        self.with_latents(std::slice::from_mut(&mut option))?;
        self.last_question = None;
        let t = Instant::now();
        let style = self.style();
        let start_pose = self.robot.pose();
        let start_area = area_of(&self.world, start_pose.point());
        let exec = {
            let mut ex = Executor::new(
                self.robot.as_mut(),
                &self.world,
                &mut self.seen,
                &self.memory,
                self.config.episodic,
                &self.stop,
                sink,
                style,
            );
            ex.absorb_perception();
            ex.run(&option.plan.steps);
            let quiet = ex.out.said.is_empty() || ex.out.unreported_motion;
            if quiet && ex.out.failure.is_none() && !ex.out.interrupted {
                let done = match style {
                    Style::Terse => "Done.".to_string(),
                    Style::Normal => format!("Done: {}.", option.plan.paraphrase()),
                };
                ex.say(done);
            }
            ex.out
        };
        times.add(Stage::Execute, t.elapsed());
        let outcome = if exec.interrupted {
            OutcomeStatus::Interrupted
        } else if exec.failure.is_some() {
            OutcomeStatus::Failed
        } else {
            OutcomeStatus::Succeeded
        };
        let mut report = TurnReport::new(outcome);
        report.said = exec.said.clone();
        report.plan = Some(option.plan.paraphrase());
        report.reading = Some(option.plan.clone());
        report.visits = exec.visits.clone();
        report.max_speed_mps = exec.max_speed_mps;
        report.path = exec.path.clone();
        let t = Instant::now();
        self.apply_settings(&exec);
        // Words a question or a correction left open are learned from the
        // plan that resolved them, unless the person stopped it.
        let lesson = match self.resolving.take() {
            Some(r) if outcome != OutcomeStatus::Interrupted => self.lesson(&r, &option.plan)?,
            _ => Lesson::default(),
        };
        let suggestion = self.learn(
            p, &option, &exec, outcome, clarified, start_pose, start_area, lesson,
        )?;
        times.add(Stage::Learn, t.elapsed());
        if let Some(s) = suggestion {
            if style == Style::Normal {
                Self::suggest(sink, &mut report, s);
            }
        }
        Ok(report)
    }

    pub(super) fn apply_settings(&mut self, exec: &Execution) {
        for (_, s) in &exec.settings {
            match s {
                Setting::Confirm { on } => self.state.confirm = Some(*on),
                Setting::Replies { terse } => self.state.terse = Some(*terse),
                Setting::Speed { .. } => {}
            }
        }
        if self.config.core.ablation.preference_model {
            if let Some(b) = self.state.beliefs.as_mut() {
                if let Some(m) = b.human_model_mut() {
                    for (k, s) in &exec.settings {
                        m.set_preference(k, &crate::execute::setting_words(s), None);
                    }
                }
            }
        }
    }
}
