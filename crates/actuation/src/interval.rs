//! Closed intervals of reals, for bounds that certify where a function has no zero.
//!
//! Each operation returns an interval holding every value the operation takes on its
//! operands' intervals, each end moved outward by more than a unit in the last place (a
//! correctly rounded operation is within half of one; see [`Interval::new`]), so that a bound
//! that excludes zero does so for the exact function. An operand with an infinite end makes every
//! real.

use std::ops::{Add, Mul, Neg, Sub};

/// `[lo, hi]`, `lo ≤ hi`; the whole line where nothing is known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// The least value.
    pub lo: f64,
    /// The greatest value.
    pub hi: f64,
}

impl Interval {
    /// Every real.
    pub const ALL: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };

    /// `[lo, hi]` (each computed with one rounding to nearest) widened outward for it. An end
    /// `x` in the binade `[2ᵉ, 2ᵉ⁺¹)` is within half an ulp `u = 2ᵉ⁻⁵²` of the exact value; it
    /// is moved by `d = |x|·2⁻⁵¹ + 2⁻¹⁰²²` (the product exact but in underflow), so `d ≥ 2u`,
    /// and the moved end, rounded in turn, errs by at most half the ulp there (`u`, as it may
    /// cross into the next binade): `2u ≥ u/2 + u` keeps it beyond the exact value. Below the
    /// normal range both errors are under `2⁻¹⁰⁷⁴` and `d ≥ 2⁻¹⁰²²`. (Branch-free, unlike
    /// `next_down`/`next_up`, which cost a quarter of the loci's time.)
    #[inline]
    pub fn new(lo: f64, hi: f64) -> Interval {
        const WIDEN: f64 = 2.0 * f64::EPSILON;
        if lo.is_finite() && hi.is_finite() {
            Interval {
                lo: lo - (lo.abs() * WIDEN + f64::MIN_POSITIVE),
                hi: hi + (hi.abs() * WIDEN + f64::MIN_POSITIVE),
            }
        } else {
            Interval::ALL
        }
    }

    /// Whether both ends are finite.
    #[inline]
    fn finite(&self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }

    /// The single value `x`.
    pub fn point(x: f64) -> Interval {
        Interval { lo: x, hi: x }
    }

    /// Whether it holds 0.
    pub fn holds_zero(&self) -> bool {
        self.lo <= 0.0 && self.hi >= 0.0
    }

    /// Its square (not the product with itself: `[−1, 1]² = [0, 1]`).
    #[inline]
    pub fn square(self) -> Interval {
        let (a, b) = (self.lo * self.lo, self.hi * self.hi);
        if self.holds_zero() {
            Interval::new(0.0, a.max(b)).clamp_low(0.0)
        } else {
            Interval::new(a.min(b), a.max(b)).clamp_low(0.0)
        }
    }

    /// `√max(x, 0)` over it.
    pub fn sqrt(self) -> Interval {
        Interval::new(self.lo.max(0.0).sqrt(), self.hi.max(0.0).sqrt()).clamp_low(0.0)
    }

    /// Its reciprocal, or every real if it holds 0.
    pub fn recip(self) -> Interval {
        if self.holds_zero() {
            Interval::ALL
        } else {
            Interval::new(1.0 / self.hi, 1.0 / self.lo)
        }
    }

    /// `sin` over it: the ends' values (the library's sine is within an ulp: moved out by two
    /// of 1's), and `±1` where it holds a crest or a trough (found with slack, which only widens
    /// it).
    pub fn sin(self) -> Interval {
        self.periodic(|x| x.sin(), std::f64::consts::FRAC_PI_2)
    }

    /// `cos` over it, as [`Interval::sin`].
    pub fn cos(self) -> Interval {
        self.periodic(|x| x.cos(), 0.0)
    }

    /// A function of period 2π with its crest at `crest` and its trough half a period on.
    fn periodic(self, f: impl Fn(f64) -> f64, crest: f64) -> Interval {
        use std::f64::consts::{PI, TAU};
        const SLACK: f64 = 1e-9;
        const ULPS: f64 = 2.0 * f64::EPSILON;
        if !self.finite() || self.hi - self.lo >= TAU {
            return Interval { lo: -1.0, hi: 1.0 };
        }
        let (a, b) = (f(self.lo), f(self.hi));
        let mut lo = a.min(b) - ULPS;
        let mut hi = a.max(b) + ULPS;
        let holds = |at: f64| {
            let k = ((self.lo - at) / TAU - SLACK).ceil();
            at + k * TAU <= self.hi + SLACK * (1.0 + self.hi.abs())
        };
        if holds(crest) {
            hi = 1.0;
        }
        if holds(crest + PI) {
            lo = -1.0;
        }
        Interval {
            lo: lo.max(-1.0),
            hi: hi.min(1.0),
        }
    }

    /// The common part of two enclosures of one quantity; every real where they are disjoint
    /// (which sound enclosures never are: a bug upstream certifies nothing, rather than an
    /// empty interval, which holds no zero, certifying everything).
    pub(crate) fn meet(self, o: Interval) -> Interval {
        let (lo, hi) = (self.lo.max(o.lo), self.hi.min(o.hi));
        if lo <= hi {
            Interval { lo, hi }
        } else {
            Interval::ALL
        }
    }

    fn clamp_low(self, at: f64) -> Interval {
        Interval {
            lo: self.lo.max(at),
            hi: self.hi,
        }
    }
}

