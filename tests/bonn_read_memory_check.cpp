// read_bonn_btf streams its file: reading a Bonn DFMF file (half floats) takes the memory of the
// factors it decodes to, not the file's bytes on top. A 900 × 900-texel, 4-channel, 16-component
// BTF is 207 MB of float factors and a 104 MB file; a child process reads it (so the peak is the
// read's alone) and must stay under the factors plus 60 MB. Reading the file whole first, as
// spax did, peaked at the factors plus the file. Exit 0 when under.
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "formats/measured/bonn_btf.hpp"
#include "under_asan.hpp"

int main() {
  SPAX_SKIP_MEMORY_CHECK_UNDER_ASAN();
  using namespace spax;
  const std::size_t side = 900, k = 16, channels = 4, directions = 16;
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("spax_bonn_read_" + std::to_string(getpid()) + ".btf");
  double factors_mb = 0;
  {
    DfmfBtf b;
    b.width = b.height = side, b.colour_model = kColourModelNone;
    for (std::size_t i = 0; i < directions; ++i) b.views.push_back({0.07f * static_cast<float>(i), 0.4f * static_cast<float>(i)}), b.lights = b.views;
    for (std::size_t c = 0; c < channels; ++c) {
      b.channel_names.push_back(std::to_string(450 + 50 * c));
      DfmfChannel f;
      f.S = Eigen::VectorXf::LinSpaced(static_cast<Eigen::Index>(k), 1.0f, 0.1f);
      f.U = Eigen::MatrixXf::Random(static_cast<Eigen::Index>(b.rows()), static_cast<Eigen::Index>(k));
      f.SxV = Eigen::MatrixXf::Random(static_cast<Eigen::Index>(b.texels()), static_cast<Eigen::Index>(k));
      factors_mb += static_cast<double>(f.S.size() + f.U.size() + f.SxV.size()) * 4 / 1e6;
      b.channels.push_back(std::move(f));
    }
    write_bonn_dfmf(file, b, true);
  }
  malloc_trim(0);  // the child starts from this process's memory
  const double file_mb = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
  const pid_t child = fork();
  if (child == 0) {
    const auto start = std::chrono::steady_clock::now();
    const DfmfBtf back = read_bonn_btf(file);
    std::printf("the read took %.2f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    std::fflush(stdout);
    _exit(back.channels.size() == channels && back.texels() == side * side ? 0 : 3);
  }
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  std::filesystem::remove(file);
  const double peak_mb = static_cast<double>(usage.ru_maxrss) * 1024 / 1e6, limit_mb = factors_mb + 60;
  std::printf("read a %.0f MB Bonn DFMF file into %.0f MB of factors: peak resident memory %.0f MB, limit %.0f MB (the factors plus the file: %.0f MB)\n", file_mb,
              factors_mb, peak_mb, limit_mb, factors_mb + file_mb);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::printf("FAIL: the read failed\n"), 1;
  if (file_mb < 50) return std::printf("FAIL: the file is too small to tell\n"), 1;
  if (peak_mb >= limit_mb) return std::printf("FAIL: over the limit\n"), 1;
  return 0;
}
