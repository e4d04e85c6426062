// SHA-256 (FIPS 180-4): the stable hash behind case keys, run keys and the provenance of imported
// reference files. The digest is OpenSSL's (libcrypto), which uses the CPU's SHA extensions where
// it has them: hashing the canonical JSON of every shard was 13 % of the ingest time with a
// portable C++ version.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace vft::db {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(Sha256&&) noexcept;
  Sha256& operator=(Sha256&&) noexcept;
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void update(std::string_view bytes);
  std::array<std::uint8_t, 32> finish();  // the object is spent afterwards

 private:
  struct Context;
  std::unique_ptr<Context> ctx_;
};

// Lower-case hex digest of `bytes`.
std::string sha256_hex(std::string_view bytes);

}  // namespace vft::db
