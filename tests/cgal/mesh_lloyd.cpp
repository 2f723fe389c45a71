// CGAL reference for sadr's quality meshing: meshes a Triangle .poly domain
// with CGAL Mesh_2 (Delaunay refinement, aspect bound 0.125, i.e. a minimum
// angle of about 20.7 degrees, and edge-length bound sqrt(2 * MAX_AREA)),
// then optionally smooths it with CGAL's Lloyd optimizer, and writes the
// result as one JSON object on stdout:
//   {"seconds_mesh": s, "seconds_lloyd": s,
//    "vertices": [["x", "y"], ...],       every finite vertex of the CDT,
//                                         each coordinate the exact value of
//                                         its double as a reduced rational
//                                         "p/q" (or "p" when q is 1)
//    "on_constraint": [bool, ...],        vertex i incident to a constrained
//                                         edge
//    "triangles": [[i, j, k], ...]}       in-domain faces, counter-clockwise,
//                                         0-based indices into "vertices"
// The kernel is Exact_predicates_inexact_constructions_kernel: predicates
// are exact, constructed points (Steiner points, Lloyd moves) are doubles.
//
// Usage: mesh_lloyd FILE.poly MAX_AREA LLOYD_ITERATIONS
//   LLOYD_ITERATIONS may be 0 (plain Mesh_2). Lloyd runs with convergence 0
//   and freeze bound 0, so it performs exactly LLOYD_ITERATIONS iterations
//   (unless it reaches a fixed point). Hole points of the .poly file are the
//   seeds (mark = false) of both the mesher and Lloyd. A .poly file whose
//   vertex count is 0 (vertices in a separate .node file) is rejected.
//   Errors: one line "mesh_lloyd: error: ..." on stderr, exit code 2.
// Build:
//   g++ -O2 -std=c++17 mesh_lloyd.cpp -o mesh_lloyd -lgmp -lmpfr
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/lloyd_optimize_mesh_2.h>
#include <CGAL/Gmpq.h>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Delaunay_mesh_vertex_base_2<K> Vb;
typedef CGAL::Delaunay_mesh_face_base_2<K> Fb;
typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
typedef CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag> CDT;
typedef CGAL::Delaunay_mesh_size_criteria_2<CDT> Criteria;
typedef CDT::Point Point;
typedef CDT::Vertex_handle Vertex_handle;

[[noreturn]] static void fail(const std::string& msg) {
  std::cerr << "mesh_lloyd: error: " << msg << "\n";
  std::exit(2);
}

// The non-blank lines of a .poly file, comments removed, split into tokens.
struct Lines {
  std::vector<std::vector<std::string>> lines;
  std::vector<std::size_t> numbers;  // 1-based source line numbers
  std::size_t next = 0;
  std::string file;

  const std::vector<std::string>& take(const char* what) {
    if (next >= lines.size()) fail(file + ": unexpected end of file, expected " + what);
    return lines[next++];
  }
  std::string where() const { return file + ":" + std::to_string(numbers[next - 1]); }
};

static Lines read_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("cannot read " + path);
  Lines l;
  l.file = path;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream s(line);
    std::vector<std::string> toks;
    std::string t;
    while (s >> t) toks.push_back(t);
    if (toks.empty()) continue;
    l.lines.push_back(toks);
    l.numbers.push_back(n);
  }
  if (in.bad()) fail("cannot read " + path);
  return l;
}

static long parse_int(const Lines& l, const std::string& t, const char* what) {
  errno = 0;
  char* end = nullptr;
  long v = std::strtol(t.c_str(), &end, 10);
  if (t.empty() || *end != '\0' || errno != 0) fail(l.where() + ": bad " + what + " '" + t + "'");
  return v;
}

static double parse_double(const Lines& l, const std::string& t, const char* what) {
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    fail(l.where() + ": bad " + what + " '" + t + "'");
  return v;
}

struct Poly {
  std::vector<Point> vertices;
  std::vector<std::pair<std::size_t, std::size_t>> segments;  // 0-based
  std::vector<Point> holes;
};

