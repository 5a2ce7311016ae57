#include <array>
#include <fstream>
#include <sstream>
#include <vector>

#include "recto/core/durable_file.h"
#include "recto/mesh/mesh_io.h"

namespace recto::mesh {
namespace fs = std::filesystem;
namespace {

// The map_Kd of the first material in an MTL file, or empty.
std::string textureOfMaterialFile(const fs::path& mtl) {
  std::ifstream in(mtl);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "map_Kd") {
      std::string rest;
      std::getline(words >> std::ws, rest);
      while (!rest.empty() && (rest.back() == '\r' || rest.back() == ' ')) rest.pop_back();
      return rest;
    }
  }
  return {};
}

// Resolves a 1-based or negative OBJ index against the current count.
bool resolveIndex(long raw, std::size_t count, int& out) {
  const long index = raw > 0 ? raw - 1 : long(count) + raw;
  if (raw == 0 || index < 0 || index >= long(count)) return false;
  out = int(index);
  return true;
}

}  // namespace

Result<TriangleMesh> readObj(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return Error{ErrorCode::NotFound, path.string() + ": cannot open"};
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<double, 2>> uvs;
  std::vector<std::array<int, 3>> faces, faceUvs;
  bool allFacesHaveUv = true;
  std::string line, texture;
  for (int lineNumber = 1; std::getline(in, line); ++lineNumber) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    auto bad = [&](const std::string& why) {
      return Error{ErrorCode::BadInput, path.string() + ":" + std::to_string(lineNumber) + ": " + why};
    };
    if (keyword == "v") {
      std::array<double, 3> p{};
      if (!(words >> p[0] >> p[1] >> p[2])) return bad("vertex needs x y z");
      positions.push_back(p);
    } else if (keyword == "vt") {
      std::array<double, 2> t{};
      if (!(words >> t[0] >> t[1])) return bad("texture coordinate needs u v");
      uvs.push_back(t);
    } else if (keyword == "f") {
      std::vector<int> corners, cornerUvs;
      for (std::string token; words >> token;) {
        int v = 0, t = -1;
        const auto slash = token.find('/');
        try {
          if (!resolveIndex(std::stol(token.substr(0, slash)), positions.size(), v)) return bad("face index out of range");
          if (slash != std::string::npos && slash + 1 < token.size() && token[slash + 1] != '/') {
            const auto second = token.find('/', slash + 1);
            if (!resolveIndex(std::stol(token.substr(slash + 1, second - slash - 1)), uvs.size(), t)) {
              return bad("texture index out of range");
            }
          }
        } catch (const std::exception&) {
          return bad("unreadable face corner \"" + token + "\"");
        }
        corners.push_back(v);
        cornerUvs.push_back(t);
      }
      if (corners.size() < 3) return bad("face with fewer than 3 corners");
      for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
        faces.push_back({corners[0], corners[k], corners[k + 1]});
        faceUvs.push_back({cornerUvs[0], cornerUvs[k], cornerUvs[k + 1]});
        allFacesHaveUv &= cornerUvs[0] >= 0 && cornerUvs[k] >= 0 && cornerUvs[k + 1] >= 0;
      }
    } else if (keyword == "mtllib" && texture.empty()) {
      std::string name;
      std::getline(words >> std::ws, name);
      while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
      texture = textureOfMaterialFile(path.parent_path() / name);
    }
  }
  TriangleMesh mesh;
  mesh.V.resize(Eigen::Index(positions.size()), 3);
  for (std::size_t i = 0; i < positions.size(); ++i) mesh.V.row(Eigen::Index(i)) << positions[i][0], positions[i][1], positions[i][2];
  mesh.F.resize(Eigen::Index(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) mesh.F.row(Eigen::Index(i)) << faces[i][0], faces[i][1], faces[i][2];
  if (!uvs.empty() && allFacesHaveUv) {
    mesh.TC.resize(Eigen::Index(uvs.size()), 2);
    for (std::size_t i = 0; i < uvs.size(); ++i) mesh.TC.row(Eigen::Index(i)) << uvs[i][0], uvs[i][1];
    mesh.FTC.resize(Eigen::Index(faceUvs.size()), 3);
    for (std::size_t i = 0; i < faceUvs.size(); ++i) mesh.FTC.row(Eigen::Index(i)) << faceUvs[i][0], faceUvs[i][1], faceUvs[i][2];
    mesh.texture = texture;
  }
  return mesh;
}

Status writeObj(const fs::path& path, const TriangleMesh& mesh) {
  const bool textured = mesh.hasTexture();
  const fs::path mtl = fs::path(path).replace_extension(".mtl");
  std::ostringstream out;
  out.precision(10);
  out << "# written by Recto\n";
  if (textured) out << "mtllib " << mtl.filename().string() << "\nusemtl folio\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) out << "v " << mesh.V(v, 0) << ' ' << mesh.V(v, 1) << ' ' << mesh.V(v, 2) << '\n';
  if (textured) {
    for (Eigen::Index t = 0; t < mesh.TC.rows(); ++t) out << "vt " << mesh.TC(t, 0) << ' ' << mesh.TC(t, 1) << '\n';
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    out << 'f';
    for (int k = 0; k < 3; ++k) {
      out << ' ' << mesh.F(f, k) + 1;
      if (textured) out << '/' << mesh.FTC(f, k) + 1;
    }
    out << '\n';
  }
  if (textured) {
    std::ostringstream material;
    material << "# written by Recto\nnewmtl folio\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nillum 1\nmap_Kd " << mesh.texture << '\n';
    if (auto s = writeFileDurably(mtl, material.str()); !s) return s;
  }
  return writeFileDurably(path, out.str());
}

}  // namespace recto::mesh
