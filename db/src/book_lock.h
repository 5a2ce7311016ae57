#pragma once
// An exclusive advisory lock (flock) on NAME.recto/catalogue.lock. The kernel drops it when the
// holder exits, however it exits, so a crash never leaves a stale lock; the file's text names
// the holder for the message a second process shows.
#include <filesystem>
#include <memory>
#include <string>

#include "recto/core/result.h"

namespace recto::db {

class BookLock {
 public:
  static Result<std::unique_ptr<BookLock>> acquire(const std::filesystem::path& bookRoot,
                                                   const std::string& holder);
  ~BookLock();
  BookLock(const BookLock&) = delete;
  BookLock& operator=(const BookLock&) = delete;

 private:
  explicit BookLock(int fd) : fd_(fd) {}
  int fd_;
};

}  // namespace recto::db
