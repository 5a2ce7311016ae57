#pragma once
/// SHA-256 (FIPS 180-4), used to fix the identity of every master photograph and derived file.
/// Computed by OpenSSL's libcrypto, which uses the CPU's SHA extensions where present.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "recto/core/result.h"

namespace recto {

/// Incremental SHA-256: update() any number of times, then hexDigest() once.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const void* data, std::size_t size);
  void update(std::string_view text) { update(text.data(), text.size()); }
  /// Finishes the hash; the object must not be updated afterwards.
  std::array<std::uint8_t, 32> digest();
  /// Finishes the hash and returns 64 lowercase hex characters.
  std::string hexDigest();

 private:
  void* context_;  // EVP_MD_CTX
  bool finished_ = false;
};

/// Hex SHA-256 of a whole file, read in large blocks; Io error when it cannot be read.
Result<std::string> sha256File(const std::filesystem::path& path);

/// Hex SHA-256 of a byte string.
std::string sha256Hex(std::string_view bytes);

}  // namespace recto
