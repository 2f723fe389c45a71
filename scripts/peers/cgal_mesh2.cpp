// CGAL Mesh_2 on the refinement benchmark domain (the unit square with the
// hole [0.4, 0.6]^2): Delaunay_mesh_size_criteria_2 with shape bound
// sin^2(angle) and edge-length bound S (S = the edge of an equilateral
// triangle of the area bound). Prints {"peer", "seconds", "vertices",
// "triangles"} (triangles in the domain).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <list>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Triangulation_vertex_base_2<K> Vb;
typedef CGAL::Delaunay_mesh_face_base_2<K> Fb;
typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
typedef CGAL::Constrained_Delaunay_triangulation_2<K, Tds> CDT;
typedef CGAL::Delaunay_mesh_size_criteria_2<CDT> Criteria;
typedef CDT::Point Point;

int main(int argc, char** argv) {
  double area = argc > 1 ? std::atof(argv[1]) : 1.5e-6;
  double angle = argc > 2 ? std::atof(argv[2]) : 30.0;
  bool lshape = argc > 3 && std::string(argv[3]) == "l-shape";
  auto start = std::chrono::steady_clock::now();
  CDT cdt;
  auto ring = [&](double lo, double hi) {
    auto a = cdt.insert(Point(lo, lo)), b = cdt.insert(Point(hi, lo));
    auto c = cdt.insert(Point(hi, hi)), d = cdt.insert(Point(lo, hi));
    cdt.insert_constraint(a, b); cdt.insert_constraint(b, c);
    cdt.insert_constraint(c, d); cdt.insert_constraint(d, a);
  };
  std::list<Point> seeds;
  if (lshape) {
    double xy[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    CDT::Vertex_handle h[6];
    for (int k = 0; k < 6; ++k) h[k] = cdt.insert(Point(xy[k][0], xy[k][1]));
    for (int k = 0; k < 6; ++k) cdt.insert_constraint(h[k], h[(k + 1) % 6]);
  } else {
    ring(0.0, 1.0);
    ring(0.4, 0.6);
    seeds.push_back(Point(0.5, 0.5));
  }
  double s = std::sqrt(4.0 * area / std::sqrt(3.0));
  double b = std::pow(std::sin(angle * M_PI / 180.0), 2);
  // Seeds mark holes (none for the L-shape: then the bounded faces are meshed).
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(b, s), false);
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t in = 0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->is_in_domain()) ++in;
  std::printf("{\"peer\": \"cgal-mesh2\", \"seconds\": %.4f, \"vertices\": %zu, \"triangles\": %zu}\n", secs, cdt.number_of_vertices(), in);
}
