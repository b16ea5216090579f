//! The number of compute threads, as a setting.
//!
//! candle's CPU matrix products read `RAYON_NUM_THREADS` on every call and run
//! on rayon's global pool, so the setting is applied to both. Call
//! [`configure_threads`] once at start-up, before any model runs. Two busy
//! threads on two shared cores collapse, so tests use one.

/// Environment variable holding the number of compute threads.
pub const SIL_THREADS: &str = "SIL_THREADS";

/// The thread count from `SIL_THREADS`, else the machine's available parallelism.
pub fn threads_from_env() -> usize {
    std::env::var(SIL_THREADS)
        .ok()
        .and_then(|s| s.trim().parse::<usize>().ok())
        .filter(|n| *n > 0)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// Sets the number of compute threads for candle and rayon. Returns the count in force:
/// rayon's global pool can be sized only once per process, so a later call
/// changes candle's split but not the pool.
pub fn configure_threads(threads: usize) -> usize {
    let threads = threads.max(1);
    // candle reads this on every matmul to choose its parallelism; setting it
    // here, at start-up, is what makes the thread count a setting.
    std::env::set_var("RAYON_NUM_THREADS", threads.to_string());
    let _ = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build_global();
    threads
}
