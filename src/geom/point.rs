//! Exact points and the point store that predicates read.
//!
//! Every point keeps its nearest-f64 approximation beside its exact value.
//! Most inputs are f64 values already (then the approximation *is* the
//! value and no big number is stored); only points that are not exactly
//! f64 (decimals such as 0.1, rationals such as 1/3) carry rug rationals
//! and their homogeneous integer form (X, Y, W), x = X/W, y = Y/W, W > 0,
//! which the exact predicates use without any division.

#![warn(missing_docs)]

use crate::exact::rational::{is_exact_f64, to_f64_nearest};
use rug::{Integer, Rational};
use std::fmt;

/// An exact point of the plane.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Point {
    /// The abscissa, exactly.
    pub x: Rational,
    /// The ordinate, exactly.
    pub y: Rational,
}

impl Point {
    /// The point (x, y), exact.
    pub fn new(x: Rational, y: Rational) -> Point {
        Point { x, y }
    }

    /// The integer point (x, y).
    pub fn from_integers(x: i64, y: i64) -> Point {
        Point {
            x: Rational::from(x),
            y: Rational::from(y),
        }
    }

    /// The point of two exact rationals written as text ("3/4", "-2",
    /// "0.125", "1e-3"): what the input files accept.
    pub fn parse(x: &str, y: &str) -> Result<Point, crate::exact::ParseError> {
        Ok(Point {
            x: crate::exact::parse_rational(x)?,
            y: crate::exact::parse_rational(y)?,
        })
    }

    /// The exact value of an f64 pair (fails on NaN or infinity).
    pub fn from_f64(x: f64, y: f64) -> Option<Point> {
        Some(Point {
            x: Rational::from_f64(x)?,
            y: Rational::from_f64(y)?,
        })
    }

    /// The nearest f64 of each coordinate (display and filters; never a decision).
    pub fn approx(&self) -> [f64; 2] {
        [to_f64_nearest(&self.x), to_f64_nearest(&self.y)]
    }
}

/// Why a point cannot be one of a [`PointSet`]'s.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PointError {
    /// A coordinate of point `index` is NaN or infinite.
    NotFinite {
        /// The point's index.
        index: usize,
    },
    /// A coordinate of point `index` is beyond the f64 range (the filters
    /// need its nearest f64).
    OutOfRange {
        /// The point's index.
        index: usize,
    },
}

impl fmt::Display for PointError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PointError::NotFinite { index } => {
                write!(f, "point {index}: coordinate is NaN or infinite")
            }
            PointError::OutOfRange { index } => {
                write!(
                    f,
                    "point {index}: coordinate magnitude exceeds the f64 range (about 1.8e308)"
                )
            }
        }
    }
}

impl std::error::Error for PointError {}

/// Homogeneous integer coordinates: (x, y) = (X/W, Y/W), W > 0.
#[derive(Clone, Debug)]
pub struct Homogeneous {
    /// X.
    pub x: Integer,
    /// Y.
    pub y: Integer,
    /// W, positive.
    pub w: Integer,
}

impl Homogeneous {
    /// The homogeneous form of an f64 point without rationals: W = 2^s
    /// with the least s making both coordinates integers (`exact::dyadic`),
    /// the same triple as [`Homogeneous::of`] gives.
    pub fn of_f64(p: [f64; 2]) -> Option<Homogeneous> {
        let ([x, y], s) = crate::exact::dyadic::common_scale(p)?;
        Some(Homogeneous {
            x,
            y,
            w: Integer::from(1) << s,
        })
    }

    /// The point's coordinates over the least common denominator.
    pub fn of(p: &Point) -> Homogeneous {
        let w = Integer::from(p.x.denom().lcm_ref(p.y.denom()));
        let x = Integer::from(&w / p.x.denom()) * p.x.numer();
        let y = Integer::from(&w / p.y.denom()) * p.y.numer();
        Homogeneous { x, y, w }
    }
}

/// How a point may be evaluated (see `predicates`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Class {
    /// Exactly f64, every coordinate 0 or of magnitude in [2^-180, 2^180]:
    /// Shewchuk's adaptive predicates are exact on these (no overflow or
    /// underflow in their expansions; see `proofs/filter.md`).
    Fast = 0,
    /// Exactly f64 but very large or very small: filter, then exact.
    F64 = 1,
    /// Not an f64: the approximation is rounded; filter, then exact.
    Rounded = 2,
}

