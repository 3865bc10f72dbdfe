// What `spax scan` and `spax demo` report about a scan: the JSON of --report and the summary.
#pragma once
#include <filesystem>

#include "cli/args.hpp"
#include "fit/scan/scan_pipeline.hpp"
#include "formats/base/json.hpp"

namespace spax::cli {

// {"texels", "bands", "samples", "frames", "fit": {fitted, filled, unseen, median_rel_residual,
// median_iterations, clusters: [...]}, "geometry": {...}, "seconds": {...}}.
Json scan_report_json(const ScanResult& scan);
void print_scan_summary(const ScanResult& scan, const std::filesystem::path& out);

// Shared by scan and demo: --model/--fresnel, --threads, and a scan of a capture folder with
// progress on the terminal.
// --model (ward-gm|ward-duer|ward|blinn-phong) and --fresnel into the scan's options.
void parse_model(const Args& args, ScanOptions& options);
void apply_threads(const Args& args);
ScanResult scan_folder(const std::filesystem::path& capture, ScanOptions options, bool quiet);

}  // namespace spax::cli
