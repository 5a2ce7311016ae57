#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "recto/core/durable_file.h"
#include "recto/mesh/mesh_io.h"

namespace recto::mesh {
namespace {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool parseType(const std::string& name, Type& type) {
  static const std::pair<const char*, Type> names[] = {
      {"char", Type::Int8},    {"int8", Type::Int8},      {"uchar", Type::UInt8},   {"uint8", Type::UInt8},
      {"short", Type::Int16},  {"int16", Type::Int16},    {"ushort", Type::UInt16}, {"uint16", Type::UInt16},
      {"int", Type::Int32},    {"int32", Type::Int32},    {"uint", Type::UInt32},   {"uint32", Type::UInt32},
      {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64}, {"float64", Type::Float64}};
  for (const auto& [n, t] : names) {
    if (name == n) {
      type = t;
      return true;
    }
  }
  return false;
}

int typeSize(Type t) {
  switch (t) {
    case Type::Int8: case Type::UInt8: return 1;
    case Type::Int16: case Type::UInt16: return 2;
    case Type::Int32: case Type::UInt32: case Type::Float32: return 4;
    case Type::Float64: return 8;
  }
  return 1;
}

struct Property {
  std::string name;
  Type type = Type::Float32;
  bool isList = false;
  Type countType = Type::UInt8;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

enum class Format { Ascii, BinaryLE, BinaryBE };

// Reads values of one element's data, in either encoding.
class DataReader {
 public:
  DataReader(std::istream& in, Format format) : in_(in), format_(format) {}

  bool read(Type type, double& value) {
    if (format_ == Format::Ascii) return bool(in_ >> value);
    unsigned char bytes[8];
    const int n = typeSize(type);
    if (!in_.read(reinterpret_cast<char*>(bytes), n)) return false;
    if (format_ == Format::BinaryBE) std::reverse(bytes, bytes + n);
    switch (type) {
      case Type::Int8: value = double(*reinterpret_cast<std::int8_t*>(bytes)); break;
      case Type::UInt8: value = double(bytes[0]); break;
      case Type::Int16: { std::int16_t v; std::memcpy(&v, bytes, 2); value = v; break; }
      case Type::UInt16: { std::uint16_t v; std::memcpy(&v, bytes, 2); value = v; break; }
      case Type::Int32: { std::int32_t v; std::memcpy(&v, bytes, 4); value = v; break; }
      case Type::UInt32: { std::uint32_t v; std::memcpy(&v, bytes, 4); value = v; break; }
      case Type::Float32: { float v; std::memcpy(&v, bytes, 4); value = v; break; }
      case Type::Float64: { double v; std::memcpy(&v, bytes, 8); value = v; break; }
    }
    return true;
  }

 private:
  std::istream& in_;
  Format format_;
};

Error malformed(const std::filesystem::path& path, const std::string& why) {
  return Error{ErrorCode::BadInput, path.string() + ": malformed PLY (" + why + ")"};
}

}  // namespace

Result<TriangleMesh> readPly(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{ErrorCode::NotFound, path.string() + ": cannot open"};
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) return malformed(path, "no 'ply' magic");
  Format format = Format::Ascii;
  std::vector<Element> elements;
  bool haveFormat = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      std::string f;
      words >> f;
      if (f == "ascii") format = Format::Ascii;
      else if (f == "binary_little_endian") format = Format::BinaryLE;
      else if (f == "binary_big_endian") format = Format::BinaryBE;
      else return malformed(path, "unknown format " + f);
      haveFormat = true;
    } else if (keyword == "element") {
      Element e;
      long long count = -1;
      words >> e.name >> count;
      if (count < 0) return malformed(path, "bad element line: " + line);
      e.count = std::size_t(count);
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) return malformed(path, "property before any element");
      Property p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string countType, itemType;
        words >> countType >> itemType >> p.name;
        p.isList = true;
        if (!parseType(countType, p.countType) || !parseType(itemType, p.type)) return malformed(path, "bad list type: " + line);
      } else {
        words >> p.name;
        if (!parseType(type, p.type)) return malformed(path, "unknown property type " + type);
      }
      elements.back().properties.push_back(p);
    } else if (keyword == "end_header") {
      break;
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      return malformed(path, "unexpected header line: " + line);
    }
  }
  if (!haveFormat) return malformed(path, "no format line");

  TriangleMesh mesh;
  DataReader reader(in, format);
  std::vector<std::array<int, 3>> faces;
  std::map<std::string, std::vector<double>> faceValues;
  for (const Element& e : elements) {
    const bool isVertex = e.name == "vertex", isFace = e.name == "face";
    if (isVertex) {
      mesh.V.resize(Eigen::Index(e.count), 3);
      bool hasNormals = false, hasColours = false;
      for (const Property& p : e.properties) {
        hasNormals |= p.name == "nx";
        hasColours |= p.name == "red";
      }
      if (hasNormals) mesh.N.resize(Eigen::Index(e.count), 3);
      if (hasColours) mesh.C.resize(Eigen::Index(e.count), 3);
      for (const Property& p : e.properties) {
        if (p.isList) return malformed(path, "list property on vertices");
        static const char* kCore[] = {"x", "y", "z", "nx", "ny", "nz", "red", "green", "blue"};
        if (std::find(std::begin(kCore), std::end(kCore), p.name) == std::end(kCore)) {
          mesh.vertexScalars[p.name] = Eigen::VectorXd::Zero(Eigen::Index(e.count));
        }
      }
    }
    for (std::size_t i = 0; i < e.count; ++i) {
      for (const Property& p : e.properties) {
        if (p.isList) {
          double n = 0;
          if (!reader.read(p.countType, n) || n < 0 || n > 1e6) return malformed(path, "truncated " + e.name + " " + std::to_string(i));
          std::vector<int> items(static_cast<std::size_t>(n));
          for (auto& item : items) {
            double v = 0;
            if (!reader.read(p.type, v)) return malformed(path, "truncated " + e.name + " " + std::to_string(i));
            item = int(v);
          }
          if (isFace && (p.name == "vertex_indices" || p.name == "vertex_index")) {
            if (items.size() < 3) return malformed(path, "face " + std::to_string(i) + " has fewer than 3 vertices");
            for (std::size_t k = 1; k + 1 < items.size(); ++k) faces.push_back({items[0], items[k], items[k + 1]});
          }
          continue;
        }
        double v = 0;
        if (!reader.read(p.type, v)) return malformed(path, "truncated " + e.name + " " + std::to_string(i));
        if (isVertex) {
          const Eigen::Index r = Eigen::Index(i);
          if (p.name == "x") mesh.V(r, 0) = v;
          else if (p.name == "y") mesh.V(r, 1) = v;
          else if (p.name == "z") mesh.V(r, 2) = v;
          else if (p.name == "nx") mesh.N(r, 0) = v;
          else if (p.name == "ny") mesh.N(r, 1) = v;
          else if (p.name == "nz") mesh.N(r, 2) = v;
          else if (p.name == "red") mesh.C(r, 0) = std::uint8_t(v);
          else if (p.name == "green") mesh.C(r, 1) = std::uint8_t(v);
          else if (p.name == "blue") mesh.C(r, 2) = std::uint8_t(v);
          else mesh.vertexScalars[p.name](r) = v;
        } else if (isFace) {
          faceValues[p.name].push_back(v);
        }
      }
    }
  }
  mesh.F.resize(Eigen::Index(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) mesh.F.row(Eigen::Index(f)) << faces[f][0], faces[f][1], faces[f][2];
  for (auto& [name, values] : faceValues) {
    // Face scalars only map one-to-one when no polygon was split.
    if (values.size() == faces.size()) mesh.faceScalars[name] = Eigen::Map<Eigen::VectorXd>(values.data(), Eigen::Index(values.size()));
  }
  if (auto s = validateMesh(mesh); !s && s.error().message.find("zero area") == std::string::npos) {
    return Error{ErrorCode::BadInput, path.string() + ": " + s.error().message};
  }
  return mesh;
}

