//! Certificates of the zero set of a smooth function over a rectangle (ARCHITECTURE.md,
//! "Actuation and singularities"): that it has no zero there (its bound, or monotonicity), that
//! it is one curve between the two sign changes round the rectangle (monotone across one axis),
//! and the same shown on a lattice of sub-rectangles. The function is a [`Field`]: `g` over the
//! object's position (`loci.rs`), or over the joints' coordinates of a finger whose reach
//! circle crosses a cell (`edge.rs`), where `g` is smooth but not in the position.

use crate::interval::Interval;

/// An enclosure of a function's gradient over a box: `(∂/∂u, ∂/∂v)`.
pub(crate) type Gradient = (Interval, Interval);

/// A function of two variables `(u, v)`, smooth where it is defined, with the bounds the
/// certificates use. `None` from a bound means it is certainly defined nowhere in the box (so
/// it has no zero there); from a value, that it is not defined at the point.
pub(crate) trait Field {
    /// An enclosure of the value at `(u, v)`.
    fn at_point(&self, u: f64, v: f64) -> Option<Interval>;
    /// A bound over the box `u × v`, with the gradient's enclosure it used (`None` where a
    /// bound without it sufficed).
    fn bound(&self, u: Interval, v: Interval) -> Option<(Interval, Option<Gradient>)>;
    /// An enclosure of the gradient over the box `u × v` (a segment where one is a point).
    fn gradient(&self, u: Interval, v: Interval) -> Option<Gradient>;
}

/// Levels of halving in which a side of a box is bounded by [`monotone_clears`].
const EDGE_LEVELS: usize = 3;

/// Whether the function, whose corners on the box `u × v` agree in sign, certainly has no zero
/// in it by monotonicity: where the enclosure of `∂/∂u` over the box (`gradient`, valid over a
/// box holding it) excludes zero, it is strictly monotone along every segment of constant `v`,
/// so if it has no zero on the sides `u = lo` and `u = hi` — each connected, so then of the
/// corners' sign throughout — it lies between two values of that sign on every segment, and
/// has none inside. Each side is bounded in one dimension (the value at its middle plus the
/// other partial times the half-side), halved up to [`EDGE_LEVELS`] times; likewise with the
/// axes swapped. A box whose both enclosures exclude zero is clear at once: along each side
/// the function is monotone between corners of one sign.
pub(crate) fn monotone_clears(
    field: &impl Field,
    u: Interval,
    v: Interval,
    (du, dv): Gradient,
) -> bool {
    let (across_u, across_v) = (!du.holds_zero(), !dv.holds_zero());
    if across_u && across_v {
        return true;
    }
    (across_u && side_clear(field, u.lo, v, dv, true) && side_clear(field, u.hi, v, dv, true))
        || (across_v
            && side_clear(field, v.lo, u, du, false)
            && side_clear(field, v.hi, u, du, false))
}

/// Whether the function has no zero on the segment at `fixed` (`u` if `along_v`, else `v`)
/// over `along`, `slope` an enclosure of its derivative along it: the value at the middle plus
/// the slope times the half-length, halved up to [`EDGE_LEVELS`] times.
fn side_clear(
    field: &impl Field,
    fixed: f64,
    along: Interval,
    slope: Interval,
    along_v: bool,
) -> bool {
    let mut stack = vec![(along.lo, along.hi, 0)];
    while let Some((lo, hi, level)) = stack.pop() {
        let c = 0.5 * (lo + hi);
        let (pu, pv) = if along_v { (fixed, c) } else { (c, fixed) };
        let Some(value) = field.at_point(pu, pv) else {
            return false;
        };
        let bound = value + slope * (Interval::new(lo, hi) - Interval::point(c));
        if bound.holds_zero() {
            if level == EDGE_LEVELS {
                return false;
            }
            stack.extend([(lo, c, level + 1), (c, hi, level + 1)]);
        }
    }
    true
}

