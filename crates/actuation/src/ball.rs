//! Numbers known to within a radius (midpoint–radius arithmetic), for `g` at a point with its
//! rounding bounded: a third of the work of [`Interval`]s there (no four products and their
//! least and greatest), and the same guarantee — the exact value lies within `r` of `m`
//! (ARCHITECTURE.md, "Actuation and singularities").
//!
//! Each operation rounds its midpoint to nearest, within `u = 2⁻⁵³` of it relatively (so
//! within `ε·|m′|`, `ε = 2⁻⁵²`), and adds that to the radius the operands' radii give. The
//! radius, a sum of at most six rounded non-negative terms, is then moved up by `4ε` of itself
//! (the terms' roundings lose at most `6u`; `(1 + 8u)(1 − u) ≥ 1 + 6u`) and by the least normal
//! number (for underflow, whose errors are below `2⁻¹⁰⁷⁴`). A result that is not finite is
//! every real: a midpoint that is not finite makes the radius so too (it holds `ε·|m′|`), and
//! a radius that is not finite (∞, or the NaN of `0·∞`) stays so through every operation, which
//! [`Ball::hull`] and the operations that branch on a ball (`sqrt`, `recip`) take as every real
//! (not tested at each step: that test was a tenth of the loci's time).

use std::ops::{Add, Mul, Neg, Sub};

use crate::interval::{Interval, Num, Trig};

/// `m ± r`, `r ≥ 0`; every real where `m` or `r` is not finite (∞, or the NaN of `0·∞`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Ball {
    m: f64,
    r: f64,
}

const EPS: f64 = f64::EPSILON;

impl Ball {
    /// Every real.
    const ALL: Ball = Ball {
        m: 0.0,
        r: f64::INFINITY,
    };

    /// `m` within `r`, the radius `r` (its terms rounded) moved up for those roundings and for
    /// underflow (a non-finite `m` or `r` kept: [`Ball::hull`] makes it every real).
    #[inline]
    fn new(m: f64, r: f64) -> Ball {
        Ball {
            m,
            r: r * (1.0 + 4.0 * EPS) + f64::MIN_POSITIVE,
        }
    }

    /// The interval it stands for, ends widened outward for their rounding.
    pub(crate) fn hull(self) -> Interval {
        if self.m.is_finite() && self.r.is_finite() {
            Interval::new(self.m - self.r, self.m + self.r)
        } else {
            Interval::ALL
        }
    }
}

impl Add for Ball {
    type Output = Ball;
    #[inline]
    fn add(self, o: Ball) -> Ball {
        let m = self.m + o.m;
        Ball::new(m, self.r + o.r + EPS * m.abs())
    }
}

impl Sub for Ball {
    type Output = Ball;
    #[inline]
    fn sub(self, o: Ball) -> Ball {
        let m = self.m - o.m;
        Ball::new(m, self.r + o.r + EPS * m.abs())
    }
}

impl Neg for Ball {
    type Output = Ball;
    fn neg(self) -> Ball {
        Ball {
            m: -self.m,
            r: self.r,
        }
    }
}

impl Mul for Ball {
    type Output = Ball;
    /// `|xy − ab| ≤ |a|·s + |b|·r + r·s` for `x` within `r` of `a`, `y` within `s` of `b`.
    #[inline]
    fn mul(self, o: Ball) -> Ball {
        let m = self.m * o.m;
        let r = self.m.abs() * o.r + o.m.abs() * self.r + self.r * o.r + EPS * m.abs();
        // (`0 · ∞` is NaN, which stays NaN and `hull` makes every real.)
        Ball::new(m, r)
    }
}

