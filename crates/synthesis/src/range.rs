//! Closed integer ranges, as given on the command line (`3..6` or `4`).

use serde::{Deserialize, Serialize};

use crate::Error;

/// A closed range `min..=max` of non-negative integers; never empty once built.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct IntRange {
    min: u32,
    max: u32,
}

impl IntRange {
    /// The range `min..=max`; an error naming `what` if `min > max`.
    pub fn new(what: &'static str, min: u32, max: u32) -> Result<IntRange, Error> {
        if min > max {
            return Err(Error::EmptyRange { what, min, max });
        }
        Ok(IntRange { min, max })
    }

    /// The range `min..=max` for bounds known to be ordered; panics at compile time otherwise,
    /// so use it in `const` items only.
    pub(crate) const fn ordered(min: u32, max: u32) -> IntRange {
        assert!(min <= max, "IntRange::ordered needs min <= max");
        IntRange { min, max }
    }

    /// The one-value range `value..=value`.
    pub const fn single(value: u32) -> IntRange {
        IntRange {
            min: value,
            max: value,
        }
    }

    /// Lower end, inclusive.
    pub const fn min(self) -> u32 {
        self.min
    }

    /// Upper end, inclusive.
    pub const fn max(self) -> u32 {
        self.max
    }

    /// Whether `value` lies in the range.
    pub const fn contains(self, value: i64) -> bool {
        self.min as i64 <= value && value <= self.max as i64
    }

    /// The values of the range in increasing order.
    pub fn iter(self) -> std::ops::RangeInclusive<u32> {
        self.min..=self.max
    }
}

impl std::fmt::Display for IntRange {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.min == self.max {
            write!(f, "{}", self.min)
        } else {
            write!(f, "{}..{}", self.min, self.max)
        }
    }
}
