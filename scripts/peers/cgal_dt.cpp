// Peer timing: CGAL 5.5 Delaunay_triangulation_2 with Epick (exact
// predicates, inexact constructions) and Epeck, on the same N points as
// sadr's generator (SplitMix64, 53-bit uniform coordinates in [0,1)).
// Build: g++ -O3 -DNDEBUG -std=c++17 cgal_dt.cpp -o cgal_dt -lgmp -lmpfr
// Run:   cgal_dt epick|epeck N [SEED]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

struct SplitMix64 {
  uint64_t s;
  uint64_t next() {
    s += 0x9E3779B97F4A7C15ull;
    uint64_t z = s;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double next_f64() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
};

static double peak_mb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) * 1024.0 / 1e6;
  return -1;
}

template <class K>
static void run(const char* name, std::size_t n, uint64_t seed) {
  SplitMix64 r{seed};
  std::vector<typename K::Point_2> pts;
  pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    double x = r.next_f64(), y = r.next_f64();
    pts.emplace_back(x, y);
  }
  auto t0 = std::chrono::steady_clock::now();
  CGAL::Delaunay_triangulation_2<K> dt(pts.begin(), pts.end());
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("{\"peer\": \"cgal-%s\", \"n\": %zu, \"seconds\": %.4f, \"triangles\": %zu, \"peak_rss_mb\": %.1f}\n", name, n, s,
              dt.number_of_faces(), peak_mb());
}

int main(int argc, char** argv) {
  std::string k = argc > 1 ? argv[1] : "epick";
  std::size_t n = argc > 2 ? std::stoul(argv[2]) : 1000000;
  uint64_t seed = argc > 3 ? std::stoull(argv[3]) : 1;
  if (k == "epeck") run<CGAL::Exact_predicates_exact_constructions_kernel>("epeck", n, seed);
  else run<CGAL::Exact_predicates_inexact_constructions_kernel>("epick", n, seed);
}
