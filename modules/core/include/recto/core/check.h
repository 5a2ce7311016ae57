#pragma once
/// RECTO_CHECK: the one way to state a precondition. A broken precondition is a bug, so it
/// throws recto::CheckFailure naming file and line; failures caused by data use Result<T>.
#include <stdexcept>
#include <string>

namespace recto {

/// Thrown when a precondition stated with RECTO_CHECK does not hold.
class CheckFailure : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void throwCheckFailure(const char* file, int line, const char* condition,
                                    const std::string& message);

}  // namespace recto

#define RECTO_CHECK(condition, message)                                        \
  do {                                                                         \
    if (!(condition)) ::recto::throwCheckFailure(__FILE__, __LINE__, #condition, (message)); \
  } while (false)
