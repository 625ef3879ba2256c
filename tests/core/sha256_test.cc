#include "core/sha256.h"

#include <catch2/catch.hpp>

#include <algorithm>

#include "core/error.h"
#include "test_util.h"

using mtac::Sha256Hex;

TEST_CASE("SHA-256 matches the FIPS 180-4 test vectors", "[core][sha256]") {
  CHECK(Sha256Hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(Sha256Hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // FIPS 180-4's two-block message of 896 bits.
  CHECK(Sha256Hex(
            "abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmn"
            "opqrlmnopqrsmnopqrstnopqrstu") ==
        "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  // One million 'a' crosses many block boundaries.
  CHECK(Sha256Hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("SHA-256 fed in pieces equals SHA-256 of the whole", "[core][sha256]") {
  const std::string text(1000, 'x');
  mtac::Sha256 hash;
  for (size_t i = 0; i < text.size(); i += 37)
    hash.Update(text.data() + i, std::min<size_t>(37, text.size() - i));
  CHECK(hash.HexDigest() == Sha256Hex(text));
}

TEST_CASE("SHA-256 of a file equals that of its bytes; a missing file is an error",
          "[core][sha256]") {
  mtac::testing::TempDir dir("sha256");
  mtac::testing::WriteText(dir / "a.txt", "abc");
  CHECK(mtac::Sha256File(dir / "a.txt") == Sha256Hex("abc"));
  CHECK_THROWS_WITH(mtac::Sha256File(dir / "missing.txt"),
                    Catch::Contains("missing.txt: cannot open"));
}
