#include "recto/restore/constraint_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <fstream>
#include <set>
#include <sstream>

#include "recto/core/durable_file.h"

namespace recto::restore {
namespace {

using nlohmann::json;

const char* originName(Origin o) { return o == Origin::User ? "user" : "automatic"; }

/// The error of one entry, prefixed by where it is ("lines[3] (id l12): …").
Error entryError(const std::string& where, const std::string& message) {
  return Error{ErrorCode::BadInput, where + ": " + message};
}

std::string entryName(const char* list, std::size_t index, const std::string& id) {
  std::string s = std::string(list) + "[" + std::to_string(index) + "]";
  if (!id.empty()) s += " (id " + id + ")";
  return s;
}

Status checkPoint(const SurfacePoint& p, int faceCount, const std::string& where) {
  if (p.face < 0 || (faceCount >= 0 && p.face >= faceCount)) {
    std::string m = "face " + std::to_string(p.face) + " out of range";
    if (faceCount >= 0) m += " (the mesh has " + std::to_string(faceCount) + " faces)";
    return entryError(where, m);
  }
  if (!p.barycentric.allFinite()) return entryError(where, "barycentric weights must be finite numbers");
  if (p.barycentric.minCoeff() < -1e-9) return entryError(where, "barycentric weights must not be negative");
  if (std::abs(p.barycentric.sum() - 1.0) > 1e-6) {
    std::ostringstream m;
    m << "barycentric weights sum to " << p.barycentric.sum() << ", not 1";
    return entryError(where, m.str());
  }
  return {};
}

template <typename Polyline>
Status checkPolylines(const std::vector<Polyline>& list, const char* name, int faceCount) {
  std::set<std::string> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = entryName(name, i, list[i].id);
    if (list[i].id.empty()) return entryError(where, "missing id");
    if (!ids.insert(list[i].id).second) return entryError(where, "duplicate id");
    if (list[i].points.size() < 2) return entryError(where, "needs at least 2 points");
    for (std::size_t k = 0; k < list[i].points.size(); ++k) {
      if (auto s = checkPoint(list[i].points[k], faceCount, where + ": point " + std::to_string(k)); !s) return s;
    }
  }
  return {};
}

bool positiveOrUnset(double x) { return std::isnan(x) || (std::isfinite(x) && x > 0); }

Result<double> optionalNumber(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || j.at(key).is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!j.at(key).is_number()) return entryError(where, std::string("\"") + key + "\" must be a number or null");
  return j.at(key).get<double>();
}

Result<std::string> requiredString(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) return entryError(where, std::string("missing \"") + key + "\"");
  if (!j.at(key).is_string()) return entryError(where, std::string("\"") + key + "\" must be a string");
  return j.at(key).get<std::string>();
}

Result<Origin> parseOrigin(const json& j, Origin fallback, const std::string& where) {
  if (!j.contains("origin")) return fallback;
  auto s = requiredString(j, "origin", where);
  if (!s) return s.error();
  if (*s == "user") return Origin::User;
  if (*s == "automatic") return Origin::Automatic;
  return entryError(where, "\"origin\" must be \"automatic\" or \"user\", not \"" + *s + "\"");
}

