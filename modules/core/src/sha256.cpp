#include "recto/core/sha256.h"

#include <openssl/evp.h>

#include <fstream>
#include <vector>

namespace recto {
namespace {

EVP_MD_CTX* ctx(void* p) { return static_cast<EVP_MD_CTX*>(p); }

}  // namespace

Sha256::Sha256() : context_(EVP_MD_CTX_new()) {
  RECTO_CHECK(context_ != nullptr && EVP_DigestInit_ex(ctx(context_), EVP_sha256(), nullptr) == 1,
              "cannot initialise SHA-256");
}

Sha256::~Sha256() { EVP_MD_CTX_free(ctx(context_)); }

void Sha256::update(const void* data, std::size_t size) {
  RECTO_CHECK(!finished_, "Sha256::update after digest");
  RECTO_CHECK(EVP_DigestUpdate(ctx(context_), data, size) == 1, "SHA-256 update failed");
}

std::array<std::uint8_t, 32> Sha256::digest() {
  RECTO_CHECK(!finished_, "Sha256::digest called twice");
  std::array<std::uint8_t, 32> out{};
  unsigned int length = 0;
  RECTO_CHECK(EVP_DigestFinal_ex(ctx(context_), out.data(), &length) == 1 && length == 32, "SHA-256 final failed");
  finished_ = true;
  return out;
}

std::string Sha256::hexDigest() {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(64);
  for (std::uint8_t byte : digest()) {
    hex.push_back(kHex[byte >> 4]);
    hex.push_back(kHex[byte & 15]);
  }
  return hex;
}

std::string sha256Hex(std::string_view bytes) {
  Sha256 hash;
  hash.update(bytes);
  return hash.hexDigest();
}

Result<std::string> sha256File(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{ErrorCode::Io, "cannot read " + path.string()};
  Sha256 hash;
  std::vector<char> block(1 << 20);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    hash.update(block.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) return Error{ErrorCode::Io, "read error in " + path.string()};
  return hash.hexDigest();
}

}  // namespace recto
