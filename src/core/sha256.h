#pragma once
// SHA-256 (FIPS 180-4) of bytes and files, as lowercase hex. Used to record the content hash of
// every input artifact in the artifacts made from it.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace mtac {

class Sha256 {
 public:
  Sha256();
  void Update(const void* data, size_t size);
  // Finishes the hash and returns it as 64 hex characters; the object is then spent.
  std::string HexDigest();

 private:
  void Block(const uint8_t* block);
  uint32_t h_[8];
  uint8_t buffer_[64];
  size_t buffer_size_ = 0;
  uint64_t total_bytes_ = 0;
};

std::string Sha256Hex(std::string_view bytes);
// Throws mtac::Error naming the file when it cannot be read.
std::string Sha256File(const std::filesystem::path& path);

}  // namespace mtac
