// Kills `recto-cli import` with SIGKILL at random moments, many times, and checks after each
// kill that the catalogue never names a file that is missing or differs from its hash, and
// that a final import completes the set exactly once with a clean fsck.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include "import_fixture.h"
#include "recto/core/sha256.h"
#include "recto/db/fsck.h"
#include "recto/db/master_import.h"

namespace recto::db {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

pid_t startImport(const fs::path& bookRoot, const fs::path& photos) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) _exit(127);
    const std::string cli = test::rectoCli().string();
    ::execl(cli.c_str(), cli.c_str(), "import", "--book", bookRoot.c_str(), "--side", "A1r", photos.c_str(),
            static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Every row's file exists with the recorded size and hash.
void expectRowsMatchFiles(const fs::path& bookRoot, int round) {
  auto book = Book::open(bookRoot);
  ASSERT_TRUE(book.isOk()) << "round " << round << ": " << book.error().message;
  for (const ImageRecord& r : (*book)->catalogue().images()) {
    const fs::path file = (*book)->resolve(r.path);
    ASSERT_TRUE(fs::exists(file)) << "round " << round << ": row without file " << r.path;
    ASSERT_EQ(*sha256File(file), r.sha256) << "round " << round << ": master differs from its row " << r.path;
  }
  Statement check = (*book)->database().prepare("PRAGMA integrity_check");
  check.step();
  ASSERT_EQ(check.text(0), "ok") << "round " << round;
}

TEST_F(ImportFixture, KillingImportsAtRandomMomentsLosesNothing) {
  const auto photos = makePhotos(24);
  const fs::path root = book->root();
  book.reset();  // the child processes take the lock

  // Time one whole import into a scratch copy, to spread kills over its duration.
  test::TempDir scratch;
  {
    auto probe = Book::create(scratch / "probe", {"probe", "", "", "", ""});
    ASSERT_TRUE(probe.isOk());
    ASSERT_TRUE((*probe)->catalogue().addFolio("A1").isOk());
  }
  const auto t0 = Clock::now();
  int status = 0;
  ::waitpid(startImport(scratch / "probe.recto", dir / "photos"), &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "reference import failed";
  const auto fullRun = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - t0);

  std::mt19937 rng(20261214);
  std::uniform_int_distribution<long> when(0, fullRun.count());
  int killedMidway = 0;
  for (int round = 0; round < 30; ++round) {
    const pid_t pid = startImport(root, dir / "photos");
    std::this_thread::sleep_for(std::chrono::microseconds(when(rng)));
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    killedMidway += WIFSIGNALED(status);
    expectRowsMatchFiles(root, round);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(killedMidway, 10) << "too few kills landed during an import to prove anything";

  // A last, uninterrupted import completes the set: every photo once, fsck clean.
  ::waitpid(startImport(root, dir / "photos"), &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  auto reopened = Book::open(root);
  ASSERT_TRUE(reopened.isOk());
  const auto images = (*reopened)->catalogue().images();
  ASSERT_EQ(images.size(), photos.size());
  for (const fs::path& p : photos) EXPECT_TRUE((*reopened)->catalogue().imageByHash(*sha256File(p)).has_value()) << p;
  auto report = checkBook(**reopened, JobContext::none());
  ASSERT_TRUE(report.isOk());
  for (const auto& p : report->problems) ADD_FAILURE() << p.message;
}

}  // namespace
}  // namespace recto::db
