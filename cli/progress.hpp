// A one-line progress display on stderr for long commands: shown only on a terminal and
// without --quiet, so logs and pipes stay clean. A listener, when set (the Python module's
// progress callbacks), receives every update instead.
#pragma once
#include <cstdio>
#include <functional>
#include <string>

#include <unistd.h>

namespace spax::cli {

using ProgressListener = std::function<void(const std::string& label, double fraction)>;
// Set around one command by its caller (single-threaded set and reset; updates may come from workers).
inline ProgressListener& progress_listener() {
  static ProgressListener listener;
  return listener;
}

class Progress {
public:
  Progress(std::string label, bool quiet) : label_(std::move(label)), enabled_(!quiet && ::isatty(STDERR_FILENO)) {}
  ~Progress() {
    if (enabled_ && shown_) std::fprintf(stderr, "\r%*s\r", static_cast<int>(label_.size() + 12), "");
  }
  void update(double fraction) {
    if (const ProgressListener& listener = progress_listener()) return listener(label_, fraction);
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
