#include "recto/synth/page.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "parallel.h"
#include "random.h"
#include "word_list.h"

namespace recto::synth {

using detail::fbm;
using detail::hashWords;
using detail::smoothstep;
using detail::valueNoise;
using Eigen::Vector2d;
using Eigen::Vector3d;

Status PageOptions::Check() const {
  if (!(dpi >= 50 && dpi <= 600)) return Error{ErrorCode::BadInput, "page resolution must be between 50 and 600 DPI"};
  if (minLines < 1 || maxLines < minLines || maxLines > 200) {
    return Error{ErrorCode::BadInput, "text lines must satisfy 1 <= min <= max <= 200"};
  }
  if (threads < 0) return Error{ErrorCode::BadInput, "threads must be >= 0"};
  return {};
}

Vector3d Page::sample(const Vector2d& flatMm) const {
  const double s = pixelsPerMm();
  const double gx = std::clamp(flatMm.x() * s - 0.5, 0.0, double(width - 1) - 1e-9);
  const double gy = std::clamp(flatMm.y() * s - 0.5, 0.0, double(height - 1) - 1e-9);
  const int i = int(gx), j = int(gy);
  const double tx = gx - i, ty = gy - j;
  Vector3d out;
  for (int c = 0; c < 3; ++c) {
    auto at = [&](int x, int y) { return double(rgba[(std::size_t(y) * width + x) * 4 + c]); };
    const double a = at(i, j) + tx * (at(i + 1, j) - at(i, j));
    const double b = at(i, j + 1) + tx * (at(i + 1, j + 1) - at(i, j + 1));
    out[c] = (a + ty * (b - a)) / 255.0;
  }
  return out;
}

namespace {

// A rendered glyph bitmap at one size.
struct GlyphBitmap {
  int width = 0, rows = 0, left = 0, top = 0;
  double advance = 0;  // pixels
  std::vector<std::uint8_t> coverage;
};

class Font {
 public:
  ~Font() {
    if (face_ != nullptr) FT_Done_Face(face_);
    if (library_ != nullptr) FT_Done_FreeType(library_);
  }
  Status open(const std::filesystem::path& path) {
    if (FT_Init_FreeType(&library_) != 0) return Error{ErrorCode::Internal, "cannot initialise FreeType"};
    if (FT_New_Face(library_, path.string().c_str(), 0, &face_) != 0) {
      return Error{ErrorCode::BadInput, "cannot load the font " + path.string() + " (install fonts-urw-base35)"};
    }
    return {};
  }
  // Pixel size (ppem) at which the letter 'x' is `xHeightPx` tall.
  double ppemForXHeight(double xHeightPx) {
    FT_Set_Pixel_Sizes(face_, 0, 200);
    FT_Load_Char(face_, 'x', FT_LOAD_DEFAULT);
    const double h = double(face_->glyph->metrics.height) / 64.0;
    return 200.0 * xHeightPx / std::max(1.0, h);
  }
  const GlyphBitmap& glyph(char32_t c, int ppem) {
    auto key = std::make_pair(ppem, c);
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    FT_Set_Pixel_Sizes(face_, 0, FT_UInt(ppem));
    GlyphBitmap g;
    if (FT_Load_Char(face_, c, FT_LOAD_RENDER) == 0) {
      const FT_Bitmap& bm = face_->glyph->bitmap;
      g.width = int(bm.width);
      g.rows = int(bm.rows);
      g.left = face_->glyph->bitmap_left;
      g.top = face_->glyph->bitmap_top;
      g.advance = double(face_->glyph->advance.x) / 64.0;
      g.coverage.resize(std::size_t(g.width) * g.rows);
      for (int y = 0; y < g.rows; ++y) {
        for (int x = 0; x < g.width; ++x) g.coverage[std::size_t(y) * g.width + x] = bm.buffer[y * bm.pitch + x];
      }
    }
    return cache_.emplace(key, std::move(g)).first->second;
  }

