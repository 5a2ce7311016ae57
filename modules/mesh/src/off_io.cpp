#include <array>
#include <fstream>
#include <sstream>
#include <vector>

#include "recto/mesh/mesh_io.h"

namespace recto::mesh {

Result<TriangleMesh> readOff(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return Error{ErrorCode::NotFound, path.string() + ": cannot open"};
  // Tokens with comments removed, so counts and values can be read as one stream.
  std::stringstream tokens;
  for (std::string line; std::getline(in, line);) tokens << line.substr(0, line.find('#')) << '\n';
  std::string magic;
  tokens >> magic;
  if (magic != "OFF") return Error{ErrorCode::BadInput, path.string() + ": not an OFF file"};
  long nv = -1, nf = -1, ne = -1;
  if (!(tokens >> nv >> nf >> ne) || nv < 0 || nf < 0) return Error{ErrorCode::BadInput, path.string() + ": bad OFF counts"};
  TriangleMesh mesh;
  mesh.V.resize(nv, 3);
  for (long v = 0; v < nv; ++v) {
    if (!(tokens >> mesh.V(v, 0) >> mesh.V(v, 1) >> mesh.V(v, 2))) {
      return Error{ErrorCode::BadInput, path.string() + ": truncated at vertex " + std::to_string(v)};
    }
  }
  std::vector<std::array<int, 3>> faces;
  for (long f = 0; f < nf; ++f) {
    int n = 0;
    if (!(tokens >> n) || n < 3) return Error{ErrorCode::BadInput, path.string() + ": bad face " + std::to_string(f)};
    std::vector<int> corners(static_cast<std::size_t>(n));
    for (int& c : corners) {
      if (!(tokens >> c) || c < 0 || c >= nv) return Error{ErrorCode::BadInput, path.string() + ": bad index in face " + std::to_string(f)};
    }
    std::string rest;
    std::getline(tokens, rest);  // optional face colour
    for (int k = 1; k + 1 < n; ++k) faces.push_back({corners[0], corners[std::size_t(k)], corners[std::size_t(k) + 1]});
  }
  mesh.F.resize(Eigen::Index(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) mesh.F.row(Eigen::Index(f)) << faces[f][0], faces[f][1], faces[f][2];
  return mesh;
}

}  // namespace recto::mesh