/// Whether the function is strictly monotone along the segment at `fixed` over `along` (so has
/// at most one zero there): its derivative's enclosure over the segment excludes zero.
fn side_monotone(field: &impl Field, fixed: f64, along: Interval, along_v: bool) -> bool {
    let fixed = Interval::point(fixed);
    let (u, v) = if along_v {
        (fixed, along)
    } else {
        (along, fixed)
    };
    field.gradient(u, v).is_some_and(|(du, dv)| {
        let along = if along_v { dv } else { du };
        !along.holds_zero()
    })
}

/// Whether the zero set in a box whose corners `corner` (`(lo, lo)`, `(hi, lo)`, `(hi, hi)`,
/// `(lo, hi)` in `(u, v)`) change sign twice is one curve from the one sign change on its
/// boundary to the other, as marching squares draws it. Both enclosures of `gradient`
/// excluding zero: the function is monotone along every line of the box, so its zeros are one
/// monotone curve. One of them, say `∂/∂u`: each line of constant `v` meets the zero set at
/// most once (no closed curve, a graph `u = h(v)`), the sides of constant `v` have at most one
/// zero each (their corners tell), and each side of constant `u` must hold no zero where its
/// corners agree and exactly one where they differ (monotone along it): then the graph's one
/// stretch of `v` joins the two sign changes.
pub(crate) fn crossing_is_simple(
    field: &impl Field,
    u: Interval,
    v: Interval,
    (du, dv): Gradient,
    corner: [f64; 4],
) -> bool {
    let (across_u, across_v) = (!du.holds_zero(), !dv.holds_zero());
    if across_u && across_v {
        return true;
    }
    let changes = (0..4)
        .filter(|&k| (corner[k] > 0.0) != (corner[(k + 1) % 4] > 0.0))
        .count();
    if changes != 2 {
        return false;
    }
    let differ = |a: usize, b: usize| (corner[a] > 0.0) != (corner[b] > 0.0);
    // A side between corners `a` and `b` at `fixed` over `along`.
    let side = |a: usize, b: usize, fixed: f64, along: Interval, slope: Interval, along_v: bool| {
        if differ(a, b) {
            side_monotone(field, fixed, along, along_v)
        } else {
            side_clear(field, fixed, along, slope, along_v)
        }
    };
    (across_u && side(0, 3, u.lo, v, dv, true) && side(1, 2, u.hi, v, dv, true))
        || (across_v && side(0, 1, v.lo, u, du, false) && side(3, 2, v.hi, u, du, false))
}

/// Levels of sub-boxes (a box cut into `2^LATTICE` a side at the finest) in which a box not
/// certified whole is certified piece by piece ([`zeros_on_lattice`]). A curve's box is
/// certified where the gradient's enclosure over it excludes zero in one direction; its width,
/// about proportional to the box, keeps that from holding near a place where the curve's
/// direction turns within it, and a smaller box holds it again.
pub(crate) const LATTICE: usize = 5;

/// The zero set of a box, as [`zeros_on_lattice`] shows it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Zeros {
    /// Zeros on the box's boundary (each a transversal crossing).
    pub(crate) ends: usize,
    /// Whether the zero set is connected (true where it is empty).
    pub(crate) connected: bool,
    /// Whether it is empty.
    pub(crate) empty: bool,
}

