#pragma once
/// constraints.json: the versioned file of a restoration's constraints (format
/// "recto-constraints/1", documented in docs/constraints-format.md). Reading validates
/// everything the solver relies on and names the offending entry, e.g.
/// "lines[3] (id l12): point 2: face 99999 out of range (the mesh has 46721 faces)".
#include <filesystem>
#include <string>
#include <string_view>

#include "recto/core/result.h"
#include "recto/restore/constraints.h"

namespace recto::restore {

/// The format tag written into and required from every constraints file.
inline constexpr const char* kConstraintsFormat = "recto-constraints/1";

/// Checks an in-memory set as the reader checks a file: ids present and unique per kind,
/// lines and verticals with ≥ 2 points, faces in [0, faceCount) (not checked when
/// faceCount < 0), barycentrics finite, ≥ 0 and summing to 1 (within 1e-6), scale values
/// positive and finite where set, each sample measuring something its kind uses, weights in
/// (0, 1], nominal x-height positive when set. BadInput naming the entry.
Status validateConstraints(const ConstraintSet& set, int faceCount);

/// Parses constraints.json text and validates it for a mesh of faceCount faces (< 0: faces
/// unchecked). BadInput for malformed JSON, an unknown format, missing or mistyped fields
/// and everything validateConstraints rejects.
Result<ConstraintSet> parseConstraints(std::string_view json, int faceCount);

/// Reads and parses a file (NotFound when it does not exist).
Result<ConstraintSet> readConstraints(const std::filesystem::path& path, int faceCount);

/// The JSON text of a set (NaN values as null), pretty-printed.
std::string constraintsJson(const ConstraintSet& set);

/// Writes constraintsJson(set) through a temporary file, fsync and rename.
Status writeConstraints(const std::filesystem::path& path, const ConstraintSet& set);

/// "letter", "line_pitch", "ellipse", "slant".
const char* scaleKindName(ScaleSample::Kind kind);

}  // namespace recto::restore
