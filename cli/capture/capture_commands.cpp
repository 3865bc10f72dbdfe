// `spax capture check` (validate a capture folder).
#include <iostream>
#include <map>
#include <set>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/number_arguments.hpp"
#include "formats/capture/capture_manifest.hpp"
#include "formats/capture/frame_tiff.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kCheckHelp =
    "usage: spax capture check DIR\n\n"
    "Reads DIR/manifest.xml and every frame it lists; reports every problem in one message (exit 2)\n"
    "or prints what the capture holds.\n";

}  // namespace

int run_capture(const std::vector<std::string>& argv) {
  if (argv.size() < 3 || argv[2] != "check") throw InputError("spax capture: the subcommand is check (spax capture check DIR)");
  const Args args(argv, 3, {}, "spax capture check");
  if (args.help()) return std::cout << kCheckHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax capture check: give one capture folder");
  const std::filesystem::path dir = args.positional()[0];
  const Capture capture = read_capture_manifest(dir / "manifest.xml");
  std::vector<std::string> problems;
  std::map<std::string, std::size_t> pages;
  std::set<std::string> mis_sized;  // one report per file, not per page
  std::uintmax_t bytes = 0;
  for (const CaptureFrame& f : capture.frames) {
    const std::filesystem::path file = dir / f.file;
    if (!pages.count(f.file)) {
      try {
        pages[f.file] = frame_stack_pages(file);
        bytes += std::filesystem::file_size(file);
      } catch (const InputError& e) {
        problems.push_back(e.what());
        pages[f.file] = 0;
      }
    }
    if (pages[f.file] == 0) continue;
    if (f.subimage >= pages[f.file]) {
      problems.push_back(file.string() + ": frame page " + std::to_string(f.subimage) + " missing (the file has " + std::to_string(pages[f.file]) + ")");
      continue;
    }
    const Frame16 frame = read_frame(file, f.subimage);
    for (const auto& cam : capture.cameras)
      if (cam.id == f.camera && (frame.width != cam.width || frame.height != cam.height) && mis_sized.insert(f.file).second)
        problems.push_back(file.string() + " page " + std::to_string(f.subimage) + " (and any later ones): " + std::to_string(frame.width) +
                           "x" + std::to_string(frame.height) + ", but camera " + cam.id + " is " + std::to_string(cam.width) + "x" +
                           std::to_string(cam.height));
  }
  if (!capture.truth.empty() && !std::filesystem::exists(dir / capture.truth)) problems.push_back((dir / capture.truth).string() + ": missing");
  if (!problems.empty()) {
    std::string message = dir.string() + ": " + std::to_string(problems.size()) + (problems.size() == 1 ? " problem:" : " problems:");
    for (std::size_t i = 0; i < problems.size() && i < 50; ++i) message += "\n  " + problems[i];
    if (problems.size() > 50) message += "\n  ... and " + std::to_string(problems.size() - 50) + " more";
    throw InputError(message);
  }
  std::cout << dir.string() << ": " << capture.device << ", " << capture.cameras.size() << " cameras, " << capture.turntable_deg.size()
            << " turntable steps, " << capture.lights.size() << " lights, " << capture.filters.size() << " filters, "
            << (capture.projector ? "a projector, " : "") << capture.standards.size() << " standards; " << capture.frames.size()
            << " frames in " << pages.size() << " files (" << bytes << " bytes); all present and sized as their cameras\n";
  return 0;
}

}  // namespace spax::cli