impl Num for Ball {
    fn constant(c: f64) -> Ball {
        Ball { m: c, r: 0.0 }
    }
    /// `√max(x, 0)`: where the ball reaches 0 or below, `[0, √(m + r)]`; else within
    /// `r/√m` (`|√x − √m| = |x − m|/(√x + √m)`) of the rounded root, which is within `ε·√m`.
    fn sqrt(self) -> Ball {
        if !self.r.is_finite() {
            return Ball::ALL;
        }
        if self.m - self.r <= 0.0 {
            if self.m + self.r <= 0.0 {
                return Ball::constant(0.0);
            }
            let top = ((self.m + self.r) * (1.0 + 2.0 * EPS)).sqrt() * (1.0 + 2.0 * EPS);
            return Ball::new(0.5 * top, 0.5 * top);
        }
        let s = self.m.sqrt();
        Ball::new(s, self.r / s + EPS * s)
    }
    /// Every real where the ball holds 0; else within `r/((|m| − r)·|m|)` of `1/m`, `|m| − r`
    /// taken a little low.
    fn recip(self) -> Ball {
        let a = self.m.abs();
        // (A NaN midpoint or an infinite radius fails this too.)
        if a.partial_cmp(&self.r) != Some(std::cmp::Ordering::Greater) {
            return Ball::ALL;
        }
        let q = 1.0 / self.m;
        let least = (a - self.r) * (1.0 - 2.0 * EPS);
        Ball::new(q, self.r / (least * a) + EPS * q.abs())
    }
    /// `|x² − m²| = |x − m|·|x + m| ≤ r·(2|m| + r)`.
    fn square(self) -> Ball {
        let m = self.m * self.m;
        Ball::new(m, self.r * (2.0 * self.m.abs() + self.r) + EPS * m)
    }
    fn outside(&self, lo: f64, hi: f64) -> bool {
        let i = self.hull();
        i.lo > hi * (1.0 + 1e-12) || i.hi < lo * (1.0 - 1e-12)
    }
    #[inline]
    fn scale(self, k: f64) -> Ball {
        let m = k * self.m;
        Ball::new(m, k.abs() * self.r + EPS * m.abs())
    }
    #[inline]
    fn shift(self, c: f64) -> Ball {
        let m = self.m + c;
        Ball::new(m, self.r + EPS * m.abs())
    }
}

