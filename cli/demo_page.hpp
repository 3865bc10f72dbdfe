// What both demos (the Ward fit's and the BTF's) share: timing, the renders of the truth beside
// the scan, and the HTML page around their tables.
#pragma once
#include <chrono>
#include <filesystem>
#include <string>

namespace spax::cli {

double seconds_since(std::chrono::steady_clock::time_point t);
std::string html_escape(const std::string& s);
// <!doctype html> … <body>, with the demos' table style and `css` added.
std::string demo_page_head(const std::string& title, const std::string& css = "");
// Renders DIR/capture/truth.spax and DIR/material.spax under D65 and A (light from 35° at azimuth
// 60°, viewed from 20°, 384²) as render_truth_<illuminant>.png and render_<name>_<illuminant>.png,
// and returns the page's paragraphs showing them side by side (`what`: "the scan", "the BTF").
std::string render_truth_beside(const std::filesystem::path& dir, const std::string& name, const std::string& what);

}  // namespace spax::cli
