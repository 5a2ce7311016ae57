#include "recto/db/catalogue.h"

#include <gtest/gtest.h>

#include "recto/db/book.h"
#include "test_support.h"

namespace recto::db {
namespace {

class CatalogueTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto b = Book::create(dir / "gpb", {"Great Parchment Book", "LMA", "CLA/008", "", ""});
    ASSERT_TRUE(b.isOk()) << b.error().message;
    book = std::move(b).value();
  }
  Catalogue& catalogue() { return book->catalogue(); }
  test::TempDir dir;
  std::unique_ptr<Book> book;
};

TEST_F(CatalogueTest, BookInfoRoundTrips) {
  BookInfo info = catalogue().bookInfo();
  EXPECT_EQ(info.title, "Great Parchment Book");
  EXPECT_EQ(info.institution, "LMA");
  EXPECT_EQ(info.shelfmark, "CLA/008");
  EXPECT_EQ(info.createdUtc.size(), 20u);
  info.notes = "165 folios";
  catalogue().setBookInfo(info);
  EXPECT_EQ(catalogue().bookInfo().notes, "165 folios");
}

TEST_F(CatalogueTest, AddFolioCreatesRectoAndVersoInOrder) {
  ASSERT_TRUE(catalogue().addFolio("A2", "Goldsmiths").isOk());
  ASSERT_TRUE(catalogue().addFolio("A1", "Goldsmiths", 0).isOk());
  const auto folios = catalogue().folios();
  ASSERT_EQ(folios.size(), 2u);
  EXPECT_EQ(folios[0].label, "A1");  // position 0 sorts first
  EXPECT_EQ(folios[1].label, "A2");
  const auto sides = catalogue().sides();
  ASSERT_EQ(sides.size(), 4u);
  EXPECT_EQ(sides[0].label(), "A1r");
  EXPECT_EQ(sides[1].label(), "A1v");
  EXPECT_EQ(sides[2].label(), "A2r");
  EXPECT_EQ(sides[0].status, SideStatus::New);
}

TEST_F(CatalogueTest, RejectsBadAndDuplicateLabels) {
  ASSERT_TRUE(catalogue().addFolio("A1").isOk());
  auto again = catalogue().addFolio("A1");
  ASSERT_FALSE(again.isOk());
  EXPECT_EQ(again.error().code, ErrorCode::Conflict);
  for (const char* bad : {"", " A1", "A 1", "A1/../x", "-A"}) {
    auto r = catalogue().addFolio(bad);
    ASSERT_FALSE(r.isOk()) << "accepted \"" << bad << "\"";
    EXPECT_EQ(r.error().code, ErrorCode::BadInput);
  }
  EXPECT_EQ(catalogue().folios().size(), 1u);
  EXPECT_EQ(catalogue().sides().size(), 2u);
}

TEST_F(CatalogueTest, FindSideUnderstandsLabels) {
  ASSERT_TRUE(catalogue().addFolio("B12").isOk());
  for (const char* label : {"B12r", "B12 recto", "B12-r", "B12R"}) {
    auto side = catalogue().findSide(label);
    ASSERT_TRUE(side.isOk()) << label;
    EXPECT_EQ(side->face, Face::Recto);
  }
  EXPECT_EQ(catalogue().findSide("B12v")->face, Face::Verso);
  EXPECT_EQ(catalogue().findSide("B13r").error().code, ErrorCode::NotFound);
  EXPECT_EQ(catalogue().findSide("B12").error().code, ErrorCode::BadInput);  // no face given
}

TEST_F(CatalogueTest, DamageAssessmentIsStoredAndValidated) {
  auto folio = catalogue().addFolio("C3");
  ASSERT_TRUE(folio.isOk());
  Folio f = *folio;
  f.damage = {3, 2, 1, 0, 3, 2, "calcite along the gutter"};
  f.group = "Mercers";
  ASSERT_TRUE(catalogue().updateFolio(f).isOk());
  EXPECT_EQ(*catalogue().folio(f.id), f);
  f.damage.gelatinisation = 4;
  EXPECT_EQ(catalogue().updateFolio(f).error().code, ErrorCode::BadInput);
  EXPECT_EQ(catalogue().folio(f.id)->damage.gelatinisation, 3);
}

TEST_F(CatalogueTest, ChangesAreNotifiedOnlyAfterCommit) {
  std::vector<Change> seen;
  const int id = catalogue().subscribe([&](const Change& c) { seen.push_back(c); });
  {
    Transaction tx(book->database());
    ASSERT_TRUE(catalogue().addFolio("D1").isOk());
    EXPECT_TRUE(seen.empty()) << "notified before commit";
    // rolled back: no folio, no notification
  }
  EXPECT_TRUE(seen.empty());
  EXPECT_FALSE(catalogue().findFolio("D1").has_value());
  ASSERT_TRUE(catalogue().addFolio("D1").isOk());
  ASSERT_EQ(seen.size(), 3u);  // two sides and the folio
  EXPECT_EQ(seen.back().table, Change::Table::Folio);
  EXPECT_EQ(seen.back().kind, Change::Kind::Inserted);
  catalogue().unsubscribe(id);
  ASSERT_TRUE(catalogue().addFolio("D2").isOk());
  EXPECT_EQ(seen.size(), 3u);
}

