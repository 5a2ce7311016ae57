#include "recto/core/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>

namespace recto {
namespace fs = std::filesystem;
namespace {

std::string findInPath(const std::string& program) {
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0 ? program : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

}  // namespace

Status ChildProcessOptions::Check() const {
  if (program.empty()) return Error{ErrorCode::BadInput, "no program to run"};
  if (logFile.empty()) return Error{ErrorCode::BadInput, "a child process needs a log file"};
  return {};
}

bool programAvailable(const std::string& program) { return !findInPath(program).empty(); }

Result<ChildProcessResult> runChildProcess(const ChildProcessOptions& options,
                                           const std::function<void(std::string_view)>& onLine,
                                           const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  const std::string executable = findInPath(options.program);
  if (executable.empty()) {
    return Error{ErrorCode::NotFound, "'" + options.program + "' is not installed or not in PATH"};
  }
  std::ofstream log(options.logFile, std::ios::app);
  if (!log) return Error{ErrorCode::Io, "cannot write log " + options.logFile.string()};
  log << "$ " << executable;
  for (const auto& a : options.arguments) log << ' ' << a;
  log << '\n';
  log.flush();

  int pipeFds[2];
  if (::pipe2(pipeFds, O_CLOEXEC) != 0) return Error{ErrorCode::Io, std::string("pipe: ") + std::strerror(errno)};
  const pid_t pid = ::fork();
  if (pid < 0) return Error{ErrorCode::Io, std::string("fork: ") + std::strerror(errno)};
  if (pid == 0) {
    ::dup2(pipeFds[1], STDOUT_FILENO);
    ::dup2(pipeFds[1], STDERR_FILENO);
    if (!options.workingDirectory.empty() && ::chdir(options.workingDirectory.c_str()) != 0) _exit(126);
    for (const auto& [key, value] : options.environment) ::setenv(key.c_str(), value.c_str(), 1);
    std::vector<char*> argv;
    std::string exe = executable;
    argv.push_back(exe.data());
    std::vector<std::string> args = options.arguments;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    _exit(127);
  }
  ::close(pipeFds[1]);

  std::deque<std::string> tail;
  std::string pending;
  bool stopped = false, killed = false;
  std::chrono::steady_clock::time_point stopTime;
  auto emit = [&](std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    log << line << '\n';
    if (onLine) onLine(line);
    tail.push_back(std::move(line));
    if (tail.size() > 8) tail.pop_front();
  };
  char buffer[8192];
  for (;;) {
    pollfd pfd{pipeFds[0], POLLIN, 0};
    const int ready = ::poll(&pfd, 1, 200);
    // The child is not reaped before the loop ends, so its pid cannot be reused meanwhile.
    if (context.stopRequested() && !stopped) {
      stopped = true;
      stopTime = std::chrono::steady_clock::now();
      ::kill(pid, SIGTERM);
    } else if (stopped && !killed && std::chrono::steady_clock::now() - stopTime > std::chrono::seconds(3)) {
      killed = true;
      ::kill(pid, SIGKILL);
    }
    if (ready <= 0) continue;
    const ssize_t n = ::read(pipeFds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    pending.append(buffer, std::size_t(n));
    for (std::size_t nl; (nl = pending.find('\n')) != std::string::npos;) {
      emit(pending.substr(0, nl));
      pending.erase(0, nl + 1);
    }
  }
  if (!pending.empty()) emit(pending);
  ::close(pipeFds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ChildProcessResult result;
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  for (const auto& line : tail) result.lastLines += line + "\n";
  log << "[exit " << result.exitCode << (result.signal != 0 ? ", signal " + std::to_string(result.signal) : "") << "]\n";
  if (stopped) return Error{ErrorCode::Cancelled, options.program + " was stopped"};
  if (result.exitCode == 127 && result.signal == 0 && tail.empty()) {
    return Error{ErrorCode::NotFound, "cannot start " + executable};
  }
  return result;
}

}  // namespace recto
