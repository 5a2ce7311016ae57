#pragma once
// How recto-cli's commands are described and run: each command file contributes a list of
// Command entries; cli.cpp dispatches on the first words and prints --help from them.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "args.h"
#include "recto/core/job_context.h"
#include "recto/db/book.h"

namespace recto::cli {

/// Exit statuses of recto-cli.
enum ExitStatus : int { kExitOk = 0, kExitInternal = 1, kExitBadInput = 2 };

struct Command {
  std::string name;      // "book create"
  std::string synopsis;  // "BOOK --title TITLE [options]"
  std::string summary;   // one sentence
  std::vector<OptionSpec> options;
  std::function<int(const Args&)> run;
};

std::vector<Command> bookCommands();
std::vector<Command> folioCommands();
std::vector<Command> importCommands();
std::vector<Command> fsckCommands();
std::vector<Command> eventsCommands();
std::vector<Command> qualityCommands();
std::vector<Command> textureCommands();
std::vector<Command> reconstructCommands();
std::vector<Command> paramCommands();  // flatten (modules/param)
std::vector<Command> synthCommands();  // synth (modules/synth)
std::vector<Command> restoreCommands();  // restore (modules/restore)

/// Prints "recto-cli: message" on stderr and returns the exit status for the error's code.
int fail(const Error& error);
/// Exit status for an error code: 2 for what the user can fix, 1 for internal failures.
int exitStatusFor(ErrorCode code);

/// Opens the book named by --book (or the first positional when `positionalBook`), under the
/// lock with holder "recto-cli <command>".
Result<std::unique_ptr<db::Book>> openBook(const Args& args, const std::string& command,
                                           bool positionalBook = false);

/// A JobContext that draws a one-line progress bar on stderr when it is a terminal, and asks
/// the work to stop on Ctrl+C or SIGTERM while it lives (the work then cleans up and returns
/// Cancelled). One at a time.
class TerminalProgress {
 public:
  explicit TerminalProgress(bool enabled);
  ~TerminalProgress();
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;
  [[nodiscard]] const JobContext& context() const { return context_; }

 private:
  bool enabled_;
  bool drew_ = false;
  StopToken stop_;
  JobContext context_;
  void (*previousInterrupt_)(int) = nullptr;
  void (*previousTerminate_)(int) = nullptr;
};

/// Prints a JSON value on stdout (pretty, one trailing newline).
void printJson(const std::string& dumped);

/// Whether stderr is an interactive terminal (progress bars only then).
bool stderrIsTerminal();

}  // namespace recto::cli
