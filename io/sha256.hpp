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

// A digest carried inside the text it covers: the text holds the field `"KEY":"` followed by 64 hex digits, and the
// digest is that of the whole text with those digits written as zeros, so one changed byte anywhere is caught.
// seal_digest fills in the digits of a text written with the zeros; check_digest reads them back.
enum class Seal { absent, intact, broken };
std::string seal_digest(std::string text, std::string_view key);
Seal check_digest(const std::string& text, std::string_view key);

}  // namespace evonav::io
