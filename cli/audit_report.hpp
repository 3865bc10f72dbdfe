// The audit's outputs: audit.json (figures), index.html (renders side by side, ΔE00 maps,
// tables, SPD plots) and the PNGs, all written only after everything has been computed.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "render/scene/audit.hpp"

namespace spax::cli {

struct AuditReport {
  std::string material;
  std::string rgb_space, rgb_method;
  bool patches = false;  // "patches" (charts) or "regions" (everything else) in the JSON
  double light_theta_deg = 45, view_theta_deg = 0;
  std::vector<IlluminantAudit> illuminants;
};

std::string audit_json(const AuditReport& report);

// `spax audit`'s options and their parsing, shared with the Python module's audit().
struct AuditJob {
  std::vector<SampledSpectrum> illuminants;
  AuditOptions options;
  std::string rgb_method;  // as given
};
std::vector<OptionSpec> audit_option_specs();
AuditJob parse_audit_job(const Args& args, bool object = false);
// The audit of a material; `patches` for charts (the JSON says "patches" rather than "regions").
AuditReport audit_report(const Material& material, const std::string& shown_as, bool patches, const AuditJob& job);
void write_audit_report(const std::filesystem::path& directory, const AuditReport& report);

}  // namespace spax::cli