impl Interval {
    /// The least and the greatest of the four products of the ends, each rounded to nearest
    /// and not widened (for the product and [`Interval::dot`]); `None` if an end is infinite.
    #[inline]
    fn product_ends(self, o: Interval) -> Option<(f64, f64)> {
        if !(self.finite() && o.finite()) {
            return None;
        }
        let (a, b, c, d) = (
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        );
        // (Finite operands make no NaN, so plain comparisons do for `min` and `max`.)
        let lo = |x: f64, y: f64| if x < y { x } else { y };
        let hi = |x: f64, y: f64| if x > y { x } else { y };
        Some((lo(lo(a, b), lo(c, d)), hi(hi(a, b), hi(c, d))))
    }

    /// `Σ aᵢ·bᵢ` with one widening instead of `2N − 1` (the product rule's sums and the
    /// determinant's, most of the loci's arithmetic). Each end of a product is within
    /// `|p|·2⁻⁵³` of the exact one (and `t ↦ t − |t|·2⁻⁵³` is increasing, so the least computed
    /// end bounds the least exact one so widened); the `N − 1` additions round within
    /// `2⁻⁵³` of a partial sum no larger than `Σ|p|` (to first order) each. Moving the sum by
    /// `N·2⁻⁵²·Σ|p| + 2⁻¹⁰²²` covers those `N·2⁻⁵³·Σ|p|` and the rounding of the move itself
    /// (half an ulp of a result no larger than about `Σ|p|`), as in [`Interval::new`].
    #[inline]
    pub(crate) fn dot<const N: usize>(terms: [(Interval, Interval); N]) -> Interval {
        let widen = N as f64 * f64::EPSILON;
        let (mut lo, mut hi, mut lo_abs, mut hi_abs) = (0.0, 0.0, 0.0, 0.0);
        for (a, b) in terms {
            let Some((p_lo, p_hi)) = a.product_ends(b) else {
                return Interval::ALL;
            };
            lo += p_lo;
            hi += p_hi;
            lo_abs += p_lo.abs();
            hi_abs += p_hi.abs();
        }
        if !(lo_abs.is_finite() && hi_abs.is_finite()) {
            return Interval::ALL;
        }
        Interval {
            lo: lo - (lo_abs * widen + f64::MIN_POSITIVE),
            hi: hi + (hi_abs * widen + f64::MIN_POSITIVE),
        }
    }
}

