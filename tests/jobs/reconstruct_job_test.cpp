// Reconstruction of a side with bad input (issue 5): too few photographs, photographs of
// different scenes, all-black photographs, a missing and a crashing `colmap`. Each must end
// with one clear error line naming the cause, a failure event in the paradata, no
// reconstruction recorded, the side's status unchanged, no half-written run folder, and a
// catalogue that `recto-cli fsck` finds intact.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "test_support.h"

namespace recto {
namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;

class ReconstructJobBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    book = (dir / "book.recto").string();
    ASSERT_EQ(cli({"book", "create", book, "--title", "Bad input"}).exitCode, 0);
    ASSERT_EQ(cli({"folio", "add", "--book", book, "A1"}).exitCode, 0);
  }

  static test::ProcessResult cli(const std::vector<std::string>& args) { return test::runProcess(test::rectoCli(), args); }

  // Imports the photographs that `write(path, i)` makes into side A1r.
  template <typename Write>
  void importPhotos(int count, Write write) {
    const fs::path in = dir / "in";
    fs::create_directories(in);
    std::vector<std::string> args{"import", "--book", book, "--side", "A1r"};
    for (int i = 0; i < count; ++i) {
      const fs::path p = in / ("IMG_" + std::to_string(1000 + i) + ".jpg");
      write(p, i);
      args.push_back(p.string());
    }
    const auto r = cli(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }

  static int lines(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
  }

  // The failed run left the catalogue and the book as they were; a run that started has a
  // failure event and keeps its logs, where the message says, in <run>.failed/log/.
  void expectIntactAfterFailure(const test::ProcessResult& r, const std::string& cause, bool ran = true) {
    std::cout << "message: " << r.err;
    EXPECT_NE(r.exitCode, 0);
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(cause), std::string::npos) << r.err;
    const auto events = json::parse(cli({"events", book, "--type", "reconstruct", "--json"}).out);
    ASSERT_EQ(events.size(), ran ? 1u : 0u);
    if (ran) {
      EXPECT_EQ(events[0]["outcome"], "failure");
      EXPECT_NE(events[0]["message"].get<std::string>().find(cause), std::string::npos) << events[0].dump();
    }
    const auto sides = json::parse(cli({"side", "list", "--book", book, "--json"}).out);
    bool found = false;
    for (const auto& s : sides) {
      if (s["label"] != "A1r") continue;
      found = true;
      EXPECT_EQ(s["status"], "captured") << s.dump();
    }
    EXPECT_TRUE(found);
    // Under derived/A1r/: no result and no staging folder, at most the failed run's logs.
    const fs::path derived = fs::path(book) / "derived" / "A1r";
    int failed = 0;
    if (fs::exists(derived)) {
      for (const auto& entry : fs::directory_iterator(derived)) {
        const std::string name = entry.path().filename().string();
        if (name.find("reconstruction") == std::string::npos) continue;
        ASSERT_TRUE(name.size() > 7 && name.substr(name.size() - 7) == ".failed") << name;
        ++failed;
        for (const auto& file : fs::recursive_directory_iterator(entry.path())) {
          if (file.is_regular_file()) {
            EXPECT_EQ(file.path().parent_path().filename(), "log") << file.path();
          }
        }
      }
    }
    EXPECT_LE(failed, ran ? 1 : 0);
    const auto see = r.err.find(" see ");
    if (see != std::string::npos) {
      std::string log = r.err.substr(see + 5);
      while (!log.empty() && (log.back() == '\n' || log.back() == ' ')) log.pop_back();
      EXPECT_TRUE(fs::is_regular_file(log)) << "the message names a log that is not there: " << log;
    }
    const auto fsck = cli({"fsck", book, "--json"});
    EXPECT_EQ(fsck.exitCode, 0) << fsck.out << fsck.err;
  }

  test::TempDir dir;
  std::string book;
};

TEST_F(ReconstructJobBadInput, FewerThanThreePhotographs) {
  importPhotos(2, [](const fs::path& p, int i) { test::writePhoto(p, 640, 480, std::uint32_t(i + 1)); });
  const auto r = cli({"reconstruct", "--book", book, "--side", "A1r"});
  EXPECT_EQ(r.exitCode, 2);
  expectIntactAfterFailure(r, "needs at least 3", false);
}

TEST_F(ReconstructJobBadInput, PhotographsOfDifferentScenesDoNotRegister) {
  // Unrelated content per photograph: features, but no consistent matches between them.
  importPhotos(4, [](const fs::path& p, int i) { test::writePhoto(p, 640, 480, std::uint32_t(100 + 37 * i)); });
  const auto r = cli({"reconstruct", "--book", book, "--side", "A1r"});
  EXPECT_EQ(r.exitCode, 2);
  expectIntactAfterFailure(r, "show one scene");
}

TEST_F(ReconstructJobBadInput, AllBlackPhotographs) {
  // Black up to sensor noise (distinct files, or the import would keep one of four).
  importPhotos(4, [](const fs::path& p, int i) { test::writeUniformImage(p, 640, 480, (unsigned char)(i)); });
  const auto r = cli({"reconstruct", "--book", book, "--side", "A1r"});
  expectIntactAfterFailure(r, "colmap");
}

TEST_F(ReconstructJobBadInput, MissingColmap) {
  importPhotos(3, [](const fs::path& p, int i) { test::writePhoto(p, 640, 480, std::uint32_t(i + 1)); });
  const auto r = cli({"reconstruct", "--book", book, "--side", "A1r", "--colmap", (dir / "no-such-colmap").string()});
  EXPECT_EQ(r.exitCode, 2);
  expectIntactAfterFailure(r, "colmap");
}

TEST_F(ReconstructJobBadInput, CrashingColmap) {
  importPhotos(3, [](const fs::path& p, int i) { test::writePhoto(p, 640, 480, std::uint32_t(i + 1)); });
  // A colmap that answers --help like the real one (version probes) but dies of a signal when
  // asked to work.
  const fs::path fake = dir / "colmap";
  {
    std::ofstream out(fake);
    out << "#!/bin/sh\ncase \"$1\" in\n  -h|--help|help) echo 'COLMAP 3.8 -- Structure-from-Motion'; exit 0;;\nesac\n"
           "echo 'colmap: working' >&2\nkill -SEGV $$\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  const auto r = cli({"reconstruct", "--book", book, "--side", "A1r", "--colmap", fake.string()});
  expectIntactAfterFailure(r, "colmap");
}

}  // namespace
}  // namespace recto
