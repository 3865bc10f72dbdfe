// CGATS (ANSI CGATS.17 / IT8.7) text files as ArgyllCMS and instruments write them: .sp, .ti3,
// .cie, .ti1, .ti2. Generic tables, and the spectral columns (SPEC_<nm> or nm<nm>) as spectra.
#pragma once
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "spectral/spectral_table.hpp"

namespace spax {

struct CgatsTable {
  std::string identifier;  // first line: "SPECT", "CTI3", "IT8.7/2", "CGATS.17", ...
  std::vector<std::pair<std::string, std::string>> keywords;  // in file order, quotes removed
  std::vector<std::string> fields;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> row_lines;  // source line of each row, for messages

  const std::string* keyword(std::string_view name) const;
  // Index of a field, or -1.
  int field_index(std::string_view name) const;
};

// All tables of the file, in order. Throws InputError "source:line: problem".
std::vector<CgatsTable> parse_cgats(std::string_view text, const std::string& source);

// The spectral fields of the first table that has them. Values are divided by SPECTRAL_NORM
// when present, else by 100 for CTI3 files and MEAS_TYPE REFLECTIVE or TRANSMISSIVE (ArgyllCMS
// keeps those in percent), else kept as they are (e.g. colord's CIE-TCS.sp, in 0..1).
// Names come from SAMPLE_NAME, else SAMPLE_ID, else the row number.
SpectralTable spectra_from_cgats(const std::vector<CgatsTable>& tables, const std::string& source);

// A chart's reference colours from the first table with XYZ_X/Y/Z or LAB_L/A/B fields (XYZ
// preferred; L*a*b* taken back to XYZ with `white`). Names from SAMPLE_NAME, SAMPLE_ID or
// SAMPLE_LOC. XYZ with the perfect white at Y = 100, as the .cie files of ArgyllCMS have it.
struct ChartReference {
  std::vector<std::string> names;
  std::vector<Eigen::Vector3d> xyz;
};
ChartReference chart_reference_from_cgats(const std::vector<CgatsTable>& tables, const std::string& source, const Eigen::Vector3d& white);

// A spectral table as a CGATS "SPECT" file with SAMPLE_ID and SPEC_<nm> fields and MEAS_TYPE,
// which ArgyllCMS requires: reflectances in percent (SPECTRAL_NORM 100), emission as given.
std::string format_spectra_cgats(const SpectralTable& table, const std::string& descriptor, bool emission);

}  // namespace spax
