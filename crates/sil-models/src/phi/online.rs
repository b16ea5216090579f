//! The online learner: φ's trainer, task-shift detection, consolidation and
//! checkpoints behind one call per completed interaction.
//!
//! After every interaction the agent calls [`OnlineLearner::record`] with the
//! interaction's outcome and, where its memory yielded one, a triplet. The
//! learner adds the triplet to the replay buffer and takes one step; it feeds
//! the outcome to the [`TaskShiftDetector`]. A detected shift or an explicit
//! [`OnlineLearner::task_completed`] consolidates the task that ended — θ*
//! and the Fisher over its (up to `fisher_window`) most recent triplets; on a
//! shift the recent window is left out, since it already belongs to the new
//! task — and writes a checkpoint, keeping the newest `keep_checkpoints`.
//! [`OnlineLearner::open`] resumes from the newest valid checkpoint.

use super::checkpoint::CheckpointFiles;
use super::network::Phi;
use super::task_shift::{TaskShift, TaskShiftConfig, TaskShiftDetector};
use super::train::{StepReport, TrainConfig, Trainer, Triplet};
use crate::{Error, Result};
use std::collections::VecDeque;
use std::path::{Path, PathBuf};

/// Settings of the online learner.
#[derive(Debug, Clone, PartialEq)]
pub struct LearnerConfig {
    /// Seed of φ's initialisation (used when no checkpoint exists).
    pub seed: u64,
    /// Training settings.
    pub train: TrainConfig,
    /// Task-shift detection.
    pub shift: TaskShiftConfig,
    /// The N most recent triplets the Fisher is estimated over (64).
    pub fisher_window: usize,
    /// Checkpoints kept on disk (3).
    pub keep_checkpoints: usize,
}

impl Default for LearnerConfig {
    fn default() -> Self {
        Self {
            seed: 0,
            train: TrainConfig::default(),
            shift: TaskShiftConfig::default(),
            fisher_window: 64,
            keep_checkpoints: 3,
        }
    }
}

/// One completed interaction, as the learner sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct Interaction {
    /// Whether the interaction succeeded.
    pub success: bool,
    /// A training triplet anchored on its command, where memory had one.
    pub triplet: Option<Triplet>,
}

/// What recording an interaction did.
#[derive(Debug, Clone, PartialEq)]
pub struct LearnReport {
    /// The training step, when there was something to train on.
    pub step: Option<StepReport>,
    /// A task shift this interaction revealed.
    pub shift: Option<TaskShift>,
    /// The checkpoint written after a consolidation.
    pub checkpoint: Option<PathBuf>,
}

/// φ, learning online.
#[derive(Debug)]
pub struct OnlineLearner {
    trainer: Trainer,
    detector: TaskShiftDetector,
    config: LearnerConfig,
    dir: Option<PathBuf>,
    /// Per interaction of the current task, its triplet if any (newest last).
    task: VecDeque<Option<Triplet>>,
    /// The triplets stepped on since [`OnlineLearner::mark_shared`]: what
    /// [`OnlineLearner::adopt`] takes again on another checkpoint.
    unshared: Vec<Triplet>,
}

impl OnlineLearner {
    /// A learner checkpointing into `dir` (resumed from its newest valid
    /// checkpoint when there is one), or an in-memory one for `None`.
    pub fn open(dir: Option<&Path>, config: LearnerConfig) -> Result<Self> {
        let trainer = match dir {
            Some(d) => match Trainer::resume(d, config.seed, config.train.clone())? {
                Some((t, from)) => {
                    tracing::info!("φ resumed from {}", from.display());
                    t
                }
                None => fresh_trainer(&config)?,
            },
            None => fresh_trainer(&config)?,
        };
        Ok(Self {
            trainer,
            detector: TaskShiftDetector::new(config.shift),
            dir: dir.map(Path::to_path_buf),
            config,
            task: VecDeque::new(),
            unshared: Vec::new(),
        })
    }

    /// The trainer (φ, its steps and consolidated tasks).
    pub fn trainer(&self) -> &Trainer {
        &self.trainer
    }

    /// φ(h) for a pooled 768-d input.
    pub fn encode(&self, h: &[f32]) -> Result<Vec<f32>> {
        self.trainer.phi().encode(h)
    }

    /// Learns from one completed interaction.
    pub fn record(&mut self, interaction: Interaction) -> Result<LearnReport> {
        let step = match &interaction.triplet {
            Some(t) => {
                self.trainer.observe(t.clone())?;
                let s = self.trainer.step()?;
                if s.applied && self.unshared.len() < MAX_UNSHARED {
                    self.unshared.push(t.clone());
                }
                Some(s)
            }
            None => None,
        };
        if let Some(s) = &step {
            if !s.applied {
                tracing::warn!(
                    "φ step skipped: non-finite loss ({}) or gradient",
                    s.triplet_loss
                );
            }
        }
        self.task.push_back(interaction.triplet);
        let cap = self.config.fisher_window + self.config.shift.window;
        while self.task.len() > cap.max(1) {
            self.task.pop_front();
        }
        let shift = self.detector.record(interaction.success);
        let mut checkpoint = None;
        if shift.is_some() {
            let keep = self.config.shift.window.min(self.task.len());
            let new_task = self.task.split_off(self.task.len() - keep);
            checkpoint = self.consolidate()?;
            self.task = new_task;
        }
        Ok(LearnReport {
            step,
            shift,
            checkpoint,
        })
    }

    /// The explicit "task completed": consolidates and checkpoints the
    /// current task, and starts a new one. `Ok(None)` without a checkpoint
    /// directory or when the task had no triplets.
    pub fn task_completed(&mut self) -> Result<Option<PathBuf>> {
        let out = self.consolidate();
        self.task.clear();
        self.detector.reset();
        out
    }