#[derive(Clone, Debug)]
struct Exact {
    point: Point,
    hom: Homogeneous,
}

/// The points of a triangulation, indexed 0..n in input order.
#[derive(Clone, Debug, Default)]
pub struct PointSet {
    approx: Vec<[f64; 2]>,
    class: Vec<Class>,
    /// Exact data of `Rounded` points; empty while there are none.
    exact: Vec<Option<Box<Exact>>>,
    /// Number of points that are not `Fast`.
    slow: usize,
    /// Number of points that are not tame ([`tame_coordinate`]).
    wild: usize,
}

const SAFE_MIN: f64 = f64::from_bits((1023 - 180) << 52); // 2^-180
const SAFE_MAX: f64 = f64::from_bits((1023 + 180) << 52); // 2^180

pub(crate) fn fast_coordinate(c: f64) -> bool {
    c == 0.0 || (c.abs() >= SAFE_MIN && c.abs() <= SAFE_MAX)
}

const TAME_MIN: f64 = f64::from_bits((1023 - 48) << 52); // 2^-48
const TAME_MAX: f64 = f64::from_bits((1023 + 99) << 52); // 2^99

/// Whether an exact f64 coordinate is *tame*: 0 or of magnitude in
/// [2^-48, 2^99]. The difference of two tame numbers is then 0 or of
/// magnitude in [2^-100, 2^100]: at most |a| + |b| ≤ 2^100, and both are
/// multiples of 2^-100 (an f64 of magnitude at least 2^-48 is a multiple
/// of its ulp, at least 2^-48·2^-52), so a non-zero difference is at
/// least 2^-100; rounding keeps both bounds, which are f64 numbers. The
/// static error bounds of the free region's circles need that range
/// (`fast_region::circle_through_f64`).
pub(crate) fn tame_coordinate(c: f64) -> bool {
    c == 0.0 || (c.abs() >= TAME_MIN && c.abs() <= TAME_MAX)
}

fn tame(class: Class, a: [f64; 2]) -> bool {
    class != Class::Rounded && tame_coordinate(a[0]) && tame_coordinate(a[1])
}

impl PointSet {
    /// No points.
    pub fn new() -> PointSet {
        PointSet::default()
    }

    /// No points, room for `n`.
    pub fn with_capacity(n: usize) -> PointSet {
        PointSet {
            approx: Vec::with_capacity(n),
            class: Vec::with_capacity(n),
            exact: Vec::new(),
            slow: 0,
            wild: 0,
        }
    }

    /// Points given as f64 pairs (each is its own exact value).
    pub fn from_f64(points: &[[f64; 2]]) -> Result<PointSet, PointError> {
        let mut set = PointSet::with_capacity(points.len());
        for &[x, y] in points {
            set.push_f64(x, y)?;
        }
        Ok(set)
    }

    /// Points given exactly.
    pub fn from_points(points: Vec<Point>) -> Result<PointSet, PointError> {
        let mut set = PointSet::with_capacity(points.len());
        for p in points {
            set.push(p)?;
        }
        Ok(set)
    }

    /// How many points.
    pub fn len(&self) -> usize {
        self.approx.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.approx.is_empty()
    }

    /// Appends an f64 point; returns its index.
    pub fn push_f64(&mut self, x: f64, y: f64) -> Result<u32, PointError> {
        let index = self.len();
        if !x.is_finite() || !y.is_finite() {
            return Err(PointError::NotFinite { index });
        }
        let class = if fast_coordinate(x) && fast_coordinate(y) {
            Class::Fast
        } else {
            Class::F64
        };
        self.push_raw([x, y], class, None);
        Ok(index as u32)
    }

    /// Appends an exact point; returns its index.
    pub fn push(&mut self, p: Point) -> Result<u32, PointError> {
        let index = self.len();
        let a = p.approx();
        if !a[0].is_finite() || !a[1].is_finite() {
            return Err(PointError::OutOfRange { index });
        }
        if is_exact_f64(&p.x, a[0]) && is_exact_f64(&p.y, a[1]) {
            return self.push_f64(a[0], a[1]);
        }
        let hom = Homogeneous::of(&p);
        self.push_raw(a, Class::Rounded, Some(Box::new(Exact { point: p, hom })));
        Ok(index as u32)
    }

