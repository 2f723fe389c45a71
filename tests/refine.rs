//! The thesis's iterative refinements: exact skinny decisions, exact
//! counts per iteration (Euler's formula), outputs that read back exactly.

mod common;

use common::{q, uniform};
use rug::Rational;
use sadr::geom::{Point, PointSet};
use sadr::io::triangle::{parse_ele, parse_node, write_ele, write_node};
use sadr::mesh::Triangulation;
use sadr::refine::iterative::{
    quadrangulate, refine_insert, refine_quad, CcVariant, Mesh, Steiner,
};
use sadr::refine::AngleBound;

fn pt(x: &str, y: &str) -> Point {
    Point::new(q(x), q(y))
}

#[test]
fn angle_bound_is_exact_next_to_thirty_degrees() {
    let b = AngleBound::new(30.0).expect("bound");
    // tan 30° = 1/√3 = 0.57735026918962576450914878050195745564760175127...
    let below = pt("1", "0.5773502691896257645091487805");
    let above = pt("1", "0.5773502691896257645091487806");
    let (o, x) = (pt("0", "0"), pt("1", "0"));
    assert!(b.angle_below(&o, &x, &below), "atan(y) < 30° by 1e-28");
    assert!(!b.angle_below(&o, &x, &above), "atan(y) > 30° by 1e-28");
    // The right isosceles triangle: 45°, 45°, 90°.
    let tri = [pt("0", "0"), pt("1", "0"), pt("0", "1")];
    let r = [&tri[0], &tri[1], &tri[2]];
    assert!(AngleBound::new(45.5).expect("b").skinny(r));
    assert!(!AngleBound::new(44.5).expect("b").skinny(r));
    assert!(AngleBound::new(0.0).is_none() && AngleBound::new(90.0).is_none());
}

fn hull_size(m: &Mesh) -> usize {
    let t =
        Triangulation::new(PointSet::from_points(m.points.clone()).expect("points")).expect("dt");
    t.hull().len()
}

#[test]
fn cg_refinement_adds_one_point_per_triangle() {
    let pts = uniform(10, 3, 10.0, 0.0);
    let bound = AngleBound::new(20.0).expect("bound");
    let (mesh, rows) = refine_insert(pts, 3, &bound, None, Steiner::Exact, |_| {}).expect("refine");
    for w in rows.windows(2) {
        // Centroids are strictly inside their triangles: all distinct, no
        // hull change, so n' = n + t and t' = 2n' - 2 - h.
        assert_eq!(w[1].points, w[0].points + w[0].triangles);
    }
    let h = hull_size(&mesh);
    for r in &rows {
        assert_eq!(r.triangles, 2 * r.points - 2 - h);
    }
    let last = rows.last().expect("rows");
    assert_eq!(last.skinny, mesh.skinny(&bound));
    assert_eq!(rows[0].points, 10);
}

#[test]
fn quadrangulation_multiplies_triangles_by_six() {
    let pts = uniform(12, 8, 1.0, 0.0);
    let bound = AngleBound::new(20.0).expect("bound");
    let (mesh, rows) = refine_quad(pts, 2, &bound, Steiner::Rounded, |_| {}).expect("refine");
    for w in rows.windows(2) {
        assert_eq!(w[1].triangles, 6 * w[0].triangles);
        // V' = V + E + F with E = (3F + h)/2 (h boundary edges, unchanged in number ×2).
    }
    // Every triangle counter-clockwise and the result a valid triangulation.
    let t = Triangulation::from_triangles(
        PointSet::from_points(mesh.points.clone()).expect("p"),
        &mesh.triangles,
    )
    .expect("valid");
    assert_eq!(t.triangles().count(), mesh.triangles.len());
    // One round by hand on a single triangle: 3 + 3 midpoints + 1 centroid.
    let one = Mesh {
        points: vec![pt("0", "0"), pt("6", "0"), pt("0", "6")],
        triangles: vec![[0, 1, 2]],
    };
    let m = quadrangulate(&one, Steiner::Exact);
    assert_eq!(m.points.len(), 7);
    assert_eq!(m.triangles.len(), 6);
    assert!(
        m.points.contains(&pt("2", "2"))
            && m.points.contains(&pt("3", "3"))
            && m.points.contains(&pt("3", "0"))
    );
}

#[test]
fn cc_refinement_inserts_inside_the_hull_and_stays_delaunay() {
    let pts = uniform(30, 4, 1.0, 0.0);
    let bound = AngleBound::new(25.0).expect("bound");
    for v in [CcVariant::All, CcVariant::Interior, CcVariant::Skinny] {
        let (mesh, rows) = refine_insert(pts.clone(), 3, &bound, Some(v), Steiner::Rounded, |_| {})
            .expect("refine");
        let t =
            Triangulation::new(PointSet::from_points(mesh.points.clone()).expect("p")).expect("dt");
        t.check_delaunay().expect("Delaunay");
        // Inserted points never change the hull: it is the input's.
        let t0 = Triangulation::new(PointSet::from_points(pts.clone()).expect("p")).expect("dt");
        let hull = |t: &Triangulation| {
            let mut h: Vec<Point> = t.hull().into_iter().map(|i| t.points().point(i)).collect();
            h.sort_by(|a, b| a.x.cmp(&b.x).then(a.y.cmp(&b.y)));
            h
        };
        assert_eq!(hull(&t), hull(&t0), "{v:?}");
        assert!(rows.windows(2).all(|w| w[1].points >= w[0].points));
        if v == CcVariant::All {
            assert!(rows[1].points > rows[0].points);
        }
    }
}

#[test]
fn refined_meshes_read_back_exactly() {
    let pts = uniform(8, 5, 1.0, 0.0);
    let bound = AngleBound::new(20.0).expect("bound");
    let (mesh, _) = refine_insert(pts, 2, &bound, None, Steiner::Exact, |_| {}).expect("refine");
    // Exact centroids are thirds: not f64, written as p/q, read back identical.
    assert!(mesh.points.iter().any(|p| p.x.denom().is_divisible_u(3)));
    let node = write_node(&mesh.points, 0);
    let back = parse_node("mesh.node", &node).expect("node");
    assert_eq!(back.points, mesh.points);
    let ele = write_ele(&mesh.triangles, 0);
    assert_eq!(
        parse_ele("mesh.ele", &ele, mesh.points.len(), 0).expect("ele"),
        mesh.triangles
    );
    let _ = Rational::new();
}
