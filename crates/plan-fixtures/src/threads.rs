//! Runs on a pool of a given size: what the tests of "the same run on one
//! thread and on two" compare.

/// `f`, run on a fresh rayon pool of `threads` threads.
///
/// ```
/// use rayon::prelude::*;
/// let sum = || (0..1000u64).into_par_iter().map(|i| i * i).sum::<u64>();
/// assert_eq!(plan_fixtures::on_threads(1, sum)?, plan_fixtures::on_threads(2, sum)?);
/// # Ok::<(), rayon::ThreadPoolBuildError>(())
/// ```
pub fn on_threads<T: Send>(
    threads: usize,
    f: impl FnOnce() -> T + Send,
) -> Result<T, rayon::ThreadPoolBuildError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;
    Ok(pool.install(f))
}
