#include "cli/demo/demo_goals.hpp"

#include <cstdio>

#include "cli/number_arguments.hpp"
#include "cli/scan/scan_report.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/base/text_lines.hpp"

namespace spax::cli {

std::string goals_html(const std::vector<DemoGoal>& goals) {
  std::string out;
  for (const DemoGoal& g : goals)
    out += "<tr><td>" + std::string(g.what) + "</td><td>" + format_fixed(g.value, 4) + "</td><td" +
           (g.limit > 0 ? (g.value < g.limit ? " class=\"ok\">&lt; " : " class=\"miss\">&lt; ") + format_number(g.limit) : std::string(">")) + "</td></tr>\n";
  return out;
}

void print_goals(const std::vector<DemoGoal>& goals, int width) {
  for (const DemoGoal& g : goals)
    std::printf("  %-*s %10s %s\n", width, g.what, format_fixed(g.value, 4).c_str(),
                g.limit > 0 ? ((g.value < g.limit ? "ok, < " : "MISSED, goal < ") + format_number(g.limit)).c_str() : "");
}

void finish_demo_report(Json& j, const std::filesystem::path& dir, double simulate_s, double scan_s, double audit_s, const ScanResult& scan) {
  j.key("audit").raw(detail::read_text_file(dir / "audit" / "audit.json"));
  j.key("timing_s").begin_object().key("simulate").value(simulate_s).key("scan").value(scan_s).key("audit").value(audit_s).end_object();
  j.key("scan").raw(scan_report_json(scan).str());
  j.end_object();
  write_file_atomically(dir / "report.json", j.str() + "\n");
}

}  // namespace spax::cli
