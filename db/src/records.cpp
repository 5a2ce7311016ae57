#include "recto/db/records.h"

#include <algorithm>
#include <cctype>

namespace recto::db {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

}  // namespace

const char* toString(Face face) { return face == Face::Recto ? "recto" : "verso"; }

const char* toString(SideStatus status) {
  switch (status) {
    case SideStatus::New: return "new";
    case SideStatus::Captured: return "captured";
    case SideStatus::Reconstructed: return "reconstructed";
    case SideStatus::QaPassed: return "qa_passed";
    case SideStatus::QaFailed: return "qa_failed";
    case SideStatus::Restored: return "restored";
    case SideStatus::Exported: return "exported";
  }
  return "new";
}

const char* toString(ImageRole role) {
  switch (role) {
    case ImageRole::Overview: return "overview";
    case ImageRole::CloseUp: return "close-up";
    case ImageRole::Macro: return "macro";
  }
  return "close-up";
}

const char* toString(Outcome outcome) {
  switch (outcome) {
    case Outcome::Success: return "success";
    case Outcome::Partial: return "partial";
    case Outcome::Failure: return "failure";
  }
  return "failure";
}

std::optional<Face> faceFromString(const std::string& text) {
  const std::string t = lower(text);
  if (t == "recto" || t == "r") return Face::Recto;
  if (t == "verso" || t == "v") return Face::Verso;
  return std::nullopt;
}

std::optional<SideStatus> sideStatusFromString(const std::string& text) {
  for (SideStatus s : {SideStatus::New, SideStatus::Captured, SideStatus::Reconstructed,
                       SideStatus::QaPassed, SideStatus::QaFailed, SideStatus::Restored,
                       SideStatus::Exported}) {
    if (lower(text) == toString(s)) return s;
  }
  return std::nullopt;
}

std::optional<ImageRole> imageRoleFromString(const std::string& text) {
  const std::string t = lower(text);
  if (t == "overview") return ImageRole::Overview;
  if (t == "close-up" || t == "closeup" || t == "close_up") return ImageRole::CloseUp;
  if (t == "macro") return ImageRole::Macro;
  return std::nullopt;
}

std::optional<Outcome> outcomeFromString(const std::string& text) {
  for (Outcome o : {Outcome::Success, Outcome::Partial, Outcome::Failure}) {
    if (lower(text) == toString(o)) return o;
  }
  return std::nullopt;
}

std::string Side::label() const { return folioLabel + (face == Face::Recto ? "r" : "v"); }

}  // namespace recto::db
