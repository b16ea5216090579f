//! A team of threads that spin for the tasks of one forward pass.
//!
//! A short sentence's matrix products take 5–30 µs each, and a rayon
//! worker that sleeps between them wakes too late to help: measured on the
//! 2-core Zen 5 VM, thirty fork-joins of two 15 µs halves took as long on
//! two threads as on one (1.05 ms against the ideal 0.60), while halves of
//! 50 µs ran in parallel. ONNX Runtime's pool spins between operators for
//! the same reason. So during an encoder's forward pass
//! ([`crate::threads::compute_with_team`]) the pool's width less one
//! helper threads spin on a shared ticket, and the products and attention
//! hand their tasks to them ([`for_each_task`]); between passes they
//! linger briefly, then park.
//!
//! The helpers run nothing but the tasks handed to them, which never wait
//! on anything, so a pass cannot deadlock on them: the thread that holds
//! the team claims tasks too and finishes alone if no helper comes. One
//! pass holds the team at a time; another pass at the same moment (a
//! second agent thread) splits its tasks on the rayon pool as before.
//!
//! The `unsafe` here is one lifetime erasure, with its reasons at the use:
//! a task borrowed from the holder's stack is read by helpers only while
//! the holder waits for it.
#![allow(unsafe_code)]

use std::any::Any;
use std::cell::Cell;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicPtr, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};

/// How long helpers keep spinning after a pass, for the next one.
const LINGER: Duration = Duration::from_micros(300);

/// How long a helper spins in a pass without a task before it yields its
/// core between looks (a pass that runs long stretches on one thread, or a
/// machine busy with other work).
const PATIENCE: Duration = Duration::from_millis(2);

/// Most tasks one hand-off takes (the ticket's 16-bit fields).
const MAX_TASKS: usize = u16::MAX as usize;

/// A task of a hand-off: `run(i)` for `i` in `0..tasks`.
type Task<'a> = &'a (dyn Fn(usize) + Sync);

/// The shared state of the team.
struct Team {
    /// Threads taking part in a pass: the holder and its helpers.
    width: AtomicUsize,
    /// The helpers, to wake them for a pass.
    helpers: OnceLock<Vec<std::thread::Thread>>,
    /// Whether a pass holds the team.
    held: AtomicBool,
    /// Whether helpers spin for tasks (a pass is on).
    active: AtomicBool,
    /// The hand-off: generation (32 bits), tasks (16), next unclaimed (16).
    ticket: AtomicU64,
    /// The current hand-off's task: a `*const Task` on the holder's stack.
    task: AtomicPtr<()>,
    /// Tasks of the current hand-off finished.
    done: AtomicUsize,
    /// The first panic of a task of the current hand-off.
    panic: Mutex<Option<Box<dyn Any + Send>>>,
}

static TEAM: OnceLock<&'static Team> = OnceLock::new();

thread_local! {
    /// Whether this thread holds the team (inside a pass).
    static HOLDS: Cell<bool> = const { Cell::new(false) };
}

/// The team for a pool of `width` threads, made with its `width - 1`
/// helpers on first use (fewer where the system refuses threads).
fn team(width: usize) -> &'static Team {
    TEAM.get_or_init(|| {
        let team: &'static Team = Box::leak(Box::new(Team {
            width: AtomicUsize::new(1),
            helpers: OnceLock::new(),
            held: AtomicBool::new(false),
            active: AtomicBool::new(false),
            ticket: AtomicU64::new(0),
            task: AtomicPtr::new(std::ptr::null_mut()),
            done: AtomicUsize::new(0),
            panic: Mutex::new(None),
        }));
        let helpers: Vec<std::thread::Thread> = (1..width)
            .map_while(|i| {
                std::thread::Builder::new()
                    .name(format!("sil-team-{i}"))
                    .spawn(move || team.serve())
                    .ok()
                    .map(|h| h.thread().clone())
            })
            .collect();
        team.width.store(1 + helpers.len(), Ordering::Relaxed);
        let _ = team.helpers.set(helpers);
        team
    })
}