TEST_F(CatalogueTest, EventsFilterBySideAndFolio) {
  ASSERT_TRUE(catalogue().addFolio("E1").isOk());
  ASSERT_TRUE(catalogue().addFolio("E2").isOk());
  const Side e1r = *catalogue().findSide("E1r");
  const Side e2v = *catalogue().findSide("E2v");
  Event a;
  a.type = "import";
  a.sideId = e1r.id;
  a.inputHashes = {std::string(64, 'a')};
  a.parametersJson = R"({"files": 1})";
  catalogue().recordEvent(a);
  Event b;
  b.type = "import";
  b.sideId = e2v.id;
  b.outcome = Outcome::Partial;
  catalogue().recordEvent(b);
  Event c;
  c.type = "folio-edit";
  c.folioId = e1r.folioId;
  catalogue().recordEvent(c);

  EventFilter bySide;
  bySide.sideId = e1r.id;
  auto events = catalogue().events(bySide);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].inputHashes, a.inputHashes);
  EXPECT_EQ(events[0].agent.rfind("Recto ", 0), 0u);
  EXPECT_EQ(events[0].utc.back(), 'Z');
  EventFilter byFolio;
  byFolio.folioId = e1r.folioId;
  EXPECT_EQ(catalogue().events(byFolio).size(), 2u);  // the side's import and the folio edit
  EventFilter byType;
  byType.type = "import";
  auto imports = catalogue().events(byType);
  ASSERT_EQ(imports.size(), 2u);
  EXPECT_EQ(imports[0].outcome, Outcome::Partial);  // newest first
}

TEST_F(CatalogueTest, ForeignKeysAreEnforced) {
  ImageRecord r;
  r.sideId = 999;  // no such side
  r.path = "masters/x.jpg";
  r.originalName = "x.jpg";
  r.sha256 = std::string(64, 'b');
  r.bytes = 1;
  r.width = r.height = 1;
  r.format = "jpeg";
  try {
    catalogue().addImage(r);
    FAIL() << "an image of a side that does not exist was accepted";
  } catch (const DbError& e) {
    EXPECT_TRUE(e.isConstraintViolation());
    EXPECT_NE(std::string(e.what()).find("INSERT INTO image"), std::string::npos) << "message carries the SQL";
  }
  EXPECT_TRUE(catalogue().images().empty());
}

TEST_F(CatalogueTest, RemoveFolioUndoesAddButNeverDropsMasters) {
  auto folio = catalogue().addFolio("R1");
  ASSERT_TRUE(folio.isOk());
  Event e;
  e.type = "folio-add";
  e.folioId = folio->id;
  catalogue().recordEvent(e);
  ASSERT_TRUE(catalogue().removeFolio(folio->id).isOk());
  EXPECT_FALSE(catalogue().findFolio("R1").has_value());
  EXPECT_TRUE(catalogue().sides().empty());
  EventFilter f;
  f.type = "folio-add";
  ASSERT_EQ(catalogue().events(f).size(), 1u);  // the record stays
  EXPECT_FALSE(catalogue().events(f)[0].folioId.has_value());
  EXPECT_EQ(catalogue().removeFolio(folio->id).error().code, ErrorCode::NotFound);

  auto kept = catalogue().addFolio("R2");
  ImageRecord r;
  r.sideId = catalogue().findSide("R2r")->id;
  r.path = "masters/R2r/x.jpg";
  r.originalName = "x.jpg";
  r.sha256 = std::string(64, 'c');
  r.bytes = 1;
  r.width = r.height = 1;
  r.format = "jpeg";
  catalogue().addImage(r);
  auto refused = catalogue().removeFolio(kept->id);
  ASSERT_FALSE(refused.isOk());
  EXPECT_EQ(refused.error().code, ErrorCode::Conflict);
  EXPECT_TRUE(catalogue().findFolio("R2").has_value());
  EXPECT_EQ(catalogue().images().size(), 1u);
}

TEST_F(CatalogueTest, SummaryCounts) {
  ASSERT_TRUE(catalogue().addFolio("F1").isOk());
  ASSERT_TRUE(catalogue().addFolio("F2").isOk());
  catalogue().setSideBlank(catalogue().findSide("F2v")->id, true);
  catalogue().setSideStatus(catalogue().findSide("F1r")->id, SideStatus::Captured);
  const CatalogueSummary s = catalogue().summary();
  EXPECT_EQ(s.folios, 2);
  EXPECT_EQ(s.sides, 4);
  EXPECT_EQ(s.blankSides, 1);
  EXPECT_EQ(s.images, 0);
  EXPECT_EQ(s.events, 1);  // book-create
  int captured = 0;
  for (auto [status, n] : s.sidesByStatus) if (status == SideStatus::Captured) captured = n;
  EXPECT_EQ(captured, 1);
}

}  // namespace
}  // namespace recto::db
