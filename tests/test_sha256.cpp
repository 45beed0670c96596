// SHA-256: the FIPS 180-2 test vectors, and the incremental use of the run folders (pieces of any size, a digest
// read in the middle without ending the hash).
#include "io/sha256.hpp"

#include <gtest/gtest.h>

#include <string>

using evonav::io::Sha256;
using evonav::io::sha256_hex;

TEST(Sha256, Fips180Vectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // 56 bytes: the padding needs a second block.
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1'000'000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PiecesOfAnySizeGiveTheWholeDigest) {
  std::string text;
  for (int i = 0; i < 300; ++i) text.push_back(static_cast<char>('a' + i * 7 % 26));
  const std::string whole = sha256_hex(text);
  for (std::size_t cut = 0; cut <= text.size(); cut += 13) {
    Sha256 h;
    h.update(std::string_view(text).substr(0, cut));
    const std::string prefix = h.hex();  // read in the middle ...
    EXPECT_EQ(prefix, sha256_hex(text.substr(0, cut)));
    h.update(std::string_view(text).substr(cut));  // ... and go on
    EXPECT_EQ(h.hex(), whole) << "cut at " << cut;
    EXPECT_EQ(h.size(), text.size());
  }
}
