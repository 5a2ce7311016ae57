// constraints.json: round trip and every validation error, each naming its entry.
#include "recto/restore/constraint_io.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace recto::restore {
namespace {

ConstraintSet sample() {
  ConstraintSet set;
  set.revision = 7;
  set.nominalXHeightMm = 3.25;
  TextLine a;
  a.id = "l1";
  a.points = {{10, {0.2, 0.3, 0.5}}, {11, {1.0, 0.0, 0.0}}, {12, {0.25, 0.25, 0.5}}};
  TextLine b;
  b.id = "l2";
  b.origin = Origin::User;
  b.points = {{3, {0.5, 0.5, 0.0}}, {4, {0.1, 0.1, 0.8}}};
  set.lines = {a, b};
  Vertical m;
  m.id = "margin-left";
  m.points = {{20, {0.3, 0.3, 0.4}}, {21, {0.6, 0.2, 0.2}}};
  set.verticals = {m};
  ScaleSample letter;
  letter.id = "a-17";
  letter.at = {30, {0.1, 0.2, 0.7}};
  letter.along = 0.9;
  letter.across = 0.8;
  letter.xHeightMm = 2.6;
  letter.weight = 0.75;
  ScaleSample pitch;
  pitch.id = "pitch-3";
  pitch.kind = ScaleSample::Kind::LinePitch;
  pitch.at = {31, {0.5, 0.25, 0.25}};
  pitch.across = 0.85;
  ScaleSample ellipse;
  ellipse.id = "e1";
  ellipse.kind = ScaleSample::Kind::Ellipse;
  ellipse.origin = Origin::User;
  ellipse.at = {32, {0.2, 0.2, 0.6}};
  ellipse.along = 1.2;
  ellipse.across = 1.0;
  ScaleSample slant;
  slant.id = "s1";
  slant.kind = ScaleSample::Kind::Slant;
  slant.at = {33, {0.4, 0.3, 0.3}};
  slant.lean = -0.125;
  slant.weight = 0.5;
  set.scales = {letter, pitch, ellipse, slant};
  set.handLean = 0.25;
  return set;
}

/// The sample's JSON with one edit, parsed for a 100-face mesh.
Result<ConstraintSet> parseEdited(const std::function<void(nlohmann::json&)>& edit) {
  auto j = nlohmann::json::parse(constraintsJson(sample()));
  edit(j);
  return parseConstraints(j.dump(), 100);
}

void expectError(const std::function<void(nlohmann::json&)>& edit, const std::string& message) {
  auto r = parseEdited(edit);
  ASSERT_FALSE(r.isOk()) << "accepted, expected: " << message;
  EXPECT_EQ(r.error().code, ErrorCode::BadInput);
  EXPECT_NE(r.error().message.find(message), std::string::npos) << r.error().message;
}

TEST(ConstraintIo, RoundTripThroughAFileKeepsEverything) {
  test::TempDir dir;
  const ConstraintSet set = sample();
  ASSERT_TRUE(writeConstraints(dir / "constraints.json", set).isOk());
  auto back = readConstraints(dir / "constraints.json", 100);
  ASSERT_TRUE(back.isOk()) << back.error().message;
  EXPECT_EQ(back->revision, 7);
  EXPECT_DOUBLE_EQ(back->nominalXHeightMm, 3.25);
  ASSERT_EQ(back->lines.size(), 2u);
  EXPECT_EQ(back->lines[1].id, "l2");
  EXPECT_EQ(back->lines[1].origin, Origin::User);
  EXPECT_EQ(back->lines[0].origin, Origin::Automatic);
  ASSERT_EQ(back->lines[0].points.size(), 3u);
  EXPECT_EQ(back->lines[0].points[2].face, 12);
  EXPECT_TRUE(back->lines[0].points[0].barycentric.isApprox(Eigen::Vector3d(0.2, 0.3, 0.5)));
  ASSERT_EQ(back->verticals.size(), 1u);
  EXPECT_EQ(back->verticals[0].id, "margin-left");
  ASSERT_EQ(back->scales.size(), 4u);
  EXPECT_EQ(back->scales[0].kind, ScaleSample::Kind::Letter);
  EXPECT_DOUBLE_EQ(back->scales[0].weight, 0.75);
  EXPECT_DOUBLE_EQ(back->scales[0].xHeightMm, 2.6);
  EXPECT_EQ(back->scales[1].kind, ScaleSample::Kind::LinePitch);
  EXPECT_TRUE(std::isnan(back->scales[1].along));  // NaN went out as null and came back
  EXPECT_EQ(back->scales[2].kind, ScaleSample::Kind::Ellipse);
  EXPECT_EQ(back->scales[2].origin, Origin::User);
  EXPECT_EQ(back->scales[3].kind, ScaleSample::Kind::Slant);
  EXPECT_DOUBLE_EQ(back->scales[3].lean, -0.125);  // a lean may be negative
  EXPECT_DOUBLE_EQ(back->handLean, 0.25);
  // A second write of what was read gives the same bytes.
  EXPECT_EQ(constraintsJson(*back), constraintsJson(set));
  const auto text = test::readFile(dir / "constraints.json");
  EXPECT_NE(text.find("\"format\": \"recto-constraints/1\""), std::string::npos);
  // No temporary is left beside it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
}

TEST(ConstraintIo, NominalXHeightMayBeUnset) {
  ConstraintSet set = sample();
  set.nominalXHeightMm = std::numeric_limits<double>::quiet_NaN();
  auto back = parseConstraints(constraintsJson(set), 100);
  ASSERT_TRUE(back.isOk()) << back.error().message;
  EXPECT_TRUE(std::isnan(back->nominalXHeightMm));
}

TEST(ConstraintIo, MissingFileIsNotFound) {
  test::TempDir dir;
  auto r = readConstraints(dir / "absent.json", 100);
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.error().code, ErrorCode::NotFound);
}

