//! The constraints on a node's position (DESIGN.md §2).
//!
//! Node P with neighbours v_0..v_{k-1} counter-clockwise and triangles
//! t_j = (P, v_j, v_{j+1}). Moving P to q keeps the triangulation a valid
//! Delaunay triangulation with the same combinatorics exactly when, strictly:
//!
//! | constraint | protects | g(q) > 0 with g = |
//! |---|---|---|
//! | lateral L_j | spoke P–v_j locally Delaunay | incircle(v_{j-1}, v_j, v_{j+1}, q) |
//! | radial R_j | limit edge v_j v_{j+1} locally Delaunay (far vertex w_j) | -incircle(v_{j+1}, v_j, w_j, q) |
//! | hull edge | limit edge on the hull keeps P inside | orient(v_j, v_{j+1}, q) |
//! | orientation | t_j stays counter-clockwise | orient(v_j, v_{j+1}, q) |
//! | convexity | a hull node's hull stays convex at a, P, b | orient(a', a, q), orient(b, a, q), orient(b, b', q) |
//!
//! Lateral: the spoke P–v_j is locally Delaunay iff v_{j+1} is not inside
//! the circle (P, v_{j-1}, v_j), i.e. incircle(P, v_{j-1}, v_j, v_{j+1}) < 0;
//! moving P to the last place is a cyclic shift of four arguments (odd), so
//! the condition is incircle(v_{j-1}, v_j, v_{j+1}, P) > 0, whatever the
//! orientation of the triple. Its |q|² coefficient is -orient(v_{j-1}, v_j,
//! v_{j+1}): a disc when v_j is convex in the link, the complement of a
//! disc when v_j is reflex (not the disc the thesis intersects), a
//! half-plane when the triple is collinear. `proofs/free-region.md`.

#![warn(missing_docs)]

use crate::geom::gcircle::{GCircle, Shape};
use crate::geom::region::Curve;
use crate::mesh::dcel::GHOST;
use crate::mesh::Triangulation;
use rug::Integer;

/// Where a node is, which decides its constraint family.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NodeKind {
    /// Neither P nor any neighbour is on the convex hull (the thesis's internal nodes).
    Interior,
    /// P is not on the hull but a neighbour is.
    HullAdjacent,
    /// P is a convex-hull vertex.
    Hull,
}

impl NodeKind {
    /// The name the JSON uses.
    pub fn name(self) -> &'static str {
        match self {
            NodeKind::Interior => "interior",
            NodeKind::HullAdjacent => "hull_adjacent",
            NodeKind::Hull => "hull",
        }
    }
}

/// What a constraint protects (the module's table).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConstraintType {
    /// A spoke P–v_j stays locally Delaunay.
    Lateral,
    /// A limit edge v_j v_{j+1} stays locally Delaunay.
    Radial,
    /// P stays inside a limit edge on the hull.
    HullEdge,
    /// A triangle of the star stays counter-clockwise.
    Orientation,
    /// A hull node's hull stays convex.
    Convexity,
}

impl ConstraintType {
    /// The name the JSON uses (`free-region --json`'s "type").
    pub fn name(self) -> &'static str {
        match self {
            ConstraintType::Lateral => "lateral",
            ConstraintType::Radial => "radial",
            ConstraintType::HullEdge => "hull_edge",
            ConstraintType::Orientation => "orientation",
            ConstraintType::Convexity => "convexity",
        }
    }
}

/// One constraint: g > 0, with the input points its curve passes through.
#[derive(Clone, Debug)]
pub struct Constraint {
    /// What it protects.
    pub ty: ConstraintType,
    /// The input points its curve passes through.
    pub through: Vec<u32>,
    /// Its exact curve: the constraint holds where g > 0.
    pub g: GCircle,
    /// Types of identical constraints merged into this one.
    pub merged: Vec<ConstraintType>,
}

impl Constraint {
    /// Where it holds: a disc, a disc's complement or a half-plane.
    pub fn shape(&self) -> Shape {
        self.g.shape()
    }
}

/// A node and its link.
#[derive(Clone, Debug)]
pub struct Neighbourhood {
    /// The node.
    pub node: u32,
    /// Where it is.
    pub kind: NodeKind,
    /// Neighbours counter-clockwise; for a hull node from the hull
    /// neighbour after P (b) round to the one before P (a).
    pub link: Vec<u32>,
    /// Whether the link is a closed cycle (P not on the hull).
    pub closed: bool,
}

fn on_hull(t: &Triangulation, v: u32) -> bool {
    let d = t.dcel();
    d.outgoing(v).any(|e| d.dest(e) == GHOST)
}