Result<SurfacePoint> parsePoint(const json& j, const std::string& where) {
  if (!j.is_object()) return entryError(where, "must be an object {\"face\": f, \"bary\": [w0, w1, w2]}");
  if (!j.contains("face")) return entryError(where, "missing \"face\"");
  if (!j.at("face").is_number_integer()) return entryError(where, "\"face\" must be an integer");
  if (!j.contains("bary")) return entryError(where, "missing \"bary\"");
  const json& b = j.at("bary");
  if (!b.is_array() || b.size() != 3) return entryError(where, "\"bary\" must be an array of 3 numbers");
  SurfacePoint p;
  const auto face = j.at("face").get<std::int64_t>();
  // Out-of-range faces are clamped so validation reports them as out of range.
  p.face = int(std::clamp<std::int64_t>(face, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
  for (int k = 0; k < 3; ++k) {
    if (!b[std::size_t(k)].is_number()) return entryError(where, "barycentric weights must be finite numbers");
    p.barycentric[k] = b[std::size_t(k)].get<double>();
  }
  return p;
}

template <typename Polyline>
Status parsePolylines(const json& root, const char* name, Origin defaultOrigin, std::vector<Polyline>& out) {
  if (!root.contains(name)) return {};
  const json& list = root.at(name);
  if (!list.is_array()) return Error{ErrorCode::BadInput, std::string("\"") + name + "\" must be an array"};
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& e = list[i];
    std::string where = entryName(name, i, "");
    if (!e.is_object()) return entryError(where, "must be an object");
    auto id = requiredString(e, "id", where);
    if (!id) return id.error();
    where = entryName(name, i, *id);
    Polyline poly;
    poly.id = *id;
    auto origin = parseOrigin(e, defaultOrigin, where);
    if (!origin) return origin.error();
    poly.origin = *origin;
    if (!e.contains("points")) return entryError(where, "missing \"points\"");
    if (!e.at("points").is_array()) return entryError(where, "\"points\" must be an array");
    const json& pts = e.at("points");
    for (std::size_t k = 0; k < pts.size(); ++k) {
      auto p = parsePoint(pts[k], where + ": point " + std::to_string(k));
      if (!p) return p.error();
      poly.points.push_back(*p);
    }
    out.push_back(std::move(poly));
  }
  return {};
}

json pointJson(const SurfacePoint& p) {
  return {{"face", p.face}, {"bary", {p.barycentric[0], p.barycentric[1], p.barycentric[2]}}};
}

json numberOrNull(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

}  // namespace

const char* scaleKindName(ScaleSample::Kind kind) {
  switch (kind) {
    case ScaleSample::Kind::Letter: return "letter";
    case ScaleSample::Kind::LinePitch: return "line_pitch";
    case ScaleSample::Kind::Ellipse: return "ellipse";
    case ScaleSample::Kind::Slant: return "slant";
  }
  return "letter";
}

Status validateConstraints(const ConstraintSet& set, int faceCount) {
  if (set.revision < 0) return Error{ErrorCode::BadInput, "revision must not be negative"};
  if (!positiveOrUnset(set.nominalXHeightMm)) {
    return Error{ErrorCode::BadInput, "nominal_x_height_mm must be a positive number or null"};
  }
  if (std::isinf(set.handLean)) return Error{ErrorCode::BadInput, "hand_lean must be a finite number or null"};
  if (auto s = checkPolylines(set.lines, "lines", faceCount); !s) return s;
  if (auto s = checkPolylines(set.verticals, "verticals", faceCount); !s) return s;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < set.scales.size(); ++i) {
    const ScaleSample& s = set.scales[i];
    const std::string where = entryName("scales", i, s.id);
    if (s.id.empty()) return entryError(where, "missing id");
    if (!ids.insert(s.id).second) return entryError(where, "duplicate id");
    if (auto st = checkPoint(s.at, faceCount, where + ": at"); !st) return st;
    if (!positiveOrUnset(s.along)) return entryError(where, "\"along\" must be a positive number or null");
    if (!positiveOrUnset(s.across)) return entryError(where, "\"across\" must be a positive number or null");
    if (!positiveOrUnset(s.xHeightMm)) return entryError(where, "\"x_height_mm\" must be a positive number or null");
    if (std::isinf(s.lean)) return entryError(where, "\"lean\" must be a finite number or null");
    if (!(std::isfinite(s.weight) && s.weight > 0 && s.weight <= 1)) {
      return entryError(where, "\"weight\" must be in (0, 1]");
    }
    switch (s.kind) {
      case ScaleSample::Kind::Letter:
        if (std::isnan(s.across) && std::isnan(s.xHeightMm)) {
          return entryError(where, "a letter sample needs \"across\" or \"x_height_mm\"");
        }
        break;
      case ScaleSample::Kind::LinePitch:
        if (std::isnan(s.across)) return entryError(where, "a line_pitch sample needs \"across\"");
        break;
      case ScaleSample::Kind::Ellipse:
        if (std::isnan(s.along) || std::isnan(s.across)) {
          return entryError(where, "an ellipse sample needs both \"along\" and \"across\"");
        }
        break;
      case ScaleSample::Kind::Slant:
        if (std::isnan(s.lean)) return entryError(where, "a slant sample needs \"lean\"");
        break;
    }
  }
  return {};
}