Status writePly(const std::filesystem::path& path, const TriangleMesh& mesh, const PlyWriteOptions& options) {
  const bool binary = options.encoding == PlyEncoding::BinaryLittleEndian;
  const char* real = options.doublePrecision ? "double" : "float";
  std::ostringstream out;
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\ncomment written by Recto\n";
  out << "element vertex " << mesh.V.rows() << "\n";
  for (const char* c : {"x", "y", "z"}) out << "property " << real << " " << c << "\n";
  const bool normals = mesh.N.rows() == mesh.V.rows() && mesh.V.rows() > 0;
  const bool colours = mesh.C.rows() == mesh.V.rows() && mesh.V.rows() > 0;
  if (normals) for (const char* c : {"nx", "ny", "nz"}) out << "property " << real << " " << c << "\n";
  if (colours) for (const char* c : {"red", "green", "blue"}) out << "property uchar " << c << "\n";
  for (const auto& [name, values] : mesh.vertexScalars) out << "property " << real << " " << name << "\n";
  out << "element face " << mesh.F.rows() << "\nproperty list uchar int vertex_indices\n";
  for (const auto& [name, values] : mesh.faceScalars) out << "property " << real << " " << name << "\n";
  out << "end_header\n";

  auto putReal = [&](double v) {
    if (!binary) {
      out << v << ' ';
    } else if (options.doublePrecision) {
      out.write(reinterpret_cast<const char*>(&v), 8);
    } else {
      const float f = float(v);
      out.write(reinterpret_cast<const char*>(&f), 4);
    }
  };
  out.precision(options.doublePrecision ? 17 : 9);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    for (int c = 0; c < 3; ++c) putReal(mesh.V(v, c));
    if (normals) for (int c = 0; c < 3; ++c) putReal(mesh.N(v, c));
    if (colours) {
      for (int c = 0; c < 3; ++c) {
        if (binary) out.put(char(mesh.C(v, c)));
        else out << int(mesh.C(v, c)) << ' ';
      }
    }
    for (const auto& [name, values] : mesh.vertexScalars) putReal(values(v));
    if (!binary) out << '\n';
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    if (binary) {
      out.put(char(3));
      for (int k = 0; k < 3; ++k) {
        const std::int32_t i = mesh.F(f, k);
        out.write(reinterpret_cast<const char*>(&i), 4);
      }
    } else {
      out << "3 " << mesh.F(f, 0) << ' ' << mesh.F(f, 1) << ' ' << mesh.F(f, 2) << ' ';
    }
    for (const auto& [name, values] : mesh.faceScalars) putReal(values(f));
    if (!binary) out << '\n';
  }
  return writeFileDurably(path, out.str());
}

}  // namespace recto::mesh
