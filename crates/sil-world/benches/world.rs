//! Benchmarks of issue 3's goals: A* between the two farthest places of the
//! office world (≤ 5 ms), 60 s of simulated motion (≤ 20 ms), one perception
//! step with the office's 79 objects (≤ 0.5 ms).
#![allow(missing_docs, clippy::unwrap_used, clippy::expect_used)]

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use sil_world::perception::{NoiseConfig, Perception, TrackerConfig};
use sil_world::{plan, Motion, Pose, SimRobot, World};
use std::hint::black_box;
use std::ops::ControlFlow;

fn farthest_pair(world: &World) -> (sil_world::Point, sil_world::Point, f64) {
    let r = world.robot().radius;
    let mut best = (world.places()[0].position, world.places()[0].position, 0.0);
    for a in world.places() {
        for b in world.places() {
            if let Ok(p) = plan(world.map(), a.position, b.position, r) {
                if p.length_m > best.2 {
                    best = (a.position, b.position, p.length_m);
                }
            }
        }
    }
    best
}

fn benches(c: &mut Criterion) {
    let world = World::builtin("office").unwrap();
    let (a, b, length) = farthest_pair(&world);
    eprintln!("farthest pair: {a:?} -> {b:?}, {length:.1} m");
    c.bench_function("astar_farthest_places_office", |bench| {
        bench.iter(|| {
            plan(
                world.map(),
                black_box(a),
                black_box(b),
                world.robot().radius,
            )
            .unwrap()
        })
    });

    let mut start = SimRobot::for_world(&world);
    start.teleport(Pose::new(13.0, -0.8, 0.0));
    // 60 s at 0.5 m/s on a 0.8 m circle in the corridor: 30 m, 37.5 rad.
    let circles = Motion::Arc {
        radius_m: 0.8,
        angle_rad: 37.5,
        speed_mps: 0.5,
    };
    c.bench_function("sim_60s_of_motion", |bench| {
        bench.iter_batched(
            || start.clone(),
            |mut sim| {
                let r = sim
                    .execute(&circles, &mut |_| ControlFlow::Continue(()))
                    .unwrap();
                assert!((r.duration_s - 60.0).abs() < 0.1);
                r
            },
            BatchSize::LargeInput,
        )
    });

    let mut perception =
        Perception::new(&world, NoiseConfig::default(), TrackerConfig::default(), 1);
    let pose = Pose::new(11.5, 5.5, std::f64::consts::FRAC_PI_2);
    let mut t = 0.0;
    c.bench_function("perception_step_79_objects", |bench| {
        bench.iter(|| {
            t += 0.1;
            perception.step(&world, black_box(pose), t)
        })
    });
}

criterion_group!(world_benches, benches);
criterion_main!(world_benches);