impl Add for Interval {
    type Output = Interval;
    #[inline]
    fn add(self, o: Interval) -> Interval {
        Interval::new(self.lo + o.lo, self.hi + o.hi)
    }
}

impl Sub for Interval {
    type Output = Interval;
    #[inline]
    fn sub(self, o: Interval) -> Interval {
        Interval::new(self.lo - o.hi, self.hi - o.lo)
    }
}

impl Neg for Interval {
    type Output = Interval;
    fn neg(self) -> Interval {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

impl Mul for Interval {
    type Output = Interval;
    #[inline]
    fn mul(self, o: Interval) -> Interval {
        // (Infinite ends first: `f64::min` passes over the NaN of 0 · ∞.)
        self.product_ends(o)
            .map_or(Interval::ALL, |(lo, hi)| Interval::new(lo, hi))
    }
}

impl Mul<f64> for Interval {
    type Output = Interval;
    fn mul(self, k: f64) -> Interval {
        Num::scale(self, k)
    }
}

/// What `g` is computed with: plain floating point at a point, intervals over a box, or
/// intervals with their gradient (for the centred form, see [`Slope`]). One generic function
/// is the only formula of `g`.
pub(crate) trait Num:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    /// The constant `c`.
    fn constant(c: f64) -> Self;
    /// `√max(x, 0)`.
    fn sqrt(self) -> Self;
    /// `1 / x`.
    fn recip(self) -> Self;
    /// `x²` (over an interval, not the product of two: `[−1, 1]² = [0, 1]`).
    fn square(self) -> Self;
    /// Whether every value lies above `hi` or below `lo`.
    fn outside(&self, lo: f64, hi: f64) -> bool;
    /// `k·x` for a constant `k` (cheaper than the product with `constant(k)`, and for intervals
    /// of derivatives no wider).
    fn scale(self, k: f64) -> Self;
    /// `x + c` for a constant `c` (derivatives unchanged, so not widened by rounding).
    fn shift(self, c: f64) -> Self;
    /// `Σ aᵢ·bᵢ`, left to right (so at a point, the bits of the written-out sum), for
    /// intervals rounded once ([`Interval::dot`]).
    #[inline]
    fn dot<const N: usize>(terms: [(Self, Self); N]) -> Self {
        let mut sum = Self::constant(0.0);
        for (k, (a, b)) in terms.into_iter().enumerate() {
            sum = if k == 0 { a * b } else { sum + a * b };
        }
        sum
    }
}

impl Num for f64 {
    fn constant(c: f64) -> f64 {
        c
    }
    fn sqrt(self) -> f64 {
        self.max(0.0).sqrt()
    }
    fn recip(self) -> f64 {
        1.0 / self
    }
    fn square(self) -> f64 {
        self * self
    }
    fn outside(&self, lo: f64, hi: f64) -> bool {
        *self > hi || *self < lo || *self == 0.0
    }
    fn scale(self, k: f64) -> f64 {
        k * self
    }
    fn shift(self, c: f64) -> f64 {
        self + c
    }
}

impl Num for Interval {
    fn constant(c: f64) -> Interval {
        Interval::point(c)
    }
    #[inline]
    fn dot<const N: usize>(terms: [(Interval, Interval); N]) -> Interval {
        Interval::dot(terms)
    }
    fn sqrt(self) -> Interval {
        Interval::sqrt(self)
    }
    fn recip(self) -> Interval {
        Interval::recip(self)
    }
    fn square(self) -> Interval {
        Interval::square(self)
    }
    fn outside(&self, lo: f64, hi: f64) -> bool {
        self.lo > hi * (1.0 + 1e-12) || self.hi < lo * (1.0 - 1e-12)
    }
    #[inline]
    fn scale(self, k: f64) -> Interval {
        if !(self.finite() && k.is_finite()) {
            Interval::ALL
        } else if k == 0.0 {
            Interval::point(0.0)
        } else if k > 0.0 {
            Interval::new(self.lo * k, self.hi * k)
        } else {
            Interval::new(self.hi * k, self.lo * k)
        }
    }
    #[inline]
    fn shift(self, c: f64) -> Interval {
        if c == 0.0 {
            self
        } else {
            Interval::new(self.lo + c, self.hi + c)
        }
    }
}

/// Sine and cosine of [`Num`]s, and the interval a value lies in (for the joint coordinates of
/// `edge.rs`).
pub(crate) trait Trig: Num {
    /// `sin x`.
    fn sin(self) -> Self;
    /// `cos x`.
    fn cos(self) -> Self;
    /// An interval holding every value.
    fn hull(&self) -> Interval;
}

impl Trig for f64 {
    fn sin(self) -> f64 {
        f64::sin(self)
    }
    fn cos(self) -> f64 {
        f64::cos(self)
    }
    fn hull(&self) -> Interval {
        Interval::point(*self)
    }
}

impl Trig for Interval {
    fn sin(self) -> Interval {
        Interval::sin(self)
    }
    fn cos(self) -> Interval {
        Interval::cos(self)
    }
    fn hull(&self) -> Interval {
        *self
    }
}

impl<T: Trig> Trig for Forward<T> {
    fn sin(self) -> Forward<T> {
        let d = self.value.cos();
        self.chain(self.value.sin(), d)
    }
    fn cos(self) -> Forward<T> {
        let d = -self.value.sin();
        self.chain(self.value.cos(), d)
    }
    fn hull(&self) -> Interval {
        self.value.hull()
    }
}

/// A value with its partial derivatives in `x` and `y`, each a number of kind `T`: forward
/// differentiation. Over a box in intervals ([`Slope`]), `g` over the box lies in
/// `g(c) + ∂g/∂x·(X − c_x) + ∂g/∂y·(Y − c_y)` (the mean-value theorem), a bound whose excess
/// shrinks with the square of the box, not with its side as plain intervals' does; at a point
/// in plain floating point ([`Dual`]), for following a curve (Newton's steps and tangents
/// need the gradient, not an enclosure of it; its value has the bits of `g` in `f64`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Forward<T> {
    pub(crate) value: T,
    pub(crate) dx: T,
    pub(crate) dy: T,
}