/// The team held by this thread for one forward pass; dropping it ends
/// the pass (the helpers linger, then park).
pub(crate) struct Pass {
    team: &'static Team,
    /// Not `Send`: the pass belongs to the thread that holds the team.
    _thread: std::marker::PhantomData<*const ()>,
}

impl Pass {
    /// Holds the team of a pool of `width` threads for a pass on this
    /// thread; `None` for one thread, inside a pass already, or while
    /// another thread's pass holds it.
    pub(crate) fn begin(width: usize) -> Option<Pass> {
        if width < 2 || HOLDS.get() {
            return None;
        }
        let team = team(width);
        if team.width.load(Ordering::Relaxed) < 2
            || team
                .held
                .compare_exchange(false, true, Ordering::Acquire, Ordering::Relaxed)
                .is_err()
        {
            return None;
        }
        team.active.store(true, Ordering::Release);
        for helper in team.helpers.get().into_iter().flatten() {
            helper.unpark();
        }
        HOLDS.set(true);
        Some(Pass {
            team,
            _thread: std::marker::PhantomData,
        })
    }
}

impl Drop for Pass {
    fn drop(&mut self) {
        HOLDS.set(false);
        self.team.active.store(false, Ordering::Release);
        self.team.held.store(false, Ordering::Release);
    }
}

/// Threads the tasks of a hand-off run on: the team's inside a pass, else
/// the rayon pool's.
pub(crate) fn width() -> usize {
    match TEAM.get() {
        Some(team) if HOLDS.get() => team.width.load(Ordering::Relaxed),
        _ => rayon::current_num_threads(),
    }
}

/// Runs `run(i)` for every `i` in `0..tasks`, on the team inside a pass,
/// else on the caller's rayon pool; returns when all are done (a task's
/// panic is raised here, after the others finished).
pub(crate) fn for_each_task(tasks: usize, run: impl Fn(usize) + Sync) {
    match (tasks, TEAM.get()) {
        (0, _) => {}
        (1, _) => run(0),
        (2..=MAX_TASKS, Some(team)) if HOLDS.get() => team.hand_off(tasks, &run),
        _ => rayon::scope(|s| {
            for task in 1..tasks {
                let run = &run;
                s.spawn(move |_| run(task));
            }
            run(0);
        }),
    }
}

