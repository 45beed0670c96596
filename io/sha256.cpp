#include "io/sha256.hpp"

#include <bit>
#include <cstddef>

namespace evonav::io {

namespace {

constexpr std::array<std::uint32_t, 64> kRound = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

}  // namespace

Sha256::Sha256() : h_{0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19} {}

void Sha256::block(const unsigned char* p) {
  std::array<std::uint32_t, 64> w;
  for (int i = 0; i < 16; ++i) {
    w[i] = std::uint32_t{p[4 * i]} << 24 | std::uint32_t{p[4 * i + 1]} << 16 | std::uint32_t{p[4 * i + 2]} << 8 |
           std::uint32_t{p[4 * i + 3]};
  }
  for (int i = 16; i < 64; ++i) {
    const std::uint32_t s0 = std::rotr(w[i - 15], 7) ^ std::rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
    const std::uint32_t s1 = std::rotr(w[i - 2], 17) ^ std::rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
    w[i] = w[i - 16] + s0 + w[i - 7] + s1;
  }
  auto [a, b, c, d, e, f, g, h] = h_;
  for (int i = 0; i < 64; ++i) {
    const std::uint32_t t1 =
        h + (std::rotr(e, 6) ^ std::rotr(e, 11) ^ std::rotr(e, 25)) + ((e & f) ^ (~e & g)) + kRound[i] + w[i];
    const std::uint32_t t2 = (std::rotr(a, 2) ^ std::rotr(a, 13) ^ std::rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
    h = g;
    g = f;
    f = e;
    e = d + t1;
    d = c;
    c = b;
    b = a;
    a = t1 + t2;
  }
  const std::array<std::uint32_t, 8> add = {a, b, c, d, e, f, g, h};
  for (int i = 0; i < 8; ++i) h_[i] += add[i];
}

void Sha256::update(std::string_view data) {
  std::size_t used = length_ % 64;
  length_ += data.size();
  const auto* p = reinterpret_cast<const unsigned char*>(data.data());
  std::size_t n = data.size();
  if (used > 0) {
    const std::size_t take = std::min(n, 64 - used);
    std::copy(p, p + take, buffer_.begin() + used);
    p += take;
    n -= take;
    used += take;
    if (used < 64) return;
    block(buffer_.data());
  }
  for (; n >= 64; p += 64, n -= 64) block(p);
  std::copy(p, p + n, buffer_.begin());
}

std::string Sha256::hex() const {
  Sha256 end = *this;
  const std::uint64_t bits = length_ * 8;
  std::string pad(1, '\x80');
  pad.append((length_ % 64 < 56 ? 55 : 119) - length_ % 64, '\0');
  for (int i = 7; i >= 0; --i) pad.push_back(static_cast<char>(bits >> (8 * i) & 0xff));
  end.update(pad);
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (const std::uint32_t v : end.h_) {
    for (int shift = 28; shift >= 0; shift -= 4) out.push_back(kHex[v >> shift & 0xf]);
  }
  return out;
}

namespace {

// Where the 64 digits of `"KEY":"` begin, or npos.
std::size_t digest_at(const std::string& text, std::string_view key) {
  const std::string field = "\"" + std::string(key) + "\":\"";
  const auto at = text.find(field);
  if (at == std::string::npos || text.size() < at + field.size() + 64) return std::string::npos;
  return at + field.size();
}

}  // namespace

std::string seal_digest(std::string text, std::string_view key) {
  const auto at = digest_at(text, key);
  if (at == std::string::npos) return text;
  text.replace(at, 64, std::string(64, '0'));
  const std::string digest = sha256_hex(text);
  text.replace(at, 64, digest);
  return text;
}

Seal check_digest(const std::string& text, std::string_view key) {
  const auto at = digest_at(text, key);
  if (at == std::string::npos) return Seal::absent;
  std::string zeroed = text;
  zeroed.replace(at, 64, std::string(64, '0'));
  return sha256_hex(zeroed) == text.substr(at, 64) ? Seal::intact : Seal::broken;
}

}  // namespace evonav::io