/// Intervals with intervals of their gradient over a box.
pub(crate) type Slope = Forward<Interval>;

/// Values with their gradient at a point, in `f64`.
pub(crate) type Dual = Forward<f64>;

impl<T: Num> Forward<T> {
    /// The coordinates `x` and `y` themselves: the inputs of a forward differentiation in
    /// `(x, y)`.
    pub(crate) fn variables(x: T, y: T) -> (Forward<T>, Forward<T>) {
        let (one, zero) = (T::constant(1.0), T::constant(0.0));
        (
            Forward {
                value: x,
                dx: one,
                dy: zero,
            },
            Forward {
                value: y,
                dx: zero,
                dy: one,
            },
        )
    }

    /// `value`, its derivative `d` times this one's carried through the chain rule.
    #[inline]
    fn chain(self, value: T, d: T) -> Forward<T> {
        Forward {
            value,
            dx: self.dx * d,
            dy: self.dy * d,
        }
    }
}

impl<T: Num> Add for Forward<T> {
    type Output = Forward<T>;
    #[inline]
    fn add(self, o: Forward<T>) -> Forward<T> {
        Forward {
            value: self.value + o.value,
            dx: self.dx + o.dx,
            dy: self.dy + o.dy,
        }
    }
}

impl<T: Num> Sub for Forward<T> {
    type Output = Forward<T>;
    #[inline]
    fn sub(self, o: Forward<T>) -> Forward<T> {
        Forward {
            value: self.value - o.value,
            dx: self.dx - o.dx,
            dy: self.dy - o.dy,
        }
    }
}

