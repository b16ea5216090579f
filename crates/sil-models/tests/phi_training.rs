//! φ learns (triplet loss falls, triplet accuracy rises), is deterministic
//! with a seed, and skips non-finite steps leaving everything unchanged.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use sil_models::phi::{Phi, TrainConfig, Trainer, Triplet, INPUT_DIM};

/// `classes` cluster centres (unit vectors) in the 768-d input space.
fn centres(classes: usize, rng: &mut StdRng) -> Vec<Vec<f32>> {
    (0..classes)
        .map(|_| {
            let v: Vec<f32> = (0..INPUT_DIM)
                .map(|_| rng.random_range(-1.0f32..1.0))
                .collect();
            let n = v.iter().map(|x| x * x).sum::<f32>().sqrt();
            v.into_iter().map(|x| x / n).collect()
        })
        .collect()
}

fn sample(c: &[f32], rng: &mut StdRng) -> Vec<f32> {
    c.iter()
        .map(|x| x + rng.random_range(-0.03f32..0.03))
        .collect()
}

/// Triplets whose positive shares the anchor's group and whose negative does not.
fn triplets(
    cs: &[Vec<f32>],
    group: &dyn Fn(usize) -> usize,
    n: usize,
    rng: &mut StdRng,
) -> Vec<Triplet> {
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let (a, p, q) = (
            rng.random_range(0..cs.len()),
            rng.random_range(0..cs.len()),
            rng.random_range(0..cs.len()),
        );
        if group(a) == group(p) && group(a) != group(q) {
            out.push(Triplet {
                anchor: sample(&cs[a], rng),
                positive: sample(&cs[p], rng),
                negative: sample(&cs[q], rng),
            });
        }
    }
    out
}

fn train(trainer: &mut Trainer, data: &[Triplet], steps: usize, rng: &mut StdRng) {
    for _ in 0..steps {
        for _ in 0..4 {
            trainer
                .observe(data[rng.random_range(0..data.len())].clone())
                .unwrap();
        }
        trainer.step().unwrap();
    }
}

#[test]
fn training_lowers_the_loss_and_is_deterministic() {
    let mut rng = StdRng::seed_from_u64(11);
    let cs = centres(6, &mut rng);
    let data = triplets(&cs, &|i| i, 64, &mut rng);
    let run = || {
        let mut t = Trainer::new(Phi::new(5).unwrap(), TrainConfig::default()).unwrap();
        let before = t.eval_loss(&data).unwrap();
        train(&mut t, &data, 60, &mut StdRng::seed_from_u64(2));
        (
            before,
            t.eval_loss(&data).unwrap(),
            t.accuracy(&data).unwrap(),
            t.phi().encode(&data[0].anchor).unwrap(),
        )
    };
    let (before, after, acc, z1) = run();
    let (_, _, _, z2) = run();
    assert!(after < 0.5 * before, "loss {before} -> {after}");
    assert!(acc > 0.9, "accuracy {acc}");
    assert_eq!(z1, z2, "same seed and data, same encoder");
}

#[test]
fn a_non_finite_step_is_skipped_and_changes_nothing() {
    let mut t = Trainer::new(Phi::new(1).unwrap(), TrainConfig::default()).unwrap();
    let mut nan = vec![0.1f32; INPUT_DIM];
    nan[3] = f32::NAN;
    assert!(t
        .observe(Triplet {
            anchor: nan.clone(),
            positive: nan.clone(),
            negative: nan
        })
        .is_err());
    // Finite but absurd inputs overflow to a non-finite loss: the step is skipped.
    let huge = vec![3.0e38f32; INPUT_DIM];
    let small = vec![-3.0e38f32; INPUT_DIM];
    t.observe(Triplet {
        anchor: huge.clone(),
        positive: small,
        negative: huge,
    })
    .unwrap();
    let probe = vec![0.05f32; INPUT_DIM];
    let before = t.phi().encode(&probe).unwrap();
    let stats = t.phi().batch_norm_stats();
    let r = t.step().unwrap();
    assert!(!r.applied, "{r:?}");
    assert_eq!(t.phi().encode(&probe).unwrap(), before);
    assert_eq!(t.phi().batch_norm_stats(), stats);
    assert!(t
        .observe(Triplet {
            anchor: vec![0.0; 5],
            positive: vec![0.0; 5],
            negative: vec![0.0; 5]
        })
        .is_err());
}