Result<ConstraintSet> parseConstraints(std::string_view text, int faceCount) {
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    return Error{ErrorCode::BadInput, std::string("not valid JSON: ") + e.what()};
  }
  if (!root.is_object()) return Error{ErrorCode::BadInput, "the constraints file must hold a JSON object"};
  if (!root.contains("format")) return Error{ErrorCode::BadInput, "missing \"format\" (expected \"" + std::string(kConstraintsFormat) + "\")"};
  if (!root.at("format").is_string() || root.at("format").get<std::string>() != kConstraintsFormat) {
    return Error{ErrorCode::BadInput, "unknown format " + root.at("format").dump() + " (this Recto reads \"" +
                                          std::string(kConstraintsFormat) + "\")"};
  }
  ConstraintSet set;
  try {
    if (!root.contains("revision")) return Error{ErrorCode::BadInput, "missing \"revision\""};
    if (!root.at("revision").is_number_integer()) return Error{ErrorCode::BadInput, "\"revision\" must be an integer"};
    set.revision = root.at("revision").get<int>();
    auto nominal = optionalNumber(root, "nominal_x_height_mm", "nominal_x_height_mm");
    if (!nominal) return nominal.error();
    set.nominalXHeightMm = *nominal;
    auto handLean = optionalNumber(root, "hand_lean", "hand_lean");
    if (!handLean) return handLean.error();
    set.handLean = *handLean;
    if (root.contains("use_border")) {
      if (!root.at("use_border").is_boolean()) return Error{ErrorCode::BadInput, "\"use_border\" must be true or false"};
      set.useBorder = root.at("use_border").get<bool>();
    }
    if (auto s = parsePolylines(root, "lines", Origin::Automatic, set.lines); !s) return s.error();
    if (auto s = parsePolylines(root, "verticals", Origin::User, set.verticals); !s) return s.error();
    if (root.contains("scales")) {
      const json& list = root.at("scales");
      if (!list.is_array()) return Error{ErrorCode::BadInput, "\"scales\" must be an array"};
      for (std::size_t i = 0; i < list.size(); ++i) {
        const json& e = list[i];
        std::string where = entryName("scales", i, "");
        if (!e.is_object()) return entryError(where, "must be an object");
        auto id = requiredString(e, "id", where);
        if (!id) return id.error();
        where = entryName("scales", i, *id);
        ScaleSample s;
        s.id = *id;
        auto kind = requiredString(e, "kind", where);
        if (!kind) return kind.error();
        if (*kind == "letter") {
          s.kind = ScaleSample::Kind::Letter;
        } else if (*kind == "line_pitch") {
          s.kind = ScaleSample::Kind::LinePitch;
        } else if (*kind == "ellipse") {
          s.kind = ScaleSample::Kind::Ellipse;
        } else if (*kind == "slant") {
          s.kind = ScaleSample::Kind::Slant;
        } else {
          return entryError(where, "\"kind\" must be letter, line_pitch, ellipse or slant, not \"" + *kind + "\"");
        }
        auto origin = parseOrigin(e, Origin::Automatic, where);
        if (!origin) return origin.error();
        s.origin = *origin;
        if (!e.contains("at")) return entryError(where, "missing \"at\"");
        auto at = parsePoint(e.at("at"), where + ": at");
        if (!at) return at.error();
        s.at = *at;
        auto along = optionalNumber(e, "along", where);
        auto across = optionalNumber(e, "across", where);
        auto xh = optionalNumber(e, "x_height_mm", where);
        auto lean = optionalNumber(e, "lean", where);
        for (const auto* r : {&along, &across, &xh, &lean}) {
          if (!*r) return r->error();
        }
        s.along = *along;
        s.across = *across;
        s.xHeightMm = *xh;
        s.lean = *lean;
        if (e.contains("weight")) {
          if (!e.at("weight").is_number()) return entryError(where, "\"weight\" must be a number");
          s.weight = e.at("weight").get<double>();
        }
        set.scales.push_back(s);
      }
    }
  } catch (const json::exception& e) {
    return Error{ErrorCode::BadInput, std::string("malformed constraints file: ") + e.what()};
  }
  if (auto s = validateConstraints(set, faceCount); !s) return s.error();
  return set;
}

Result<ConstraintSet> readConstraints(const std::filesystem::path& path, int faceCount) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return Error{ErrorCode::NotFound, path.string() + ": no such constraints file"};
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in && !in.eof()) return Error{ErrorCode::Io, path.string() + ": cannot read"};
  auto set = parseConstraints(bytes.str(), faceCount);
  if (!set) return Error{set.error().code, path.string() + ": " + set.error().message};
  return set;
}

std::string constraintsJson(const ConstraintSet& set) {
  json root;
  root["format"] = kConstraintsFormat;
  root["revision"] = set.revision;
  root["nominal_x_height_mm"] = numberOrNull(set.nominalXHeightMm);
  root["hand_lean"] = numberOrNull(set.handLean);
  root["use_border"] = set.useBorder;
  const auto polylines = [](const auto& list) {
    json out = json::array();
    for (const auto& l : list) {
      json pts = json::array();
      for (const auto& p : l.points) pts.push_back(pointJson(p));
      out.push_back({{"id", l.id}, {"origin", originName(l.origin)}, {"points", pts}});
    }
    return out;
  };
  root["lines"] = polylines(set.lines);
  root["verticals"] = polylines(set.verticals);
  json scales = json::array();
  for (const auto& s : set.scales) {
    scales.push_back({{"id", s.id},
                      {"kind", scaleKindName(s.kind)},
                      {"origin", originName(s.origin)},
                      {"at", pointJson(s.at)},
                      {"along", numberOrNull(s.along)},
                      {"across", numberOrNull(s.across)},
                      {"x_height_mm", numberOrNull(s.xHeightMm)},
                      {"lean", numberOrNull(s.lean)},
                      {"weight", s.weight}});
  }
  root["scales"] = scales;
  return root.dump(1) + "\n";
}

Status writeConstraints(const std::filesystem::path& path, const ConstraintSet& set) {
  return writeFileDurably(path, constraintsJson(set));
}

}  // namespace recto::restore
