// Seconds between laps: each stage of a pipeline timed from where the last one ended.
#pragma once
#include <chrono>

namespace spax {

class StageClock {
public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace spax
