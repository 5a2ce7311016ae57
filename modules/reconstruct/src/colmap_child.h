#pragma once
// colmapChild: the options every `colmap` child process runs with.
#include <filesystem>
#include <string>
#include <vector>

#include "recto/core/child_process.h"

namespace recto::reconstruct::detail {

/// `executable command arguments…`, its output appended to logFile. COLMAP links Qt, and there
/// may be no display. Its glog writes log files of its own (Ceres' solver reports among them),
/// by default into /tmp on every run, where nothing removes them: they go next to logFile
/// instead. (GLOG_logtostderr does not help: COLMAP sets that flag from its own option.)
inline ChildProcessOptions colmapChild(const std::string& executable, std::vector<std::string> arguments,
                                       const std::filesystem::path& logFile) {
  ChildProcessOptions child;
  child.program = executable;
  child.arguments = std::move(arguments);
  child.environment["QT_QPA_PLATFORM"] = "offscreen";
  child.environment["GLOG_log_dir"] = logFile.parent_path().string();
  child.logFile = logFile;
  return child;
}

}  // namespace recto::reconstruct::detail