#[test]
fn checkpoints_resume_exactly_and_fall_back_past_a_corrupt_one() {
    let dir = tempfile::tempdir().unwrap();
    assert!(Trainer::resume(dir.path(), 5, TrainConfig::default())
        .unwrap()
        .is_none());
    let mut rng = StdRng::seed_from_u64(3);
    let cs = centres(4, &mut rng);
    let data = triplets(&cs, &|i| i, 32, &mut rng);
    let mut t = Trainer::new(Phi::new(5).unwrap(), TrainConfig::default()).unwrap();
    train(&mut t, &data, 5, &mut StdRng::seed_from_u64(1));
    t.consolidate(&data[..8]).unwrap();
    let first = t.save_checkpoint(dir.path()).unwrap();
    let probe = data[0].anchor.clone();
    let z_first = t.phi().encode(&probe).unwrap();
    train(&mut t, &data, 5, &mut StdRng::seed_from_u64(2));
    let second = t.save_checkpoint(dir.path()).unwrap();
    let z_second = t.phi().encode(&probe).unwrap();

    let (resumed, from) = Trainer::resume(dir.path(), 5, TrainConfig::default())
        .unwrap()
        .unwrap();
    assert_eq!(from, second);
    assert_eq!(resumed.phi().encode(&probe).unwrap(), z_second);
    assert_eq!(resumed.steps(), t.steps());
    assert_eq!(resumed.ewc(), t.ewc());
    assert_eq!(t.ewc().tasks(), 1);
    // More consolidated tasks do not make checkpoints larger.
    let size = |manifest: &std::path::Path| {
        std::fs::metadata(manifest.with_extension("safetensors"))
            .unwrap()
            .len()
    };
    let mut more = Trainer::resume(dir.path(), 5, TrainConfig::default())
        .unwrap()
        .unwrap()
        .0;
    more.consolidate(&data[8..16]).unwrap();
    more.consolidate(&data[16..24]).unwrap();
    assert_eq!(more.ewc().tasks(), 3);
    let later = tempfile::tempdir().unwrap();
    let third = more.save_checkpoint(later.path()).unwrap();
    assert_eq!(size(&third), size(&second));
    assert_eq!(resumed.phi().batch_norm_stats(), t.phi().batch_norm_stats());

    // A NaN weight under a matching hash: skipped, the previous one resumes.
    {
        let tensors = second.with_extension("safetensors");
        let mut map = candle_core::safetensors::load(&tensors, &candle_core::Device::Cpu).unwrap();
        let key = map
            .keys()
            .find(|k| k.starts_with("param/"))
            .unwrap()
            .clone();
        let t = &map[&key];
        let mut values = t.flatten_all().unwrap().to_vec1::<f32>().unwrap();
        values[0] = f32::NAN;
        let nan =
            candle_core::Tensor::from_vec(values, t.shape(), &candle_core::Device::Cpu).unwrap();
        map.insert(key, nan);
        let good = std::fs::read(&tensors).unwrap();
        candle_core::safetensors::save(&map, &tensors).unwrap();
        use sha2::Digest;
        let sha: String = sha2::Sha256::digest(std::fs::read(&tensors).unwrap())
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect();
        let manifest_text = std::fs::read_to_string(&second).unwrap();
        let mut manifest: serde_json::Value = serde_json::from_str(&manifest_text).unwrap();
        manifest["sha256"] = serde_json::json!(sha);
        std::fs::write(&second, manifest.to_string()).unwrap();
        let (fallback, from) = Trainer::resume(dir.path(), 5, TrainConfig::default())
            .unwrap()
            .unwrap();
        assert_eq!(from, first);
        assert_eq!(fallback.phi().encode(&probe).unwrap(), z_first);
        std::fs::write(&tensors, good).unwrap();
        std::fs::write(&second, manifest_text).unwrap();
    }

    // Truncate the newest tensor file: resume falls back to the previous checkpoint.
    let tensors = second.with_extension("safetensors");
    let bytes = std::fs::read(&tensors).unwrap();
    std::fs::write(&tensors, &bytes[..bytes.len() / 2]).unwrap();
    let (fallback, from) = Trainer::resume(dir.path(), 5, TrainConfig::default())
        .unwrap()
        .unwrap();
    assert_eq!(from, first);
    assert_eq!(fallback.phi().encode(&probe).unwrap(), z_first);
    // A garbage manifest is skipped too.
    std::fs::write(dir.path().join("phi-9999999999.json"), b"{ not json").unwrap();
    let (_, from) = Trainer::resume(dir.path(), 5, TrainConfig::default())
        .unwrap()
        .unwrap();
    assert_eq!(from, first);
}

