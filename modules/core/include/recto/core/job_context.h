#pragma once
/// JobContext: how long work reports progress and learns that it should stop, without Qt.
#include <atomic>
#include <functional>
#include <string>
#include <string_view>

namespace recto {

/// A stop flag shared between the party that asks and the work that checks.
class StopToken {
 public:
  void requestStop() { stop_.store(true, std::memory_order_relaxed); }
  [[nodiscard]] bool stopRequested() const { return stop_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> stop_{false};
};

/// Passed by reference to every long operation: report a fraction in [0, 1] and a stage
/// name, check stopRequested() once per item or iteration.
class JobContext {
 public:
  using ProgressFn = std::function<void(double fraction, std::string_view stage)>;

  JobContext() = default;
  explicit JobContext(ProgressFn progress, StopToken* stop = nullptr)
      : progress_(std::move(progress)), stop_(stop) {}

  void progress(double fraction, std::string_view stage) const;
  [[nodiscard]] bool stopRequested() const { return stop_ != nullptr && stop_->stopRequested(); }

  /// A context for one step of a longer job: the step's fractions [0, 1] are reported as
  /// [from, to] of this job; it stops when this one does. Must not outlive this context's stop token.
  [[nodiscard]] JobContext slice(double from, double to) const;

  /// A context that does nothing and never stops.
  static JobContext& none();

 private:
  ProgressFn progress_;
  StopToken* stop_ = nullptr;
};

}  // namespace recto
