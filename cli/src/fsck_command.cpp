// recto-cli fsck
#include <nlohmann/json.hpp>

#include <iostream>

#include "command.h"
#include "recto/db/fsck.h"

namespace recto::cli {
namespace {

int fsck(const Args& args) {
  auto book = openBook(args, "fsck", /*positionalBook=*/true);
  if (!book) return fail(book.error());
  TerminalProgress progress(!args.flag("json"));
  auto report = db::checkBook(**book, progress.context());
  if (!report) return fail(report.error());
  if (args.flag("json")) {
    nlohmann::json problems = nlohmann::json::array();
    for (const auto& p : report->problems) {
      problems.push_back({{"kind", db::toString(p.kind)}, {"path", p.path}, {"message", p.message}});
    }
    printJson(nlohmann::json{{"ok", report->ok()}, {"images", report->imagesChecked},
                             {"bytes", report->bytesChecked}, {"problems", problems}}.dump(2));
  } else {
    for (const auto& p : report->problems) std::cout << db::toString(p.kind) << ": " << p.message << "\n";
    std::cout << "verified " << report->imagesChecked << " masters (" << report->bytesChecked / 1000000 << " MB): "
              << (report->ok() ? "no problems" : std::to_string(report->problems.size()) + " problems") << "\n";
  }
  if (!report->ok()) {
    std::cerr << "recto-cli: fsck found " << report->problems.size() << " problems in " << (*book)->root().string() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

std::vector<Command> fsckCommands() {
  return {
      {"fsck", "BOOK", "Verify every master's hash, the catalogue's integrity, orphans and missing files.",
       {{"book", true, "BOOK: the book folder (or give it as the first argument)"}}, fsck},
  };
}

}  // namespace recto::cli
