// CGAL peer for benches/compare/wachspress2d.sh (polardual project).
//
//   wachspress2d epeck|epick POLYGON.ext POINTS [fast|precise]
//
// Reads a convex polygon (cdd V-representation, vertices counter-clockwise) and one query
// point "x y" per line, evaluates CGAL's Wachspress_coordinates_2 at every point with the
// chosen kernel and prints one line of coordinates per point, in vertex order: exact values
// as p/q (CGAL::exact of the lazy number) for epeck, %.17g doubles for epick.
// Policy: fast = FAST_WITH_EDGE_CASES (linear in the number of vertices; the default of
// CGAL's free functions), precise = PRECISE_WITH_EDGE_CASES (quadratic; the class default).
#include <CGAL/Barycentric_coordinates_2/Wachspress_coordinates_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdio>

#include "io.h"

namespace BC = CGAL::Barycentric_coordinates;

template <class FT>
FT from_q(const mpq_class& q);
template <>
CGAL::Epeck::FT from_q<CGAL::Epeck::FT>(const mpq_class& q) {
  // exact: numerator and denominator as exact integers, one exact division
  return CGAL::Epeck::FT(CGAL::Epeck::FT::ET(q.get_mpq_t()));
}
template <>
double from_q<double>(const mpq_class& q) {
  return q.get_d();
}

inline void print(FILE* out, const CGAL::Epeck::FT& x) {
  std::string s = CGAL::exact(x).str();
  std::fputs(s.c_str(), out);
}
inline void print(FILE* out, double x) { std::fprintf(out, "%.17g", x); }

template <class K>
int run(const std::string& poly_path, const std::string& pts_path, BC::Computation_policy_2 policy) {
  using FT = typename K::FT;
  using Point = typename K::Point_2;
  std::vector<Point> poly;
  for (auto& v : peer::read_ext(poly_path)) {
    if (v.size() != 2) peer::fail(poly_path + ": not a polygon (2 coordinates per vertex)");
    poly.emplace_back(from_q<FT>(v[0]), from_q<FT>(v[1]));
  }
  BC::Wachspress_coordinates_2<std::vector<Point>, K> wachspress(poly, policy);
  std::ifstream in(pts_path);
  if (!in) peer::fail(pts_path + ": cannot open");
  std::string line;
  std::vector<FT> c;
  c.reserve(poly.size());
  long lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    for (auto& ch : line)
      if (ch == ',') ch = ' ';
    std::istringstream ss(line);
    std::string a, b;
    if (!(ss >> a)) continue;
    std::string where = pts_path + ":" + std::to_string(lineno);
    if (!(ss >> b)) peer::fail(where + ": expected two coordinates");
    Point q(from_q<FT>(peer::rational(a, where)), from_q<FT>(peer::rational(b, where)));
    c.clear();
    wachspress(q, std::back_inserter(c));
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (i) std::fputc(' ', stdout);
      print(stdout, c[i]);
    }
    std::fputc('\n', stdout);
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) peer::fail("usage: wachspress2d epeck|epick POLYGON.ext POINTS [fast|precise]");
  std::string kernel = argv[1], policy_name = argc == 5 ? argv[4] : "fast";
  BC::Computation_policy_2 policy;
  if (policy_name == "fast")
    policy = BC::Computation_policy_2::FAST_WITH_EDGE_CASES;
  else if (policy_name == "precise")
    policy = BC::Computation_policy_2::PRECISE_WITH_EDGE_CASES;
  else
    peer::fail("unknown policy " + policy_name);
  if (kernel == "epeck") return run<CGAL::Epeck>(argv[2], argv[3], policy);
  if (kernel == "epick") return run<CGAL::Epick>(argv[2], argv[3], policy);
  peer::fail("unknown kernel " + kernel);
}