/// The zero set in the box `[u0, u1] × [v0, v1]` (corners' values `corner` given where known,
/// else NaN: `(u0, v0)`, `(u1, v0)`, `(u1, v1)`, `(u0, v1)`), shown on sub-boxes: the box is cut
/// into quarters, and each quarter not certified is cut again, down to [`LATTICE`] levels. A
/// sub-box whose corners agree is certified to hold no zero (its bound, or monotonicity); one
/// whose corners change sign twice, to hold one curve between those changes
/// ([`crossing_is_simple`], with its own gradient); so every side of a certified sub-box holds
/// exactly the zeros its ends show, on the finest lattice too. The zero set is then a graph:
/// its vertices the sign changes on the finest lattice's segments along the sub-boxes' sides
/// (two sub-boxes that share a side see the same values there), each sub-box's curve an edge.
/// A vertex inside the box has two edges and one on its boundary one: the graph is paths
/// between boundary zeros and closed curves. `None` where some sub-box is not certified.
pub(crate) fn zeros_on_lattice(
    field: &impl Field,
    [u0, u1]: [f64; 2],
    [v0, v1]: [f64; 2],
    corner: [f64; 4],
) -> Option<Zeros> {
    let n = 1usize << LATTICE;
    let mut lattice = Lattice::new(field, [u0, u1], [v0, v1], corner);
    let differ = |a: f64, b: f64| (a > 0.0) != (b > 0.0);
    // The vertices met so far (their segments' ids), with a union-find forest and each one's
    // edges, indexed alike: a box has few (a linear search finds them).
    let mut vertices: Vec<usize> = Vec::new();
    let mut parent: Vec<usize> = Vec::new();
    let mut degree: Vec<u8> = Vec::new();
    let quarters = |r: usize, c: usize, half: usize| {
        [(r, c), (r, c + half), (r + half, c), (r + half, c + half)].map(|(r, c)| (r, c, half))
    };
    let mut todo: Vec<(usize, usize, usize)> = quarters(0, 0, n / 2).to_vec();
    while let Some((r, c, size)) = todo.pop() {
        let mut g = [0.0; 4];
        for (k, (pr, pc)) in [(r, c), (r, c + size), (r + size, c + size), (r + size, c)]
            .into_iter()
            .enumerate()
        {
            g[k] = lattice.at(pr, pc)?;
        }
        let corner_changes = (0..4).filter(|&k| differ(g[k], g[(k + 1) % 4])).count();
        let (u, v) = lattice.sub_box(r, c, size);
        let certified = match corner_changes {
            0 => match field.bound(u, v) {
                None => true,
                Some((b, _)) if !b.holds_zero() => true,
                Some((_, Some(d))) => monotone_clears(field, u, v, d),
                _ => false,
            },
            2 => field
                .gradient(u, v)
                .is_some_and(|d| crossing_is_simple(field, u, v, d, g)),
            _ => false,
        };
        if !certified {
            if size == 1 {
                return None;
            }
            todo.extend(quarters(r, c, size / 2));
            continue;
        }
        if corner_changes == 2 {
            // Its one curve: an edge between the two sign changes round it.
            let ends = <[usize; 2]>::try_from(lattice.crossings(r, c, size)?).ok()?;
            let [a, b] = ends.map(|id| {
                vertices.iter().position(|&v| v == id).unwrap_or_else(|| {
                    vertices.push(id);
                    parent.push(parent.len());
                    degree.push(0);
                    vertices.len() - 1
                })
            });
            let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
            parent[ra] = rb;
            degree[a] += 1;
            degree[b] += 1;
        }
    }
    let ends = degree.iter().filter(|&&d| d == 1).count();
    let connected = vertices.is_empty() || {
        let first = root(&mut parent, 0);
        (1..vertices.len()).all(|k| root(&mut parent, k) == first)
    };
    Some(Zeros {
        ends,
        connected,
        empty: vertices.is_empty(),
    })
}

/// The representative of `k`'s set in the union-find forest `parent` (halving the path).
pub(crate) fn root(parent: &mut [usize], mut k: usize) -> usize {
    while parent[k] != k {
        parent[k] = parent[parent[k]];
        k = parent[k];
    }
    k
}

/// The finest lattice of [`zeros_on_lattice`] over one box: the function's values, computed
/// when first asked (NaN until then), row `r` along `v`, column `c` along `u`.
struct Lattice<'a, F: Field> {
    field: &'a F,
    u: [f64; 2],
    v: [f64; 2],
    /// Lattice points a side: `2^LATTICE + 1`.
    side: usize,
    values: Vec<f64>,
    /// Whether each point's sign has been made certain (by [`Lattice::at`]).
    checked: Vec<bool>,
}