static Poly read_poly(const std::string& path) {
  Lines l = read_lines(path);
  Poly p;
  const auto& head = l.take("the vertex header");
  long n = parse_int(l, head[0], "vertex count");
  if (n == 0) fail(l.where() + ": vertices in a separate .node file are not supported");
  if (n < 0) fail(l.where() + ": negative vertex count");
  long dim = head.size() > 1 ? parse_int(l, head[1], "dimension") : 2;
  if (dim != 2) fail(l.where() + ": dimension must be 2");
  long attrs = head.size() > 2 ? parse_int(l, head[2], "attribute count") : 0;
  long markers = head.size() > 3 ? parse_int(l, head[3], "marker flag") : 0;
  if (attrs < 0 || (markers != 0 && markers != 1)) fail(l.where() + ": bad vertex header");
  long base = 0;
  for (long i = 0; i < n; ++i) {
    const auto& v = l.take("a vertex");
    if (v.size() < 3) fail(l.where() + ": a vertex needs an index and two coordinates");
    if (v.size() > static_cast<std::size_t>(3 + attrs + markers))
      fail(l.where() + ": too many fields on a vertex line");
    long idx = parse_int(l, v[0], "vertex index");
    if (i == 0) base = idx;
    if (idx != base + i) fail(l.where() + ": vertex indices must be consecutive");
    double x = parse_double(l, v[1], "coordinate");
    double y = parse_double(l, v[2], "coordinate");
    for (std::size_t k = 3; k < v.size(); ++k) parse_double(l, v[k], "attribute or marker");
    p.vertices.emplace_back(x, y);
  }
  const auto& sh = l.take("the segment header");
  long m = parse_int(l, sh[0], "segment count");
  long smarkers = sh.size() > 1 ? parse_int(l, sh[1], "marker flag") : 0;
  if (m < 0 || (smarkers != 0 && smarkers != 1) || sh.size() > 2) fail(l.where() + ": bad segment header");
  for (long i = 0; i < m; ++i) {
    const auto& s = l.take("a segment");
    if (s.size() < 3 || s.size() > static_cast<std::size_t>(3 + smarkers))
      fail(l.where() + ": a segment line is 'index a b" + std::string(smarkers ? " [marker]'" : "'"));
    parse_int(l, s[0], "segment index");
    long a = parse_int(l, s[1], "segment endpoint") - base;
    long b = parse_int(l, s[2], "segment endpoint") - base;
    if (a < 0 || a >= n || b < 0 || b >= n) fail(l.where() + ": segment endpoint out of range");
    if (a == b) fail(l.where() + ": degenerate segment");
    if (smarkers) parse_int(l, s[3], "segment marker");
    p.segments.emplace_back(static_cast<std::size_t>(a), static_cast<std::size_t>(b));
  }
  const auto& hh = l.take("the hole header");
  if (hh.size() != 1) fail(l.where() + ": bad hole header");
  long h = parse_int(l, hh[0], "hole count");
  if (h < 0) fail(l.where() + ": negative hole count");
  for (long i = 0; i < h; ++i) {
    const auto& s = l.take("a hole");
    if (s.size() != 3) fail(l.where() + ": a hole line is 'index x y'");
    parse_int(l, s[0], "hole index");
    p.holes.emplace_back(parse_double(l, s[1], "coordinate"), parse_double(l, s[2], "coordinate"));
  }
  // An optional regional-attributes section may follow; it is ignored.
  return p;
}

// The exact value of a double as a reduced rational, "p/q" or "p".
static std::string q(double d) {
  CGAL::Gmpq v(d);  // mpq_set_d: exact, canonical (lowest terms, q > 0)
  std::ostringstream s;
  s << '"' << v.numerator();
  if (v.denominator() != 1) s << '/' << v.denominator();
  s << '"';
  return s.str();
}

int main(int argc, char** argv) {
  if (argc != 4) fail("usage: mesh_lloyd FILE.poly MAX_AREA LLOYD_ITERATIONS");
  char* end = nullptr;
  double max_area = std::strtod(argv[2], &end);
  if (*argv[2] == '\0' || *end != '\0' || !(max_area > 0) || !std::isfinite(max_area))
    fail(std::string("MAX_AREA must be a positive number, not '") + argv[2] + "'");
  long iterations = std::strtol(argv[3], &end, 10);
  if (*argv[3] == '\0' || *end != '\0' || iterations < 0 || iterations > 1000000)
    fail(std::string("LLOYD_ITERATIONS must be a non-negative integer, not '") + argv[3] + "'");

  Poly poly = read_poly(argv[1]);

  CDT cdt;
  std::vector<Vertex_handle> handles;
  handles.reserve(poly.vertices.size());
  for (const Point& p : poly.vertices) handles.push_back(cdt.insert(p));
  for (const auto& s : poly.segments) cdt.insert_constraint(handles[s.first], handles[s.second]);
  const std::vector<Point>& seeds = poly.holes;

  auto t0 = std::chrono::steady_clock::now();
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(),
                               Criteria(0.125, std::sqrt(2 * max_area)), false);
  auto t1 = std::chrono::steady_clock::now();
  if (iterations > 0) {
    CGAL::lloyd_optimize_mesh_2(cdt,
                                CGAL::parameters::max_iteration_number = static_cast<int>(iterations),
                                CGAL::parameters::convergence = 0,
                                CGAL::parameters::freeze_bound = 0,
                                CGAL::parameters::seeds_begin = seeds.begin(),
                                CGAL::parameters::seeds_end = seeds.end(),
                                CGAL::parameters::mark = false);
  }
  auto t2 = std::chrono::steady_clock::now();
  double seconds_mesh = std::chrono::duration<double>(t1 - t0).count();
  double seconds_lloyd = std::chrono::duration<double>(t2 - t1).count();

  std::map<Vertex_handle, std::size_t> index;
  std::ostringstream out;
  out.precision(17);
  out << "{\"seconds_mesh\": " << seconds_mesh << ", \"seconds_lloyd\": " << seconds_lloyd << ",\n";
  out << "\"vertices\": [";
  std::vector<bool> on_constraint;
  std::size_t i = 0;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v, ++i) {
    index[v] = i;
    on_constraint.push_back(cdt.are_there_incident_constraints(v));
    out << (i ? ",\n" : "\n") << "[" << q(v->point().x()) << ", " << q(v->point().y()) << "]";
  }
  out << "],\n\"on_constraint\": [";
  for (std::size_t k = 0; k < on_constraint.size(); ++k)
    out << (k ? ", " : "") << (on_constraint[k] ? "true" : "false");
  out << "],\n\"triangles\": [";
  bool first = true;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    out << (first ? "\n" : ",\n") << "[" << index[f->vertex(0)] << ", " << index[f->vertex(1)] << ", "
        << index[f->vertex(2)] << "]";
    first = false;
  }
  out << "]}\n";
  std::cout << out.str();
  return 0;
}