    fn push_raw(&mut self, a: [f64; 2], class: Class, exact: Option<Box<Exact>>) {
        if class != Class::Fast {
            self.slow += 1;
        }
        self.wild += usize::from(!tame(class, a));
        if exact.is_some() || !self.exact.is_empty() {
            self.exact.resize_with(self.approx.len(), || None);
            self.exact.push(exact);
        }
        self.approx.push(a);
        self.class.push(class);
    }

    /// The points `order[0], order[1], ...` as a new set (a permutation).
    pub fn permuted(&self, order: &[u32]) -> PointSet {
        PointSet {
            approx: order.iter().map(|&i| self.approx[i as usize]).collect(),
            class: order.iter().map(|&i| self.class[i as usize]).collect(),
            exact: if self.exact.is_empty() {
                Vec::new()
            } else {
                order
                    .iter()
                    .map(|&i| self.exact[i as usize].clone())
                    .collect()
            },
            slow: self.slow,
            wild: self.wild,
        }
    }

    /// Drops the points from index `len` on.
    pub fn truncate(&mut self, len: usize) {
        if len >= self.approx.len() {
            return;
        }
        self.slow -= self.class[len..]
            .iter()
            .filter(|&&c| c != Class::Fast)
            .count();
        self.wild -= self.approx[len..]
            .iter()
            .zip(&self.class[len..])
            .filter(|&(&a, &c)| !tame(c, a))
            .count();
        self.approx.truncate(len);
        self.class.truncate(len);
        if !self.exact.is_empty() {
            self.exact.truncate(len);
        }
    }

    /// Moves point `i` to `p` (index and everything else unchanged).
    pub fn set(&mut self, i: u32, p: Point) -> Result<(), PointError> {
        let mut one = PointSet::new();
        one.push(p)
            .map_err(|_| PointError::OutOfRange { index: i as usize })?;
        let i = i as usize;
        if self.class[i] != Class::Fast {
            self.slow -= 1;
        }
        if one.class[0] != Class::Fast {
            self.slow += 1;
        }
        self.wild -= usize::from(!tame(self.class[i], self.approx[i]));
        self.wild += usize::from(!tame(one.class[0], one.approx[0]));
        self.approx[i] = one.approx[0];
        self.class[i] = one.class[0];
        let exact = one.exact.pop().flatten();
        if exact.is_some() && self.exact.is_empty() {
            self.exact.resize_with(self.approx.len(), || None);
        }
        if !self.exact.is_empty() {
            self.exact[i] = exact;
        }
        Ok(())
    }

    /// Moves point `i` to the f64 point (x, y), which must be finite (then
    /// it is its own exact value); the cheap path of [`PointSet::set`].
    pub fn set_f64(&mut self, i: u32, x: f64, y: f64) -> Result<(), PointError> {
        if !x.is_finite() || !y.is_finite() {
            return Err(PointError::NotFinite { index: i as usize });
        }
        let k = i as usize;
        let class = if fast_coordinate(x) && fast_coordinate(y) {
            Class::Fast
        } else {
            Class::F64
        };
        self.slow -= usize::from(self.class[k] != Class::Fast);
        self.slow += usize::from(class != Class::Fast);
        self.wild -= usize::from(!tame(self.class[k], self.approx[k]));
        self.wild += usize::from(!tame(class, [x, y]));
        self.approx[k] = [x, y];
        self.class[k] = class;
        if let Some(e) = self.exact.get_mut(k) {
            *e = None;
        }
        Ok(())
    }

    /// The f64 approximation of point `i` (its exact value when `is_f64`).
    #[inline]
    pub fn approx(&self, i: u32) -> [f64; 2] {
        self.approx[i as usize]
    }

    /// Every point's f64 approximation, by index.
    pub fn approx_all(&self) -> &[[f64; 2]] {
        &self.approx
    }

    /// How point `i` is stored, which picks the predicates' path.
    #[inline]
    pub fn class(&self, i: u32) -> Class {
        self.class[i as usize]
    }

    /// True when every point is `Fast` (the predicates' shortest path).
    #[inline]
    pub fn all_fast(&self) -> bool {
        self.slow == 0
    }

