#pragma once
/// How a side's pipeline status looks in the catalogue: an icon drawn with QPainter (a
/// coloured disc with a glyph, so it reads in monochrome too) and a translated name.
#include <QIcon>
#include <QString>

#include "recto/db/records.h"

namespace recto::ui {

/// The icon of `status` (cached; call on the GUI thread).
QIcon statusIcon(db::SideStatus status);
/// The user-visible, translated name of `status` ("images captured", "QA passed", ...).
QString statusName(db::SideStatus status);
/// Translated name of a face ("recto" / "verso").
QString faceName(db::Face face);
/// Translated name of an image role.
QString roleName(db::ImageRole role);
/// Translated name of an event outcome.
QString outcomeName(db::Outcome outcome);

}  // namespace recto::ui