/// The neighbourhood of vertex `p`; `None` if p is not a vertex.
pub fn neighbourhood(t: &Triangulation, p: u32) -> Option<Neighbourhood> {
    if !t.is_vertex(p) {
        return None;
    }
    let mut link = t.neighbours(p);
    let closed = !link.contains(&GHOST);
    if !closed {
        let g = link.iter().position(|&v| v == GHOST).unwrap_or(0);
        link.rotate_left(g + 1);
        link.pop();
    }
    let kind = if !closed {
        NodeKind::Hull
    } else if link.iter().any(|&v| on_hull(t, v)) {
        NodeKind::HullAdjacent
    } else {
        NodeKind::Interior
    };
    Some(Neighbourhood {
        node: p,
        kind,
        link,
        closed,
    })
}

impl Neighbourhood {
    /// The limit edges (v_j, v_{j+1}) of the real triangles t_j.
    pub fn limit_edges(&self) -> Vec<(u32, u32)> {
        let k = self.link.len();
        let m = if self.closed { k } else { k.saturating_sub(1) };
        (0..m)
            .map(|j| (self.link[j], self.link[(j + 1) % k]))
            .collect()
    }

    /// The interior spokes P–v_j with their neighbours: (v_{j-1}, v_j, v_{j+1}).
    pub fn spoke_triples(&self) -> Vec<[u32; 3]> {
        let k = self.link.len();
        if self.closed {
            (0..k)
                .map(|j| {
                    [
                        self.link[(j + k - 1) % k],
                        self.link[j],
                        self.link[(j + 1) % k],
                    ]
                })
                .collect()
        } else {
            (1..k.saturating_sub(1))
                .map(|j| [self.link[j - 1], self.link[j], self.link[j + 1]])
                .collect()
        }
    }
}

/// The most neighbours [`closed_star`] takes.
pub const MAX_STAR: usize = 32;

/// A node's closed link from one walk round its star, without allocation:
/// the link x_0..x_{k-1} counter-clockwise (as [`neighbourhood`] lists
/// it) and, across each limit edge x_j x_{j+1}, the far vertex w_j (dest
/// of next of the twin of the edge; the ghost next to the hull).
pub struct ClosedStar {
    /// The degree (how many of `link` and `far` are set).
    pub k: usize,
    /// The link, counter-clockwise.
    pub link: [u32; MAX_STAR],
    /// The far vertex across each limit edge.
    pub far: [u32; MAX_STAR],
}

/// The closed star of `v`; `None` for hull nodes, non-vertices and degree
/// above [`MAX_STAR`].
pub fn closed_star(t: &Triangulation, v: u32) -> Option<ClosedStar> {
    use crate::mesh::dcel::next;
    if !t.is_vertex(v) {
        return None;
    }
    let d = t.dcel();
    let mut s = ClosedStar {
        k: 0,
        link: [0; MAX_STAR],
        far: [0; MAX_STAR],
    };
    for e in d.outgoing(v) {
        let x = d.dest(e);
        if s.k == MAX_STAR || x == GHOST {
            return None;
        }
        s.link[s.k] = x;
        s.far[s.k] = d.dest(next(d.twin(next(e))));
        s.k += 1;
    }
    Some(s)
}

/// Radial triangles (thesis def. 3.2): across each limit edge v_j v_{j+1},
/// the triangle (v_{j+1}, v_j, w_j) away from P (hull edges have none).
pub fn radial_triangles(t: &Triangulation, nb: &Neighbourhood) -> Vec<[u32; 3]> {
    nb.limit_edges()
        .into_iter()
        .filter_map(|(a, b)| {
            let w = t.apex(b, a).unwrap_or(GHOST);
            (w != GHOST).then_some([b, a, w])
        })
        .collect()
}

/// Lateral triangles (thesis def. 3.3): flipping the spoke P–v_j gives
/// (v_{j-1}, v_j, v_{j+1}) away from P.
pub fn lateral_triangles(nb: &Neighbourhood) -> Vec<[u32; 3]> {
    nb.spoke_triples()
}

/// Where a constraint comes from: its type and the input points its curve
/// passes through: three for a circle (g = incircle(p1, p2, p3, q), negated
/// for a radial constraint), two for a line (g = orient(p1, p2, q)).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Source {
    /// What the constraint protects.
    pub ty: ConstraintType,
    /// The input points its curve passes through.
    pub through: Vec<u32>,
}

