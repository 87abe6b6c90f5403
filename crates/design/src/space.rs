//! The design space: the symmetric hand's four dimensions, each fixed or between bounds, and an
//! optional fixed total finger length.

use handsynth_workspace::SymmetricHand;
use serde::Serialize;
use thiserror::Error;

/// One dimension of the hand: fixed, or a variable between two bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Dimension {
    /// Fixed at this value.
    Fixed(f64),
    /// A variable from the first bound to the second (which may be equal: then fixed).
    Between(f64, f64),
}

impl Dimension {
    fn bounds(self) -> (f64, f64) {
        match self {
            Dimension::Fixed(v) => (v, v),
            Dimension::Between(a, b) => (a, b),
        }
    }
}

/// A variable of the space.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub enum Variable {
    /// `L`, the side of the base triangle (the palm).
    BaseSide,
    /// `l1`, the proximal link (with a fixed total length, `l2` is what is left of it).
    L1,
    /// `l2`, the distal link.
    L2,
    /// `l3`, the circumradius of the grasp triangle (the object).
    GraspRadius,
}

impl Variable {
    /// Its name in answers: `base_side`, `l1`, `l2`, `l3`.
    pub fn name(self) -> &'static str {
        match self {
            Variable::BaseSide => "base_side",
            Variable::L1 => "l1",
            Variable::L2 => "l2",
            Variable::GraspRadius => "l3",
        }
    }
}

/// Why a design space or an optimisation is refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DesignError {
    /// A bound is not a finite number, or a length not positive.
    #[error("{what} = {value}: expected a finite {expected}")]
    BadBound {
        /// Which dimension.
        what: &'static str,
        /// The value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// Bounds the wrong way round.
    #[error("{what} = {lo}..{hi}: expected the lower bound first")]
    Reversed {
        /// Which dimension.
        what: &'static str,
        /// Lower.
        lo: f64,
        /// Upper.
        hi: f64,
    },
    /// The links cannot add up to the total length within their bounds.
    #[error(
        "--total-length {total}: l1 in {l1_lo}..{l1_hi} and l2 in {l2_lo}..{l2_hi} cannot add up to it"
    )]
    Total {
        /// The total.
        total: f64,
        /// l1's bounds.
        l1_lo: f64,
        /// l1's bounds.
        l1_hi: f64,
        /// l2's bounds.
        l2_lo: f64,
        /// l2's bounds.
        l2_hi: f64,
    },
    /// Nothing varies.
    #[error("no dimension varies: give a range A..B for --base-side, --links or --grasp-radius")]
    NoVariable,
    /// The objective cannot be evaluated as asked.
    #[error("{0}")]
    Objective(String),
}

/// Which dimensions vary, between which bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DesignSpace {
    /// `L`.
    pub base_side: Dimension,
    /// `l1`.
    pub l1: Dimension,
    /// `l2`.
    pub l2: Dimension,
    /// `l3`.
    pub grasp_radius: Dimension,
    /// `l1 + l2`, if fixed: then `l2 = total − l1`, and `l1`'s bounds are narrowed so that both
    /// keep within theirs.
    pub total_length: Option<f64>,
}

/// The space's variables and their bounds, in order, and the fixed values.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Bounds {
    pub(crate) variables: Vec<(Variable, f64, f64)>,
    fixed: SymmetricHand,
    total: Option<f64>,
}

impl DesignSpace {
    /// The variables and their bounds, in order; refused as [`optimize`](crate::optimize())
    /// would refuse the space.
    pub fn variables(&self) -> Result<Vec<(Variable, f64, f64)>, DesignError> {
        Ok(self.bounds()?.variables)
    }

    /// The variables with their bounds, and what is fixed; refused if a bound is bad, the links
    /// cannot make the total, or nothing varies.
    pub(crate) fn bounds(&self) -> Result<Bounds, DesignError> {
        let check = |what: &'static str, d: Dimension, zero_ok: bool| {
            let (lo, hi) = d.bounds();
            for v in [lo, hi] {
                if !v.is_finite() || v < 0.0 || (v == 0.0 && !zero_ok) {
                    return Err(DesignError::BadBound {
                        what,
                        value: v,
                        expected: if zero_ok {
                            "non-negative length"
                        } else {
                            "positive length"
                        },
                    });
                }
            }
            if lo > hi {
                return Err(DesignError::Reversed { what, lo, hi });
            }
            Ok((lo, hi))
        };
        let base = check("--base-side", self.base_side, false)?;
        let l1 = check("l1", self.l1, false)?;
        let l2 = check("l2", self.l2, false)?;
        let l3 = check("--grasp-radius", self.grasp_radius, true)?;
        let mut variables = Vec::new();
        let mut add = |v: Variable, (lo, hi): (f64, f64)| {
            if hi > lo {
                variables.push((v, lo, hi));
            }
        };
        add(Variable::BaseSide, base);
        let total = match self.total_length {
            Some(t) => {
                if !t.is_finite() || t <= 0.0 {
                    return Err(DesignError::BadBound {
                        what: "--total-length",
                        value: t,
                        expected: "positive length",
                    });
                }
                let (lo, hi) = (l1.0.max(t - l2.1), l1.1.min(t - l2.0));
                // l2 = t − l1 must stay positive.
                if lo > hi || hi <= 0.0 || lo >= t {
                    return Err(DesignError::Total {
                        total: t,
                        l1_lo: l1.0,
                        l1_hi: l1.1,
                        l2_lo: l2.0,
                        l2_hi: l2.1,
                    });
                }
                add(Variable::L1, (lo, hi));
                Some(t)
            }
            None => {
                add(Variable::L1, l1);
                add(Variable::L2, l2);
                None
            }
        };
        add(Variable::GraspRadius, l3);
        if variables.is_empty() {
            return Err(DesignError::NoVariable);
        }
        let fixed = SymmetricHand {
            base_side: base.0,
            l1: total.map_or(l1.0, |t| l1.0.max(t - l2.1)),
            l2: total.map_or(l2.0, |t| t - l1.0.max(t - l2.1)),
            grasp_radius: l3.0,
        };
        Ok(Bounds {
            variables,
            fixed,
            total,
        })
    }
}

impl crate::optimize::Space for Bounds {
    fn ranges(&self) -> Vec<(f64, f64)> {
        self.variables.iter().map(|v| (v.1, v.2)).collect()
    }

    fn value(&self, objective: &crate::Objective, x: &[f64]) -> f64 {
        objective.value(&self.hand(x))
    }
}

impl Bounds {
    /// The hand at `x`, each coordinate the fraction `0..1` of its variable's range (clamped).
    pub(crate) fn hand(&self, x: &[f64]) -> SymmetricHand {
        let mut h = self.fixed;
        for (&(v, lo, hi), &t) in self.variables.iter().zip(x) {
            let value = lo + t.clamp(0.0, 1.0) * (hi - lo);
            match v {
                Variable::BaseSide => h.base_side = value,
                Variable::L1 => h.l1 = value,
                Variable::L2 => h.l2 = value,
                Variable::GraspRadius => h.grasp_radius = value,
            }
        }
        if let Some(t) = self.total {
            h.l2 = t - h.l1;
        }
        h
    }
}
