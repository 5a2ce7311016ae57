// recto-cli book create | book info
#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>

#include "command.h"

namespace recto::cli {
namespace {

int createBook(const Args& args) {
  if (args.positionals().size() != 1) return fail({ErrorCode::BadInput, "book create needs one BOOK folder"});
  auto title = args.required("title");
  if (!title) return fail(title.error());
  db::BookInfo info;
  info.title = *title;
  info.institution = args.value("institution").value_or("");
  info.shelfmark = args.value("shelfmark").value_or("");
  info.notes = args.value("notes").value_or("");
  db::BookOpenOptions options;
  options.holder = "recto-cli book create";
  auto book = db::Book::create(args.positionals().front(), info, options);
  if (!book) return fail(book.error());
  if (args.flag("json")) {
    printJson(nlohmann::json{{"book", (*book)->root().string()}, {"title", info.title},
                             {"schema", db::Book::schemaVersion()}}.dump(2));
  } else {
    std::cout << "created book \"" << info.title << "\" at " << (*book)->root().string() << "\n";
  }
  return kExitOk;
}

std::string megabytes(std::int64_t bytes) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << double(bytes) / 1e6 << " MB";
  return out.str();
}

int bookInfo(const Args& args) {
  auto book = openBook(args, "book info", /*positionalBook=*/true);
  if (!book) return fail(book.error());
  db::Catalogue& catalogue = (*book)->catalogue();
  const db::BookInfo info = catalogue.bookInfo();
  const db::CatalogueSummary summary = catalogue.summary();
  if (args.flag("json")) {
    nlohmann::json byStatus = nlohmann::json::object();
    for (auto [status, count] : summary.sidesByStatus) byStatus[db::toString(status)] = count;
    printJson(nlohmann::json{{"book", (*book)->root().string()},
                             {"title", info.title},
                             {"institution", info.institution},
                             {"shelfmark", info.shelfmark},
                             {"notes", info.notes},
                             {"created", info.createdUtc},
                             {"schema", (*book)->database().userVersion()},
                             {"folios", summary.folios},
                             {"sides", summary.sides},
                             {"blank_sides", summary.blankSides},
                             {"images", summary.images},
                             {"image_bytes", summary.imageBytes},
                             {"events", summary.events},
                             {"sides_by_status", byStatus}}.dump(2));
    return kExitOk;
  }
  std::cout << info.title << "\n";
  if (!info.institution.empty() || !info.shelfmark.empty()) {
    std::cout << "  " << info.institution << (info.institution.empty() || info.shelfmark.empty() ? "" : ", ")
              << info.shelfmark << "\n";
  }
  std::cout << "  book      " << (*book)->root().string() << " (schema " << (*book)->database().userVersion()
            << ", created " << info.createdUtc << ")\n"
            << "  folios    " << summary.folios << "\n"
            << "  sides     " << summary.sides << " (" << summary.blankSides << " blank)\n"
            << "  images    " << summary.images << " masters, " << megabytes(summary.imageBytes) << "\n"
            << "  events    " << summary.events << "\n";
  for (auto [status, count] : summary.sidesByStatus) {
    std::cout << "  " << std::left << std::setw(14) << db::toString(status) << count << " sides\n";
  }
  return kExitOk;
}

}  // namespace

std::vector<Command> bookCommands() {
  return {
      {"book create", "BOOK --title TITLE [options]", "Create a new book folder BOOK.recto with an empty catalogue.",
       {{"title", true, "TEXT: title of the book (required)"},
        {"institution", true, "TEXT: holding institution"},
        {"shelfmark", true, "TEXT: shelfmark or archive reference"},
        {"notes", true, "TEXT: free notes"}},
       createBook},
      {"book info", "BOOK", "Print the book's metadata and a summary of its catalogue.",
       {{"book", true, "BOOK: the book folder (or give it as the first argument)"}},
       bookInfo},
  };
}

}  // namespace recto::cli