impl<'a, F: Field> Lattice<'a, F> {
    /// The lattice over `u × v`, its corners' values `corner` as given (NaN: not known).
    fn new(field: &'a F, u: [f64; 2], v: [f64; 2], corner: [f64; 4]) -> Self {
        let n = 1usize << LATTICE;
        let side = n + 1;
        let mut values = vec![f64::NAN; side * side];
        for (k, (r, c)) in [(0, 0), (0, n), (n, n), (n, 0)].into_iter().enumerate() {
            values[r * side + c] = corner[k];
        }
        Lattice {
            field,
            u,
            v,
            side,
            checked: vec![false; values.len()],
            values,
        }
    }

    /// Lattice coordinate `k` of `[lo, hi]`: its ends exactly.
    fn coordinate(&self, [lo, hi]: [f64; 2], k: usize) -> f64 {
        let n = self.side - 1;
        if k == n {
            hi
        } else {
            lo + (hi - lo) * (k as f64 / n as f64)
        }
    }

    /// The box of the sub-box at `(r, c)` of side `size` (lattice steps), exactly between its
    /// lattice points (its sides pass through the points whose signs are taken).
    fn sub_box(&self, r: usize, c: usize, size: usize) -> (Interval, Interval) {
        let span = |ends: [f64; 2], k: usize| Interval {
            lo: self.coordinate(ends, k),
            hi: self.coordinate(ends, k + size),
        };
        (span(self.u, c), span(self.v, r))
    }

    /// The value at lattice point `(r, c)`, of a certain sign: the enclosure there
    /// ([`Field::at_point`]) excludes zero, and the value is its middle (a corner's value given,
    /// where the enclosure agrees in sign); `None` where the sign is not certain or the value not
    /// defined (a sign the certificate cannot use).
    fn at(&mut self, r: usize, c: usize) -> Option<f64> {
        let k = r * self.side + c;
        if !self.checked[k] {
            self.checked[k] = true;
            let (u, v) = (self.coordinate(self.u, c), self.coordinate(self.v, r));
            let given = self.values[k];
            self.values[k] = match self.field.at_point(u, v) {
                Some(i) if i.lo > 0.0 || i.hi < 0.0 => {
                    let middle = 0.5 * (i.lo + i.hi);
                    if given.is_nan() || (given > 0.0) == (middle > 0.0) {
                        middle
                    } else {
                        f64::INFINITY
                    }
                }
                _ => f64::INFINITY,
            };
        }
        Some(self.values[k]).filter(|v| v.is_finite())
    }