    /// Writes a checkpoint now (without consolidating); `None` when in memory.
    pub fn checkpoint(&self) -> Result<Option<PathBuf>> {
        let Some(dir) = &self.dir else {
            return Ok(None);
        };
        let path = self.trainer.save_checkpoint(dir)?;
        prune_checkpoints(dir, self.config.keep_checkpoints.max(1))?;
        Ok(Some(path))
    }

    /// The steps taken since [`OnlineLearner::mark_shared`] (at most
    /// 1000 are remembered).
    pub fn unshared_steps(&self) -> usize {
        self.unshared.len()
    }

    /// Says that φ as it is now was stored where others read it (a fleet's
    /// database): its steps so far need not be taken again.
    pub fn mark_shared(&mut self) {
        self.unshared.clear();
    }

    /// Takes `files` — another robot's newer checkpoint of φ for the same
    /// person — as φ, then steps again on each triplet stepped on here
    /// since [`OnlineLearner::mark_shared`], so that neither robot's
    /// learning is lost. The checkpoint is loaded from a folder of its own,
    /// then replaces the checkpoints in the learner's folder; one that does
    /// not load is an error, and φ and its folder stay as they were.
    pub fn adopt(&mut self, files: &CheckpointFiles) -> Result<()> {
        let Some(dir) = &self.dir else {
            return Err(Error::Invalid("an in-memory φ adopts no checkpoint".into()));
        };
        // Loaded from a folder of its own first: a checkpoint that does
        // not load never replaces one that does.
        let staging = dir.join(".adopting");
        let _ = std::fs::remove_dir_all(&staging);
        let loaded = files.write_into(&staging).and_then(|manifest| {
            Trainer::load_checkpoint(&manifest, self.config.seed, self.config.train.clone())
        });
        let trainer = match loaded {
            Ok(t) => t,
            Err(e) => {
                let _ = std::fs::remove_dir_all(&staging);
                return Err(e);
            }
        };
        // The tensors first, the manifest last: a checkpoint exists only
        // once it is whole.
        for ext in ["safetensors", "json"] {
            let name = format!("{}.{ext}", files.name);
            let (from, to) = (staging.join(&name), dir.join(&name));
            std::fs::rename(&from, &to).map_err(|e| Error::io(&to, e))?;
        }
        let _ = std::fs::remove_dir_all(&staging);
        remove_checkpoints_but(dir, &files.name)?;
        self.trainer = trainer;
        for t in &self.unshared {
            self.trainer.observe(t.clone())?;
            self.trainer.step()?;
        }
        Ok(())
    }

    /// Forgets everything φ learned: its checkpoints are removed from the
    /// learner's folder and φ starts again from its initialisation (the
    /// person was forgotten).
    pub fn forget(&mut self) -> Result<()> {
        if let Some(dir) = self.dir.as_ref().filter(|d| d.exists()) {
            for stem in checkpoint_stems(dir)? {
                remove_checkpoint(dir, &stem)?;
            }
        }
        self.trainer = fresh_trainer(&self.config)?;
        self.detector.reset();
        self.task.clear();
        self.unshared.clear();
        Ok(())
    }

    /// Consolidates the held task's triplets (when it has any) and checkpoints.
    fn consolidate(&mut self) -> Result<Option<PathBuf>> {
        let triplets: Vec<Triplet> = self.task.iter().flatten().cloned().collect();
        let skip = triplets.len().saturating_sub(self.config.fisher_window);
        if triplets.is_empty() {
            return Ok(None);
        }
        self.trainer.consolidate(&triplets[skip..])?;
        self.checkpoint()
    }
}

/// φ as initialised by `config`'s seed, with its trainer.
fn fresh_trainer(config: &LearnerConfig) -> Result<Trainer> {
    Trainer::new(Phi::new(config.seed)?, config.train.clone())
}

/// The most triplets kept for [`OnlineLearner::adopt`] (a robot that
/// cannot share for longer loses its oldest steps, never its memory).
const MAX_UNSHARED: usize = 1000;

/// Removes every checkpoint in `dir` but the one named `keep`.
fn remove_checkpoints_but(dir: &Path, keep: &str) -> Result<()> {
    for stem in checkpoint_stems(dir)? {
        if stem != keep {
            remove_checkpoint(dir, &stem)?;
        }
    }
    Ok(())
}

fn remove_checkpoint(dir: &Path, stem: &str) -> Result<()> {
    for ext in ["json", "safetensors"] {
        let p = dir.join(format!("{stem}.{ext}"));
        if p.exists() {
            std::fs::remove_file(&p).map_err(|e| Error::io(&p, e))?;
        }
    }
    Ok(())
}

/// Removes all but the newest `keep` checkpoints (manifest and tensors) in `dir`.
fn prune_checkpoints(dir: &Path, keep: usize) -> Result<()> {
    let stems = checkpoint_stems(dir)?;
    let drop = stems.len().saturating_sub(keep);
    for stem in &stems[..drop] {
        remove_checkpoint(dir, stem)?;
    }
    Ok(())
}

/// The checkpoints' stems in `dir`, oldest first.
fn checkpoint_stems(dir: &Path) -> Result<Vec<String>> {
    let mut stems: Vec<String> = std::fs::read_dir(dir)
        .map_err(|e| Error::io(dir, e))?
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            name.strip_suffix(".json")
                .filter(|s| s.starts_with("phi-"))
                .map(str::to_owned)
        })
        .collect();
    stems.sort();
    Ok(stems)
}
