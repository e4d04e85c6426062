// SHA-256 through OpenSSL's EVP digest interface (the low-level SHA256_* calls are deprecated in
// OpenSSL 3). Failures of the EVP calls mean an unusable libcrypto (no memory, no provider): they
// throw rather than return a wrong key.
#include "db/sha256.hpp"

#include <openssl/evp.h>

#include <stdexcept>

namespace vft::db {

struct Sha256::Context {
  EVP_MD_CTX* md = nullptr;
  ~Context() { EVP_MD_CTX_free(md); }
};

namespace {
[[noreturn]] void fail_evp(const char* call) {
  throw std::runtime_error(std::string("SHA-256: OpenSSL ") + call + " failed");
}
}  // namespace

Sha256::Sha256() : ctx_(std::make_unique<Context>()) {
  ctx_->md = EVP_MD_CTX_new();
  if (ctx_->md == nullptr) fail_evp("EVP_MD_CTX_new");
  if (EVP_DigestInit_ex(ctx_->md, EVP_sha256(), nullptr) != 1) fail_evp("EVP_DigestInit_ex");
}

Sha256::~Sha256() = default;
Sha256::Sha256(Sha256&&) noexcept = default;
Sha256& Sha256::operator=(Sha256&&) noexcept = default;

void Sha256::update(std::string_view bytes) {
  if (EVP_DigestUpdate(ctx_->md, bytes.data(), bytes.size()) != 1) fail_evp("EVP_DigestUpdate");
}

std::array<std::uint8_t, 32> Sha256::finish() {
  std::array<std::uint8_t, 32> out{};
  unsigned int n = 0;
  if (EVP_DigestFinal_ex(ctx_->md, out.data(), &n) != 1 || n != out.size()) {
    fail_evp("EVP_DigestFinal_ex");
  }
  return out;
}

std::string sha256_hex(std::string_view bytes) {
  std::array<std::uint8_t, 32> digest{};
  unsigned int n = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest.data(), &n, EVP_sha256(), nullptr) != 1 ||
      n != digest.size()) {
    fail_evp("EVP_Digest");
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s;
  s.reserve(64);
  for (const std::uint8_t b : digest) {
    s += kHex[b >> 4];
    s += kHex[b & 0xf];
  }
  return s;
}

}  // namespace vft::db
