// recto-cli as users and scripts see it: exit statuses, one-line errors, --json, --help.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "recto/core/sha256.h"
#include "test_support.h"

namespace recto {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

test::ProcessResult cli(const std::vector<std::string>& args) { return test::runProcess(test::rectoCli(), args); }

int lines(const std::string& text) { return int(std::count(text.begin(), text.end(), '\n')); }

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    book = (dir / "gpb.recto").string();
    auto r = cli({"book", "create", (dir / "gpb").string(), "--title", "Great Parchment Book", "--institution", "LMA"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_EQ(cli({"folio", "add", "--book", book, "A1", "A2", "--group", "Goldsmiths"}).exitCode, 0);
  }
  test::TempDir dir;
  std::string book;
};

TEST(Cli, HelpWorksEverywhere) {
  auto top = test::runProcess(test::rectoCli(), {"--help"});
  EXPECT_EQ(top.exitCode, 0);
  for (const char* c : {"book create", "book info", "folio add", "folio list", "folio set", "side list", "side set",
                        "import", "fsck", "events", "quality"}) {
    EXPECT_NE(top.out.find(c), std::string::npos) << c << " missing from the overview";
    std::vector<std::string> args;
    std::istringstream words(c);
    for (std::string w; words >> w;) args.push_back(w);
    args.push_back("--help");
    auto r = test::runProcess(test::rectoCli(), args);
    EXPECT_EQ(r.exitCode, 0) << c;
    EXPECT_EQ(r.out.rfind(std::string("usage: recto-cli ") + c, 0), 0u) << r.out;
  }
}

TEST(Cli, BadInvocationsExitTwoWithOneLine) {
  test::TempDir dir;
  const std::vector<std::vector<std::string>> bad = {
      {"frobnicate"},
      {"book"},
      {"book", "create", (dir / "x").string()},                      // no --title
      {"book", "info", (dir / "missing").string()},
      {"folio", "list"},                                             // no --book
      {"folio", "add", "--book", (dir / "x").string(), "--colour", "red", "A1"},
      {"import", "--book", (dir / "x").string(), "--side"},          // option without value
      {"reconstruct", "--images", dir.path().string(), "--out", (dir / "run").string(), "--checker-pitch", "18",
       "--checker-patch", "20"},                                     // patches larger than their pitch
  };
  for (const auto& args : bad) {
    auto r = test::runProcess(test::rectoCli(), args);
    EXPECT_EQ(r.exitCode, 2) << args[0] << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("recto-cli: ", 0), 0u) << r.err;
  }
  // A camera model Recto cannot undistort is named in the one line.
  auto fisheye = test::runProcess(test::rectoCli(), {"reconstruct", "--images", dir.path().string(), "--out",
                                                      (dir / "run").string(), "--camera-model", "FISHEYE"});
  EXPECT_EQ(fisheye.exitCode, 2);
  EXPECT_EQ(lines(fisheye.err), 1) << fisheye.err;
  EXPECT_NE(fisheye.err.find("--camera-model: camera model FISHEYE is not supported"), std::string::npos) << fisheye.err;
}

TEST_F(CliTest, InfoAndListsInJson) {
  auto info = cli({"book", "info", book, "--json"});
  ASSERT_EQ(info.exitCode, 0) << info.err;
  const json j = json::parse(info.out);
  EXPECT_EQ(j["title"], "Great Parchment Book");
  EXPECT_EQ(j["institution"], "LMA");
  EXPECT_EQ(j["folios"], 2);
  EXPECT_EQ(j["sides"], 4);
  EXPECT_EQ(j["images"], 0);
  auto sides = json::parse(cli({"side", "list", "--book", book, "--json"}).out);
  ASSERT_EQ(sides.size(), 4u);
  EXPECT_EQ(sides[0]["label"], "A1r");
  EXPECT_EQ(sides[3]["label"], "A2v");
}

