//! The number of compute threads, as a setting, and the pool models run on.
//!
//! candle's CPU kernels parallelise with rayon (`par_iter`) and with its own
//! barrier pool, and its matrix products read `RAYON_NUM_THREADS` to choose
//! their split. Called from a thread outside any rayon pool, every small
//! kernel pays a cross-thread wake-up (measured here: a 12×11×11 softmax took
//! 110 µs from outside the pool and 7 µs inside it). So models run their
//! forward passes inside one process-wide pool via [`compute`], and the
//! setting is applied to candle's environment variables as well.
//!
//! Two busy threads on two shared cores collapse, so tests use one.

use std::sync::OnceLock;

/// Environment variable holding the number of compute threads.
pub const SIL_THREADS: &str = "SIL_THREADS";

static POOL: OnceLock<rayon::ThreadPool> = OnceLock::new();

/// The thread count from `SIL_THREADS`, else the machine's available parallelism.
pub fn threads_from_env() -> usize {
    std::env::var(SIL_THREADS)
        .ok()
        .and_then(|s| s.trim().parse::<usize>().ok())
        .filter(|n| *n > 0)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// Sets the number of compute threads for the models. The first call (or the
/// first model run) fixes the pool; returns the count in force.
pub fn configure_threads(threads: usize) -> usize {
    pool_with(threads.max(1)).current_num_threads()
}

fn pool_with(threads: usize) -> &'static rayon::ThreadPool {
    POOL.get_or_init(|| {
        // candle reads these on every kernel call to choose its parallelism;
        // they are set once, before the first model runs, from the setting.
        std::env::set_var("RAYON_NUM_THREADS", threads.to_string());
        std::env::set_var("CANDLE_NUM_THREADS", threads.to_string());
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("sil-compute-{i}"))
            .build()
            .unwrap_or_else(|_| {
                // Spawning threads failed: run on the caller's thread alone.
                rayon::ThreadPoolBuilder::new()
                    .num_threads(1)
                    .use_current_thread()
                    .build()
                    .unwrap_or_else(|_| std::process::abort())
            })
    })
}

/// Runs `f` on the compute pool (sized by [`configure_threads`], else by
/// [`threads_from_env`]).
pub fn compute<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    pool_with(threads_from_env()).install(f)
}

/// [`compute`] for a forward pass of this crate's encoders: their products
/// and attention hand their tasks to the pool's width of spinning threads
/// ([`crate::team`]) rather than to rayon workers that may be asleep.
/// Passes with candle's own kernels (the LLM) keep [`compute`]: rayon
/// splits those.
pub fn compute_with_team<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    let width = pool_with(threads_from_env()).current_num_threads();
    match crate::team::Pass::begin(width) {
        Some(_pass) => f(),
        None => compute(f),
    }
}