 private:
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
  std::map<std::pair<int, char32_t>, GlyphBitmap> cache_;
};

// A glyph to draw: where, which size, in what ink.
struct Placement {
  char32_t c;
  int ppem;
  int x, y;  // bitmap origin: pen x and baseline y in pixels
  Vector3d ink;
};

}  // namespace

Result<Page> makePage(const DamageModel& damage, const PageOptions& options, std::uint64_t seed,
                      const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  Font font;
  if (auto s = font.open(options.fontPath); !s) return s.error();

  Page page;
  page.widthMm = damage.options().pageWidthMm;
  page.heightMm = damage.options().pageHeightMm;
  page.dpi = options.dpi;
  const double ppmm = page.pixelsPerMm();
  page.width = int(std::lround(page.widthMm * ppmm));
  page.height = int(std::lround(page.heightMm * ppmm));
  const double W = page.widthMm, H = page.heightMm;
  detail::Rng rng(hashWords(seed, 0x9A6E));

  // Layout: a text block with wider outer and lower margins, as in a medieval folio.
  Margins& m = page.margins;
  m.top = rng.uniform(32, 42) * H / 390;
  m.bottom = rng.uniform(68, 85) * H / 390;
  m.left = rng.uniform(30, 40) * W / 300;
  m.right = rng.uniform(55, 70) * W / 300;
  const int lineCount = rng.integer(options.minLines, options.maxLines);
  page.lineSpacingMm = (H - m.top - m.bottom) / lineCount;
  const double xHeight = page.lineSpacingMm * rng.uniform(0.28, 0.34);
  const int ppem = std::max(4, int(std::lround(font.ppemForXHeight(xHeight * ppmm))));
  const double baselineOffset = 0.72;  // of a line spacing, below the line's top
  auto baselineY = [&](int line) { return m.top + page.lineSpacingMm * (line + baselineOffset); };

  std::vector<Placement> placements;
  std::vector<int> placementGlyph;  // index into page.glyphs per placement
  const Vector3d baseInk(0.16, 0.105, 0.07);
  auto addGlyph = [&](char32_t c, int size, double penXmm, double baseYmm, const Vector3d& ink, int line) -> double {
    const GlyphBitmap& g = font.glyph(c, size);
    const int x = int(std::lround(penXmm * ppmm)), y = int(std::lround(baseYmm * ppmm));
    placements.push_back({c, size, x, y, ink});
    if (g.width > 0 && g.rows > 0) {
      Glyph glyph;
      glyph.character = c;
      glyph.line = line;
      glyph.minMm = Vector2d(x + g.left, y - g.top) / ppmm;
      glyph.maxMm = Vector2d(x + g.left + g.width, y - g.top + g.rows) / ppmm;
      page.glyphs.push_back(glyph);
    }
    return g.advance / ppmm;
  };
  auto wordWidth = [&](std::string_view w, int size) {
    double width = 0;
    for (char c : w) width += font.glyph(char32_t(c), size).advance;
    return width / ppmm;
  };

  // The initial spans three lines; the first lines are indented past it.
  double indent = 0;
  int indentedLines = 0;
  if (options.initial && lineCount >= 4) {
    const char32_t letter = U"ANIPSU"[rng.integer(0, 5)];
    const int initialPpem = int(std::lround(ppem * 4.6));
    const Vector3d red(0.58 + rng.uniform(-0.04, 0.04), 0.15, 0.09);
    const double w = addGlyph(letter, initialPpem, m.left, baselineY(2), red, -1);
    indent = w + 2.0;
    indentedLines = 3;
  }

  const double space = wordWidth(" ", ppem);
  const int inkWordSeed = rng.integer(0, 1 << 30);
  int wordCounter = 0;
  for (int line = 0; line < lineCount; ++line) {
    const double x0 = m.left + (line < indentedLines ? indent : 0), x1 = W - m.right;
    std::vector<std::string_view> words;
    double used = 0;
    for (;;) {
      std::string_view w = detail::kWords[std::size_t(rng.integer(0, int(std::size(detail::kWords)) - 1))];
      const double ww = wordWidth(w, ppem);
      const double need = used + (words.empty() ? 0 : space) + ww;
      if (need > x1 - x0) break;
      used = need;
      words.push_back(w);
    }
    if (words.empty()) continue;
    const bool last = line == lineCount - 1;
    const double gap = (!last && words.size() > 1) ? space + (x1 - x0 - used) / double(words.size() - 1) : space;
    TextLine tl;
    tl.kind = LineKind::Text;
    tl.xHeightMm = xHeight;
    const int lineIndex = int(page.lines.size());
    double pen = x0;
    const double y = baselineY(line);
    for (std::size_t k = 0; k < words.size(); ++k) {
      detail::Rng inkRng(hashWords(std::uint64_t(inkWordSeed), std::uint64_t(wordCounter++)));
      const Vector3d ink = baseInk * inkRng.uniform(0.8, 1.25);
      for (char c : words[k]) pen += addGlyph(char32_t(c), ppem, pen, y, ink, lineIndex);
      if (k + 1 < words.size()) pen += gap;
    }
    for (double x = x0;; x += 5.0) {
      tl.baselineMm.emplace_back(std::min(x, pen), y);
      if (x >= pen) break;
    }
    page.lines.push_back(std::move(tl));
  }

  // Marginal notes in the outer margin, smaller and paler.
  if (options.marginalia) {
    const int notes = rng.integer(2, 4);
    const int small = std::max(4, int(std::lround(ppem * 0.62)));
    for (int n = 0; n < notes; ++n) {
      const int line = rng.integer(0, lineCount - 1);
      const double x0 = W - m.right + 5, x1 = W - 6;
      double pen = x0;
      const double y = baselineY(line) + 0.3 * page.lineSpacingMm;
      TextLine tl;
      tl.kind = LineKind::Marginal;
      tl.xHeightMm = xHeight * 0.62;
      const int lineIndex = int(page.lines.size());
      const Vector3d ink = baseInk * 1.5;
      for (int k = 0; k < 2; ++k) {
        std::string_view w = detail::kWords[std::size_t(rng.integer(0, int(std::size(detail::kWords)) - 1))];
        if (pen + wordWidth(w, small) > x1) break;
        for (char c : w) pen += addGlyph(char32_t(c), small, pen, y, ink, lineIndex);
        pen += wordWidth(" ", small);
      }
      if (pen <= x0) continue;
      tl.baselineMm = {Vector2d(x0, y), Vector2d(pen, y)};
      page.lines.push_back(std::move(tl));
    }
  }
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "page generation was cancelled"};
  context.progress(0.1, "page: parchment");

