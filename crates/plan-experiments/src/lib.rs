//! # plan-experiments
//!
//! What the project's experiments (`cargo xtask reproduce-paper`,
//! `compare-strategies`, `bench-peers`) compute about their runs, as a
//! library: so that a report's numbers come from tested code, and one rule
//! holds everywhere.
//!
//! - [`stats`]: the mean, median and quantiles of a sample, the median's
//!   bootstrap interval ([`stats::MedianCi`]), the Mann–Whitney rank test
//!   ([`stats::mann_whitney_p`]) and a paired difference with its
//!   interval ([`stats::Paired`]). **Every statistic of an empty sample
//!   is `None`**: never 0, never NaN.
//!
//! ```
//! use plan_experiments::stats::{mann_whitney_p, median, MedianCi};
//!
//! let ene = [212.0, 250.5, 198.0, 240.0, 231.0];
//! let ars = [180.0, 175.5, 190.0, 185.0, 160.0];
//! assert_eq!(median(&ene), Some(231.0));
//! let ci = MedianCi::of(&ene).expect("five values");
//! assert!(ci.lo <= ci.median && ci.median <= ci.hi);
//! // Fully separated, five a side: p = 2/252.
//! assert!(mann_whitney_p(&ene, &ars).expect("two samples") < 0.01);
//! assert_eq!(median(Vec::<f64>::new()), None);
//! ```

pub mod stats;
mod units;

pub use units::seconds;
