// The audit's outputs: audit.json (figures), index.html (renders side by side, ΔE00 maps,
// tables, SPD plots) and the PNGs, all written only after everything has been computed.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "render/audit.hpp"

namespace spax::cli {

struct AuditReport {
  std::string material;
  std::string rgb_space, rgb_method;
  bool patches = false;  // "patches" (charts) or "regions" (everything else) in the JSON
  double light_theta_deg = 45, view_theta_deg = 0;
  std::vector<IlluminantAudit> illuminants;
};

std::string audit_json(const AuditReport& report);
void write_audit_report(const std::filesystem::path& directory, const AuditReport& report);

}  // namespace spax::cli
