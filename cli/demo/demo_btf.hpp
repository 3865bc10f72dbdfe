// `spax demo --model btf`: the BTF backend on the demo's capture, in DIR/report.json and
// DIR/index.html (held-out error with and without hole filling, with all samples and with 30 %
// removed; error against component count, randomized against exact).
#pragma once
#include <filesystem>
#include <set>
#include <string>

#include "fit/scan/scan_pipeline.hpp"
#include "render/device/capture.hpp"

namespace spax::cli {

struct DemoCapture {
  std::filesystem::path work;  // the demo's folder (capture/ inside)
  Capture capture;
  std::set<std::string> held_out;  // light ids
  std::string size;
  double simulate_s = 0;
  bool quiet = false;
};

// Writes into demo.work; the caller commits the folder.
void run_btf_demo(const DemoCapture& demo, ScanOptions options);

}  // namespace spax::cli
