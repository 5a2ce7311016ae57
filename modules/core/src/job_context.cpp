#include "recto/core/job_context.h"

#include <algorithm>

namespace recto {

void JobContext::progress(double fraction, std::string_view stage) const {
  if (progress_) progress_(std::clamp(fraction, 0.0, 1.0), stage);
}

JobContext JobContext::slice(double from, double to) const {
  ProgressFn parent = progress_;
  return JobContext(
      [parent, from, to](double fraction, std::string_view stage) {
        if (parent) parent(from + (to - from) * std::clamp(fraction, 0.0, 1.0), stage);
      },
      stop_);
}

JobContext& JobContext::none() {
  static JobContext context;
  return context;
}

}  // namespace recto