#[test]
fn a_task_shift_or_task_completed_consolidates_and_checkpoints_and_open_resumes() {
    use sil_models::phi::{Interaction, LearnerConfig, OnlineLearner};
    let dir = tempfile::tempdir().unwrap();
    let mut rng = StdRng::seed_from_u64(9);
    let cs = centres(4, &mut rng);
    let data = triplets(&cs, &|i| i, 64, &mut rng);
    let config = LearnerConfig {
        seed: 4,
        keep_checkpoints: 2,
        ..LearnerConfig::default()
    };
    let mut learner = OnlineLearner::open(Some(dir.path()), config.clone()).unwrap();
    assert_eq!(learner.trainer().steps(), 0);
    let mut shifts = Vec::new();
    for i in 0..60 {
        // 40 successful interactions, then a run of failures: a new task.
        let r = learner
            .record(Interaction {
                success: i < 40,
                triplet: Some(data[i % data.len()].clone()),
            })
            .unwrap();
        if r.shift.is_some() {
            assert!(r.checkpoint.is_some());
            shifts.push(i);
        }
    }
    assert_eq!(shifts.len(), 1, "{shifts:?}");
    assert!((40..50).contains(&shifts[0]), "{shifts:?}");
    assert_eq!(learner.trainer().ewc().tasks(), 1);
    // An interaction without a triplet trains nothing but still counts.
    let r = learner
        .record(Interaction {
            success: true,
            triplet: None,
        })
        .unwrap();
    assert!(r.step.is_none());
    let done = learner.task_completed().unwrap();
    assert!(done.is_some());
    assert_eq!(learner.trainer().ewc().tasks(), 2);
    // Nothing to consolidate right after a completed task.
    assert!(learner.task_completed().unwrap().is_none());
    let manifests = std::fs::read_dir(dir.path())
        .unwrap()
        .filter(|e| e.as_ref().unwrap().path().extension().unwrap() == "json")
        .count();
    assert_eq!(manifests, 2, "older checkpoints are pruned");

    let resumed = OnlineLearner::open(Some(dir.path()), config).unwrap();
    assert_eq!(resumed.trainer().ewc(), learner.trainer().ewc());
    assert_eq!(resumed.trainer().steps(), learner.trainer().steps());
    let probe = &data[0].anchor;
    assert_eq!(
        resumed.encode(probe).unwrap(),
        learner.encode(probe).unwrap()
    );
}

#[test]
fn a_learner_adopts_another_checkpoint_and_takes_its_own_steps_again() {
    use sil_models::phi::{CheckpointFiles, Interaction, LearnerConfig, OnlineLearner};
    let (da, db) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let mut rng = StdRng::seed_from_u64(11);
    let cs = centres(4, &mut rng);
    let data = triplets(&cs, &|i| i, 16, &mut rng);
    let config = LearnerConfig {
        seed: 4,
        ..LearnerConfig::default()
    };
    let learn = |l: &mut OnlineLearner, from: usize, n: usize| {
        for t in &data[from..from + n] {
            l.record(Interaction {
                success: true,
                triplet: Some(t.clone()),
            })
            .unwrap();
        }
    };
    // Two robots learn the same person at once: 3 steps here, 2 there.
    let mut a = OnlineLearner::open(Some(da.path()), config.clone()).unwrap();
    let mut b = OnlineLearner::open(Some(db.path()), config.clone()).unwrap();
    learn(&mut a, 0, 3);
    learn(&mut b, 3, 2);
    let files = CheckpointFiles::read(&a.checkpoint().unwrap().unwrap()).unwrap();
    assert_eq!(files.name, "phi-0000000003");
    b.checkpoint().unwrap();
    assert_eq!(b.unshared_steps(), 2);
    b.adopt(&files).unwrap();
    assert_eq!(b.trainer().steps(), 5, "a's three steps and b's own two");
    assert_ne!(
        b.encode(&data[0].anchor).unwrap(),
        a.encode(&data[0].anchor).unwrap()
    );
    // Its folder holds the adopted checkpoint only; shared, nothing is
    // taken again.
    let names: Vec<String> = std::fs::read_dir(db.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
    assert!(names.iter().all(|n| n.starts_with("phi-0000000003.")));
    b.mark_shared();
    b.adopt(&files).unwrap();
    assert_eq!(b.trainer().steps(), 3);
    assert_eq!(
        b.encode(&data[0].anchor).unwrap(),
        a.encode(&data[0].anchor).unwrap()
    );

    // Files from elsewhere are checked before anything is replaced.
    let mut bad = files.clone();
    bad.name = "../phi-0000000003".into();
    assert!(b.adopt(&bad).is_err());
    let mut bad = files.clone();
    let n = bad.tensors.len();
    bad.tensors[n - 1] ^= 0xff;
    assert!(b.adopt(&bad).is_err(), "a damaged checkpoint is refused");
    assert_eq!(b.trainer().steps(), 3, "and φ stays as it was");
    let resumed = OnlineLearner::open(Some(db.path()), config).unwrap();
    assert_eq!(resumed.trainer().steps(), 3);
}
