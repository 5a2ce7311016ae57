// recto-cli folio add | folio list | folio set | side list | side set
#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>

#include "command.h"

namespace recto::cli {
namespace {

nlohmann::json folioJson(const db::Folio& f) {
  const db::DamageAssessment& d = f.damage;
  return {{"id", f.id},
          {"label", f.label},
          {"group", f.group},
          {"position", f.position},
          {"damage",
           {{"planar_distortion", d.planarDistortion},
            {"shrinking", d.shrinking},
            {"tears", d.tears},
            {"calcite", d.calcite},
            {"gelatinisation", d.gelatinisation},
            {"ink_loss", d.inkLoss},
            {"notes", d.notes}}}};
}

nlohmann::json sideJson(const db::Side& s) {
  return {{"id", s.id}, {"label", s.label()}, {"folio", s.folioLabel}, {"face", db::toString(s.face)},
          {"blank", s.blank}, {"status", db::toString(s.status)}, {"images", s.imageCount}};
}

int addFolio(const Args& args) {
  if (args.positionals().empty()) return fail({ErrorCode::BadInput, "folio add needs at least one LABEL"});
  auto position = args.integer("position", 0, 1000000);
  if (!position) return fail(position.error());
  auto book = openBook(args, "folio add");
  if (!book) return fail(book.error());
  db::Catalogue& catalogue = (*book)->catalogue();
  nlohmann::json added = nlohmann::json::array();
  // All labels or none: one transaction for the whole command.
  db::Transaction tx((*book)->database());
  std::optional<int> next = *position;
  for (const std::string& label : args.positionals()) {
    auto folio = catalogue.addFolio(label, args.value("group").value_or(""), next);
    if (!folio) return fail(folio.error());
    if (next) ++*next;
    db::Event event;
    event.type = "folio-add";
    event.folioId = folio->id;
    event.parametersJson = folioJson(*folio).dump();
    event.message = "added folio " + folio->label + " with sides " + folio->label + "r and " + folio->label + "v";
    catalogue.recordEvent(event);
    added.push_back(folioJson(*folio));
  }
  tx.commit();
  if (args.flag("json")) {
    printJson(added.dump(2));
  } else {
    for (const auto& f : added) std::cout << "added folio " << f["label"].get<std::string>() << " (sides r, v)\n";
  }
  return kExitOk;
}

int listFolios(const Args& args) {
  auto book = openBook(args, "folio list");
  if (!book) return fail(book.error());
  db::Catalogue& catalogue = (*book)->catalogue();
  const auto folios = catalogue.folios();
  if (args.flag("json")) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& f : folios) out.push_back(folioJson(f));
    printJson(out.dump(2));
    return kExitOk;
  }
  std::cout << std::left << std::setw(10) << "folio" << std::setw(24) << "group" << std::setw(6) << "pos"
            << "damage (planar/shrink/tears/calcite/gel/ink)\n";
  for (const auto& f : folios) {
    const auto& d = f.damage;
    std::cout << std::setw(10) << f.label << std::setw(24) << f.group << std::setw(6) << f.position << d.planarDistortion
              << "/" << d.shrinking << "/" << d.tears << "/" << d.calcite << "/G" << d.gelatinisation << "/" << d.inkLoss
              << (d.notes.empty() ? "" : "  " + d.notes) << "\n";
  }
  return kExitOk;
}

// Reads a damage grade flag: 0–3, or G0–G3 for gelatinisation.
Status readGrade(const Args& args, const std::string& name, int& grade) {
  auto v = args.value(name);
  if (!v) return {};
  std::string text = *v;
  if (name == "gelatinisation" && !text.empty() && (text[0] == 'G' || text[0] == 'g')) text = text.substr(1);
  if (text.size() != 1 || text[0] < '0' || text[0] > '3') {
    return Error{ErrorCode::BadInput, "--" + name + " must be a grade from 0 to 3" +
                                          (name == "gelatinisation" ? " (or G0–G3)" : "") + ", not \"" + *v + "\""};
  }
  grade = text[0] - '0';
  return {};
}

int setFolio(const Args& args) {
  if (args.positionals().size() != 1) return fail({ErrorCode::BadInput, "folio set needs one LABEL"});
  auto position = args.integer("position", 0, 1000000);
  if (!position) return fail(position.error());
  auto book = openBook(args, "folio set");
  if (!book) return fail(book.error());
  db::Catalogue& catalogue = (*book)->catalogue();
  auto folio = catalogue.findFolio(args.positionals().front());
  if (!folio) return fail({ErrorCode::NotFound, "no folio " + args.positionals().front() + " in this book"});
  const db::Folio before = *folio;
  if (auto v = args.value("label")) folio->label = *v;
  if (auto v = args.value("group")) folio->group = *v;
  if (*position) folio->position = **position;
  db::DamageAssessment& d = folio->damage;
  for (auto [name, grade] : {std::pair<const char*, int*>{"planar-distortion", &d.planarDistortion},
                             {"shrinking", &d.shrinking}, {"tears", &d.tears}, {"calcite", &d.calcite},
                             {"gelatinisation", &d.gelatinisation}, {"ink-loss", &d.inkLoss}}) {
    if (auto s = readGrade(args, name, *grade); !s) return fail(s.error());
  }
  if (auto v = args.value("damage-notes")) d.notes = *v;
  db::Transaction tx((*book)->database());
  if (auto s = catalogue.updateFolio(*folio); !s) return fail(s.error());
  db::Event event;
  event.type = "folio-edit";
  event.folioId = folio->id;
  event.parametersJson = nlohmann::json{{"before", folioJson(before)}, {"after", folioJson(*folio)}}.dump();
  event.message = "edited folio " + folio->label;
  catalogue.recordEvent(event);
  tx.commit();
  if (args.flag("json")) printJson(folioJson(*folio).dump(2));
  else std::cout << "updated folio " << folio->label << "\n";
  return kExitOk;
}

