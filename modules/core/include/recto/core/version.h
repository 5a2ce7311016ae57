#pragma once
/// Recto's own name and version, recorded as the agent of every paradata event.
#include <string>

namespace recto {

/// "0.1.0" (from CMake's project version).
const std::string& versionString();
/// "Recto 0.1.0": the agent string stored in paradata events.
const std::string& agentString();

}  // namespace recto
