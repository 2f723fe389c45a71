// CGAL reference for sadr's Delaunay fixtures.
//
// Reads "n" then n lines "x y" (exact rationals "p/q" or integers) on stdin;
// writes a JSON object with CGAL's Delaunay triangles (counter-clockwise,
// input indices) and, per triangle, the exact circumcentre and squared
// radius. Everything is computed over GMP rationals (Simple_cartesian<Gmpq>),
// so the output is exact. Build:
//   g++ -O2 -std=c++17 dt.cpp -o dt -lgmp -lmpfr
#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/version.h>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Simple_cartesian<CGAL::Gmpq> K;
typedef CGAL::Triangulation_vertex_base_with_info_2<unsigned, K> Vb;
typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
typedef CGAL::Delaunay_triangulation_2<K, Tds> DT;
typedef K::Point_2 Point;

static std::string q(const CGAL::Gmpq& v) {
  std::ostringstream s;
  s << '"' << v.numerator();
  if (v.denominator() != 1) s << '/' << v.denominator();
  s << '"';
  return s.str();
}

int main() {
  std::size_t n;
  if (!(std::cin >> n)) { std::cerr << "dt: expected a point count\n"; return 2; }
  std::vector<std::pair<Point, unsigned>> pts;
  pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::string xs, ys;
    if (!(std::cin >> xs >> ys)) { std::cerr << "dt: expected " << n << " points\n"; return 2; }
    CGAL::Gmpq x(xs), y(ys);
    pts.emplace_back(Point(x, y), static_cast<unsigned>(i));
  }
  DT dt;
  // Insert one by one, in input order, so that the info of a vertex is the
  // index of the first point at its position (Gmpq's string constructor
  // canonicalizes, so equal values compare equal).
  for (auto& p : pts) {
    std::size_t before = dt.number_of_vertices();
    auto v = dt.insert(p.first);
    if (dt.number_of_vertices() > before) v->info() = p.second;
  }
  std::cout << "{\"generator\": \"tests/cgal/dt.cpp\", \"cgal\": \"" << CGAL_VERSION_STR
            << "\", \"compiler\": \"g++ " << __VERSION__ << "\", \"kernel\": \"Simple_cartesian<Gmpq>\",\n";
  std::cout << "\"triangles\": [";
  bool first = true;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    std::cout << (first ? "" : ", ") << "[" << f->vertex(0)->info() << ", " << f->vertex(1)->info() << ", "
              << f->vertex(2)->info() << "]";
    first = false;
  }
  std::cout << "],\n\"circumcircles\": [";
  first = true;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    const Point &a = f->vertex(0)->point(), &b = f->vertex(1)->point(), &c = f->vertex(2)->point();
    Point o = CGAL::circumcenter(a, b, c);
    CGAL::Gmpq r2 = CGAL::squared_radius(a, b, c);
    std::cout << (first ? "" : ",\n  ") << "{\"triangle\": [" << f->vertex(0)->info() << ", "
              << f->vertex(1)->info() << ", " << f->vertex(2)->info() << "], \"center\": [" << q(o.x()) << ", "
              << q(o.y()) << "], \"squared_radius\": " << q(r2) << "}";
    first = false;
  }
  std::cout << "]}\n";
  return 0;
}
