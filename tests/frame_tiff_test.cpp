#include <catch2/catch.hpp>

#include "formats/capture/frame_tiff.hpp"
#include "spectral/error.hpp"
#include "test_support.hpp"

using namespace spax;

TEST_CASE("16-bit frame stacks round-trip losslessly, page by page") {
  test::TempDir dir;
  std::vector<Frame16> pages;
  for (std::uint32_t p = 0; p < 5; ++p) {
    Frame16 f{37, 21, {}};
    for (std::uint32_t i = 0; i < 37 * 21; ++i) f.pixels.push_back(static_cast<std::uint16_t>((i * 2654435761u + p * 977u) >> 16));
    pages.push_back(f);
  }
  write_frame_stack(dir / "cam0_step0.tif", pages);
  CHECK(frame_stack_pages(dir / "cam0_step0.tif") == 5);
  for (std::size_t p = 0; p < 5; ++p) {
    const Frame16 back = read_frame(dir / "cam0_step0.tif", p);
    CHECK(back.width == 37);
    CHECK(back.height == 21);
    CHECK(back.pixels == pages[p].pixels);
  }
  CHECK_THROWS_WITH(read_frame(dir / "cam0_step0.tif", 5), Catch::Matchers::Contains("has no page 5"));
  test::write_text(dir / "bad.tif", "not a tiff");
  CHECK_THROWS_AS(read_frame(dir / "bad.tif", 0), InputError);
  CHECK_THROWS_AS(frame_stack_pages(dir / "missing.tif"), InputError);
}