    /// True when every point is tame (exactly f64, coordinates 0 or of
    /// magnitude in [2^-48, 2^99]): differences of coordinates are then 0
    /// or in [2^-100, 2^100] (`tame_coordinate`).
    #[inline]
    pub fn all_tame(&self) -> bool {
        self.wild == 0
    }

    /// Whether point `i`'s approximation is its exact value.
    #[inline]
    pub fn is_f64(&self, i: u32) -> bool {
        self.class[i as usize] != Class::Rounded
    }

    /// The points `ids` (at most three: a constraint's) as the f64s they
    /// exactly are, with their count; `None` if one is not an f64.
    pub fn f64_points(&self, ids: &[u32]) -> Option<([[f64; 2]; 3], usize)> {
        if ids.len() > 3 || !ids.iter().all(|&v| self.is_f64(v)) {
            return None;
        }
        let mut p = [[0.0; 2]; 3];
        for (x, &v) in p.iter_mut().zip(ids) {
            *x = self.approx(v);
        }
        Some((p, ids.len()))
    }

    /// The exact point `i`.
    pub fn point(&self, i: u32) -> Point {
        match self.exact.get(i as usize).and_then(|e| e.as_ref()) {
            Some(e) => e.point.clone(),
            None => {
                let [x, y] = self.approx(i);
                Point::from_f64(x, y).expect("stored f64 coordinates are finite")
            }
        }
    }

    /// Homogeneous integer coordinates of point `i`.
    pub fn homogeneous(&self, i: u32) -> Homogeneous {
        match self.exact.get(i as usize).and_then(|e| e.as_ref()) {
            Some(e) => e.hom.clone(),
            None => Homogeneous::of_f64(self.approx(i)).expect("stored f64 coordinates are finite"),
        }
    }

    /// Exact coordinate equality of two points.
    pub fn same(&self, a: u32, b: u32) -> bool {
        if self.is_f64(a) && self.is_f64(b) {
            return self.approx(a) == self.approx(b);
        }
        self.point(a) == self.point(b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The count of wild points follows pushes, moves and truncation, and
    /// only coordinates outside {0} ∪ [2^-48, 2^99] (or rounded points)
    /// are wild.
    #[test]
    fn all_tame_tracks_every_change_of_the_set() {
        let mut s = PointSet::from_f64(&[[0.5, 0.0], [-3.0, 2f64.powi(-48)]]).unwrap();
        assert!(s.all_tame());
        s.push_f64(1e-20, 1.0).unwrap(); // 2^-66.4: exact and Fast, not tame
        assert!(!s.all_tame() && s.all_fast());
        s.set(2, Point::from_f64(0.25, 2f64.powi(99)).unwrap())
            .unwrap();
        assert!(s.all_tame());
        s.set(2, Point::from_f64(0.25, 2f64.powi(100)).unwrap())
            .unwrap();
        assert!(!s.all_tame());
        s.truncate(2);
        assert!(s.all_tame());
        let third = Point::new(Rational::from((1, 3)), Rational::from(0));
        s.push(third).unwrap(); // rounded
        assert!(!s.all_tame());
        assert!(!s.permuted(&[2, 0, 1]).all_tame());
        s.truncate(2);
        assert!(s.permuted(&[1, 0]).all_tame());
    }

    /// Differences of tame coordinates are 0 or of magnitude in
    /// [2^-100, 2^100], at the extremes of the range too.
    #[test]
    fn differences_of_tame_coordinates_stay_in_range() {
        let lo = 2f64.powi(-48);
        let hi = 2f64.powi(99);
        let ulp = |x: f64| f64::from_bits(x.to_bits() + 1) - x;
        let edge = [
            0.0,
            lo,
            lo + ulp(lo),
            1.0,
            hi,
            f64::from_bits(hi.to_bits() - 1),
        ];
        for &a in &edge {
            for &b in &edge {
                for (x, y) in [(a, b), (-a, b), (a, -b)] {
                    assert!(tame_coordinate(x) && tame_coordinate(y));
                    let d = (x - y).abs();
                    assert!(
                        d == 0.0 || (2f64.powi(-100)..=2f64.powi(100)).contains(&d),
                        "{x} {y}"
                    );
                }
            }
        }
        assert!(!tame_coordinate(f64::from_bits(lo.to_bits() - 1)));
        assert!(!tame_coordinate(f64::from_bits(hi.to_bits() + 1)));
    }
}
