#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <iostream>

#include "command.h"

namespace recto::cli {

int exitStatusFor(ErrorCode code) {
  switch (code) {
    case ErrorCode::BadInput:
    case ErrorCode::NotFound:
    case ErrorCode::Conflict:
    case ErrorCode::Locked:
    case ErrorCode::Corrupt:
    case ErrorCode::Cancelled: return kExitBadInput;
    case ErrorCode::Io:
    case ErrorCode::Internal: return kExitInternal;
  }
  return kExitInternal;
}

int fail(const Error& error) {
  std::cerr << "recto-cli: " << error.message << std::endl;
  return exitStatusFor(error.code);
}

Result<std::unique_ptr<db::Book>> openBook(const Args& args, const std::string& command, bool positionalBook) {
  std::optional<std::string> path = args.value("book");
  if (!path && positionalBook && !args.positionals().empty()) path = args.positionals().front();
  if (!path || path->empty()) return Error{ErrorCode::BadInput, "missing --book BOOK (a folder NAME.recto)"};
  db::BookOpenOptions options;
  options.holder = "recto-cli " + command;
  return db::Book::open(*path, options);
}

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) != 0; }

namespace {
StopToken* gInterruptStop = nullptr;
extern "C" void requestStopOnSignal(int) {
  if (gInterruptStop != nullptr) gInterruptStop->requestStop();
}
}  // namespace

TerminalProgress::TerminalProgress(bool enabled)
    : enabled_(enabled && stderrIsTerminal()),
      context_(
          [this](double fraction, std::string_view stage) {
            if (!enabled_) return;
            const int width = 30, filled = int(fraction * width + 0.5);
            std::fprintf(stderr, "\r[%-*s] %3d%% %-40.40s", width, std::string(std::size_t(filled), '#').c_str(),
                         int(fraction * 100 + 0.5), std::string(stage).c_str());
            std::fflush(stderr);
            drew_ = true;
          },
          &stop_) {
  gInterruptStop = &stop_;
  previousInterrupt_ = std::signal(SIGINT, requestStopOnSignal);
  previousTerminate_ = std::signal(SIGTERM, requestStopOnSignal);
}

TerminalProgress::~TerminalProgress() {
  std::signal(SIGINT, previousInterrupt_ == SIG_ERR ? SIG_DFL : previousInterrupt_);
  std::signal(SIGTERM, previousTerminate_ == SIG_ERR ? SIG_DFL : previousTerminate_);
  gInterruptStop = nullptr;
  if (drew_) std::fprintf(stderr, "\r%80s\r", "");
}

void printJson(const std::string& dumped) { std::cout << dumped << std::endl; }

}  // namespace recto::cli
