//! The forgetting experiment: does EWC keep what φ learned on task A while it
//! learns task B?
//!
//! Protocol (seeded, synthetic so that the ground truth is exact):
//! - Inputs are noisy samples around unit cluster centres in the 768-d input
//!   space (per-coordinate uniform noise, like paraphrases of one command).
//! - Task A: `classes` centres grouped in pairs — a triplet's positive comes
//!   from the anchor's pair, its negative from another pair (taught aliases:
//!   "patrol now" ≈ "do the rounds").
//! - Task B: `classes` new centres, each a mix of an A centre and a fresh
//!   direction (cosine `overlap` to it), grouped in pairs that straddle A's
//!   pairs. B is learnable together with A, but gradient steps on B move the
//!   same weights that A's separation depends on — the interference behind
//!   the paper's "w/o EWC" ablation.
//! - φ trains on A until A's held-out triplet accuracy reaches `criterion`
//!   (or `max_steps_a`), the task is consolidated (θ*, Fisher of the triplet
//!   loss over the last `fisher_window` triplets), then φ trains on B for
//!   `steps_b` steps. Both runs — with and without the EWC penalty — start
//!   from the same seed and see the same triplets in the same order.
//! - A's and B's accuracy on held-out triplets (share with d(a,p) < d(a,n))
//!   are measured every `eval_every` steps of B.

use super::network::{Phi, INPUT_DIM};
use super::train::{StepReport, TrainConfig, Trainer, Triplet};
use crate::Result;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// Settings of the experiment.
#[derive(Debug, Clone, PartialEq)]
pub struct ForgettingConfig {
    /// Seed of data, initialisation and dropout.
    pub seed: u64,
    /// Cluster centres per task (even).
    pub classes: usize,
    /// Per-coordinate noise amplitude of a sample around its centre.
    pub noise: f32,
    /// Cosine of each B centre to the A centre it is mixed from.
    pub overlap: f32,
    /// Triplets per task for training, and again for evaluation.
    pub triplets: usize,
    /// Triplets added to the replay buffer before each step.
    pub per_step: usize,
    /// Held-out accuracy on A that ends A's training.
    pub criterion: f32,
    /// Most steps on A.
    pub max_steps_a: usize,
    /// Steps on B.
    pub steps_b: usize,
    /// Accuracy is measured every this many steps of B.
    pub eval_every: usize,
    /// Recent triplets the Fisher is estimated over.
    pub fisher_window: usize,
    /// Training settings (the `ewc` flag is set per run).
    pub train: TrainConfig,
}

impl Default for ForgettingConfig {
    fn default() -> Self {
        Self {
            seed: 7,
            classes: 8,
            noise: 0.03,
            overlap: 0.7,
            triplets: 256,
            per_step: 4,
            criterion: 0.95,
            max_steps_a: 400,
            steps_b: 300,
            eval_every: 25,
            fisher_window: 64,
            train: TrainConfig::default(),
        }
    }
}

/// One run's measurements.
#[derive(Debug, Clone, PartialEq)]
pub struct ForgettingRun {
    /// Whether the EWC penalty was on.
    pub ewc: bool,
    /// Steps A took to reach the criterion.
    pub steps_a: usize,
    /// A's accuracy when A was consolidated.
    pub a_before: f32,
    /// (step of B, A's accuracy, B's accuracy), from step 0.
    pub curve: Vec<(usize, f32, f32)>,
}

impl ForgettingRun {
    /// A's accuracy after all of B.
    pub fn a_after(&self) -> f32 {
        self.curve.last().map_or(self.a_before, |c| c.1)
    }

    /// B's accuracy after all of B.
    pub fn b_after(&self) -> f32 {
        self.curve.last().map_or(0.0, |c| c.2)
    }
}

/// Both runs of the experiment.
#[derive(Debug, Clone, PartialEq)]
pub struct ForgettingReport {
    /// The settings used.
    pub config: ForgettingConfig,
    /// Without EWC.
    pub plain: ForgettingRun,
    /// With EWC.
    pub ewc: ForgettingRun,
}

fn unit(v: Vec<f32>) -> Vec<f32> {
    let n = sil_core::vector::norm(&v).max(f32::MIN_POSITIVE);
    v.into_iter().map(|x| x / n).collect()
}

fn random_unit(rng: &mut StdRng) -> Vec<f32> {
    unit(
        (0..INPUT_DIM)
            .map(|_| rng.random_range(-1.0f32..1.0))
            .collect(),
    )
}

/// The two tasks' centres and groupings.
struct Tasks {
    a: Vec<Vec<f32>>,
    b: Vec<Vec<f32>>,
}

