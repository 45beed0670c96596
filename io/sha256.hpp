// SHA-256 (FIPS 180-4), incremental: the run folders' manifests and the checkpoints' record of the CSV files they
// depend on. The state can be read out at any point without ending it, so a growing file is hashed once,
// as it is written.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace evonav::io {

class Sha256 {
 public:
  Sha256();
  void update(std::string_view data);
  // The digest of everything given so far, as 64 lower-case hex digits; update() may continue afterwards.
  std::string hex() const;
  std::uint64_t size() const { return length_; }

 private:
  void block(const unsigned char* p);
  std::array<std::uint32_t, 8> h_;
  std::array<unsigned char, 64> buffer_{};
  std::uint64_t length_ = 0;  // bytes given so far
};

inline std::string sha256_hex(std::string_view data) {
  Sha256 h;
  h.update(data);
  return h.hex();
}

}  // namespace evonav::io
