//! What this machine can do, measured now: the GEMM rate on all threads
//! and the rate at which they stream a working set, so that a workload's
//! time has a floor to be compared with.

use std::time::Instant;

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use rayon::prelude::*;
use serde::Serialize;

/// The machine, as the floors use it.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Machine {
    /// Threads the workloads run on.
    pub threads: usize,
    /// faer's f32 GEMM rate on all of them.
    pub gemm_gflop_per_s: f64,
}

/// The GEMM rate, measured now on all threads (as the workloads run).
pub fn measure_machine() -> Machine {
    let m = 1024;
    let (a, b) = (
        Mat::<f32>::from_fn(m, m, |i, j| (i + j) as f32 * 1e-3),
        Mat::<f32>::from_fn(m, m, |i, j| (i * j % 7) as f32),
    );
    let mut c = Mat::<f32>::zeros(m, m);
    let gemm = best_of_5(&mut || {
        matmul(
            c.as_mut(),
            Accum::Replace,
            a.as_ref(),
            b.as_ref(),
            1.0,
            Par::rayon(0),
        )
    });
    Machine {
        threads: rayon::current_num_threads(),
        gemm_gflop_per_s: 2.0 * (m * m * m) as f64 / gemm / 1e9,
    }
}

fn best_of_5(f: &mut dyn FnMut()) -> f64 {
    (0..5)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Which way a stream moves data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stream {
    /// Reading the set.
    Read,
    /// Writing it.
    Write,
}

/// The rate (bytes/s) at which all threads stream a working set of
/// `bytes` (split between them), measured now: where the set sits (L1,
/// L2, the shared L3 or memory) decides it, and it varies by 2× between
/// 32 MB and 128 MB here. Small sets are streamed repeatedly, until 64 MB
/// have passed.
pub fn stream_rate(bytes: f64, way: Stream) -> f64 {
    const PASS_BYTES: usize = 64 << 20;
    let threads = rayon::current_num_threads();
    let n = ((bytes / 4.0) as usize).clamp(1024 * threads, 64 << 20);
    let passes = (PASS_BYTES / (n * 4)).max(1);
    let mut buf = vec![1.0f32; n];
    let t = best_of_5(&mut || {
        buf.par_chunks_mut(n.div_ceil(threads)).for_each(|c| {
            for _ in 0..passes {
                match way {
                    Stream::Read => {
                        std::hint::black_box(lane_sums(std::hint::black_box(&*c)));
                    }
                    Stream::Write => {
                        c.fill(std::hint::black_box(2.0));
                        std::hint::black_box(&*c);
                    }
                }
            }
        })
    });
    (n * 4 * passes) as f64 / t
}

/// Sixteen lanes of partial sums, so the loop vectorises and the adds keep
/// up with the loads.
fn lane_sums(values: &[f32]) -> [f32; 16] {
    values.chunks_exact(16).fold([0.0f32; 16], |mut acc, v| {
        acc.iter_mut().zip(v).for_each(|(a, x)| *a += x);
        acc
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lane_sums_add_every_sixteenth_value() {
        let values: Vec<f32> = (0..64).map(|i| i as f32).collect();
        let sums = lane_sums(&values);
        // Lane k holds k + (k + 16) + (k + 32) + (k + 48).
        for (k, s) in sums.iter().enumerate() {
            assert_eq!(*s, (4 * k + 96) as f32);
        }
    }
}
