#include "sheet_remesh.h"

#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

namespace recto::reconstruct::detail {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;
}  // namespace

Status remeshIsotropic(Eigen::MatrixX3d& V, Eigen::MatrixX3i& F, double targetEdgeLength, int iterations) {
  RECTO_CHECK(targetEdgeLength > 0 && iterations > 0, "remeshIsotropic: bad parameters");
  Surface sm;
  std::vector<Surface::Vertex_index> vs(std::size_t(V.rows()));
  for (Eigen::Index i = 0; i < V.rows(); ++i) vs[std::size_t(i)] = sm.add_vertex(Point(V(i, 0), V(i, 1), V(i, 2)));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const auto face = sm.add_face(vs[std::size_t(F(f, 0))], vs[std::size_t(F(f, 1))], vs[std::size_t(F(f, 2))]);
    if (face == Surface::null_face()) {
      return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " breaks the halfedge structure (non-manifold "
                                        "or inconsistently oriented); cannot remesh"};
    }
  }
  auto constrained = sm.add_property_map<Surface::Edge_index, bool>("e:constrained", false).first;
  for (auto e : sm.edges()) constrained[e] = sm.is_border(e);
  PMP::isotropic_remeshing(faces(sm), targetEdgeLength, sm,
                           CGAL::parameters::number_of_iterations(unsigned(iterations))
                               .edge_is_constrained_map(constrained)
                               .protect_constraints(false)
                               .relax_constraints(true));
  sm.collect_garbage();
  V.resize(Eigen::Index(sm.number_of_vertices()), 3);
  std::vector<int> index(sm.num_vertices(), -1);
  int n = 0;
  for (auto v : sm.vertices()) {
    const Point& p = sm.point(v);
    V.row(n) << p.x(), p.y(), p.z();
    index[std::size_t(v.idx())] = n++;
  }
  F.resize(Eigen::Index(sm.number_of_faces()), 3);
  Eigen::Index f = 0;
  for (auto face : sm.faces()) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(face), sm)) F(f, k++) = index[std::size_t(v.idx())];
    ++f;
  }
  return {};
}

}  // namespace recto::reconstruct::detail
