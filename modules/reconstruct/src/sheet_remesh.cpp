#include "sheet_remesh.h"

#include <exception>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

namespace recto::reconstruct::detail {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

Status buildSurface(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const char* purpose, Surface& sm) {
  std::vector<Surface::Vertex_index> vs(std::size_t(V.rows()));
  for (Eigen::Index i = 0; i < V.rows(); ++i) vs[std::size_t(i)] = sm.add_vertex(Point(V(i, 0), V(i, 1), V(i, 2)));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const auto face = sm.add_face(vs[std::size_t(F(f, 0))], vs[std::size_t(F(f, 1))], vs[std::size_t(F(f, 2))]);
    if (face == Surface::null_face()) {
      return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " breaks the halfedge structure (non-manifold "
                                        "or inconsistently oriented); cannot " + purpose};
    }
  }
  return {};
}

}  // namespace

Status remeshIsotropic(Eigen::MatrixX3d& V, Eigen::MatrixX3i& F, double targetEdgeLength, int iterations) {
  RECTO_CHECK(targetEdgeLength > 0 && iterations > 0, "remeshIsotropic: bad parameters");
  Surface sm;
  if (auto s = buildSurface(V, F, "remesh", sm); !s) return s;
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

Status fillHolesFaired(Eigen::MatrixX3d& V, Eigen::MatrixX3i& F, const std::vector<std::vector<int>>& loops,
                       std::vector<Eigen::Index>& facesAdded) {
  facesAdded.assign(loops.size(), 0);
  Surface sm;
  if (auto s = buildSurface(V, F, "close its holes", sm); !s) return s;
  // Each boundary vertex of a manifold mesh has one border halfedge leaving it.
  std::map<int, Surface::Halfedge_index> borderFrom;
  for (auto h : sm.halfedges()) {
    if (sm.is_border(h)) borderFrom[int(sm.source(h).idx())] = h;
  }
  std::vector<Eigen::RowVector3i> added;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    if (loops[i].size() < 3) continue;
    const auto h = borderFrom.find(loops[i].front());
    if (h == borderFrom.end() || !sm.is_border(h->second)) continue;
    std::vector<Surface::Face_index> patch;
    std::vector<Surface::Vertex_index> inner;
    // Unfaired (the bool CGAL returns), the refined patch is still a valid fill; it stays.
    try {
      PMP::triangulate_refine_and_fair_hole(sm, h->second, std::back_inserter(patch), std::back_inserter(inner));
    } catch (const std::exception& e) {
      return Error{ErrorCode::Internal, std::string("CGAL could not close a hole: ") + e.what()};
    }
    for (auto f : patch) {
      Eigen::RowVector3i row;
      int k = 0;
      for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) row(k++) = int(v.idx());
      added.push_back(row);
    }
    facesAdded[i] = Eigen::Index(patch.size());
  }
  // Surface_mesh appends vertices in order and nothing was removed: indices are rows.
  const Eigen::Index v0 = V.rows(), f0 = F.rows();
  V.conservativeResize(Eigen::Index(sm.number_of_vertices()), 3);
  for (Eigen::Index v = v0; v < V.rows(); ++v) {
    const Point& p = sm.point(Surface::Vertex_index(Surface::size_type(v)));
    V.row(v) << p.x(), p.y(), p.z();
  }
  F.conservativeResize(f0 + Eigen::Index(added.size()), 3);
  for (std::size_t k = 0; k < added.size(); ++k) F.row(f0 + Eigen::Index(k)) = added[k];
  return {};
}

}  // namespace recto::reconstruct::detail
