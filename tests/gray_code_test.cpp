#include <catch2/catch.hpp>

#include "render/device/gray_code.hpp"
#include "spectral/error.hpp"

using namespace spax;

TEST_CASE("Gray-code pattern count: 2(⌈log₂W⌉ + ⌈log₂H⌉) + 2") {
  CHECK(GrayCodePatterns(848, 480).count() == 40);  // REFERENCE.md §3: 38 + 2
  CHECK(GrayCodePatterns(1024, 768).count() == 2 * (10 + 10) + 2);
  CHECK(GrayCodePatterns(1, 1).count() == 2);
  CHECK_THROWS_AS(GrayCodePatterns(0, 480), InputError);
}

TEST_CASE("decoding the bits of every projector pixel gives back its column and row") {
  const GrayCodePatterns p(848, 480);
  for (std::uint32_t y = 0; y < p.height(); y += 7)
    for (std::uint32_t x = 0; x < p.width(); ++x) {
      std::uint32_t gx = 0, gy = 0;
      for (std::size_t i = 2; i < p.count(); i += 2) {
        const GrayCodePattern pat = p.pattern(i);
        REQUIRE(p.lit(i, x, y) != p.lit(i + 1, x, y));  // a pattern and its inverse disagree everywhere
        if (pat.kind == GrayCodePattern::Kind::Column) gx |= std::uint32_t(p.lit(i, x, y)) << pat.bit;
        else gy |= std::uint32_t(p.lit(i, x, y)) << pat.bit;
      }
      REQUIRE(gray_decode(gx) == x);
      REQUIRE(gray_decode(gy) == y);
    }
  CHECK(p.pattern(0).name() == "white");
  CHECK(p.pattern(2).name() == "col09");
  CHECK(p.pattern(3).name() == "col09i");
  CHECK(p.pattern(39).name() == "row00i");
}

TEST_CASE("neighbouring columns differ in exactly one Gray bit") {
  for (std::uint32_t x = 0; x + 1 < 4096; ++x) CHECK(__builtin_popcount(gray_encode(x) ^ gray_encode(x + 1)) == 1);
  for (std::uint32_t v : {0u, 1u, 2u, 1000u, 65535u, 0x7fffffffu}) CHECK(gray_decode(gray_encode(v)) == v);
}
