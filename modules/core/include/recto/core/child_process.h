#pragma once
/// Running an external tool (COLMAP, …) as a child process: arguments without a shell, its
/// output appended to a log file and handed line by line to a callback (for progress), stopped
/// when the JobContext asks.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "recto/core/job_context.h"
#include "recto/core/result.h"

namespace recto {

/// What to run and where.
struct ChildProcessOptions {
  std::string program;                       ///< name looked up in PATH, or a path
  std::vector<std::string> arguments;        ///< passed as they are, no shell
  std::map<std::string, std::string> environment;  ///< added to (or overriding) the parent's
  std::filesystem::path workingDirectory;    ///< empty: the parent's
  std::filesystem::path logFile;             ///< stdout and stderr appended here (required)
  [[nodiscard]] Status Check() const;
};

/// How a child ended.
struct ChildProcessResult {
  int exitCode = -1;   ///< exit status, or -1 when killed by a signal
  int signal = 0;      ///< the signal that ended it, 0 when it exited
  std::string lastLines;  ///< its last few output lines, for error messages
};

/// Runs the child to completion. `onLine` receives each output line as it appears (stdout and
/// stderr merged). Errors: NotFound when the program cannot be started (not installed),
/// Cancelled when `context` asked to stop (the child is sent SIGTERM, then SIGKILL).
Result<ChildProcessResult> runChildProcess(const ChildProcessOptions& options,
                                           const std::function<void(std::string_view)>& onLine,
                                           const JobContext& context);

/// Whether `program` is found in PATH (or is an executable path).
bool programAvailable(const std::string& program);

}  // namespace recto