    /// The segments of the finest lattice round the sub-box at `(r, c)` of side `size`
    /// (lattice steps) across which the function changes sign, as ids (the segment along `u`
    /// from lattice point `(r, c)` is `2·(r·side + c)`, the one along `v` that plus one), for a
    /// sub-box whose every side holds one zero where its ends differ and none where they
    /// agree: each side whose ends differ is bisected along the lattice to its one segment.
    fn crossings(&mut self, r: usize, c: usize, size: usize) -> Option<Vec<usize>> {
        let side = self.side;
        // Each side as its first lattice point, its step and whether it runs along `u`.
        type Side = ((usize, usize), (isize, isize), bool);
        let sides: [Side; 4] = [
            ((r, c), (0, 1), true),
            ((r, c + size), (1, 0), false),
            ((r + size, c), (0, 1), true),
            ((r, c), (1, 0), false),
        ];
        let mut out = Vec::with_capacity(2);
        for ((r0, c0), (dr, dc), along_u) in sides {
            let point = |k: usize| {
                (
                    (r0 as isize + dr * k as isize) as usize,
                    (c0 as isize + dc * k as isize) as usize,
                )
            };
            let (a, b) = (point(0), point(size));
            let (ga, gb) = (self.at(a.0, a.1)? > 0.0, self.at(b.0, b.1)? > 0.0);
            if ga == gb {
                continue;
            }
            // The one sign change lies between lattice steps `lo` and `hi`.
            let (mut lo, mut hi) = (0, size);
            while hi - lo > 1 {
                let mid = (lo + hi) / 2;
                let m = point(mid);
                if (self.at(m.0, m.1)? > 0.0) == ga {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let (pr, pc) = point(lo);
            out.push(2 * (pr * side + pc) + usize::from(!along_u));
        }
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::{Num, Slope};

    /// Test functions of `(u, v)` on `[0, 1]²`, written once for every kind of number.
    #[derive(Clone, Copy)]
    enum Shape {
        /// `u − 0.3`: one curve across.
        Line,
        /// `(u − 0.3)(u − 0.6)`: two curves across.
        TwoLines,
        /// `(u − 0.5)² + (v − 0.5)² − 0.04`: a closed curve inside.
        Circle,
        /// `(u − 0.5)² + (v + 0.2)² − 0.25`: one arc, both ends on the side `v = 0`.
        Arc,
        /// `u + v + 2`: no zero.
        Clear,
        /// `(u − 0.51)(v − 0.49)`: two curves crossing.
        Saddle,
        /// `(u − 0.2)·((u − 0.65)² + (v − 0.5)² − 0.04)`: one curve across and a closed one.
        LineAndLoop,
    }

    impl Shape {
        fn of<T: Num>(self, u: T, v: T) -> T {
            match self {
                Shape::Line => u.shift(-0.3),
                Shape::TwoLines => u.shift(-0.3) * u.shift(-0.6),
                Shape::Circle => (u.shift(-0.5).square() + v.shift(-0.5).square()).shift(-0.04),
                Shape::Arc => (u.shift(-0.5).square() + v.shift(0.2).square()).shift(-0.25),
                Shape::Clear => (u + v).shift(2.0),
                Shape::Saddle => u.shift(-0.51) * v.shift(-0.49),
                Shape::LineAndLoop => {
                    u.shift(-0.2) * (u.shift(-0.65).square() + v.shift(-0.5).square()).shift(-0.04)
                }
            }
        }
    }

    impl Field for Shape {
        fn at_point(&self, u: f64, v: f64) -> Option<Interval> {
            Some(self.of(Interval::point(u), Interval::point(v)))
        }
        fn bound(&self, u: Interval, v: Interval) -> Option<(Interval, Option<Gradient>)> {
            let plain = self.of(u, v);
            let (su, sv) = Slope::variables(u, v);
            let d = self.of(su, sv);
            Some((plain, Some((d.dx, d.dy))))
        }
        fn gradient(&self, u: Interval, v: Interval) -> Option<Gradient> {
            let (su, sv) = Slope::variables(u, v);
            let d = self.of(su, sv);
            Some((d.dx, d.dy))
        }
    }

    #[test]
    fn the_lattice_tells_one_curve_from_two_from_a_closed_one_and_from_none() {
        let zeros = |s: Shape| zeros_on_lattice(&s, [0.0, 1.0], [0.0, 1.0], [f64::NAN; 4]);
        let line = zeros(Shape::Line).expect("certified");
        assert_eq!((line.ends, line.connected, line.empty), (2, true, false));
        let arc = zeros(Shape::Arc).expect("certified");
        assert_eq!((arc.ends, arc.connected), (2, true));
        let two = zeros(Shape::TwoLines).expect("certified");
        assert_eq!((two.ends, two.connected), (4, false));
        let circle = zeros(Shape::Circle).expect("certified");
        assert_eq!((circle.ends, circle.empty), (0, false));
        let both = zeros(Shape::LineAndLoop).expect("certified");
        assert_eq!((both.ends, both.connected), (2, false));
        // A saddle on no lattice line: no sub-box round it can be certified.
        assert_eq!(zeros(Shape::Saddle), None);
        let clear = zeros(Shape::Clear).expect("certified");
        assert!(clear.empty);
    }
}