/// A source's coefficients from its f64 points, exactly: incircle (negated
/// for a radial constraint) or orient, a positive multiple of the
/// primitive form (`GCircle::incircle_raw_f64`, `orient_raw_f64`).
pub fn raw_coefficients(ty: ConstraintType, p: &[[f64; 2]]) -> Option<[Integer; 4]> {
    match *p {
        [a, b, c] => {
            let h = GCircle::incircle_raw_f64([a, b, c])?;
            Some(if ty == ConstraintType::Radial {
                h.map(|x| -x)
            } else {
                h
            })
        }
        [a, b] => GCircle::orient_raw_f64([a, b]),
        _ => None,
    }
}

/// The constraints of a node, before their coefficients are computed (in
/// the order of the table above; duplicates not yet merged).
pub fn sources(t: &Triangulation, nb: &Neighbourhood) -> Vec<Source> {
    let mut out: Vec<Source> = lateral_triangles(nb)
        .into_iter()
        .map(|tr| Source {
            ty: ConstraintType::Lateral,
            through: tr.to_vec(),
        })
        .collect();
    for (a, b) in nb.limit_edges() {
        let w = t.apex(b, a).unwrap_or(GHOST);
        out.push(if w == GHOST {
            Source {
                ty: ConstraintType::HullEdge,
                through: vec![a, b],
            }
        } else {
            Source {
                ty: ConstraintType::Radial,
                through: vec![b, a, w],
            }
        });
    }
    out.extend(nb.limit_edges().into_iter().map(|(a, b)| Source {
        ty: ConstraintType::Orientation,
        through: vec![a, b],
    }));
    if !nb.closed && nb.link.len() >= 2 {
        // Hull a → P → b (counter-clockwise); a' before a, b' after b.
        let (b, a) = (nb.link[0], nb.link[nb.link.len() - 1]);
        let ghost_neighbour = |v: u32, step: usize| -> u32 {
            let n = t.neighbours(v);
            let g = n.iter().position(|&x| x == GHOST).unwrap_or(0);
            n[(g + step) % n.len()]
        };
        let (a1, b1) = (
            ghost_neighbour(a, t.neighbours(a).len() - 1),
            ghost_neighbour(b, 1),
        );
        for through in [vec![b, a], vec![a1, a], vec![b, b1]] {
            out.push(Source {
                ty: ConstraintType::Convexity,
                through,
            });
        }
    }
    out
}

/// All constraints of the node, identical ones merged.
pub fn constraints(t: &Triangulation, nb: &Neighbourhood) -> Vec<Constraint> {
    constraints_of(t, &sources(t, nb)).0
}

/// The constraints of these sources, identical ones merged, and for each
/// source the constraint it became or was merged into (`None` for a
/// source with no curve).
pub fn constraints_of(t: &Triangulation, srcs: &[Source]) -> (Vec<Constraint>, Vec<Option<usize>>) {
    let pts = t.points();
    let h = |v: u32| pts.homogeneous(v);
    let mut out: Vec<Constraint> = Vec::new();
    let mut of_source = Vec::with_capacity(srcs.len());
    for src in srcs {
        let f64s = src.through.iter().all(|&v| pts.is_f64(v));
        let g = match *src.through.as_slice() {
            [a, b, c] => {
                let g = if f64s {
                    GCircle::incircle_of_f64([pts.approx(a), pts.approx(b), pts.approx(c)])
                } else {
                    GCircle::incircle_of(&h(a), &h(b), &h(c))
                };
                if src.ty == ConstraintType::Radial {
                    g.map(|g| g.negated())
                } else {
                    g
                }
            }
            [a, b] if f64s => GCircle::orient_of_f64([pts.approx(a), pts.approx(b)]),
            [a, b] => GCircle::orient_of(&h(a), &h(b)),
            _ => None,
        };
        let Some(g) = g else {
            of_source.push(None);
            continue;
        };
        if let Some(at) = out.iter().position(|c| c.g == g) {
            out[at].merged.push(src.ty);
            of_source.push(Some(at));
        } else {
            of_source.push(Some(out.len()));
            out.push(Constraint {
                ty: src.ty,
                through: src.through.clone(),
                g,
                merged: Vec::new(),
            });
        }
    }
    (out, of_source)
}

/// The curves of some constraints, with the input points they pass through.
pub fn curves(t: &Triangulation, cs: &[&Constraint]) -> Vec<Curve> {
    cs.iter()
        .map(|c| {
            let known: Vec<_> = c.through.iter().map(|&v| t.points().point(v)).collect();
            Curve {
                g: c.g.clone(),
                anchor: known[0].clone(),
                known,
            }
        })
        .collect()
}