TEST_F(CliTest, FolioSetStoresDamageAndRejectsBadGrades) {
  auto r = cli({"folio", "set", "--book", book, "A1", "--shrinking", "2", "--gelatinisation", "G3", "--damage-notes",
                "burnt lower edge", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto folios = json::parse(cli({"folio", "list", "--book", book, "--json"}).out);
  EXPECT_EQ(folios[0]["damage"]["shrinking"], 2);
  EXPECT_EQ(folios[0]["damage"]["gelatinisation"], 3);
  EXPECT_EQ(folios[0]["damage"]["notes"], "burnt lower edge");
  auto bad = cli({"folio", "set", "--book", book, "A1", "--tears", "7"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("0 to 3"), std::string::npos) << bad.err;
  folios = json::parse(cli({"folio", "list", "--book", book, "--json"}).out);
  EXPECT_EQ(folios[0]["damage"]["tears"], 0);
  // A duplicate label in a multi-folio add adds none of them.
  EXPECT_EQ(cli({"folio", "add", "--book", book, "A3", "A1"}).exitCode, 2);
  EXPECT_EQ(json::parse(cli({"folio", "list", "--book", book, "--json"}).out).size(), 2u);
}

TEST_F(CliTest, ImportReportsEachBadFileOnItsOwnLine) {
  fs::create_directories(dir / "in");
  test::writePhoto(dir / "in" / "good1.jpg", 400, 300, 1);
  test::writePhoto(dir / "in" / "good2.jpg", 400, 300, 2);
  test::writeFile(dir / "in" / "zero.jpg", "");
  test::writeFile(dir / "in" / "junk.tif", "II*\0garbage");
  auto r = cli({"import", "--book", book, "--side", "A1r", (dir / "in").string(), (dir / "nowhere.jpg").string(), "--json"});
  EXPECT_EQ(r.exitCode, 2) << "some files were rejected";
  EXPECT_EQ(lines(r.err), 3) << r.err;
  EXPECT_NE(r.err.find("zero.jpg"), std::string::npos);
  EXPECT_NE(r.err.find("junk.tif"), std::string::npos);
  EXPECT_NE(r.err.find("nowhere.jpg"), std::string::npos);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["imported"], 2);
  EXPECT_EQ(j["rejected"], 3);
  for (const auto& item : j["items"]) {
    if (item["result"] == "imported") {
      EXPECT_EQ(item["sha256"], *sha256File(item["source"].get<std::string>()));
    }
  }
  auto again = cli({"import", "--book", book, "--side", "A1r", (dir / "in" / "good1.jpg").string(), "--json"});
  EXPECT_EQ(again.exitCode, 0);
  EXPECT_EQ(json::parse(again.out)["duplicates"], 1);

  auto events = json::parse(cli({"events", book, "--type", "import", "--json"}).out);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1]["outcome"], "partial");
  EXPECT_EQ(events[1]["inputs"].size(), 2u);
  EXPECT_EQ(events[1]["parameters"]["rejected"].size(), 3u);
  auto sideEvents = json::parse(cli({"events", book, "--side", "A2r", "--json"}).out);
  EXPECT_TRUE(sideEvents.empty());
}

TEST_F(CliTest, FsckExitsNonZeroWhenAMasterChanged) {
  test::writePhoto(dir / "p.jpg", 400, 300, 3);
  ASSERT_EQ(cli({"import", "--book", book, "--side", "A2v", (dir / "p.jpg").string()}).exitCode, 0);
  auto clean = cli({"fsck", book, "--json"});
  EXPECT_EQ(clean.exitCode, 0) << clean.out;
  EXPECT_EQ(json::parse(clean.out)["ok"], true);
  const fs::path master = fs::path(book) / "masters" / "A2v" / "p.jpg";
  fs::permissions(master, fs::perms::owner_write, fs::perm_options::add);
  std::string bytes = test::readFile(master);
  bytes[100] ^= 0x20;
  test::writeFile(master, bytes);
  auto dirty = cli({"fsck", book, "--json"});
  EXPECT_EQ(dirty.exitCode, 2);
  const json j = json::parse(dirty.out);
  EXPECT_EQ(j["ok"], false);
  bool mismatch = false;
  for (const auto& p : j["problems"]) mismatch |= p["kind"] == "hash-mismatch" && p["path"] == "masters/A2v/p.jpg";
  EXPECT_TRUE(mismatch) << dirty.out;
}

TEST_F(CliTest, AFullDiskStopsTheImportAndRecordsNothing) {
  // A file-size limit makes writes fail as on a full disk (EFBIG instead of ENOSPC) without
  // needing a small filesystem; SIGXFSZ is ignored so the write reports the error.
  fs::create_directories(dir / "big");
  test::writePhoto(dir / "big" / "a.tif", 600, 400, 1);  // ~720 KB uncompressed
  test::writePhoto(dir / "big" / "b.tif", 600, 400, 2);
  const std::string command = "trap '' XFSZ; ulimit -f 600; exec \"" + test::rectoCli().string() +
                              "\" import --book \"" + book + "\" --side A1r \"" + (dir / "big").string() + "\"";
  auto r = test::runProcess("/bin/sh", {"-c", command});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("nothing recorded"), std::string::npos) << r.err;
  // Nothing half-written is left behind, and the catalogue is intact and unchanged.
  EXPECT_TRUE(fs::is_empty(fs::path(book) / "masters" / "A1r"));
  auto fsck = cli({"fsck", book, "--json"});
  EXPECT_EQ(fsck.exitCode, 0) << fsck.out;
  EXPECT_EQ(json::parse(cli({"book", "info", book, "--json"}).out)["images"], 0);
}

TEST_F(CliTest, SideSetValidatesStatus) {
  EXPECT_EQ(cli({"side", "set", "--book", book, "A1v", "--blank", "yes"}).exitCode, 0);
  EXPECT_EQ(cli({"side", "set", "--book", book, "A1v", "--status", "flattened"}).exitCode, 2);
  auto sides = json::parse(cli({"side", "list", "--book", book, "--folio", "A1", "--json"}).out);
  EXPECT_EQ(sides[1]["blank"], true);
  EXPECT_EQ(sides[1]["status"], "new");
}

}  // namespace
}  // namespace recto