impl Trig for Ball {
    /// Within `r` of `sin m` (the sine's slope is at most 1), which the library computes within
    /// an ulp (of at most `ε` below 1: `2ε` taken).
    fn sin(self) -> Ball {
        Ball::new(self.m.sin(), self.r + 2.0 * EPS)
    }
    fn cos(self) -> Ball {
        Ball::new(self.m.cos(), self.r + 2.0 * EPS)
    }
    fn hull(&self) -> Interval {
        Ball::hull(*self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// `Σ` of f64s as a double-double `(hi, lo)`: Knuth's two-sum, for exact references.
    fn two_sum(a: f64, b: f64) -> (f64, f64) {
        let s = a + b;
        let bb = s - a;
        (s, (a - (s - bb)) + (b - bb))
    }

    /// Whether the ball holds `(hi, lo)`, a double-double (the exact value to about 2⁻¹⁰⁶).
    fn holds(b: Ball, (hi, lo): (f64, f64)) -> bool {
        let (d, e) = two_sum(hi, -b.m);
        let off = (d + (e + lo)).abs();
        off <= b.r
    }

    /// Every operation holds the exact result (computed in double-double) for points within its
    /// operands' radii, and the operations on exact points (radius 0) hold their exact values,
    /// so the roundings are covered.
    #[test]
    fn operations_hold_the_exact_values() {
        let mut rng = ChaCha8Rng::seed_from_u64(31);
        for _ in 0..20_000 {
            let mut ball = || {
                let scale = 10f64.powi(rng.random_range(-3..4));
                let m = rng.random_range(-1.0..1.0) * scale;
                // Exact points, small balls, and balls reaching past 0.
                let r = match rng.random_range(0..3) {
                    0 => 0.0,
                    1 => rng.random_range(0.0..0.1) * m.abs(),
                    _ => rng.random_range(0.0..2.0) * m.abs(),
                };
                Ball { m, r }
            };
            let (a, b) = (ball(), ball());
            // Points inside, and half of them at an end (where the radius is all used).
            let mut inside = |x: Ball| {
                let t: f64 = if rng.random_bool(0.5) {
                    rng.random_range(-1.0..=1.0)
                } else if rng.random_bool(0.5) {
                    1.0
                } else {
                    -1.0
                };
                let p = x.m + x.r * t;
                // (Rounded, an end can fall just outside: then the middle.)
                let (d, e) = two_sum(p, -x.m);
                if (d + e).abs() <= x.r { p } else { x.m }
            };
            let (x, y) = (inside(a), inside(b));
            // Products and sums exactly: `fma` for the product's error.
            let product = (x * y, x.mul_add(y, -(x * y)));
            assert!(holds(a * b, product), "{a:?} · {b:?} at {x}, {y}");
            assert!(holds(a + b, two_sum(x, y)), "{a:?} + {b:?}");
            assert!(holds(a - b, two_sum(x, -y)), "{a:?} − {b:?}");
            let square = (x * x, x.mul_add(x, -(x * x)));
            assert!(holds(a.square(), square), "{a:?}²");
            assert!(holds(
                a.scale(-3.0),
                (-3.0 * x, (-3.0f64).mul_add(x, 3.0 * x))
            ));
            assert!(holds(a.shift(0.7), two_sum(x, 0.7)));
            // The root and the reciprocal in double-double: the rounded value corrected by its
            // residual (`x − s²` and `1 − q·x`, exact by `fma`), to about 2⁻¹⁰⁵.
            let s = a.sqrt();
            let root = x.max(0.0).sqrt();
            let root = if root > 0.0 {
                (root, (-root).mul_add(root, x.max(0.0)) / (2.0 * root))
            } else {
                (0.0, 0.0)
            };
            assert!(holds(s, root), "√{a:?} at {x}: {s:?} against {root:?}");
            let q = a.recip();
            if q.r.is_finite() {
                let r0 = 1.0 / x;
                let reciprocal = (r0, r0 * (-r0).mul_add(x, 1.0));
                assert!(
                    holds(q, reciprocal),
                    "1/{a:?} at {x}: {q:?} against {reciprocal:?}"
                );
            } else {
                assert!(a.m.abs() <= a.r, "1/{a:?}: every real only round 0");
            }
            let (sn, cs) = (a.sin(), a.cos());
            assert!((x.sin() - sn.m).abs() <= sn.r);
            assert!((x.cos() - cs.m).abs() <= cs.r);
        }
        // The product's bound is the exact one at the ends: without its `r·s` it fails.
        let (a, b) = (Ball { m: 1.0, r: 0.5 }, Ball { m: 2.0, r: 0.5 });
        assert!(holds(a * b, (1.5 * 2.5, 0.0)));
        assert!((a * b).r < 1.75 * (1.0 + 1e-12));
        // Every real stays every real through every operation, and a ball round 0 has no
        // reciprocal.
        let all = Ball::ALL;
        let one = Ball::constant(1.0);
        let zero = Ball::constant(0.0);
        let huge = Ball::constant(f64::MAX);
        for b in [
            all * zero,
            zero * all,
            all + one,
            one - all,
            -all,
            all.sqrt(),
            all.recip(),
            all.square(),
            all.scale(0.0),
            all.shift(1.0),
            all.sin(),
            all.cos(),
            (all * zero).recip() + one,
            (all * zero).sqrt(),
            huge * huge,
            (huge + huge) - huge,
            (huge * huge).sin(),
            Ball::dot([(all, zero), (one, one)]),
        ] {
            assert_eq!(b.hull(), Interval::ALL, "{b:?}");
            assert!(!b.outside(-1.0, 1.0));
        }
        assert_eq!(Ball { m: 0.1, r: 0.2 }.recip(), Ball::ALL);
    }

    /// `g`'s kind of expression at points, as balls and as intervals: each holds the other's
    /// midpoint, and the ball is no wider than a few times the interval.
    #[test]
    fn balls_agree_with_intervals_at_points() {
        let mut rng = ChaCha8Rng::seed_from_u64(32);
        let f = |x: f64, y: f64| -> (Ball, Interval) {
            fn expr<T: Num>(x: T, y: T) -> T {
                let d2 = x * x + y * y;
                let t = d2.recip();
                let h = t.scale(0.36).shift(-0.25).sqrt();
                T::dot([(x, t.scale(0.5).shift(0.5)), (-y, h)]) * (x - y).shift(0.3)
            }
            (
                expr(Ball::constant(x), Ball::constant(y)),
                expr(Interval::point(x), Interval::point(y)),
            )
        };
        for _ in 0..10_000 {
            let (x, y) = (rng.random_range(0.3..0.6), rng.random_range(0.3..0.6));
            let (b, i) = f(x, y);
            let h = b.hull();
            assert!(
                h.lo <= i.hi && i.lo <= h.hi,
                "{b:?} and {i:?} at ({x}, {y})"
            );
            assert!(
                h.hi - h.lo <= 8.0 * (i.hi - i.lo) + 1e-300,
                "{b:?} wider than {i:?}"
            );
        }
    }
}
