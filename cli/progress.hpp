// A one-line progress display on stderr for long commands: shown only on a terminal and
// without --quiet, so logs and pipes stay clean.
#pragma once
#include <cstdio>
#include <string>

#include <unistd.h>

namespace spax::cli {

class Progress {
public:
  Progress(std::string label, bool quiet) : label_(std::move(label)), enabled_(!quiet && ::isatty(STDERR_FILENO)) {}
  ~Progress() {
    if (enabled_ && shown_) std::fprintf(stderr, "\r%*s\r", static_cast<int>(label_.size() + 12), "");
  }
  void update(double fraction) {
    if (!enabled_) return;
    std::fprintf(stderr, "\r%s %5.1f %%", label_.c_str(), 100.0 * fraction);
    std::fflush(stderr);
    shown_ = true;
  }
  void set_label(std::string label) { label_ = std::move(label); }

private:
  std::string label_;
  bool enabled_, shown_ = false;
};

}  // namespace spax::cli
