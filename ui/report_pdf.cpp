#include "report_pdf.h"

#include <QBuffer>
#include <QFile>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QTextDocument>
#include <QUrl>

#include <algorithm>
#include <system_error>

#include "qt_text.h"
#include "recto/core/durable_file.h"
#include "recto/core/version.h"

namespace recto::ui {
namespace {

namespace fs = std::filesystem;

/// Layout width of the text, in CSS pixels (A4's 210 mm at 96 DPI less the margins), so
/// the report keeps the proportions a browser gives it before it is scaled onto the page.
constexpr double kTextWidthPx = 720.0;
/// Margins of the page, millimetres.
constexpr double kMarginMm = 12.0;

/// The images the report refers to, loaded from its folder and registered with `doc` under
/// their own names, each given a width (at most `maxWidth`) so that two fit side by side.
/// The HTML is rewritten: `<img>` gets width and height, and two image paragraphs in a row
/// become one table row, so the four maps and histograms take two rows instead of four.
Result<QString> prepareImages(QString html, const fs::path& folder, QTextDocument& doc, double maxWidth) {
  static const QRegularExpression image(QStringLiteral(R"re(<img\s+src="([^"]+)"([^>]*)>)re"));
  QString out;
  qsizetype last = 0;
  for (auto it = image.globalMatch(html); it.hasNext();) {
    const QRegularExpressionMatch match = it.next();
    const QString name = match.captured(1);
    const fs::path file = folder / toPath(name);
    QImage loaded(qs(file));
    if (loaded.isNull()) {
      return Error{ErrorCode::NotFound,
                   "the report refers to " + ss(name) + ", which is missing or unreadable in " + folder.string()};
    }
    doc.addResource(QTextDocument::ImageResource, QUrl(name), loaded);
    const double width = std::min(maxWidth, double(loaded.width()));
    const double height = width * loaded.height() / std::max(1, loaded.width());
    out += html.mid(last, match.capturedStart() - last);
    out += QStringLiteral(R"re(<img src="%1" width="%2" height="%3"%4>)re")
               .arg(name)
               .arg(int(width))
               .arg(int(height))
               .arg(match.captured(2));
    last = match.capturedEnd();
  }
  out += html.mid(last);
  static const QRegularExpression pair(QStringLiteral(R"re(<p>\s*(<img[^>]*>)\s*</p>\s*<p>\s*(<img[^>]*>)\s*</p>)re"));
  out.replace(pair,
              QStringLiteral(R"re(<table cellspacing="0" cellpadding="2"><tr><td>\1</td><td>\2</td></tr></table>)re"));
  return out;
}

}  // namespace

Status writeReportPdf(const fs::path& reportHtml, const fs::path& pdf) {
  std::error_code ec;
  if (!fs::is_regular_file(reportHtml, ec)) {
    return Error{ErrorCode::NotFound, "there is no report at " + reportHtml.string()};
  }
  QFile file(qs(reportHtml));
  if (!file.open(QIODevice::ReadOnly)) {
    return Error{ErrorCode::Io, "cannot read " + reportHtml.string() + ": " + ss(file.errorString())};
  }
  const QString html = QString::fromUtf8(file.readAll());

  QTextDocument doc;
  doc.setDocumentMargin(0);
  doc.setTextWidth(kTextWidthPx);
  auto prepared = prepareImages(html, reportHtml.parent_path(), doc, kTextWidthPx * 0.49);
  if (!prepared) return prepared.error();
  doc.setHtml(*prepared);

  QBuffer bytes;
  bytes.open(QIODevice::WriteOnly);
  {
    QPdfWriter writer(&bytes);
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                     QMarginsF(kMarginMm, kMarginMm, kMarginMm, kMarginMm), QPageLayout::Millimeter));
    writer.setResolution(300);
    writer.setTitle(doc.metaInformation(QTextDocument::DocumentTitle));
    writer.setCreator(qs(agentString()));
    QPainter painter;
    if (!painter.begin(&writer)) return Error{ErrorCode::Io, "cannot start a PDF page for " + pdf.string()};
    // One page by construction: the whole document is scaled to fit the printable area and
    // no newPage() is ever issued.
    const QRectF page = writer.pageLayout().paintRectPixels(writer.resolution());
    const QSizeF size = doc.size();
    const double scale = std::min(page.width() / size.width(), page.height() / size.height());
    painter.scale(scale, scale);
    doc.drawContents(&painter);
    if (!painter.end()) return Error{ErrorCode::Io, "cannot finish the PDF for " + pdf.string()};
  }
  const QByteArray& data = bytes.data();
  return writeFileDurably(pdf, std::string_view(data.constData(), std::size_t(data.size())));
}

}  // namespace recto::ui
