// What the flat and the object demo share: their goals (a measure, its value, the goal it must
// stay under) as a page's table and a printed table, and the end of report.json (the audit, the
// stages' times, the scan's own report).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "fit/scan/scan_pipeline.hpp"
#include "formats/base/json.hpp"

namespace spax::cli {

struct DemoGoal {
  const char* key;
  const char* what;
  double value, limit;  // limit ≤ 0: no goal
};

// <table> rows of the goals, met ones green, missed ones red.
std::string goals_html(const std::vector<DemoGoal>& goals);
// One line per goal: what, the value, "ok" or the goal missed.
void print_goals(const std::vector<DemoGoal>& goals, int width);
// Adds "audit" (DIR/audit/audit.json), "timing_s" and "scan" to the open report object `j`,
// closes it and writes DIR/report.json.
void finish_demo_report(Json& j, const std::filesystem::path& dir, double simulate_s, double scan_s, double audit_s, const ScanResult& scan);

}  // namespace spax::cli
