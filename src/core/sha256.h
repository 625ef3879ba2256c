#pragma once
// SHA-256 (FIPS 180-4) of bytes and files, as lowercase hex, computed by GNU Nettle (Debian's
// nettle-dev). Used to record the content hash of every input artifact in the artifacts made
// from it.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

struct sha256_ctx;  // nettle/sha2.h

namespace mtac {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void Update(const void* data, size_t size);
  // Finishes the hash and returns it as 64 hex characters; the object is then spent.
  std::string HexDigest();

 private:
  std::unique_ptr<sha256_ctx> context_;
};

std::string Sha256Hex(std::string_view bytes);
// Throws mtac::Error naming the file when it cannot be read.
std::string Sha256File(const std::filesystem::path& path);

}  // namespace mtac
