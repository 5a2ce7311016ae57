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

/// A copy of a file, complete and fsynced under a temporary name in its destination folder and
/// hashed while it was copied (one read of the source). publish() gives it its final name;
/// destruction without publish() removes it.
class StagedCopy {
 public:
  /// Copies `source` into `folder` under a temporary name; read-only first if `readOnly`.
  static Result<StagedCopy> create(const std::filesystem::path& source, const std::filesystem::path& folder,
                                   bool readOnly);
  StagedCopy(StagedCopy&& other) noexcept;
  StagedCopy& operator=(StagedCopy&&) = delete;
  StagedCopy(const StagedCopy&) = delete;
  ~StagedCopy();
  [[nodiscard]] const CopiedFile& copied() const { return copied_; }
  /// Links the copy to `destination` in the same folder; Conflict if `destination` exists (a
  /// file is never replaced). Fsyncs the folder unless `syncFolder` is false — then the
  /// caller calls syncDirectory once for a batch, before it records the files anywhere.
  Status publish(const std::filesystem::path& destination, bool syncFolder = true);

 private:
  StagedCopy(std::filesystem::path temporary, CopiedFile copied)
      : temporary_(std::move(temporary)), copied_(std::move(copied)) {}
  std::filesystem::path temporary_;
  CopiedFile copied_;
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
