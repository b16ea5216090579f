//! The fuzz targets' budget, shared by the crates' proptest fuzz tests.

/// Cases per fuzz target (default 300).
pub const SIL_FUZZ_CASES: &str = "SIL_FUZZ_CASES";

/// How many cases each fuzz target runs: `SIL_FUZZ_CASES`, else 300.
pub fn cases() -> u32 {
    std::env::var(SIL_FUZZ_CASES)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300)
}
