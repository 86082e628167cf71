//! The seeds of a comparison: consecutive seeds from a first one. Every
//! run is deterministic for its seed, so a comparison from a first seed
//! no earlier one reached is a fresh sample, not the same runs again.

use std::num::NonZeroU64;
use std::ops::Range;

use serde::Serialize;

use crate::error::CompareError;

/// Seeds `first`, `first + 1`, …, `count` of them. Built only by `new`,
/// which checks them, so a `Seeds` is never empty and its end is a `u64`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Seeds {
    first: u64,
    count: u64,
}

impl Seeds {
    /// `count` seeds from `first`: at least one, and one past the last
    /// still a `u64` (so the seeds are a `Range`).
    pub fn new(first: u64, count: u64) -> Result<Self, CompareError> {
        if count == 0 {
            return Err(CompareError::NoSeeds);
        }
        if first.checked_add(count).is_none() {
            return Err(CompareError::SeedsPastTheEnd { first, count });
        }
        Ok(Self { first, count })
    }

    /// The first seed.
    pub fn first(self) -> u64 {
        self.first
    }

    /// How many (at least one).
    pub fn count(self) -> u64 {
        self.count
    }

    /// The seeds, in order.
    pub fn range(self) -> Range<u64> {
        // `new` made sure the end fits.
        self.first..self.first + self.count
    }

    /// The first `cap` of them (all when there is no cap; a cap is at
    /// least one, so some are left).
    pub fn capped(self, cap: Option<NonZeroU64>) -> Self {
        Self {
            first: self.first,
            count: cap.map_or(self.count, |c| self.count.min(c.get())),
        }
    }
}

impl std::fmt::Display for Seeds {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.count {
            1 => write!(f, "seed {}", self.first),
            n => write!(f, "{n} seeds, {}–{}", self.first, self.first + (n - 1)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_run_from_the_first_and_refuse_none_or_an_end_past_the_last_u64() {
        let s = Seeds::new(100, 20).unwrap();
        assert_eq!(s.range(), 100..120);
        assert_eq!(s.to_string(), "20 seeds, 100–119");
        let cap = |c| NonZeroU64::new(c);
        assert_eq!(s.capped(cap(5)).range(), 100..105);
        assert_eq!(s.capped(cap(50)), s);
        assert_eq!((s.first(), s.count()), (100, 20));
        assert_eq!(s.capped(None), s);
        assert_eq!(Seeds::new(7, 1).unwrap().to_string(), "seed 7");
        assert!(matches!(Seeds::new(0, 0), Err(CompareError::NoSeeds)));
        assert_eq!(Seeds::new(u64::MAX - 1, 1).unwrap().range().count(), 1);
        let e = Seeds::new(u64::MAX, 1).unwrap_err();
        assert!(matches!(e, CompareError::SeedsPastTheEnd { .. }), "{e}");
    }
}