  // Parchment albedo, row by row (sRGB in [0, 1]).
  const std::uint64_t s = hashWords(seed, 0xA1BED0);
  std::vector<float> rgb(std::size_t(page.width) * page.height * 3);
  const double fibreAngle = rng.uniform(-0.5, 0.5);
  const double ca = std::cos(fibreAngle), sa = std::sin(fibreAngle);
  const Vector3d parchment(0.86 + rng.uniform(-0.02, 0.02), 0.79, 0.65 + rng.uniform(-0.03, 0.03));
  const double blockLeft = m.left, blockRight = W - m.right, blockTop = m.top, blockBottom = H - m.bottom;
  const int rowsPerItem = 16;
  const int items = (page.height + rowsPerItem - 1) / rowsPerItem;
  detail::parallelFor(items, options.threads, [&](int item) {
    for (int j = item * rowsPerItem; j < std::min(page.height, (item + 1) * rowsPerItem); ++j) {
      const double y = (j + 0.5) / ppmm;
      for (int i = 0; i < page.width; ++i) {
        const double x = (i + 0.5) / ppmm;
        Vector3d c = parchment;
        c *= 1 + 0.07 * fbm(s + 1, x, y, 70, 3);
        c += Vector3d(0.03, 0.012, -0.03) * fbm(s + 2, x, y, 55, 2);
        const double fu = ca * x + sa * y, fv = -sa * x + ca * y;
        c *= 1 + 0.035 * valueNoise(s + 3, fu / 2.2, fv / 0.3) + 0.02 * valueNoise(s + 4, x / 0.12, y / 0.12);
        // Follicles: at most one dark speck per 1.2 mm cell.
        {
          const double cell = 1.2;
          const double gx = std::floor(x / cell), gy = std::floor(y / cell);
          const std::uint64_t h = hashWords(s + 5, std::uint64_t(std::int64_t(gx)), std::uint64_t(std::int64_t(gy)));
          if ((h & 0xFF) < 90) {
            const double px = (gx + 0.25 + 0.5 * detail::unitFromHash(hashWords(h, 1))) * cell;
            const double py = (gy + 0.25 + 0.5 * detail::unitFromHash(hashWords(h, 2))) * cell;
            const double r = 0.06 + 0.1 * detail::unitFromHash(hashWords(h, 3));
            const double d2 = ((x - px) * (x - px) + (y - py) * (y - py)) / (r * r);
            if (d2 < 9) c *= 1 - 0.14 * std::exp(-d2);
          }
        }
        // Stains with a darker tide line.
        const double st = fbm(s + 6, x, y, 45, 4);
        if (st > 0.3) {
          const double k = smoothstep(0.3, 0.48, st);
          c = c.cwiseProduct(Vector3d::Ones() - k * Vector3d(0.10, 0.16, 0.26));
          c *= 1 - 0.07 * std::exp(-std::pow((st - 0.31) / 0.015, 2));
        }
        // Ruling: faint lines under each text line and at the bounds of the block.
        if (x > blockLeft - 1 && x < blockRight + 1 && y > blockTop - 1 && y < blockBottom + 1) {
          const double rel = (y - m.top) / page.lineSpacingMm - baselineOffset;
          const double d = std::abs(rel - std::round(rel)) * page.lineSpacingMm;
          double rule = std::exp(-std::pow(d / 0.12, 2));
          rule = std::max({rule, std::exp(-std::pow((x - blockLeft) / 0.12, 2)), std::exp(-std::pow((x - blockRight) / 0.12, 2))});
          c *= 1 - 0.09 * rule;
        }
        // Scorch towards burnt edges.
        const double b = damage.burn({x, y});
        if (b > 0.05) {
          const double n = 0.12 * fbm(s + 7, x, y, 6, 2);
          c = c + smoothstep(0.25, 0.8, b + n) * (Vector3d(0.42, 0.27, 0.14) - c);
          c = c + smoothstep(0.78, 1.0, b + n) * (Vector3d(0.07, 0.055, 0.045) - c);
        }
        float* o = &rgb[(std::size_t(j) * page.width + i) * 3];
        for (int k = 0; k < 3; ++k) o[k] = float(std::clamp(c[k], 0.0, 1.0));
      }
    }
  });
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "page generation was cancelled"};
  context.progress(0.7, "page: ink");

  // Ink, with flaking and fading where the sheet is burnt.
  for (const Placement& p : placements) {
    const GlyphBitmap& g = font.glyph(p.c, p.ppem);
    for (int y = 0; y < g.rows; ++y) {
      const int py = p.y - g.top + y;
      if (py < 0 || py >= page.height) continue;
      for (int x = 0; x < g.width; ++x) {
        const int px = p.x + g.left + x;
        if (px < 0 || px >= page.width) continue;
        const double cov = g.coverage[std::size_t(y) * g.width + x] / 255.0;
        if (cov <= 0) continue;
        const double mx = (px + 0.5) / ppmm, my = (py + 0.5) / ppmm;
        double a = cov * 0.95;
        const double flake = fbm(s + 8, mx, my, 0.5, 2);
        if (flake > 0.42) a *= 0.25;
        a *= 1 - 0.6 * damage.burn({mx, my});
        float* o = &rgb[(std::size_t(py) * page.width + px) * 3];
        for (int k = 0; k < 3; ++k) o[k] = float(o[k] * (1 - a) + p.ink[k] * a);
      }
    }
  }

  page.rgba.resize(std::size_t(page.width) * page.height * 4);
  detail::parallelFor(items, options.threads, [&](int item) {
    for (int j = item * rowsPerItem; j < std::min(page.height, (item + 1) * rowsPerItem); ++j) {
      for (int i = 0; i < page.width; ++i) {
        const std::size_t k = std::size_t(j) * page.width + i;
        for (int c = 0; c < 3; ++c) page.rgba[k * 4 + c] = std::uint8_t(std::lround(rgb[k * 3 + c] * 255.0));
        page.rgba[k * 4 + 3] = damage.hasMaterial({(i + 0.5) / ppmm, (j + 0.5) / ppmm}) ? 255 : 0;
      }
    }
  });
  context.progress(1.0, "page");
  return page;
}

}  // namespace recto::synth
