// What both demos (the Ward fit's and the BTF's) share: timing and the HTML page around their
// tables (their renders against the truth: cli/demo/demo_appearance.hpp).
#pragma once
#include <chrono>
#include <filesystem>
#include <string>

namespace spax::cli {

double seconds_since(std::chrono::steady_clock::time_point t);
std::string html_escape(const std::string& s);
// <!doctype html> … <body>, with the demos' table style and `css` added.
std::string demo_page_head(const std::string& title, const std::string& css = "");

}  // namespace spax::cli