impl<T: Num> Neg for Forward<T> {
    type Output = Forward<T>;
    fn neg(self) -> Forward<T> {
        Forward {
            value: -self.value,
            dx: -self.dx,
            dy: -self.dy,
        }
    }
}

impl<T: Num> Mul for Forward<T> {
    type Output = Forward<T>;
    /// The product rule, each derivative's sum rounded once ([`Num::dot`]).
    #[inline]
    fn mul(self, o: Forward<T>) -> Forward<T> {
        Forward {
            value: self.value * o.value,
            dx: T::dot([(self.value, o.dx), (o.value, self.dx)]),
            dy: T::dot([(self.value, o.dy), (o.value, self.dy)]),
        }
    }
}

impl<T: Num> Num for Forward<T> {
    /// The value rounded once, and each derivative `Σ aᵢ·b′ᵢ + a′ᵢ·bᵢ` once too.
    #[inline]
    fn dot<const N: usize>(terms: [(Forward<T>, Forward<T>); N]) -> Forward<T> {
        let value = T::dot(terms.map(|(a, b)| (a.value, b.value)));
        let (mut dx, mut dy) = (T::constant(0.0), T::constant(0.0));
        // (`N` of 2 or 3 in the loci: the derivatives' `2N` products in two fused sums.)
        match N {
            2 => {
                let [(a, b), (c, d)] = [terms[0], terms[1]];
                dx = T::dot([
                    (a.value, b.dx),
                    (a.dx, b.value),
                    (c.value, d.dx),
                    (c.dx, d.value),
                ]);
                dy = T::dot([
                    (a.value, b.dy),
                    (a.dy, b.value),
                    (c.value, d.dy),
                    (c.dy, d.value),
                ]);
            }
            _ => {
                for (a, b) in terms {
                    dx = dx + T::dot([(a.value, b.dx), (a.dx, b.value)]);
                    dy = dy + T::dot([(a.value, b.dy), (a.dy, b.value)]);
                }
            }
        }
        Forward { value, dx, dy }
    }
    fn constant(c: f64) -> Forward<T> {
        let zero = T::constant(0.0);
        Forward {
            value: T::constant(c),
            dx: zero,
            dy: zero,
        }
    }
    fn sqrt(self) -> Forward<T> {
        let s = self.value.sqrt();
        let half = s.scale(2.0).recip();
        self.chain(s, half)
    }
    fn recip(self) -> Forward<T> {
        let r = self.value.recip();
        let d = -(r.square());
        self.chain(r, d)
    }
    fn square(self) -> Forward<T> {
        let two = self.value.scale(2.0);
        self.chain(self.value.square(), two)
    }
    fn outside(&self, lo: f64, hi: f64) -> bool {
        self.value.outside(lo, hi)
    }
    #[inline]
    fn scale(self, k: f64) -> Forward<T> {
        Forward {
            value: self.value.scale(k),
            dx: self.dx.scale(k),
            dy: self.dy.scale(k),
        }
    }
    #[inline]
    fn shift(self, c: f64) -> Forward<T> {
        Forward {
            value: self.value.shift(c),
            ..self
        }
    }
}

/// Values with their gradient and Hessian in `(x, y)`: second-order forward differentiation,
/// for the mean-value enclosure of the gradient over a box (`loci::mean_value_gradient`). Over
/// intervals each component encloses the exact derivative at every point of the box where the
/// function is twice differentiable (a square root at 0 makes its derivatives every real).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Second<T> {
    pub(crate) value: T,
    pub(crate) dx: T,
    pub(crate) dy: T,
    pub(crate) dxx: T,
    pub(crate) dxy: T,
    pub(crate) dyy: T,
}

impl<T: Num> Second<T> {
    /// The coordinates `x` and `y` themselves.
    pub(crate) fn variables(x: T, y: T) -> (Second<T>, Second<T>) {
        let (one, zero) = (T::constant(1.0), T::constant(0.0));
        let at = |value: T, dx: T, dy: T| Second {
            value,
            dx,
            dy,
            dxx: zero,
            dxy: zero,
            dyy: zero,
        };
        (at(x, one, zero), at(y, zero, one))
    }

