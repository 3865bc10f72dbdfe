#include "cli/demo_page.hpp"

#include "cli/commands.hpp"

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

std::string render_truth_beside(const std::filesystem::path& dir, const std::string& name, const std::string& what) {
  std::string html;
  for (const std::string illuminant : {"D65", "A"}) {
    for (const auto& [who, file] : {std::pair{std::string("truth"), dir / "capture" / "truth.spax"}, std::pair{name, dir / "material.spax"}})
      run_render({"spax", "render", file.string(), "--illuminant", illuminant, "--light", "dir:35,60", "--view", "20,0", "--size", "384x384", "--quiet", "-o",
                  (dir / ("render_" + who + "_" + illuminant + ".png")).string()});
    html += "<p>Under " + illuminant + ", light from 35° at azimuth 60°, viewed from 20°: the truth, then " + what + ".<br><img src=\"render_truth_" + illuminant +
            ".png\"> <img src=\"render_" + name + "_" + illuminant + ".png\"></p>\n";
  }
  return html;
}

}  // namespace spax::cli
