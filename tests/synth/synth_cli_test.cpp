// recto-cli synth as a user runs it: reproducible bit for bit, clear errors for bad arguments.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <set>

#include "test_support.h"

namespace recto {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> tinyArgs(const fs::path& out, const std::string& seed) {
  return {"synth", "--preset", "crumpled", "--seed", seed, "--out", out.string(), "--images", "3", "--width", "200",
          "--dpi", "60", "--triangles", "1500", "--threads", "2"};
}

std::map<std::string, std::string> filesUnder(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = test::readFile(e.path());
  }
  return files;
}

TEST(SynthCli, SameSeedGivesIdenticalFiles) {
  test::TempDir dir;
  const auto a = test::runProcess(test::rectoCli(), tinyArgs(dir / "a", "5"));
  ASSERT_EQ(a.exitCode, 0) << a.err;
  const auto b = test::runProcess(test::rectoCli(), tinyArgs(dir / "b", "5"));
  ASSERT_EQ(b.exitCode, 0) << b.err;
  const auto c = test::runProcess(test::rectoCli(), tinyArgs(dir / "c", "6"));
  ASSERT_EQ(c.exitCode, 0) << c.err;
  const auto fa = filesUnder(dir / "a"), fb = filesUnder(dir / "b"), fc = filesUnder(dir / "c");
  const std::set<std::string> expected = {"images/IMG_0001.jpg", "images/IMG_0002.jpg", "images/IMG_0003.jpg",
                                          "truth/page.png", "truth/page.json", "truth/mesh.ply", "truth/cameras.txt",
                                          "truth/images.txt", "truth/dpi.ply", "truth/folio.obj", "truth/folio.mtl",
                                          "truth/folio.png"};
  for (const auto& name : expected) EXPECT_TRUE(fa.count(name)) << name;
  ASSERT_EQ(fa.size(), fb.size());
  for (const auto& [name, bytes] : fa) {
    ASSERT_TRUE(fb.count(name)) << name;
    EXPECT_TRUE(bytes == fb.at(name)) << name << " differs between two runs with the same seed";
  }
  EXPECT_NE(fa.at("images/IMG_0001.jpg"), fc.at("images/IMG_0001.jpg"));
  EXPECT_NE(fa.at("truth/mesh.ply"), fc.at("truth/mesh.ply"));
}

TEST(SynthCli, JsonSummary) {
  test::TempDir dir;
  auto args = tinyArgs(dir / "out", "9");
  args[2] = "flat";
  args.push_back("--json");
  const auto r = test::runProcess(test::rectoCli(), args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["preset"], "flat");
  EXPECT_EQ(j["images"], 3);
  EXPECT_EQ(j["image_size"][0], 200);
  EXPECT_NEAR(j["stretch_range"][0].get<double>(), 1.0, 1e-6);
}

TEST(SynthCli, BadArgumentsExitTwoWithOneLine) {
  test::TempDir dir;
  fs::create_directories(dir / "full");
  test::writeFile(dir / "full" / "x", "x");
  const std::vector<std::vector<std::string>> cases = {
      {"synth", "--preset", "burnt", "--out", (dir / "o1").string()},
      {"synth", "--seed", "-1", "--out", (dir / "o2").string()},
      {"synth", "--seed", "abc", "--out", (dir / "o3").string()},
      {"synth", "--width", "10", "--out", (dir / "o4").string()},
      {"synth", "--images", "0", "--out", (dir / "o5").string()},
      {"synth", "--dpi", "1200", "--out", (dir / "o6").string()},
      {"synth", "--triangles", "5", "--out", (dir / "o7").string()},
      {"synth", "--preset", "flat"},
      {"synth", "--out", (dir / "full").string()},
      {"synth", "--out", (dir / "missing" / "deeper").string()},
      {"synth", "--bogus", "1", "--out", (dir / "o8").string()},
  };
  for (const auto& args : cases) {
    const auto r = test::runProcess(test::rectoCli(), args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_EQ(r.exitCode, 2) << joined << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << joined;
  }
  EXPECT_FALSE(fs::exists(dir / "o1"));
}

}  // namespace
}  // namespace recto
