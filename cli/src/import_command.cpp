// recto-cli import
#include <nlohmann/json.hpp>

#include <iostream>

#include "command.h"
#include "recto/db/master_import.h"

namespace recto::cli {
namespace {

int importImages(const Args& args) {
  auto sideLabel = args.required("side");
  if (!sideLabel) return fail(sideLabel.error());
  if (args.positionals().empty()) return fail({ErrorCode::BadInput, "import needs FILES or a FOLDER of photographs"});
  db::ImportOptions options;
  if (auto role = args.value("role")) {
    auto parsed = db::imageRoleFromString(*role);
    if (!parsed) return fail({ErrorCode::BadInput, "--role must be overview, close-up or macro, not \"" + *role + "\""});
    options.role = *parsed;
  }
  if (auto check = args.value("check")) {
    if (*check == "full") options.check = capture::IntegrityCheck::FullDecode;
    else if (*check != "structure") return fail({ErrorCode::BadInput, "--check must be structure or full, not \"" + *check + "\""});
  }
  auto session = args.integer("session", 1, 1 << 30);
  if (!session) return fail(session.error());
  if (*session) options.sessionId = **session;
  options.operatorName = args.value("operator").value_or("");
  options.cameraBody = args.value("camera").value_or("");
  options.lens = args.value("lens").value_or("");
  options.lighting = args.value("lighting").value_or("");

  std::vector<std::filesystem::path> sources(args.positionals().begin(), args.positionals().end());
  auto files = db::expandImportSources(sources);
  if (!files) return fail(files.error());
  if (files->empty()) return fail({ErrorCode::BadInput, "no photographs found in the given folders"});

  auto book = openBook(args, "import");
  if (!book) return fail(book.error());

  // Ctrl+C stops after the current file and keeps what was imported.
  TerminalProgress progress(!args.flag("json"));
  auto report = db::importMasters(**book, *sideLabel, *files, options, progress.context());
  if (!report) return fail(report.error());

  using Kind = db::ImportItem::Kind;
  if (args.flag("json")) {
    nlohmann::json items = nlohmann::json::array();
    for (const auto& item : report->items) {
      nlohmann::json j{{"source", item.source.string()},
                       {"result", item.kind == Kind::Imported ? "imported" : item.kind == Kind::Duplicate ? "duplicate" : "rejected"},
                       {"message", item.message}};
      if (item.image) {
        j["path"] = item.image->path;
        j["sha256"] = item.image->sha256;
        j["width"] = item.image->width;
        j["height"] = item.image->height;
      }
      items.push_back(j);
    }
    printJson(nlohmann::json{{"side", *sideLabel}, {"imported", report->imported}, {"duplicates", report->duplicates},
                             {"rejected", report->rejected}, {"cancelled", report->cancelled}, {"bytes", report->bytes},
                             {"event", report->eventId}, {"session", report->sessionId}, {"items", items}}.dump(2));
  } else {
    for (const auto& item : report->items) {
      if (item.kind == Kind::Duplicate) std::cout << "skipped duplicate " << item.message << "\n";
    }
    std::cout << "imported " << report->imported << " of " << files->size() << " into " << *sideLabel << " ("
              << report->duplicates << " duplicates skipped, " << report->rejected << " rejected"
              << (report->cancelled ? ", cancelled" : "") << ")\n";
  }
  // Each rejected file gets its own line on stderr.
  for (const auto& item : report->items) {
    if (item.kind == Kind::Rejected) std::cerr << "recto-cli: rejected " << item.message << "\n";
  }
  return report->rejected > 0 || report->cancelled ? kExitBadInput : kExitOk;
}

}  // namespace

std::vector<Command> importCommands() {
  return {
      {"import", "--book BOOK --side SIDE FILES|FOLDER...",
       "Copy photographs into the book's masters (hashed, read-only, never modified) and record them.",
       {{"book", true, "BOOK: the book folder (required)"},
        {"side", true, "SIDE: the side they show, e.g. A1r (required)"},
        {"role", true, "ROLE: overview, close-up (default) or macro"},
        {"check", true, "HOW: structure (default, fast) or full (decode every pixel)"},
        {"session", true, "ID: add to an existing capture session"},
        {"operator", true, "NAME: photographer, for a new capture session"},
        {"camera", true, "TEXT: camera body (default from EXIF)"},
        {"lens", true, "TEXT: lens (default from EXIF)"},
        {"lighting", true, "TEXT: lighting set-up"}},
       importImages},
  };
}

}  // namespace recto::cli
