//! A node's constraints and distances computed a second way, for tests
//! that must be able to catch a wrong ρ or a wrong clearance: straight from
//! the table of `DESIGN.md` (lateral, radial, hull edge, orientation and,
//! at a hull node, convexity), on the triangulation's neighbour lists and
//! hull only, with rational determinants for the signs and 300-bit MPFR
//! for the distances (s - r² and the line values exact, so nothing
//! cancels). None of sadr's constraint or radius code is used.

use rug::{Float, Rational};
use sadr::geom::Point;
use sadr::mesh::dcel::GHOST;
use sadr::mesh::Triangulation;

/// Working precision of the distances: far beyond the 2^-50 of what sadr
/// prints, so a wrong last bit there shows.
pub const BITS: u32 = 300;

/// One constraint: the generalized circle through `through` (a circle
/// through three points, a line when they are collinear, the line through
/// two), and the function that must be positive at an admissible q.
#[derive(Clone, Debug)]
pub struct Independent {
    pub name: &'static str,
    pub through: Vec<Point>,
    /// `incircle(through, q)` with this sign (±1) or `orient(through, q)`.
    pub sign: i32,
}

fn orient(a: &Point, b: &Point, c: &Point) -> Rational {
    let (ux, uy) = (Rational::from(&b.x - &a.x), Rational::from(&b.y - &a.y));
    let (vx, vy) = (Rational::from(&c.x - &a.x), Rational::from(&c.y - &a.y));
    ux * vy - uy * vx
}

/// The 4×4 lifted determinant, > 0 when d is inside the counter-clockwise
/// circle through a, b, c.
fn incircle(a: &Point, b: &Point, c: &Point, d: &Point) -> Rational {
    let row = |p: &Point| {
        let (x, y) = (Rational::from(&p.x - &d.x), Rational::from(&p.y - &d.y));
        let l = Rational::from(&x * &x) + Rational::from(&y * &y);
        (x, y, l)
    };
    let (ax, ay, al) = row(a);
    let (bx, by, bl) = row(b);
    let (cx, cy, cl) = row(c);
    let m = |p: &Rational, q: &Rational, r: &Rational, s: &Rational| {
        Rational::from(p * s) - Rational::from(q * r)
    };
    Rational::from(&ax * &m(&by, &bl, &cy, &cl)) - Rational::from(&ay * &m(&bx, &bl, &cx, &cl))
        + Rational::from(&al * &m(&bx, &by, &cx, &cy))
}

impl Independent {
    /// The constraint's function at q (its sign decides; exact).
    pub fn value(&self, q: &Point) -> Rational {
        let t = &self.through;
        let v = if t.len() == 3 {
            incircle(&t[0], &t[1], &t[2], q)
        } else {
            orient(&t[0], &t[1], q)
        };
        v * self.sign
    }

    /// The line through the constraint's points, when it is one: its two
    /// ends.
    fn line(&self) -> Option<(&Point, &Point)> {
        let t = &self.through;
        match t.len() {
            2 => Some((&t[0], &t[1])),
            _ if orient(&t[0], &t[1], &t[2]) == 0 => Some((&t[0], &t[2])),
            _ => None,
        }
    }

    /// The distance from z to the curve and the unit direction from z to
    /// its nearest point, in `BITS`-bit MPFR.
    pub fn distance(&self, z: &Point) -> (Float, [Float; 2]) {
        let f = |r: &Rational| Float::with_val(BITS, r);
        if let Some((a, b)) = self.line() {
            // |orient(a, b, z)| / |b - a|, towards the foot of the
            // perpendicular: the normal (-(b-a)_y, (b-a)_x) points to the
            // left, where orient > 0.
            let (dx, dy) = (Rational::from(&b.x - &a.x), Rational::from(&b.y - &a.y));
            let o = orient(a, b, z);
            let len = f(&(Rational::from(&dx * &dx) + Rational::from(&dy * &dy))).sqrt();
            let side = if o > 0 { -1 } else { 1 };
            let u = [-f(&dy) / &len * side, f(&dx) / &len * side];
            return (f(&o).abs() / len, u);
        }
        // Circle: centre c, s = |z - c|², r²; distance |s - r²| / (√s + r),
        // from z towards the centre when z is outside, away when inside.
        let (r2, [ox, oy], _) = self.circle();
        let (ex, ey) = (Rational::from(&z.x - &ox), Rational::from(&z.y - &oy));
        let s = Rational::from(&ex * &ex) + Rational::from(&ey * &ey);
        let (rs, rr) = (f(&s).sqrt(), f(&r2).sqrt());
        let dist = f(&Rational::from(&s - &r2)).abs() / (rs.clone() + &rr);
        let toward = if s > r2 { -1 } else { 1 };
        let u = [f(&ex) / &rs * toward, f(&ey) / &rs * toward];
        (dist, u)
    }

    /// The circle through three non-collinear points: r², its exact
    /// centre, and r in MPFR.
    fn circle(&self) -> (Rational, [Rational; 2], Float) {
        let [a, b, p3] = [&self.through[0], &self.through[1], &self.through[2]];
        let (bx, by) = (Rational::from(&b.x - &a.x), Rational::from(&b.y - &a.y));
        let (cx, cy) = (Rational::from(&p3.x - &a.x), Rational::from(&p3.y - &a.y));
        let d = (Rational::from(&bx * &cy) - Rational::from(&by * &cx)) * 2u32;
        let (lb, lc) = (
            Rational::from(&bx * &bx) + Rational::from(&by * &by),
            Rational::from(&cx * &cx) + Rational::from(&cy * &cy),
        );
        let ux = (Rational::from(&cy * &lb) - Rational::from(&by * &lc)) / &d;
        let uy = (Rational::from(&bx * &lc) - Rational::from(&cx * &lb)) / &d;
        let r2 = Rational::from(&ux * &ux) + Rational::from(&uy * &uy);
        let r = Float::with_val(BITS, &r2).sqrt();
        (r2, [ux + &a.x, uy + &a.y], r)
    }
}

