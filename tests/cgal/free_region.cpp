// CGAL reference for sadr's free-region fixtures (a measurement program:
// its constraints are derived here from CGAL's own Delaunay triangulation,
// independently of sadr).
//
// Reads "n" then n lines "x y" (exact rationals) on stdin. For every
// interior node P (not on the hull, no neighbour on the hull) whose lateral
// triples are never collinear: intersects the lateral discs of convex
// link vertices, subtracts the lateral discs of reflex ones and every radial
// disc (Gps_circle_segment_traits_2, exact), locates P, and writes the
// vertices of P's face (points where the supporting curve changes) and the
// number of faces. Build (about a minute, 1.5 GB):
//   g++ -O2 -std=c++17 free_region.cpp -o free_region -lgmp -lmpfr
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Gps_circle_segment_traits_2.h>
#include <CGAL/General_polygon_set_2.h>
#include <CGAL/version.h>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
typedef CGAL::Triangulation_vertex_base_with_info_2<unsigned, K> Vb;
typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
typedef CGAL::Delaunay_triangulation_2<K, Tds> DT;
typedef CGAL::Gps_circle_segment_traits_2<K> Traits;
typedef CGAL::General_polygon_set_2<Traits> Polygon_set;
typedef Traits::Polygon_2 Polygon_2;
typedef Traits::Polygon_with_holes_2 Polygon_with_holes_2;
typedef Traits::Curve_2 Curve_2;
typedef Traits::X_monotone_curve_2 X_monotone_curve_2;
typedef Traits::Point_2 OPoint;

static std::string q(const K::FT& v) {
  std::ostringstream s;
  s << '"' << CGAL::exact(v) << '"';
  return s.str();
}

static std::string coord(const Traits::CoordNT& c) {
  std::ostringstream s;
  s << "{\"a\": " << q(c.a0()) << ", \"b\": " << q(c.a1()) << ", \"d\": " << q(c.root()) << "}";
  return s.str();
}

static Polygon_2 disc(const K::Point_2& a, const K::Point_2& b, const K::Point_2& c) {
  K::Circle_2 raw(a, b, c);
  K::Circle_2 circle(raw.center(), raw.squared_radius(), CGAL::COUNTERCLOCKWISE);
  Traits traits;
  std::vector<boost::variant<OPoint, X_monotone_curve_2>> parts;
  traits.make_x_monotone_2_object()(Curve_2(circle), std::back_inserter(parts));
  Polygon_2 pgn;
  for (auto& p : parts) pgn.push_back(boost::get<X_monotone_curve_2>(p));
  return pgn;
}

int main() {
  std::size_t n;
  if (!(std::cin >> n)) return 2;
  std::vector<std::pair<K::Point_2, unsigned>> pts;
  for (std::size_t i = 0; i < n; ++i) {
    std::string xs, ys;
    if (!(std::cin >> xs >> ys)) return 2;
    typedef K::FT::ET ET;
    pts.emplace_back(K::Point_2(K::FT(ET(xs)), K::FT(ET(ys))), unsigned(i));
  }
  DT dt;
  for (auto& p : pts) {
    std::size_t before = dt.number_of_vertices();
    auto v = dt.insert(p.first);
    if (dt.number_of_vertices() > before) v->info() = p.second;
  }
  std::cout << "{\"generator\": \"tests/cgal/free_region.cpp\", \"cgal\": \"" << CGAL_VERSION_STR
            << "\", \"semantics\": \"regularised; laterals of convex link vertices intersected, of reflex ones and radial discs subtracted\",\n\"nodes\": [";
  bool first_node = true;
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    std::vector<DT::Vertex_handle> link;
    auto c = dt.incident_vertices(v), done = c;
    bool interior = true;
    do {
      if (dt.is_infinite(c)) interior = false;
      link.push_back(c);
    } while (++c != done);
    if (!interior) continue;
    for (auto& w : link) {
      auto cc = dt.incident_vertices(w), d2 = cc;
      do {
        if (dt.is_infinite(cc)) interior = false;
      } while (++cc != d2);
    }
    if (!interior) continue;
    std::size_t k = link.size();
    bool collinear = false;
    std::vector<Polygon_2> plus, minus;
    for (std::size_t j = 0; j < k; ++j) {
      const K::Point_2 &a = link[(j + k - 1) % k]->point(), &b = link[j]->point(), &cpt = link[(j + 1) % k]->point();
      CGAL::Orientation o = CGAL::orientation(a, b, cpt);
      if (o == CGAL::COLLINEAR) { collinear = true; break; }
      (o == CGAL::LEFT_TURN ? plus : minus).push_back(disc(a, b, cpt));
    }
    if (collinear || plus.empty()) continue;
    for (std::size_t j = 0; j < k; ++j) {
      // The face (v, link[j], link[j+1]) and the vertex across its edge link[j] link[j+1].
      DT::Face_handle f;
      int i;
      if (!dt.is_face(v, link[j], link[(j + 1) % k], f)) continue;
      i = f->index(v);
      auto w = dt.mirror_vertex(f, i);
      minus.push_back(disc(link[(j + 1) % k]->point(), link[j]->point(), w->point()));
    }
    Polygon_set s(plus[0]);
    for (std::size_t j = 1; j < plus.size(); ++j) s.intersection(plus[j]);
    for (auto& m : minus) s.difference(m);
    OPoint p(v->point().x(), v->point().y());
    Polygon_with_holes_2 face;
    if (s.oriented_side(p) != CGAL::ON_POSITIVE_SIDE || !s.locate(p, face)) continue;
    std::vector<X_monotone_curve_2> cv(face.outer_boundary().curves_begin(), face.outer_boundary().curves_end());
    std::cout << (first_node ? "" : ",\n") << "{\"node\": " << v->info() << ", \"components\": " << s.number_of_polygons_with_holes()
              << ", \"holes\": " << std::distance(face.holes_begin(), face.holes_end()) << ", \"vertices\": [";
    first_node = false;
    bool first = true;
    for (std::size_t j = 0; j < cv.size(); ++j) {
      const X_monotone_curve_2& prev = cv[(j + cv.size() - 1) % cv.size()];
      if (cv.size() > 1 && prev.has_same_supporting_curve(cv[j])) continue;
      const OPoint& s0 = cv[j].source();
      std::cout << (first ? "" : ", ") << "[" << coord(s0.x()) << ", " << coord(s0.y()) << "]";
      first = false;
    }
    std::cout << "]}";
  }
  std::cout << "]}\n";
  return 0;
}