    /// `f(self)`, given `f`, `f′` and `f″` at its value: `(f∘u)″ = f″·u′u′ᵀ + f′·u″`.
    #[inline]
    fn chain(self, f: T, d1: T, d2: T) -> Second<T> {
        Second {
            value: f,
            dx: self.dx * d1,
            dy: self.dy * d1,
            dxx: T::dot([(d2, self.dx.square()), (d1, self.dxx)]),
            dxy: T::dot([(d2, self.dx * self.dy), (d1, self.dxy)]),
            dyy: T::dot([(d2, self.dy.square()), (d1, self.dyy)]),
        }
    }
}

impl<T: Num> Add for Second<T> {
    type Output = Second<T>;
    #[inline]
    fn add(self, o: Second<T>) -> Second<T> {
        Second {
            value: self.value + o.value,
            dx: self.dx + o.dx,
            dy: self.dy + o.dy,
            dxx: self.dxx + o.dxx,
            dxy: self.dxy + o.dxy,
            dyy: self.dyy + o.dyy,
        }
    }
}

impl<T: Num> Sub for Second<T> {
    type Output = Second<T>;
    #[inline]
    fn sub(self, o: Second<T>) -> Second<T> {
        self + -o
    }
}

impl<T: Num> Neg for Second<T> {
    type Output = Second<T>;
    #[inline]
    fn neg(self) -> Second<T> {
        Second {
            value: -self.value,
            dx: -self.dx,
            dy: -self.dy,
            dxx: -self.dxx,
            dxy: -self.dxy,
            dyy: -self.dyy,
        }
    }
}

impl<T: Num> Mul for Second<T> {
    type Output = Second<T>;
    /// Leibniz's rule: `(ab)″ = a″b + a′b′ᵀ + b′a′ᵀ + ab″`, each sum rounded once.
    #[inline]
    fn mul(self, o: Second<T>) -> Second<T> {
        let (a, b) = (self, o);
        Second {
            value: a.value * b.value,
            dx: T::dot([(a.value, b.dx), (a.dx, b.value)]),
            dy: T::dot([(a.value, b.dy), (a.dy, b.value)]),
            dxx: T::dot([(a.value, b.dxx), (a.dx, b.dx.scale(2.0)), (a.dxx, b.value)]),
            dxy: T::dot([
                (a.value, b.dxy),
                (a.dx, b.dy),
                (a.dy, b.dx),
                (a.dxy, b.value),
            ]),
            dyy: T::dot([(a.value, b.dyy), (a.dy, b.dy.scale(2.0)), (a.dyy, b.value)]),
        }
    }
}