int listSides(const Args& args) {
  auto book = openBook(args, "side list");
  if (!book) return fail(book.error());
  db::Catalogue& catalogue = (*book)->catalogue();
  std::optional<db::RowId> folioId;
  if (auto label = args.value("folio")) {
    auto folio = catalogue.findFolio(*label);
    if (!folio) return fail({ErrorCode::NotFound, "no folio " + *label + " in this book"});
    folioId = folio->id;
  }
  const auto sides = catalogue.sides(folioId);
  if (args.flag("json")) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& s : sides) out.push_back(sideJson(s));
    printJson(out.dump(2));
    return kExitOk;
  }
  std::cout << std::left << std::setw(10) << "side" << std::setw(16) << "status" << std::setw(8) << "images" << "blank\n";
  for (const auto& s : sides) {
    std::cout << std::setw(10) << s.label() << std::setw(16) << db::toString(s.status) << std::setw(8) << s.imageCount
              << (s.blank ? "yes" : "") << "\n";
  }
  return kExitOk;
}

int setSide(const Args& args) {
  if (args.positionals().size() != 1) return fail({ErrorCode::BadInput, "side set needs one SIDE (e.g. A1r)"});
  auto book = openBook(args, "side set");
  if (!book) return fail(book.error());
  db::Catalogue& catalogue = (*book)->catalogue();
  auto side = catalogue.findSide(args.positionals().front());
  if (!side) return fail(side.error());
  std::optional<bool> blank;
  if (auto v = args.value("blank")) {
    if (*v == "yes" || *v == "true" || *v == "1") blank = true;
    else if (*v == "no" || *v == "false" || *v == "0") blank = false;
    else return fail({ErrorCode::BadInput, "--blank must be yes or no, not \"" + *v + "\""});
  }
  std::optional<db::SideStatus> status;
  if (auto v = args.value("status")) {
    status = db::sideStatusFromString(*v);
    if (!status) {
      return fail({ErrorCode::BadInput, "unknown status \"" + *v +
                                            "\" (new, captured, reconstructed, qa_passed, qa_failed, restored, exported)"});
    }
  }
  db::Transaction tx((*book)->database());
  if (blank) catalogue.setSideBlank(side->id, *blank);
  if (status) catalogue.setSideStatus(side->id, *status);
  db::Event event;
  event.type = "side-edit";
  event.sideId = side->id;
  event.folioId = side->folioId;
  event.parametersJson = nlohmann::json{{"blank", blank ? nlohmann::json(*blank) : nlohmann::json()},
                                        {"status", status ? nlohmann::json(db::toString(*status)) : nlohmann::json()}}.dump();
  event.message = "edited side " + side->label();
  catalogue.recordEvent(event);
  tx.commit();
  auto updated = catalogue.side(side->id);
  if (args.flag("json")) printJson(sideJson(*updated).dump(2));
  else std::cout << "updated side " << updated->label() << ": " << db::toString(updated->status) << (updated->blank ? ", blank" : "") << "\n";
  return kExitOk;
}

const OptionSpec kBookOption{"book", true, "BOOK: the book folder (required)"};

}  // namespace

std::vector<Command> folioCommands() {
  return {
      {"folio add", "--book BOOK LABEL... [--group G] [--position N]",
       "Add folios (each with a recto and a verso side), e.g. A1 A2 A3.",
       {kBookOption, {"group", true, "TEXT: group, e.g. the livery company"},
        {"position", true, "N: position of the first folio (default: after the last)"}},
       addFolio},
      {"folio list", "--book BOOK", "List the folios with their group, position and damage assessment.", {kBookOption}, listFolios},
      {"folio set", "--book BOOK LABEL [options]", "Edit a folio's metadata and damage assessment (grades 0-3).",
       {kBookOption,
        {"label", true, "TEXT: new label"},
        {"group", true, "TEXT: group"},
        {"position", true, "N: position in the book"},
        {"planar-distortion", true, "0-3: planar distortion"},
        {"shrinking", true, "0-3: shrinking"},
        {"tears", true, "0-3: tears and losses"},
        {"calcite", true, "0-3: calcite deposits"},
        {"gelatinisation", true, "G0-G3: gelatinisation"},
        {"ink-loss", true, "0-3: ink loss"},
        {"damage-notes", true, "TEXT: free notes on the damage"}},
       setFolio},
      {"side list", "--book BOOK [--folio LABEL]", "List sides with their workflow status and image counts.",
       {kBookOption, {"folio", true, "LABEL: only the sides of this folio"}}, listSides},
      {"side set", "--book BOOK SIDE [--blank yes|no] [--status S]", "Mark a side blank or set its workflow status.",
       {kBookOption, {"blank", true, "yes|no: the side carries no text"},
        {"status", true, "S: new, captured, reconstructed, qa_passed, qa_failed, restored, exported"}},
       setSide},
  };
}

}  // namespace recto::cli
