// End-to-end `spax scan` at production-like sizes: builtin:tac7 at SIZE² cameras (2 turntable
// steps) on builtin:tile, scanned at 128 / SIZE mm pitch so the texels grow with the cameras
// (14 400 at 128²). Each size is simulated, then scanned in a child process (its peak RSS from
// wait4) twice: as spax scans by default (calibrated frames spilled to disk, read per tile) and,
// the baseline, with --keep-frames (every frame in memory, as before the spill). Prints texels/s,
// peak memory, each stage's share of the time, and the exponent of time against texels.
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench.hpp"

extern char** environ;

namespace spax::bench {
namespace {

struct Run {
  double seconds = 0, peak_mb = 0;
};

// Runs argv, waits, returns its wall time and peak RSS; throws if it fails.
Run run_child(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  Stopwatch clock;
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) throw std::runtime_error("cannot start " + argv[0]);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(argv[0] + " " + argv[1] + " failed");
  return {clock.seconds(), static_cast<double>(usage.ru_maxrss) / 1024.0};
}

std::map<std::string, double> stage_seconds(const std::filesystem::path& report, double& texels) {
  std::ifstream in(report);
  std::stringstream text;
  text << in.rdbuf();
  const std::string j = text.str();
  std::map<std::string, double> out;
  std::smatch m;
  if (std::regex_search(j, m, std::regex("\"texels\":([0-9.e+]+)"))) texels = std::stod(m[1]);
  if (std::regex_search(j, m, std::regex("\"seconds\":\\{([^}]*)\\}"))) {
    const std::string body = m[1];
    const std::regex pair("\"([a-z]+)\":([0-9.e+-]+)");
    for (auto it = std::sregex_iterator(body.begin(), body.end(), pair); it != std::sregex_iterator(); ++it) out[(*it)[1]] = std::stod((*it)[2]);
  }
  return out;
}

}  // namespace

int scan(int argc, char** argv) {
  std::vector<unsigned> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(static_cast<unsigned>(std::stoul(argv[i])));
  if (sizes.empty()) sizes = {128, 256};
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw std::runtime_error("cannot find spax-bench's own path");
  self[n] = 0;
  const std::string spax = (std::filesystem::path(self).parent_path() / "spax").string();
  const std::filesystem::path work = std::filesystem::temp_directory_path() / ("spax-bench-scan-" + std::to_string(getpid()));
  std::filesystem::create_directories(work);
  std::printf("scan: builtin:tac7 (2 turntable steps) on builtin:tile, scanned at 128/SIZE mm; each scan a child process\n");
  std::string json = "{\"bench\":\"scan\",\"sizes\":[";
  std::vector<std::pair<double, double>> texels_seconds;
  for (unsigned size : sizes) {
    const std::string capture = (work / ("cap" + std::to_string(size))).string(), pitch = std::to_string(128.0 / size);
    run_child({spax, "simulate", "--material", "builtin:tile", "--resolution", std::to_string(size), "--turntable-steps", "2", "-o", capture, "--quiet"});
    std::map<std::string, Run> runs;
    std::map<std::string, double> stages;
    double texels = 0;
    for (const std::string mode : {"spill", "keep-frames"}) {
      const std::string out = (work / ("m" + std::to_string(size) + mode + ".spax")).string(), report = out + ".json";
      std::vector<std::string> cmd = {spax, "scan", capture, "-o", out, "--pitch", pitch, "--report", report, "--quiet"};
      if (mode == "keep-frames") cmd.push_back("--keep-frames");
      runs[mode] = run_child(cmd);
      if (mode == "spill") stages = stage_seconds(report, texels);
    }
    const Run &s = runs["spill"], &k = runs["keep-frames"];
    texels_seconds.push_back({texels, s.seconds});
    std::printf("  %4u² cameras, %.3f mm, %.0f texels: %.1f s (%.0f texels/s), peak RSS %.0f MB; frames kept in memory (baseline): %.1f s, %.0f MB (%.2f× the time, %.2f× the memory)\n",
                size, 128.0 / size, texels, s.seconds, texels / s.seconds, s.peak_mb, k.seconds, k.peak_mb, s.seconds / k.seconds, s.peak_mb / k.peak_mb);
    double total = 0;
    for (const auto& [name, t] : stages) total += t;
    std::printf("        stages:");
    for (const auto& [name, t] : stages) std::printf(" %s %.1f s (%.0f %%)", name.c_str(), t, 100 * t / total);
    std::printf("\n");
    json += std::string(size == sizes.front() ? "" : ",") + "{\"size\":" + std::to_string(size) + ",\"texels\":" + std::to_string(texels) + ",\"seconds\":" + std::to_string(s.seconds) +
            ",\"peak_mb\":" + std::to_string(s.peak_mb) + ",\"keep_frames_seconds\":" + std::to_string(k.seconds) + ",\"keep_frames_peak_mb\":" + std::to_string(k.peak_mb) + "}";
    std::filesystem::remove_all(capture);
  }
  double exponent = std::nan("");
  if (texels_seconds.size() >= 2) {  // least squares of log time on log texels
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [x, y] : texels_seconds) sx += std::log(x), sy += std::log(y), sxx += std::log(x) * std::log(x), sxy += std::log(x) * std::log(y);
    const double m = static_cast<double>(texels_seconds.size());
    exponent = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    std::printf("  time ∝ texels^%.2f over these sizes\n", exponent);
  }
  std::filesystem::remove_all(work);
  std::printf("%s],\"time_exponent\":%s}\n", json.c_str(), std::isfinite(exponent) ? std::to_string(exponent).c_str() : "null");
  return 0;
}

}  // namespace spax::bench
