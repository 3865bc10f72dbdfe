// `spax view`: the browser viewer (formats/viewer/viewer_export.hpp).
#include <cstdlib>
#include <iostream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/material_source.hpp"
#include "cli/number_arguments.hpp"
#include "formats/base/install_layout.hpp"
#include "formats/viewer/viewer_export.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kViewHelp =
    "usage: spax view MATERIAL.spax -o DIR [--illuminants NAME,NAME,...] [--btf-components K] [--quiet]\n\n"
    "Writes a self-contained static page (open DIR/index.html; no network) that draws the material\n"
    "with WebGL: the displaced heightfield, Lambert + Ward + Schlick, the dichromatic Blinn-Phong\n"
    "model, or a DFMF BTF decoded per pixel, each as spax renders it, the light dragged with the\n"
    "mouse, an illuminant menu (default\n"
    "D65,A,FL4,HP1,LED-B3) carrying the renderer's\n"
    "exact per-texel XYZ triples for each, so switching light is exact spectral relighting; and the RGB\n"
    "pipeline's result with a ΔE00 map beside it. URL parameters fix a view for links and tests:\n"
    "?illuminant=A&light=THETA,PHI&view=THETA,PHI&size=WxH&mode=spectral|rgb|compare&filter=bilinear|nearest\n"
    "(degrees; texels filtered as spax render --filter, one ray per pixel as --spp 1).\n"
    "three.js is this installation's share/spax/three.min.js, or the one SPAX_THREE_JS names.\n"
    "(--approximate is spax export's: the page shows a dichromatic material exactly, and refuses it.)\n"
    "A BTF keeps at most K components per channel (--btf-components, default 16; the largest\n"
    "singular values): the page and this command say how many and the decoded error the cut costs.\n"
    "This command prints the page's weight: bytes per texel, and shared by all texels.\n";

}  // namespace

int run_view(const std::vector<std::string>& argv) {
  std::vector<OptionSpec> specs = {output_option("-o", OutputKind::NewFolder), {"--illuminants", true}, {"--approximate", false}, {"--btf-components", true}, {"--quiet", false}};
  for (const auto& s : material_options()) specs.push_back(s);
  const Args args(argv, 2, specs, "spax view");
  if (args.help()) return std::cout << kViewHelp << kMaterialSourceHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax view: give one material (spax view MATERIAL.spax -o DIR)");
  const std::string out = args.required("-o");
  ViewerOptions options;
  if (auto list = args.get("--illuminants")) {
    options.illuminants.clear();
    std::size_t start = 0;
    while (start <= list->size()) {
      const std::size_t comma = std::min(list->find(',', start), list->size());
      if (comma == start) throw InputError("--illuminants '" + *list + "': an empty name");
      options.illuminants.push_back(list->substr(start, comma - start));
      start = comma + 1;
    }
  }
  if (auto v = args.get("--btf-components")) {
    options.btf_components = parse_count(*v, "--btf-components");
    if (options.btf_components < 1 || options.btf_components > 1024) throw InputError("--btf-components " + *v + ": give 1 to 1024");
  }
  const char* env = std::getenv("SPAX_THREE_JS");
  options.three_js = env && *env ? std::filesystem::path(env) : spax_data_folder() / "three.min.js";
  if (args.flag("--approximate"))
    throw InputError("--approximate: spax view shows a dichromatic material exactly; the Ward approximation is for the exports (spax export --approximate)");
  const Material material = load_material(args.positional()[0], args);
  require_flat(material, args.positional()[0], "spax view");
  const ViewerSummary s = write_viewer(out, material, options);
  if (args.flag("--quiet")) return 0;
  std::cout << out << "/index.html: " << material.name << " under " << options.illuminants.size() << " illuminants; " << s.page_bytes
            << " bytes (" << s.bytes_per_texel << " per texel";
  if (s.shared_bytes) std::cout << " and " << s.shared_bytes << " shared";
  std::cout << ")\n";
  if (s.btf_stored_components)
    std::cout << "BTF: " << s.btf_components << " of " << s.btf_stored_components << " components per channel kept; decoded relative RMS error of the cut "
              << s.btf_truncation_error << "\n";
  return 0;
}

}  // namespace spax::cli