TEST(ConstraintIo, MalformedJsonIsBadInput) {
  auto r = parseConstraints("{\"format\": \"recto-constraints/1\", ", 100);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.error().message.find("not valid JSON"), std::string::npos);
}

TEST(ConstraintIo, UnknownVersionIsRejected) {
  expectError([](auto& j) { j["format"] = "recto-constraints/2"; }, "unknown format \"recto-constraints/2\"");
  expectError([](auto& j) { j.erase("format"); }, "missing \"format\"");
}

TEST(ConstraintIo, MissingFieldsAreNamed) {
  expectError([](auto& j) { j.erase("revision"); }, "missing \"revision\"");
  expectError([](auto& j) { j["lines"][1].erase("id"); }, "lines[1]: missing \"id\"");
  expectError([](auto& j) { j["lines"][1].erase("points"); }, "lines[1] (id l2): missing \"points\"");
  expectError([](auto& j) { j["lines"][0]["points"][1].erase("bary"); }, "lines[0] (id l1): point 1: missing \"bary\"");
  expectError([](auto& j) { j["scales"][0].erase("at"); }, "scales[0] (id a-17): missing \"at\"");
  expectError([](auto& j) { j["scales"][0]["kind"] = "blob"; }, "scales[0] (id a-17): \"kind\" must be");
}

TEST(ConstraintIo, FaceOutOfRangeNamesTheEntry) {
  expectError([](auto& j) { j["lines"][1]["points"][1]["face"] = 99999; },
              "lines[1] (id l2): point 1: face 99999 out of range (the mesh has 100 faces)");
  expectError([](auto& j) { j["verticals"][0]["points"][0]["face"] = -3; }, "verticals[0] (id margin-left): point 0: face -3");
  expectError([](auto& j) { j["scales"][2]["at"]["face"] = 100; }, "scales[2] (id e1): at: face 100 out of range");
}

TEST(ConstraintIo, BadBarycentricsAreRejected) {
  expectError([](auto& j) { j["lines"][0]["points"][2]["bary"] = {0.5, 0.5, 0.5}; },
              "lines[0] (id l1): point 2: barycentric weights sum to 1.5, not 1");
  expectError([](auto& j) { j["lines"][0]["points"][0]["bary"] = {1.5, -0.5, 0.0}; }, "must not be negative");
  expectError([](auto& j) { j["lines"][0]["points"][0]["bary"] = {0.5, 0.5}; }, "\"bary\" must be an array of 3 numbers");
}

TEST(ConstraintIo, NaNIsRejected) {
  // JSON has no NaN: a null (what a NaN would be written as) where a number is required.
  expectError([](auto& j) { j["lines"][0]["points"][0]["bary"][1] = nullptr; },
              "lines[0] (id l1): point 0: barycentric weights must be finite numbers");
  // In memory a NaN weight is caught by the same validation.
  ConstraintSet set = sample();
  set.lines[0].points[0].barycentric[0] = std::numeric_limits<double>::quiet_NaN();
  auto s = validateConstraints(set, 100);
  ASSERT_FALSE(s.isOk());
  EXPECT_NE(s.error().message.find("lines[0] (id l1): point 0: barycentric weights must be finite"), std::string::npos);
  set = sample();
  set.scales[0].weight = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(validateConstraints(set, 100).isOk());
}

TEST(ConstraintIo, ALineWithFewerThanTwoPointsIsRejected) {
  expectError([](auto& j) { j["lines"][1]["points"].erase(1); }, "lines[1] (id l2): needs at least 2 points");
  expectError([](auto& j) { j["verticals"][0]["points"] = nlohmann::json::array(); }, "verticals[0] (id margin-left): needs at least 2 points");
}

TEST(ConstraintIo, DuplicateIdsAreRejected) {
  expectError([](auto& j) { j["lines"][1]["id"] = "l1"; }, "lines[1] (id l1): duplicate id");
  expectError([](auto& j) { j["scales"][2]["id"] = "a-17"; }, "scales[2] (id a-17): duplicate id");
}

TEST(ConstraintIo, ScaleValuesAreChecked) {
  expectError([](auto& j) { j["scales"][0]["along"] = -1.0; }, "scales[0] (id a-17): \"along\" must be a positive number");
  expectError([](auto& j) { j["scales"][1]["across"] = nullptr; }, "scales[1] (id pitch-3): a line_pitch sample needs \"across\"");
  expectError([](auto& j) { j["scales"][2]["along"] = nullptr; }, "an ellipse sample needs both");
  expectError([](auto& j) { j["scales"][0]["weight"] = 0.0; }, "\"weight\" must be in (0, 1]");
  expectError([](auto& j) { j["nominal_x_height_mm"] = -2; }, "nominal_x_height_mm must be a positive number");
  expectError([](auto& j) { j["scales"][3]["lean"] = nullptr; }, "scales[3] (id s1): a slant sample needs \"lean\"");
  expectError([](auto& j) { j["scales"][3]["kind"] = "slope"; }, "must be letter, line_pitch, ellipse or slant");
}

TEST(ConstraintIo, HandLeanMayBeAbsent) {
  auto r = parseEdited([](auto& j) { j.erase("hand_lean"); });
  ASSERT_TRUE(r.isOk()) << r.error().message;
  EXPECT_TRUE(std::isnan(r->handLean));  // files written before the field read as "estimate it"
}

}  // namespace
}  // namespace recto::restore
