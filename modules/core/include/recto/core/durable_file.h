#pragma once
/// Crash-safe file writing: write to a temporary name, fsync, rename, fsync the folder, so a
/// file appears complete or not at all.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "recto/core/result.h"

namespace recto {

/// Result of copyFileDurably: bytes copied and their SHA-256, computed while copying.
struct CopiedFile {
  std::uint64_t bytes = 0;
  std::string sha256;
};

/// Copies `source` to `destination` (which must not exist) through a temporary file in the
/// destination's folder, hashing as it goes; fsyncs file and folder. On any failure the
/// temporary is removed and nothing appears at `destination`. With `readOnly` the file is
/// read-only before it gets its name, so a master is never visible writable.
Result<CopiedFile> copyFileDurably(const std::filesystem::path& source,
                                   const std::filesystem::path& destination, bool readOnly = false);

/// Writes `bytes` to `destination` (replacing it) through a temporary, fsync and rename.
Status writeFileDurably(const std::filesystem::path& destination, std::string_view bytes);

/// fsyncs a folder so a rename or create inside it survives a power cut.
Status syncDirectory(const std::filesystem::path& directory);

/// Prefix of temporary files made by this module; stale ones may be removed at start-up.
inline constexpr std::string_view kTemporaryPrefix = ".recto-tmp-";

/// Clears every write permission bit, so a master photograph is read-only on disk.
Status makeReadOnly(const std::filesystem::path& path);

}  // namespace recto
