// `spax demo --object`: builtin:vase on builtin:dome (built to tolerances, with sensor noise, some
// camera and light pairs held out) → spax scan → spax audit → against the truth: the shape (DTU's
// measures), each fitted texel's normal, roughness, anisotropy axis and colour, the held-out
// samples' error beside their own noise, and renders of scan and truth from a view no camera had.
#pragma once
#include <filesystem>
#include <string>

#include "fit/scan/scan_pipeline.hpp"

namespace spax::cli {

struct ObjectDemo {
  std::filesystem::path work;  // the demo's folder, being written
  std::string size;            // small (160² cameras) or medium (256²)
  std::string tolerance;       // --device-tolerance, or "exact"
  bool quiet = false;
};

// Writes capture/, material.spax, audit/, the renders, report.json and index.html into work and
// prints the table.
void run_object_demo(const ObjectDemo& demo, ScanOptions options);

}  // namespace spax::cli
