#pragma once
/// A QA report (report.html with its images beside it) printed as one A4 page of PDF, so a
/// cataloguer can file it with the side. Used by the QA view's "Export PDF…" and by
/// `recto --report-pdf REPORT.html OUT.pdf`.
#include <filesystem>

#include "recto/core/result.h"

namespace recto::ui {

/// Lays out `reportHtml` (images resolved relative to its folder) with QTextDocument and
/// writes it, scaled down to fit, as a single A4 portrait page to `pdf` (written to a
/// temporary name and renamed). NotFound when the HTML file is missing, Io when it cannot be
/// read or the PDF cannot be written. Needs a QGuiApplication (fonts); any platform, offscreen
/// included.
Status writeReportPdf(const std::filesystem::path& reportHtml, const std::filesystem::path& pdf);

}  // namespace recto::ui
