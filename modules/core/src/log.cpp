#include "recto/core/log.h"

#include <atomic>
#include <cstdio>
#include <map>
#include <mutex>

namespace recto::log {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<int, Sink> sinks;
  int nextId = 1;
  std::atomic<int> threshold{static_cast<int>(Level::Warning)};
  std::atomic<bool> stderrEnabled{true};
};

Registry& registry() {
  static Registry r;
  return r;
}

const char* levelName(Level level) {
  switch (level) {
    case Level::Debug: return "debug";
    case Level::Info: return "info";
    case Level::Warning: return "warning";
    case Level::Error: return "error";
  }
  return "info";
}

}  // namespace

int addSink(Sink sink) {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  const int id = r.nextId++;
  r.sinks.emplace(id, std::move(sink));
  return id;
}

void removeSink(int id) {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  r.sinks.erase(id);
}

void setThreshold(Level level) { registry().threshold = static_cast<int>(level); }
Level threshold() { return static_cast<Level>(registry().threshold.load()); }
void setStderrEnabled(bool enabled) { registry().stderrEnabled = enabled; }

void write(Level level, std::string_view module, std::string_view message) {
  auto& r = registry();
  if (static_cast<int>(level) < r.threshold.load()) return;
  Record record{level, std::string(module), std::string(message)};
  std::lock_guard lock(r.mutex);
  if (r.stderrEnabled) {
    std::fprintf(stderr, "recto [%s] %s: %s\n", levelName(level), record.module.c_str(),
                 record.message.c_str());
  }
  for (auto& [id, sink] : r.sinks) sink(record);
}

}  // namespace recto::log
