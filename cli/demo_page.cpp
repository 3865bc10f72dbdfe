#include "cli/demo_page.hpp"

namespace spax::cli {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

std::string demo_page_head(const std::string& title, const std::string& css) {
  return "<!doctype html><html><head><meta charset=\"utf-8\"><title>" + html_escape(title) +
         "</title><style>body{font-family:sans-serif;max-width:62em;margin:2em auto}td,th{padding:.2em .8em;text-align:left}" + css + "</style></head><body>\n";
}

}  // namespace spax::cli