/// A constraint in f64, for searches that only propose points (every
/// answer they lead to is then decided with [`Independent`]).
pub enum Approx {
    /// Positive where σ·(r² - |z - o|²) > 0.
    Circle { o: [f64; 2], r: f64, sigma: f64 },
    /// Positive where σ·(b - a) × (z - a) > 0.
    Line {
        a: [f64; 2],
        b: [f64; 2],
        sigma: f64,
    },
}

impl Approx {
    pub fn positive(&self, z: [f64; 2]) -> bool {
        match *self {
            Approx::Circle { o, r, sigma } => {
                sigma * (r * r - ((z[0] - o[0]).powi(2) + (z[1] - o[1]).powi(2))) > 0.0
            }
            Approx::Line { a, b, sigma } => {
                sigma * ((b[0] - a[0]) * (z[1] - a[1]) - (b[1] - a[1]) * (z[0] - a[0])) > 0.0
            }
        }
    }

    pub fn distance(&self, z: [f64; 2]) -> f64 {
        match *self {
            Approx::Circle { o, r, .. } => ((z[0] - o[0]).hypot(z[1] - o[1]) - r).abs(),
            Approx::Line { a, b, .. } => {
                let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                ((dx * (z[1] - a[1]) - dy * (z[0] - a[0])) / dx.hypot(dy)).abs()
            }
        }
    }
}

impl Independent {
    /// The f64 approximation of the curve and its positive side.
    pub fn approx(&self) -> Approx {
        let t = &self.through;
        let sigma = f64::from(self.sign);
        if let Some((a, b)) = self.line() {
            // The positive side: the sign at a point left of a → b.
            let (dx, dy) = (Rational::from(&b.x - &a.x), Rational::from(&b.y - &a.y));
            let off = Point::new(Rational::from(&a.x - &dy), Rational::from(&a.y + &dx));
            let s = if self.value(&off) > 0 { 1.0 } else { -1.0 };
            return Approx::Line {
                a: a.approx(),
                b: b.approx(),
                sigma: s,
            };
        }
        let o = orient(&t[0], &t[1], &t[2]);
        let (_, c, r) = self.circle();
        Approx::Circle {
            o: [c[0].to_f64(), c[1].to_f64()],
            r: r.to_f64(),
            sigma: sigma * if o > 0 { 1.0 } else { -1.0 },
        }
    }
}

/// Every constraint of vertex `v` by the table: neighbours v_0..v_{k-1}
/// counter-clockwise (at a hull node rotated so that the outside comes
/// last: v_0 = b follows P on the hull, v_{m-1} = a precedes it).
pub fn constraints(t: &Triangulation, v: u32) -> Vec<Independent> {
    let p = |i: u32| t.points().point(i);
    let mut nb = t.neighbours(v);
    let hull_node = nb.contains(&GHOST);
    if let Some(g) = nb.iter().position(|&x| x == GHOST) {
        nb.rotate_left(g + 1);
        nb.pop();
    }
    let k = nb.len();
    let c = |name, through: Vec<u32>, sign| Independent {
        name,
        through: through.into_iter().map(p).collect(),
        sign,
    };
    let mut out = Vec::new();
    let links = if hull_node { k - 1 } else { k };
    for j in 0..k {
        let interior_spoke = !hull_node || (j > 0 && j + 1 < k);
        if interior_spoke {
            let (prev, next) = (nb[(j + k - 1) % k], nb[(j + 1) % k]);
            out.push(c("lateral", vec![prev, nb[j], next], 1));
        }
    }
    for j in 0..links {
        let (x, y) = (nb[j], nb[(j + 1) % k]);
        match t.apex(y, x) {
            Some(w) if w != GHOST => out.push(c("radial", vec![y, x, w], -1)),
            _ => out.push(c("hull edge", vec![x, y], 1)),
        }
        // orient(q, x, y) = orient(x, y, q).
        out.push(c("orientation", vec![x, y], 1));
    }
    if hull_node {
        let hull = t.hull();
        let h = hull.len();
        let at = hull
            .iter()
            .position(|&x| x == v)
            .expect("hull node on the hull");
        let (a, b) = (hull[(at + h - 1) % h], hull[(at + 1) % h]);
        let (a2, b2) = (hull[(at + h - 2) % h], hull[(at + 2) % h]);
        assert_eq!((a, b), (nb[k - 1], nb[0]), "hull neighbours");
        out.push(c("convexity", vec![a2, a], 1));
        out.push(c("convexity", vec![b, a], 1));
        out.push(c("convexity", vec![b, b2], 1));
    }
    out
}

/// The nearest constraint curve from z: its index, distance and the unit
/// direction to its nearest point.
pub fn nearest(cs: &[Independent], z: &Point) -> (usize, Float, [Float; 2]) {
    cs.iter()
        .enumerate()
        .map(|(i, c)| {
            let (d, u) = c.distance(z);
            (i, d, u)
        })
        .min_by(|x, y| x.1.partial_cmp(&y.1).expect("finite"))
        .expect("a constraint")
}

/// z + s·u rounded to a rational (exact from the MPFR values).
pub fn step(z: &Point, u: &[Float; 2], s: &Float) -> Point {
    let f = |r: &Rational| Float::with_val(BITS, r);
    let x = f(&z.x) + u[0].clone() * s;
    let y = f(&z.y) + u[1].clone() * s;
    Point::new(
        x.to_rational().expect("finite"),
        y.to_rational().expect("finite"),
    )
}
