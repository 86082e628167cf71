//! Shared inputs for the criterion benchmarks in `benches/`, and our side
//! of `cargo xtask bench-peers`.
//!
//! Run the benchmarks with `cargo bench -p plan-benches`; each bench file
//! is one layer of the workspace. [`workloads`] are what bench-peers times
//! against the reference, each with the floor this machine sets it
//! ([`measure_machine`], [`Workload::floor`]).

mod machine;
mod workloads;

pub use machine::{Machine, Stream, measure_machine, stream_rate};
pub use workloads::{Workload, workloads};

pub mod peers;

use plan_core::{Dataset, Matrix};

/// A deterministic pseudo-random data set of `n × f` values in [−3, 3) with
/// `c` classes, cheap to make and the same on every run.
pub fn synthetic(n: usize, f: usize, c: usize) -> Dataset {
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        // xorshift64*: plenty for benchmark inputs.
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 40) as f32 / (1u64 << 24) as f32
    };
    let x: Vec<f32> = (0..n * f).map(|_| next() * 6.0 - 3.0).collect();
    let labels: Vec<i64> = (0..n).map(|i| (i % c) as i64).collect();
    match Matrix::new(n, f, x).and_then(|m| Dataset::new(m, labels)) {
        Ok(d) => d,
        Err(e) => unreachable!("synthetic data is valid by construction: {e}"),
    }
}

/// The README's examples, compiled and run as doctests (this crate sits
/// above every library crate of the workspace, so it sees all they use).
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
struct ReadmeExamples;
