#pragma once
/// The logger facade: every library logs through here with a level and a module tag; the
/// command line prints to stderr, the GUI's log view adds its own sink.
#include <functional>
#include <string>
#include <string_view>

namespace recto::log {

enum class Level { Debug = 0, Info = 1, Warning = 2, Error = 3 };

/// One log record, as sinks receive it.
struct Record {
  Level level = Level::Info;
  std::string module;   ///< e.g. "db", "capture"
  std::string message;  ///< one line, no trailing newline
};

using Sink = std::function<void(const Record&)>;

/// Adds a sink; returns an id for removeSink. Sinks are called under a lock, so keep them short.
int addSink(Sink sink);
void removeSink(int id);
/// Records below this level are dropped (default Warning, so libraries stay quiet).
void setThreshold(Level level);
Level threshold();
/// Whether the built-in stderr sink prints (on by default; the GUI turns it off).
void setStderrEnabled(bool enabled);

void write(Level level, std::string_view module, std::string_view message);
inline void debug(std::string_view m, std::string_view s) { write(Level::Debug, m, s); }
inline void info(std::string_view m, std::string_view s) { write(Level::Info, m, s); }
inline void warning(std::string_view m, std::string_view s) { write(Level::Warning, m, s); }
inline void error(std::string_view m, std::string_view s) { write(Level::Error, m, s); }

}  // namespace recto::log
