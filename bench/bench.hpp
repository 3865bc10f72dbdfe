// The benchmarks of spax-bench: each prints readable lines, then one JSON line of its figures.
#pragma once
#include <chrono>
#include <string>

namespace spax::bench {

int colorimetry(int argc, char** argv);
int relight(int argc, char** argv);
int rays(int argc, char** argv);
int format(int argc, char** argv);
int simulate(int argc, char** argv);
int hdr(int argc, char** argv);
int geometry(int argc, char** argv);
int fit(int argc, char** argv);
int btf(int argc, char** argv);
int scan(int argc, char** argv);
int calibrate(int argc, char** argv);
int atlas(int argc, char** argv);

// Seconds of wall time since construction.
class Stopwatch {
public:
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace spax::bench