impl Tasks {
    fn new(cfg: &ForgettingConfig, rng: &mut StdRng) -> Self {
        let a: Vec<Vec<f32>> = (0..cfg.classes).map(|_| random_unit(rng)).collect();
        let (o, rest) = (
            cfg.overlap,
            (1.0 - cfg.overlap * cfg.overlap).max(0.0).sqrt(),
        );
        let b = a
            .iter()
            .map(|c| {
                let fresh = random_unit(rng);
                unit(
                    c.iter()
                        .zip(&fresh)
                        .map(|(x, y)| o * x + rest * y)
                        .collect(),
                )
            })
            .collect();
        Self { a, b }
    }
}

/// A's groups are pairs (0,1), (2,3), …; B's pairs are shifted by one (1,2), (3,4), …, (n−1,0).
fn group(task_b: bool, i: usize, n: usize) -> usize {
    if task_b {
        ((i + n - 1) % n) / 2
    } else {
        i / 2
    }
}

fn triplets(
    centres: &[Vec<f32>],
    task_b: bool,
    count: usize,
    noise: f32,
    rng: &mut StdRng,
) -> Vec<Triplet> {
    let n = centres.len();
    let sample = |c: &[f32], rng: &mut StdRng| -> Vec<f32> {
        c.iter()
            .map(|x| x + rng.random_range(-noise..noise))
            .collect()
    };
    let mut out = Vec::with_capacity(count);
    while out.len() < count {
        let (a, p, q) = (
            rng.random_range(0..n),
            rng.random_range(0..n),
            rng.random_range(0..n),
        );
        if group(task_b, a, n) == group(task_b, p, n) && group(task_b, a, n) != group(task_b, q, n)
        {
            out.push(Triplet {
                anchor: sample(&centres[a], rng),
                positive: sample(&centres[p], rng),
                negative: sample(&centres[q], rng),
            });
        }
    }
    out
}

fn feed(
    trainer: &mut Trainer,
    data: &[Triplet],
    count: usize,
    rng: &mut StdRng,
) -> Result<StepReport> {
    for _ in 0..count {
        trainer.observe(data[rng.random_range(0..data.len())].clone())?;
    }
    trainer.step()
}

fn run_once(cfg: &ForgettingConfig, ewc: bool) -> Result<ForgettingRun> {
    let mut rng = StdRng::seed_from_u64(cfg.seed);
    let tasks = Tasks::new(cfg, &mut rng);
    let train_a = triplets(&tasks.a, false, cfg.triplets, cfg.noise, &mut rng);
    let test_a = triplets(&tasks.a, false, cfg.triplets, cfg.noise, &mut rng);
    let train_b = triplets(&tasks.b, true, cfg.triplets, cfg.noise, &mut rng);
    let test_b = triplets(&tasks.b, true, cfg.triplets, cfg.noise, &mut rng);
    let mut order = StdRng::seed_from_u64(cfg.seed ^ 0x5eed);
    let train_cfg = TrainConfig {
        ewc,
        ..cfg.train.clone()
    };
    let mut trainer = Trainer::new(Phi::new(cfg.seed)?, train_cfg)?;
    let mut steps_a = 0;
    let mut a_before = trainer.accuracy(&test_a)?;
    while steps_a < cfg.max_steps_a && a_before < cfg.criterion {
        feed(&mut trainer, &train_a, cfg.per_step, &mut order)?;
        steps_a += 1;
        if steps_a % 5 == 0 {
            a_before = trainer.accuracy(&test_a)?;
        }
    }
    a_before = trainer.accuracy(&test_a)?;
    let recent: Vec<Triplet> = trainer.recent(cfg.fisher_window);
    trainer.consolidate(&recent)?;
    let mut curve = vec![(0, a_before, trainer.accuracy(&test_b)?)];
    for step in 1..=cfg.steps_b {
        feed(&mut trainer, &train_b, cfg.per_step, &mut order)?;
        if step % cfg.eval_every.max(1) == 0 || step == cfg.steps_b {
            curve.push((step, trainer.accuracy(&test_a)?, trainer.accuracy(&test_b)?));
        }
    }
    Ok(ForgettingRun {
        ewc,
        steps_a,
        a_before,
        curve,
    })
}

/// Runs the experiment without and with EWC.
pub fn forgetting_experiment(cfg: &ForgettingConfig) -> Result<ForgettingReport> {
    Ok(ForgettingReport {
        config: cfg.clone(),
        plain: run_once(cfg, false)?,
        ewc: run_once(cfg, true)?,
    })
}
