// CGAL peer for benches/compare/hull3d.sh (polardual project).
//
//   hull3d POINTS.ext
//
// Reads 3D points (cdd V-representation, rational), computes their convex hull with
// CGAL::convex_hull_3 on the Epeck kernel (filtered exact predicates) into a Surface_mesh,
// and prints the facets as a cdd H-representation: every triangle's plane computed exactly
// from its corners (GMP rationals), as the primitive integer row b -a1 -a2 -a3 meaning
// a.y <= b with a the outward normal; coplanar triangles give the same row, printed once
// (sorted), so the output is the facet set of the polytope. Vertex count on stderr.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cstdio>

#include "io.h"

using K = CGAL::Epeck;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

static mpq_class q(const K::FT& x) {
  const auto& e = CGAL::exact(x);
  return mpq_class(e.backend().data());
}

int main(int argc, char** argv) {
  if (argc != 2) peer::fail("usage: hull3d POINTS.ext");
  std::vector<Point> pts;
  for (auto& v : peer::read_ext(argv[1])) {
    if (v.size() != 3) peer::fail(std::string(argv[1]) + ": not 3D");
    pts.emplace_back(K::FT(K::FT::ET(v[0].get_mpq_t())), K::FT(K::FT::ET(v[1].get_mpq_t())),
                     K::FT(K::FT::ET(v[2].get_mpq_t())));
  }
  if (pts.size() < 4) peer::fail("fewer than 4 points");
  Mesh mesh;
  CGAL::convex_hull_3(pts.begin(), pts.end(), mesh);
  if (mesh.number_of_faces() < 4) peer::fail("not full-dimensional");
  std::vector<std::vector<mpz_class>> rows;
  rows.reserve(mesh.number_of_faces());
  for (auto f : mesh.faces()) {
    mpq_class c[3][3];
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      const Point& p = mesh.point(v);
      c[k][0] = q(p.x()), c[k][1] = q(p.y()), c[k][2] = q(p.z());
      ++k;
    }
    mpq_class u[3], w[3], n[3];
    for (int i = 0; i < 3; ++i) u[i] = c[1][i] - c[0][i], w[i] = c[2][i] - c[0][i];
    n[0] = u[1] * w[2] - u[2] * w[1];
    n[1] = u[2] * w[0] - u[0] * w[2];
    n[2] = u[0] * w[1] - u[1] * w[0];
    mpq_class b = n[0] * c[0][0] + n[1] * c[0][1] + n[2] * c[0][2];
    mpq_class row[4] = {b, -n[0], -n[1], -n[2]};
    mpz_class l = 1, g = 0;
    for (auto& x : row) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den_mpz_t());
    std::vector<mpz_class> r(4);
    for (int i = 0; i < 4; ++i) {
      r[i] = row[i].get_num() * (l / row[i].get_den());
      mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), r[i].get_mpz_t());
    }
    for (auto& x : r) x /= g;
    rows.push_back(std::move(r));
  }
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  std::printf("* convex_hull_3 (CGAL Epeck), facets as primitive integer rows\nH-representation\nbegin\n%zu 4 integer\n",
              rows.size());
  for (auto& r : rows) {
    std::string s = r[0].get_str() + " " + r[1].get_str() + " " + r[2].get_str() + " " + r[3].get_str() + "\n";
    std::fputs(s.c_str(), stdout);
  }
  std::puts("end");
  std::fprintf(stderr, "vertices %zu triangles %zu facets %zu\n", (size_t)mesh.number_of_vertices(),
               (size_t)mesh.number_of_faces(), rows.size());
  return 0;
}
