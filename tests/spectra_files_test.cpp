#include <catch2/catch.hpp>

#include "formats/spectra/cgats.hpp"
#include "formats/spectra/spectra_csv.hpp"
#include "formats/spectra/spectra_file.hpp"
#include "spectral/error.hpp"
#include "test_support.hpp"

using namespace spax;
using Catch::Matchers::Contains;

TEST_CASE("CSV spectra: header, comments, irregular wavelengths") {
  const SpectralTable t = parse_spectra_csv("# a comment\nwavelength_nm,red,green\n380,0.05,0.05\n550,0.1,0.6\n600,0.7,0.2\n780,0.8,0.1\n", "c.csv");
  REQUIRE(t.size() == 2);
  CHECK(t.names[1] == "green");
  CHECK(t.wavelengths == std::vector<double>{380, 550, 600, 780});
  CHECK(t.columns[0][2] == 0.7);
  // Semicolons and CRLF line endings as spreadsheets write them.
  const SpectralTable s = parse_spectra_csv("nm;a\r\n400;1\r\n500;2\r\n", "s.csv");
  CHECK(s.columns[0][1] == 2);
}

TEST_CASE("CSV spectra: every bad input names the file and the line") {
  auto message = [](const std::string& text) {
    try {
      parse_spectra_csv(text, "bad.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message(""), Contains("bad.csv") && Contains("empty"));
  CHECK_THAT(message("# only a comment\n"), Contains("empty"));
  CHECK_THAT(message("nm,a\n"), Contains("bad.csv:1") && Contains("no data"));
  CHECK_THAT(message("nm\n400\n"), Contains("bad.csv:1"));
  CHECK_THAT(message("nm,a,a\n400,1,2\n"), Contains("bad.csv:1") && Contains("'a' appears twice"));
  CHECK_THAT(message("nm,a,\n400,1,2\n"), Contains("no name"));
  CHECK_THAT(message("nm,a,b\n400,1,2\n500,1\n"), Contains("bad.csv:3") && Contains("expected 3 fields"));
  CHECK_THAT(message("nm,a\n400,1\n400,2\n"), Contains("bad.csv:3") && Contains("does not increase"));
  CHECK_THAT(message("nm,a\n500,1\n400,2\n"), Contains("does not increase"));
  CHECK_THAT(message("nm,a\n400,nan\n"), Contains("bad.csv:2") && Contains("not a finite number"));
  CHECK_THAT(message("nm,a\n400,inf\n"), Contains("not a finite number"));
  CHECK_THAT(message("nm,a\n400,1x\n"), Contains("not a finite number"));
  CHECK_THAT(message("nm,a\n-5,1\n"), Contains("not positive"));
}

TEST_CASE("negative SPDs are refused, negative reflectances kept") {
  test::TempDir dir;
  test::write_text(dir / "n.csv", "nm,lamp\n400,1\n500,-0.5\n");
  CHECK_THROWS_WITH(read_spectra(dir / "n.csv", SpectraKind::Emission), Contains("negative") && Contains("n.csv"));
  CHECK(read_spectra(dir / "n.csv", SpectraKind::Reflectance).columns[0][1] == -0.5);
  CHECK_THROWS_WITH(read_spectra(dir / "missing.csv"), Contains("missing.csv") && Contains("cannot open"));
}

TEST_CASE("CGATS: Argyll .sp with SPECTRAL_NORM, .ti3 in percent, errors") {
  const std::string sp =
      "SPECT\n\nDESCRIPTOR \"x\"\nKEYWORD \"SPECTRAL_NORM\"\nSPECTRAL_NORM \"100.0\"\n"
      "NUMBER_OF_FIELDS 3\nBEGIN_DATA_FORMAT\nSAMPLE_ID SPEC_400 SPEC_410\nEND_DATA_FORMAT\n"
      "NUMBER_OF_SETS 2\nBEGIN_DATA\nA 50 60\n\"B c\" 10 20\nEND_DATA\n";
  const SpectralTable t = spectra_from_cgats(parse_cgats(sp, "x.sp"), "x.sp");
  CHECK(t.names == std::vector<std::string>{"A", "B c"});
  CHECK(t.wavelengths == std::vector<double>{400, 410});
  CHECK(t.columns[0][1] == Approx(0.6));

  const std::string ti3 = "CTI3\nBEGIN_DATA_FORMAT\nSAMPLE_ID SAMPLE_NAME nm400 nm500\nEND_DATA_FORMAT\nBEGIN_DATA\n1 white 90 95\nEND_DATA\n";
  const SpectralTable u = spectra_from_cgats(parse_cgats(ti3, "y.ti3"), "y.ti3");
  CHECK(u.names[0] == "white");
  CHECK(u.columns[0][1] == Approx(0.95));

  CHECK_THROWS_WITH(parse_cgats("SPECT\nBEGIN_DATA_FORMAT\nSAMPLE_ID SPEC_400\nEND_DATA_FORMAT\nBEGIN_DATA\nA 1 2\nEND_DATA\n", "z.sp"),
                    Contains("z.sp:6") && Contains("expected 2 values"));
  CHECK_THROWS_WITH(parse_cgats("SPECT\nBEGIN_DATA_FORMAT\nSAMPLE_ID SPEC_400\nEND_DATA_FORMAT\nBEGIN_DATA\nA 1\n", "z.sp"),
                    Contains("no END_DATA"));
  CHECK_THROWS_WITH(spectra_from_cgats(parse_cgats("IT8.7/2\nBEGIN_DATA_FORMAT\nSAMPLE_ID LAB_L\nEND_DATA_FORMAT\nBEGIN_DATA\nA 50\nEND_DATA\n", "c.cie"), "c.cie"),
                    Contains("no spectral fields"));
  CHECK_THROWS_WITH(spectra_from_cgats(parse_cgats("SPECT\nBEGIN_DATA_FORMAT\nSAMPLE_ID SPEC_400\nEND_DATA_FORMAT\nBEGIN_DATA\nA nan\nEND_DATA\n", "n.sp"), "n.sp"),
                    Contains("n.sp:6") && Contains("not a finite number"));
  CHECK_THROWS_WITH(parse_cgats("", "e.sp"), Contains("empty"));
}

TEST_CASE("the ColorChecker reference of argyll-ref parses as a CGATS table") {
  const auto tables = parse_cgats(test::read_text("/usr/share/color/argyll/ref/ColorChecker.cie"), "ColorChecker.cie");
  REQUIRE(tables.size() == 1);
  CHECK(tables[0].rows.size() == 24);
  CHECK(tables[0].field_index("LAB_L") == 1);
  CHECK(tables[0].rows[0][1] == "37.99");
}

TEST_CASE("spectra files round-trip through CSV and CGATS, written atomically") {
  test::TempDir dir;
  const SpectralTable t{{400, 405.5, 700}, {"a", "b"}, {{0.1, 0.2, 0.3}, {1e-7, 0.5, 0.999}}};
  for (const char* name : {"t.csv", "t.sp"}) {
    INFO(name);
    write_spectra(dir / name, t);
    const SpectralTable back = read_spectra(dir / name);
    CHECK(back.names == t.names);
    CHECK(back.wavelengths == t.wavelengths);
    for (std::size_t i = 0; i < t.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k) CHECK(back.columns[i][k] == Approx(t.columns[i][k]).epsilon(1e-7));
  }
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file();
  CHECK(files == 2);  // no temporaries left behind
  // Missing folders are made, as mkdir -p would; a parent that is a file is refused.
  write_spectra(dir / "new" / "dir" / "x.csv", t);
  CHECK(read_spectra(dir / "new" / "dir" / "x.csv").names == t.names);
  CHECK_THROWS_AS(write_spectra(dir / "t.csv" / "x.csv", t), InputError);
}
