#include "book_lock.h"

#include <fcntl.h>
#include <pwd.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "recto/db/catalogue.h"

namespace recto::db {
namespace {

std::string readAll(int fd) {
  std::string text;
  char buffer[512];
  ::lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, std::size_t(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text;
}

std::string holderDescription(const std::string& holder) {
  char host[256] = "unknown";
  ::gethostname(host, sizeof host - 1);
  const passwd* user = ::getpwuid(::getuid());
  return holder + " (pid " + std::to_string(::getpid()) + ", user " +
         (user != nullptr ? user->pw_name : std::to_string(::getuid())) + " on " + host +
         ", since " + utcNow() + ")";
}

}  // namespace

Result<std::unique_ptr<BookLock>> BookLock::acquire(const std::filesystem::path& bookRoot,
                                                    const std::string& holder) {
  const std::filesystem::path file = bookRoot / "catalogue.lock";
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    return Error{ErrorCode::Io, "cannot open lock file " + file.string() + ": " + std::strerror(errno)};
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    std::string who = readAll(fd);
    ::close(fd);
    if (why == EWOULDBLOCK) {
      return Error{ErrorCode::Locked, "book " + bookRoot.string() + " is open in " +
                                          (who.empty() ? "another process" : who)};
    }
    return Error{ErrorCode::Io, "cannot lock " + file.string() + ": " + std::strerror(why)};
  }
  const std::string text = holderDescription(holder) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != ssize_t(text.size())) {
    ::close(fd);
    return Error{ErrorCode::Io, "cannot write lock file " + file.string() + ": " + std::strerror(errno)};
  }
  return std::unique_ptr<BookLock>(new BookLock(fd));
}

BookLock::~BookLock() {
  // Emptying the text first means a reader never names a holder that has gone.
  if (::ftruncate(fd_, 0) != 0) {
  }
  ::close(fd_);
}

}  // namespace recto::db