impl<T: Num> Num for Second<T> {
    fn constant(c: f64) -> Second<T> {
        let zero = T::constant(0.0);
        Second {
            value: T::constant(c),
            dx: zero,
            dy: zero,
            dxx: zero,
            dxy: zero,
            dyy: zero,
        }
    }
    /// `√u`: `f′ = 1/(2√u)`, `f″ = −1/(4u^{3/2}) = −2f′³`.
    fn sqrt(self) -> Second<T> {
        let s = self.value.sqrt();
        let d1 = s.scale(2.0).recip();
        let d2 = (d1.square() * d1).scale(-2.0);
        self.chain(s, d1, d2)
    }
    /// `1/u`: `f′ = −1/u²`, `f″ = 2/u³`.
    fn recip(self) -> Second<T> {
        let r = self.value.recip();
        let r2 = r.square();
        self.chain(r, -r2, (r2 * r).scale(2.0))
    }
    fn square(self) -> Second<T> {
        self.chain(self.value.square(), self.value.scale(2.0), T::constant(2.0))
    }
    fn outside(&self, lo: f64, hi: f64) -> bool {
        self.value.outside(lo, hi)
    }
    #[inline]
    fn scale(self, k: f64) -> Second<T> {
        Second {
            value: self.value.scale(k),
            dx: self.dx.scale(k),
            dy: self.dy.scale(k),
            dxx: self.dxx.scale(k),
            dxy: self.dxy.scale(k),
            dyy: self.dyy.scale(k),
        }
    }
    #[inline]
    fn shift(self, c: f64) -> Second<T> {
        Second {
            value: self.value.shift(c),
            ..self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// `Σ aᵢ·bᵢ` as a double-double `(hi, lo)`, exact to about 2⁻¹⁰⁶ relative: each product
    /// split by a fused multiply-add, each sum by Knuth's two-sum.
    fn two_sum_of_products(terms: &[(f64, f64)]) -> (f64, f64) {
        let (mut hi, mut lo) = (0.0f64, 0.0f64);
        for &(a, b) in terms {
            let p = a * b;
            let e = a.mul_add(b, -p);
            let s = hi + p;
            let bb = s - hi;
            let err = (hi - (s - bb)) + (p - bb);
            hi = s;
            lo += err + e;
        }
        let s = hi + lo;
        (s, lo - (s - hi))
    }

    /// Every operation holds the values it takes at random points of its operands.
    #[test]
    fn operations_hold_every_value_they_take() {
        let mut rng = ChaCha8Rng::seed_from_u64(14);
        for _ in 0..10_000 {
            let mut interval = || {
                let (a, b) = (rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0));
                Interval::new(f64::min(a, b), f64::max(a, b))
            };
            let (x, y, z, w) = (interval(), interval(), interval(), interval());
            let t = rng.random_range(0.0..=1.0);
            let s = rng.random_range(0.0..=1.0);
            let (a, b) = (x.lo + t * (x.hi - x.lo), y.lo + s * (y.hi - y.lo));
            let holds = |i: Interval, v: f64| i.lo <= v && v <= i.hi;
            assert!(holds(x + y, a + b));
            assert!(holds(x - y, a - b));
            assert!(holds(x * y, a * b));
            let (c, d) = (z.lo + s * (z.hi - z.lo), w.lo + t * (w.hi - w.lo));
            let fused = Interval::dot([(x, y), (z, w)]);
            assert!(holds(fused, a * b + c * d), "{x:?}·{y:?} + {z:?}·{w:?}");
            // No wider than the unfused form, but for a rounding or two.
            let unfused = x * y + z * w;
            let slack = 8.0 * f64::EPSILON * (unfused.lo.abs() + unfused.hi.abs());
            assert!(fused.lo >= unfused.lo - slack && fused.hi <= unfused.hi + slack);
            let four = Interval::dot([(x, y), (z, w), (-x, w), (y, -z)]);
            assert!(holds(four, a * b + c * d - a * d - b * c));
            // At points, where only the roundings count: against the sum in exact
            // (double-double) arithmetic, the products' and the sum's errors included.
            let p = |v: f64| Interval::point(v);
            let at = Interval::dot([(p(a), p(b)), (p(-c), p(d)), (p(b), p(d))]);
            let exact = two_sum_of_products(&[(a, b), (-c, d), (b, d)]);
            let (e, below) = exact;
            assert!(
                (at.lo < e || (at.lo == e && below >= 0.0))
                    && (e < at.hi || (e == at.hi && below <= 0.0)),
                "{at:?} misses {exact:?}"
            );
            assert!(holds(x.square(), a * a));
            assert!(holds(x.sqrt(), a.max(0.0).sqrt()));
            if !x.holds_zero() {
                assert!(holds(x.recip(), 1.0 / a));
            }
        }
        assert_eq!(Interval::new(-1.0, 2.0).square().lo, 0.0);
        // The sine and cosine, over intervals of every width and place.
        for _ in 0..10_000 {
            let a = rng.random_range(-20.0..20.0);
            let w = rng.random_range(0.0..7.0) * rng.random_range(0.0..1.0f64).powi(3);
            let x = Interval::new(a, a + w);
            let t = x.lo + rng.random_range(0.0..=1.0) * (x.hi - x.lo);
            let (s, c) = (x.sin(), x.cos());
            assert!(
                s.lo <= t.sin() && t.sin() <= s.hi,
                "sin {x:?} at {t}: {s:?}"
            );
            assert!(
                c.lo <= t.cos() && t.cos() <= c.hi,
                "cos {x:?} at {t}: {c:?}"
            );
        }
        let near_zero = Interval::new(-0.1, 0.1).cos();
        assert_eq!(near_zero.hi, 1.0);
        assert!(near_zero.lo > 0.99);
        assert_eq!(Interval::new(-1.0, 2.0).recip(), Interval::ALL);
    }

    /// A function of two variables with every operation of [`Num`] in it.
    fn every_operation<T: Num>(x: T, y: T) -> T {
        let root = (x.square() + x * y.scale(0.5)).shift(3.0).sqrt();
        let over = (y.shift(2.5)).recip();
        T::dot([(root, over), (x.scale(2.0), x - y), (-y, y.square())])
    }

    /// Second-order derivatives at points are nested first-order ones (an independent
    /// computation: dual numbers of dual numbers), and over boxes they hold every point's.
    #[test]
    fn second_order_derivatives_are_nested_first_order_ones_and_hold_them_over_boxes() {
        let mut rng = ChaCha8Rng::seed_from_u64(15);
        for _ in 0..2_000 {
            let (x, y) = (rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
            let (sx, sy) = Second::variables(x, y);
            let s = every_operation(sx, sy);
            let (ix, iy) = Forward::<f64>::variables(x, y);
            let (nx, ny) = Forward::<Forward<f64>>::variables(ix, iy);
            let n = every_operation(nx, ny);
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + b.abs());
            assert!(close(s.value, n.value.value));
            assert!(close(s.dx, n.dx.value) && close(s.dy, n.dy.value));
            assert!(close(s.dxx, n.dx.dx) && close(s.dyy, n.dy.dy));
            assert!(
                close(s.dxy, n.dx.dy) && close(s.dxy, n.dy.dx),
                "{s:?} {n:?}"
            );
            // Over a box round the point.
            let (w, h) = (rng.random_range(0.0..0.3), rng.random_range(0.0..0.3));
            let (bx, by) = (
                Interval::new(x - w * rng.random_range(0.0..1.0), x + w),
                Interval::new(y - h, y + h * rng.random_range(0.0..1.0)),
            );
            let (vx, vy) = Second::variables(bx, by);
            let b = every_operation(vx, vy);
            let holds = |i: Interval, v: f64| i.lo <= v && v <= i.hi;
            for (i, v) in [
                (b.value, s.value),
                (b.dx, s.dx),
                (b.dy, s.dy),
                (b.dxx, s.dxx),
                (b.dxy, s.dxy),
                (b.dyy, s.dyy),
            ] {
                assert!(holds(i, v), "{i:?} misses {v} at ({x}, {y})");
            }
        }
        // A root at 0 in the box, or a reciprocal of a box round 0: the derivatives are every
        // real, never a finite enclosure.
        let (x, y) = Second::variables(Interval::new(-0.1, 0.2), Interval::new(0.5, 0.6));
        for f in [x.square().sqrt() * y, (x * y).recip(), x.sqrt() + y] {
            for d in [f.dx, f.dxx, f.dxy] {
                assert_eq!(d, Interval::ALL, "{f:?}");
            }
        }
        // Disjoint enclosures meet in every real, not in an empty interval.
        assert_eq!(
            Interval::new(0.0, 1.0).meet(Interval::new(2.0, 3.0)),
            Interval::ALL
        );
    }
}