impl Team {
    /// Posts `tasks` of `run`, takes part, and waits for all of them.
    fn hand_off(&self, tasks: usize, run: Task<'_>) {
        let generation = (self.ticket.load(Ordering::Relaxed) >> 32).wrapping_add(1) & 0xffff_ffff;
        self.task
            .store(&run as *const Task<'_> as *mut (), Ordering::Relaxed);
        self.done.store(0, Ordering::Relaxed);
        self.ticket
            .store(generation << 32 | (tasks as u64) << 16, Ordering::Release);
        while let Some(i) = self.claim() {
            self.execute(i);
        }
        // A helper the system took off its core mid-task may need this
        // core back: after about a millisecond of spinning, yield it.
        let mut looks = 0u32;
        while self.done.load(Ordering::Acquire) < tasks {
            looks = looks.saturating_add(1);
            if looks < 1 << 14 {
                std::hint::spin_loop();
            } else {
                std::thread::yield_now();
            }
        }
        let panic = match self.panic.lock() {
            Ok(mut first) => first.take(),
            Err(poisoned) => poisoned.into_inner().take(),
        };
        if let Some(payload) = panic {
            resume_unwind(payload);
        }
    }

    /// The next unclaimed task of the current hand-off, if any.
    fn claim(&self) -> Option<usize> {
        let mut ticket = self.ticket.load(Ordering::Acquire);
        loop {
            let (tasks, next) = ((ticket >> 16) & 0xffff, ticket & 0xffff);
            if next >= tasks {
                return None;
            }
            match self.ticket.compare_exchange_weak(
                ticket,
                ticket + 1,
                Ordering::AcqRel,
                Ordering::Acquire,
            ) {
                Ok(_) => return Some(next as usize),
                Err(now) => ticket = now,
            }
        }
    }

    /// Runs claimed task `i` of the current hand-off and counts it done.
    fn execute(&self, i: usize) {
        // SAFETY: `i` was claimed from the current hand-off's ticket, whose
        // Release store followed the store of `task` (the claim's Acquire
        // sees it), and the hand-off has not finished: task `i` is not
        // counted done yet, and the holder returns from `hand_off` — and
        // its borrowed `run` dies — only after every task is. The ticket's
        // generation makes a claim on an older hand-off fail.
        let run: Task<'_> = unsafe { *(self.task.load(Ordering::Relaxed) as *const Task<'_>) };
        if let Err(payload) = catch_unwind(AssertUnwindSafe(|| run(i))) {
            if let Ok(mut first) = self.panic.lock() {
                first.get_or_insert(payload);
            }
        }
        self.done.fetch_add(1, Ordering::Release);
    }

    /// A helper's life: tasks while a pass is on, a short linger after,
    /// then parked until the next pass.
    fn serve(&self) {
        let mut idle_since: Option<Instant> = None;
        let mut looks = 0u32;
        loop {
            if let Some(i) = self.claim() {
                self.execute(i);
                idle_since = None;
                continue;
            }
            // The clock is read every 64 looks (a look is a few ns, a
            // reading of the clock tens).
            looks = looks.wrapping_add(1);
            if !looks.is_multiple_of(64) {
                std::hint::spin_loop();
                continue;
            }
            let idle = idle_since.get_or_insert_with(Instant::now).elapsed();
            if self.active.load(Ordering::Acquire) {
                if idle < PATIENCE {
                    std::hint::spin_loop();
                } else {
                    std::thread::yield_now();
                }
            } else if idle < LINGER {
                std::hint::spin_loop();
            } else {
                std::thread::park();
                idle_since = None;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn counts(n: usize) -> Vec<AtomicUsize> {
        (0..n).map(|_| AtomicUsize::new(0)).collect()
    }

    /// Inside a pass every task runs once, on the team (a helper takes
    /// some); a task's panic reaches the caller after the others finished
    /// and leaves the team working; a second pass at the same time is
    /// refused and its tasks still run; ended, tasks go to rayon again.
    #[test]
    fn a_pass_hands_every_task_out_once() {
        let pass = Pass::begin(2).expect("the team, held by no one else");
        assert_eq!(width(), 2);
        let threads = Mutex::new(std::collections::HashSet::new());
        for tasks in [2, 3, 17, 400] {
            let seen = counts(tasks);
            for_each_task(tasks, |i| {
                seen[i].fetch_add(1, Ordering::Relaxed);
                // Long enough that the helper, spinning, takes a share.
                let t = Instant::now();
                while t.elapsed() < Duration::from_micros(50) {}
                threads.lock().unwrap().insert(std::thread::current().id());
            });
            assert!(seen.iter().all(|c| c.load(Ordering::Relaxed) == 1));
        }
        assert_eq!(threads.lock().unwrap().len(), 2, "the helper took no task");

        let finished = counts(8);
        let caught = catch_unwind(AssertUnwindSafe(|| {
            for_each_task(8, |i| {
                assert_ne!(i, 5, "task five fails");
                finished[i].fetch_add(1, Ordering::Relaxed);
            })
        }));
        assert!(caught.is_err());
        assert_eq!(
            finished
                .iter()
                .map(|c| c.load(Ordering::Relaxed))
                .sum::<usize>(),
            7
        );
        let again = counts(4);
        for_each_task(4, |i| {
            again[i].fetch_add(1, Ordering::Relaxed);
        });
        assert!(again.iter().all(|c| c.load(Ordering::Relaxed) == 1));

        std::thread::scope(|s| {
            s.spawn(|| {
                assert!(Pass::begin(2).is_none(), "one pass at a time");
                let seen = counts(5);
                for_each_task(5, |i| {
                    seen[i].fetch_add(1, Ordering::Relaxed);
                });
                assert!(seen.iter().all(|c| c.load(Ordering::Relaxed) == 1));
            });
        });
        assert!(Pass::begin(2).is_none(), "no pass inside a pass");
        drop(pass);
        assert_eq!(width(), rayon::current_num_threads());
        let after = Pass::begin(2).expect("free again");
        drop(after);
    }
}
