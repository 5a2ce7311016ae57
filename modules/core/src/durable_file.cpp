#include "recto/core/durable_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>
#include <vector>

#include "recto/core/sha256.h"

namespace recto {
namespace fs = std::filesystem;
namespace {

std::string systemError(const std::string& what, const fs::path& path) {
  return what + " " + path.string() + ": " + std::strerror(errno);
}

fs::path temporarySibling(const fs::path& destination) {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  return destination.parent_path() /
         (std::string(kTemporaryPrefix) + std::to_string(rng() % 100000000000ULL) + "-" +
          destination.filename().string());
}

// Closes the descriptor and removes the temporary unless release() was called.
class TemporaryFile {
 public:
  TemporaryFile(fs::path path, int fd) : path_(std::move(path)), fd_(fd) {}
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!released_) ::unlink(path_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  int fd() const { return fd_; }
  Status closeSynced() {
    if (::fsync(fd_) != 0) return Error{ErrorCode::Io, systemError("cannot sync", path_)};
    const int rc = ::close(fd_);
    fd_ = -1;
    if (rc != 0) return Error{ErrorCode::Io, systemError("cannot close", path_)};
    return {};
  }
  void release() { released_ = true; }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  int fd_;
  bool released_ = false;
};

Status writeAll(int fd, const char* data, std::size_t size, const fs::path& path) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return Error{ErrorCode::Io, systemError("cannot write", path)};
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return {};
}

Result<int> createTemporary(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return Error{ErrorCode::Io, systemError("cannot create", path)};
  return fd;
}

}  // namespace

Status syncDirectory(const fs::path& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return Error{ErrorCode::Io, systemError("cannot open folder", directory)};
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) return Error{ErrorCode::Io, systemError("cannot sync folder", directory)};
  return {};
}

Result<StagedCopy> StagedCopy::create(const fs::path& source, const fs::path& folder, bool readOnly) {
  const int in = ::open(source.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) return Error{ErrorCode::NotFound, systemError("cannot open", source)};
  struct InputCloser {
    int fd;
    ~InputCloser() { ::close(fd); }
  } closer{in};

  const fs::path tmpPath = temporarySibling(folder / source.filename());
  auto fd = createTemporary(tmpPath);
  if (!fd) return fd.error();
  TemporaryFile tmp(tmpPath, *fd);

  Sha256 hash;
  CopiedFile copied;
  std::vector<char> block(1 << 20);
  for (;;) {
    const ssize_t n = ::read(in, block.data(), block.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return Error{ErrorCode::Io, systemError("cannot read", source)};
    }
    if (n == 0) break;
    hash.update(block.data(), static_cast<std::size_t>(n));
    if (auto s = writeAll(tmp.fd(), block.data(), static_cast<std::size_t>(n), tmpPath); !s) {
      return s.error();
    }
    copied.bytes += static_cast<std::uint64_t>(n);
  }
  copied.sha256 = hash.hexDigest();
  if (readOnly && ::fchmod(tmp.fd(), 0444) != 0) {
    return Error{ErrorCode::Io, systemError("cannot make read-only", tmpPath)};
  }
  if (auto s = tmp.closeSynced(); !s) return s.error();
  tmp.release();
  return StagedCopy(tmpPath, std::move(copied));
}

StagedCopy::StagedCopy(StagedCopy&& other) noexcept
    : temporary_(std::move(other.temporary_)), copied_(std::move(other.copied_)) {
  other.temporary_.clear();
}

StagedCopy::~StagedCopy() {
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
}

Status StagedCopy::publish(const fs::path& destination, bool syncFolder) {
  RECTO_CHECK(!temporary_.empty(), "StagedCopy published twice");
  // link() fails if the destination exists, so a file is never silently replaced.
  if (::link(temporary_.c_str(), destination.c_str()) != 0) {
    return Error{errno == EEXIST ? ErrorCode::Conflict : ErrorCode::Io, systemError("cannot create", destination)};
  }
  if (syncFolder) {
    if (auto s = syncDirectory(destination.parent_path()); !s) {
      ::unlink(destination.c_str());
      return s;
    }
  }
  ::unlink(temporary_.c_str());
  temporary_.clear();
  return {};
}

Result<CopiedFile> copyFileDurably(const fs::path& source, const fs::path& destination, bool readOnly) {
  auto staged = StagedCopy::create(source, destination.parent_path(), readOnly);
  if (!staged) return staged.error();
  if (auto s = staged->publish(destination); !s) return s.error();
  return staged->copied();
}

Status writeFileDurably(const fs::path& destination, std::string_view bytes) {
  const fs::path tmpPath = temporarySibling(destination);
  auto fd = createTemporary(tmpPath);
  if (!fd) return fd.error();
  TemporaryFile tmp(tmpPath, *fd);
  if (auto s = writeAll(tmp.fd(), bytes.data(), bytes.size(), tmpPath); !s) return s;
  if (auto s = tmp.closeSynced(); !s) return s;
  if (::rename(tmpPath.c_str(), destination.c_str()) != 0) {
    return Error{ErrorCode::Io, systemError("cannot rename to", destination)};
  }
  tmp.release();
  return syncDirectory(destination.parent_path());
}

Status makeReadOnly(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return Error{ErrorCode::Io, systemError("cannot stat", path)};
  if (::chmod(path.c_str(), st.st_mode & ~(S_IWUSR | S_IWGRP | S_IWOTH)) != 0) {
    return Error{ErrorCode::Io, systemError("cannot make read-only", path)};
  }
  return {};
}

}  // namespace recto
