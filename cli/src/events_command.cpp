// recto-cli events
#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>
#include <iostream>

#include "command.h"

namespace recto::cli {
namespace {

int listEvents(const Args& args) {
  auto limit = args.integer("limit", 1, 1 << 30);
  if (!limit) return fail(limit.error());
  auto book = openBook(args, "events", /*positionalBook=*/true);
  if (!book) return fail(book.error());
  db::Catalogue& catalogue = (*book)->catalogue();
  db::EventFilter filter;
  filter.type = args.value("type").value_or("");
  filter.limit = limit->value_or(0);
  if (auto label = args.value("side")) {
    auto side = catalogue.findSide(*label);
    if (!side) return fail(side.error());
    filter.sideId = side->id;
  }
  if (auto label = args.value("folio")) {
    auto folio = catalogue.findFolio(*label);
    if (!folio) return fail({ErrorCode::NotFound, "no folio " + *label + " in this book"});
    filter.folioId = folio->id;
  }
  const auto events = catalogue.events(filter);
  if (args.flag("json")) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : events) {
      nlohmann::json params = nlohmann::json::parse(e.parametersJson, nullptr, false);
      out.push_back({{"id", e.id}, {"type", e.type}, {"utc", e.utc}, {"agent", e.agent},
                     {"parameters", params.is_discarded() ? nlohmann::json(e.parametersJson) : params},
                     {"inputs", e.inputHashes}, {"outputs", e.outputHashes}, {"outcome", db::toString(e.outcome)},
                     {"message", e.message},
                     {"folio_id", e.folioId ? nlohmann::json(*e.folioId) : nlohmann::json()},
                     {"side_id", e.sideId ? nlohmann::json(*e.sideId) : nlohmann::json()}});
    }
    printJson(out.dump(2));
    return kExitOk;
  }
  // The type column is as wide as its longest entry ("reconstruct-texture"), so columns never run together.
  std::size_t typeWidth = 12;
  for (const auto& e : events) typeWidth = std::max(typeWidth, e.type.size() + 2);
  for (const auto& e : events) {
    std::cout << std::left << std::setw(6) << e.id << e.utc << "  " << std::setw(int(typeWidth)) << e.type
              << std::setw(9) << db::toString(e.outcome) << e.message << "  [" << e.agent << "]\n";
  }
  return kExitOk;
}

}  // namespace

std::vector<Command> eventsCommands() {
  return {
      {"events", "BOOK [--side S] [--folio F] [--type T] [--limit N]",
       "List the paradata events (what was done, when, by which software), newest first.",
       {{"book", true, "BOOK: the book folder (or give it as the first argument)"},
        {"side", true, "SIDE: only events of this side"},
        {"folio", true, "LABEL: only events of this folio and its sides"},
        {"type", true, "TYPE: only events of this type (import, fsck, folio-add, ...)"},
        {"limit", true, "N: at most N events"}},
       listEvents},
  };
}

}  // namespace recto::cli
