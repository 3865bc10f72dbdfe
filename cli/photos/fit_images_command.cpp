// `spax fit-images --images LIST.txt --lights DIRS.txt [--intensities RGB.txt] [--mask MASK.png]
// [--model ..] -o OUT.spax [--normals-out N.exr]`: single-view multi-light images (a light
// dome, RTI, photometric stereo) to per-pixel normals and a material.
#include <cmath>
#include <iostream>

#include "cli/args.hpp"
#include "cli/photos/light_images.hpp"
#include "cli/commands.hpp"
#include "cli/number_arguments.hpp"
#include "cli/progress.hpp"
#include "cli/scan/scan_report.hpp"
#include "fit/dichromatic/dichromatic_material.hpp"
#include "fit/svbrdf/photometric_stereo.hpp"
#include "fit/light_dome/single_view.hpp"
#include "fit/svbrdf/svbrdf_material.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/material/spax_material.hpp"
#include "formats/material/spectral_exr.hpp"
#include "spectral/error.hpp"
#include "spectral/median.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/observer.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/rgb_space.hpp"

namespace spax::cli {
namespace {

const char* kFitImagesHelp =
    "usage: spax fit-images --images LIST.txt --lights DIRS.txt [--intensities RGB.txt] [--mask MASK.png]\n"
    "                       [--model lambert|ward-gm|ward-duer|ward|blinn-phong] [--fresnel none|schlick]\n"
    "                       [--pitch MM] [--normals-out N.exr] [--hold-out K] [--threads N] [--quiet] -o OUT.spax\n\n"
    "One camera looking down -z, many calibrated lights. LIST.txt names one image per line (paths\n"
    "relative to LIST.txt; # comments): 8/16-bit grey or RGB, linear: PNG, spax's 16-bit grey TIFF\n"
    "frames, or any format OpenImageIO reads (camera raw, DNG, EXR and HDR are linear; JPEG is not);\n"
    "or an exposure bracket per light on one line, 'a.png b.png c.png' (times from EXIF) or\n"
    "'a.png@0.01 b.png@0.04 …' (seconds), merged as spax hdr merge does.\n"
    "DIRS.txt has one 'x y z' row per image, the direction toward the light in the camera frame\n"
    "(x right, y up, z toward the camera); RGB.txt one 'r g b' (or one value) per image, the light's\n"
    "intensity, which divides the image. MASK.png: pixels to fit (non-zero). --model lambert is\n"
    "photometric stereo alone (normals and albedo, outliers such as highlights and shadows left\n"
    "out); the Ward models and blinn-phong fit as spax scan does, with three differences for one view:\n"
    "each pixel's normal is pulled toward photometric stereo's with the weight of their two\n"
    "uncertainties, and samples far from the fitted model's prediction (shadows, inter-reflections)\n"
    "are dropped and the pixel refitted; no Ward lobe is narrower than the lights resolve (α at least\n"
    "tan(spacing / 4), the spacing the median angle between neighbouring lights: a narrower one falls\n"
    "between them). Clipped values (at the format's maximum) are left out. DIRS.txt\n"
    "may come from spax lights (a mirror sphere in the same dome). The material is flat (--pitch,\n"
    "default 0.1 mm per pixel) with the fitted normals as its shading normals. RGB is taken as\n"
    "linear sRGB and fitted in CIE XYZ (D65), whose matching functions the spectral reconstruction\n"
    "turns into spectra; grey is luminance.\n"
    "--normals-out N.exr: normal.x/y/z, the normals of the fitted model (camera frame), ps_normal.x/y/z,\n"
    "photometric stereo's (the fit's start), albedo.R/G/B (or albedo.Y), photometric stereo's, and\n"
    "residual, the fit's RMS relative residual per pixel; rows as the images (row 0 at the top, where\n"
    "the material's maps have row 0 at the bottom).\n"
    "--hold-out K leaves image K (1 = the first listed) out of the fit and prints how well the fit\n"
    "predicts it: the RMS and the median of |predicted − measured| / (measured + 0.01) over the mask,\n"
    "beside those of photometric stereo's Lambertian surface (not for blinn-phong).\n";

// RGB images are fitted in CIE XYZ (D65) scaled so the white is (1, 1, 1): every sRGB → XYZ
// weight is positive, so the bands stay non-negative, and the XYZ matching functions under D65
// are the non-negative sensitivities the spectral reconstruction needs. The models are linear
// in kd and ks per band, so this is the RGB fit in another basis.
struct ImageBands {
  Eigen::Matrix3d rgb_to_bands;  // linear sRGB → white-normalised XYZ
  std::vector<std::string> names;
  Eigen::MatrixXd sensitivities;  // rows on the grid
};

ImageBands image_bands(std::size_t channels, const WavelengthGrid& grid) {
  const auto d65 = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("D65"), grid);
  const Eigen::Matrix3d& to_xyz = RgbSpace::by_name("srgb").to_xyz;
  const Eigen::Vector3d white = to_xyz * Eigen::Vector3d::Ones();
  ImageBands b;
  b.rgb_to_bands = white.cwiseInverse().asDiagonal() * to_xyz;
  b.names = channels == 1 ? std::vector<std::string>{""} : std::vector<std::string>{"X", "Y", "Z"};
  b.sensitivities.resize(static_cast<Eigen::Index>(channels), static_cast<Eigen::Index>(grid.count));
  for (std::size_t k = 0; k < grid.count; ++k) {
    const auto col = static_cast<Eigen::Index>(k);
    if (channels == 1) b.sensitivities(0, col) = d65.y[k];
    else b.sensitivities(0, col) = d65.x[k], b.sensitivities(1, col) = d65.y[k], b.sensitivities(2, col) = d65.z[k];
  }
  return b;
}

// Of e = (predicted − measured) / (measured + 0.01), the fit's metric: the RMS (which the few
// values in shadows the models do not cast dominate) and the median of |e|.
struct HeldOutError {
  double model_rms = 0, model_median = 0, lambert_rms = 0, lambert_median = 0;
  std::size_t values = 0;
};

// How well the fit predicts an image it did not see, and how well photometric stereo's
// Lambertian surface does (kd · n·l at the normal of band best_band[t]). `ward` null: the model
// is that Lambertian.
HeldOutError held_out_error(const LightImage& image, const SampleStore& store, const std::vector<std::uint8_t>& mask,
                            const std::vector<PhotometricNormals>& ps, const std::vector<std::size_t>& best_band, const SvbrdfFitResult* ward,
                            const WardFitSettings& settings) {
  const std::size_t w = store.width, h = store.height, nb = store.bands.size();
  const Eigen::Vector3d l = image.direction, v = Eigen::Vector3d::UnitZ();
  std::vector<double> model, lambert;
  HeldOutError e;
  for (std::size_t t = 0; t < w * h; ++t) {
    const std::size_t pixel = image_pixel(t, w, h), best = best_band[t];
    if ((!mask.empty() && !mask[pixel]) || !ps[best].solved[t]) continue;
    for (std::size_t b = 0; b < nb; ++b) {
      const double measured = image.values[pixel * image.channels + b];
      if (!std::isfinite(measured)) continue;
      const double diffuse = ps[b].albedo[t] * std::max(0.0, ps[best].normal[t].cast<double>().dot(l));
      const double predicted = ward && (*ward).flag[t] != kTexelUnseen
                                   ? ward_model_value((*ward).shape[t], (*ward).kd[t * nb + b], (*ward).ks[t * nb + b], settings, l, v)
                                   : diffuse;
      const double scale = 1 / (std::max(measured, 0.0) + 0.01);
      model.push_back(std::abs(predicted - measured) * scale), lambert.push_back(std::abs(diffuse - measured) * scale);
    }
  }
  auto rms = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
  };
  e.values = model.size();
  e.model_rms = rms(model), e.lambert_rms = rms(lambert), e.model_median = median(model, 0.0), e.lambert_median = median(lambert, 0.0);
  return e;
}

}  // namespace

int run_fit_images(const std::vector<std::string>& argv) {
  const Args args(argv, 2,
                  {{"--images", true}, {"--lights", true}, {"--intensities", true}, {"--mask", true}, {"--model", true}, {"--fresnel", true},
                   {"--pitch", true}, {"--hold-out", true}, output_option("--normals-out", OutputKind::File), {"--threads", true}, {"--quiet", false}, output_option("-o", OutputKind::File)},
                  "spax fit-images");
  if (args.help()) return std::cout << kFitImagesHelp, 0;
  if (!args.positional().empty()) throw InputError("spax fit-images: unexpected argument '" + args.positional()[0] + "' (see --help)");
  const std::filesystem::path list = args.required("--images"), out = args.required("-o");
  const std::string model = args.get_or("--model", "ward-gm");
  const bool lambert = model == "lambert";
  ScanOptions options;
  if (!lambert) parse_model(args, options);
  else if (args.get("--fresnel")) throw InputError("--fresnel applies to the Ward models, not lambert");
  // One view: the normal is free, so the lobe may move it only as far as its evidence outweighs
  // photometric stereo's; outliers are judged from the model's own prediction.
  options.fit.normal_prior = true, options.fit.robust_outliers = true;
  apply_threads(args);
  const double pitch = args.get("--pitch") ? parse_real(*args.get("--pitch"), "--pitch") : 0.1;
  if (!(pitch > 0)) throw InputError("--pitch: must be positive");

  const std::vector<LightSource> files = light_sources(list);
  std::optional<std::size_t> hold_out;  // 0-based
  if (auto h = args.get("--hold-out")) {
    const std::size_t k = parse_count(*h, "--hold-out");
    if (k < 1 || k > files.size())
      throw InputError("--hold-out " + *h + ": give the number of one of the " + std::to_string(files.size()) + " images (1 to " + std::to_string(files.size()) + ")");
    if (options.dichromatic) throw InputError("--hold-out predicts with lambert and the Ward models, not blinn-phong");
    hold_out = k - 1;
  }
  if (files.size() - (hold_out ? 1 : 0) < 3)
    throw InputError(list.string() + ": " + std::to_string(files.size() - (hold_out ? 1 : 0)) + " images to fit; photometric stereo needs at least 3");
  const std::vector<std::vector<double>> dirs = number_rows(args.required("--lights"), 3, 3);
  if (dirs.size() != files.size())
    throw InputError(args.required("--lights") + ": " + std::to_string(dirs.size()) + " directions for " + std::to_string(files.size()) + " images");
  std::vector<std::vector<double>> intensities;
  if (auto f = args.get("--intensities")) {
    intensities = number_rows(*f, 1, 3);
    if (intensities.size() != files.size())
      throw InputError(*f + ": " + std::to_string(intensities.size()) + " intensities for " + std::to_string(files.size()) + " images");
  }
  Progress progress("fit-images", args.flag("--quiet"));
  std::vector<LightImage> images;
  for (std::size_t k = 0; k < files.size(); ++k) {
    LightImage im = read_light_source(files[k]);
    const Eigen::Vector3d d(dirs[k][0], dirs[k][1], dirs[k][2]);
    if (!(d.norm() > 1e-9)) throw InputError(args.required("--lights") + ": direction " + std::to_string(k + 1) + " (for " + std::filesystem::path(files[k].name()).filename().string() + ") is zero");
    if (!(d.z() > 0))
      throw InputError(args.required("--lights") + ": direction " + std::to_string(k + 1) + " (for " + std::filesystem::path(files[k].name()).filename().string() +
                       ") is below the horizon (z ≤ 0); the camera looks down −z at lights with z > 0");
    im.direction = d.normalized();
    for (float& v : im.values)  // a clipped value says only that the pixel was brighter: left out
      if (v >= im.clip_level) v = NAN;
    if (!intensities.empty()) {
      const std::vector<double>& i = intensities[k];
      for (std::size_t p = 0; p < im.values.size(); ++p) {
        const double v = im.channels == 3 && i.size() == 3 ? i[p % 3] : (i.size() == 3 ? (i[0] + i[1] + i[2]) / 3 : i[0]);
        if (!(v > 0)) throw InputError(*args.get("--intensities") + ": intensities must be positive (image " + std::to_string(k + 1) + ")");
        im.values[p] = static_cast<float>(im.values[p] / v);
      }
    }
    images.push_back(std::move(im));
    progress.update(0.3 * static_cast<double>(k + 1) / static_cast<double>(files.size()));
  }
  std::vector<std::uint8_t> mask;
  if (auto m = args.get("--mask")) {
    for (float v : read_mask(*m, images[0].width, images[0].height).values) mask.push_back(v > 0);
  }
  std::optional<LightImage> held;
  if (hold_out) held = std::move(images[*hold_out]), images.erase(images.begin() + static_cast<std::ptrdiff_t>(*hold_out));

  const ImageBands bands = image_bands(images[0].channels, options.grid);
  if (held) images.push_back(std::move(*held));  // into the fitted bands with the others
  if (images[0].channels == 3)
    for (LightImage& im : images)
      for (std::size_t p = 0; p + 2 < im.values.size(); p += 3) {
        const Eigen::Vector3d v = bands.rgb_to_bands * Eigen::Vector3d(im.values[p], im.values[p + 1], im.values[p + 2]);
        for (int k = 0; k < 3; ++k) im.values[p + static_cast<std::size_t>(k)] = static_cast<float>(v[k]);
      }
  if (held) held = std::move(images.back()), images.pop_back();
  // No lobe narrower than the lights can resolve (fit/light_dome/single_view.hpp).
  const double spacing = light_spacing(images);
  options.fit.ward.min_alpha = std::max(options.fit.ward.min_alpha, resolvable_alpha(spacing));
  const SampleStore store = single_view_store(images, mask, bands.names);
  const HeightRaster raster = flat_raster(store.width, store.height, pitch);
  const Eigen::MatrixXd& sensitivities = bands.sensitivities;
  const std::size_t texels = store.texels(), nb = store.bands.size();
  // Photometric stereo of every band; the normal from the band with the most light.
  std::vector<PhotometricNormals> ps;
  for (std::size_t b = 0; b < nb; ++b) ps.push_back(photometric_stereo(store, static_cast<std::uint16_t>(b)));
  progress.update(0.5);
  // The band photometric stereo trusts most per texel: the one with the most light.
  std::vector<std::size_t> best_band(texels, 0);
  for (std::size_t t = 0; t < texels; ++t)
    for (std::size_t b = 1; b < nb; ++b)
      if (ps[b].albedo[t] > ps[best_band[t]].albedo[t]) best_band[t] = b;
  // The model's own normal and residual per texel (photometric stereo's where the model has none).
  std::vector<Eigen::Vector3f> model_normal(texels);
  std::vector<float> model_residual(texels);
  for (std::size_t t = 0; t < texels; ++t) model_normal[t] = ps[best_band[t]].normal[t], model_residual[t] = ps[best_band[t]].residual[t];
  // Outside the mask there is no object: black, not filled from the nearest pixel of it.
  auto mark_outside = [&](SvbrdfFitResult& fit) {
    for (std::size_t t = 0; t < texels && !mask.empty(); ++t)
      if (!mask[image_pixel(t, store.width, store.height)]) fit.flag[t] = kTexelOutside;
  };
  Material material;
  std::optional<SvbrdfFitResult> ward_fit;
  if (lambert) {
    SvbrdfFitResult fit;
    fit.width = store.width, fit.height = store.height, fit.bands = nb;
    fit.shape.resize(texels), fit.kd.assign(texels * nb, 0), fit.ks.assign(texels * nb, 0), fit.rel_rms.assign(texels, 0);
    fit.iterations.assign(texels, 0), fit.flag.assign(texels, kTexelUnseen), fit.cluster.assign(texels, -1);
    for (std::size_t t = 0; t < texels; ++t) {
      const std::size_t best = best_band[t];
      if (!ps[best].solved[t]) continue;
      fit.flag[t] = kTexelFitted, fit.shape[t].frame = ward_frame(ps[best].normal[t].cast<double>(), 0);
      for (std::size_t b = 0; b < nb; ++b) fit.kd[t * nb + b] = ps[b].albedo[t];
    }
    mark_outside(fit);
    material = svbrdf_material(fit, raster, sensitivities, options.fit.ward, options.grid);
    material.metadata["model"] = "lambert (photometric stereo)";
  } else if (options.dichromatic) {
    std::vector<std::uint8_t> flags;
    material = dichromatic_material(store, raster, sensitivities, options.grid, flags);
    material.metadata["model"] = "dichromatic blinn-phong";
  } else {
    SvbrdfFitResult& fit = ward_fit.emplace(fit_svbrdf(store, options.fit, [&](std::size_t d, std::size_t n) { progress.update(0.5 + 0.5 * static_cast<double>(d) / static_cast<double>(n)); }));
    for (std::size_t t = 0; t < texels; ++t)
      if (fit.flag[t] != kTexelUnseen) model_normal[t] = fit.shape[t].frame.col(2).cast<float>(), model_residual[t] = fit.rel_rms[t];
    mark_outside(fit);
    material = svbrdf_material(fit, raster, sensitivities, options.fit.ward, options.grid);
    material.metadata["model"] = ward_variant_name(options.fit.ward.variant) + (options.fit.ward.fresnel ? " + schlick" : "");
  }
  if (held) {
    const HeldOutError e = held_out_error(*held, store, mask, ps, best_band, ward_fit ? &*ward_fit : nullptr, options.fit.ward);
    auto rounded = [](double v) { return format_number(std::round(v * 1e4) / 1e4); };
    std::cout << "held-out image " << *hold_out + 1 << " (" << std::filesystem::path(files[*hold_out].name()).filename().string() << "), " << e.values
              << " values: relative error RMS " << rounded(e.model_rms) << ", median " << rounded(e.model_median)
              << "; photometric stereo's Lambertian RMS " << rounded(e.lambert_rms) << ", median " << rounded(e.lambert_median) << "\n";
  }
  material.name = "fit-images of " + list.filename().string();
  material.metadata["source"] = "spax fit-images";
  material.metadata["light_spacing_deg"] = format_number(std::round(spacing * 180 / M_PI * 100) / 100);
  if (!lambert && !options.dichromatic) material.metadata["min_alpha"] = format_number(std::round(options.fit.ward.min_alpha * 1e4) / 1e4);

  std::optional<AtomicOutput> normals_out;
  if (auto n = args.get("--normals-out")) {
    normals_out.emplace(*n);
    const std::size_t w = store.width, h = store.height;
    ChannelImage im{w, h, {"normal.x", "normal.y", "normal.z", "ps_normal.x", "ps_normal.y", "ps_normal.z"}, {}};
    for (std::size_t b = 0; b < nb; ++b) im.channels.push_back(nb == 1 ? "albedo.Y" : std::string("albedo.") + "RGB"[b]);
    im.channels.push_back("residual");
    const std::size_t stride = im.channels.size();
    im.values.assign(w * h * stride, 0.0f);
    for (std::size_t p = 0; p < w * h; ++p) {
      const std::size_t t = image_pixel(p, w, h);  // image row 0 is texel row h − 1
      float* row = &im.values[p * stride];
      for (int k = 0; k < 3; ++k) row[k] = model_normal[t][k], row[3 + k] = ps[best_band[t]].normal[t][k];
      if (nb == 1) {
        row[6] = ps[0].albedo[t];
      } else {  // back from the fitted XYZ bands to the images' RGB
        const Eigen::Vector3d rgb = bands.rgb_to_bands.inverse() * Eigen::Vector3d(ps[0].albedo[t], ps[1].albedo[t], ps[2].albedo[t]);
        for (int k = 0; k < 3; ++k) row[6 + k] = static_cast<float>(rgb[k]);
      }
      row[stride - 1] = model_residual[t];
    }
    im.attributes = {{"spax:frame", "camera: x right, y up, z toward the camera"},
                     {"spax:rows", "row 0 at the top, as the images (the material's maps have row 0 at the bottom)"},
                     {"spax:normal", "the normals of the fitted model (" + material.metadata["model"] + ")"},
                     {"spax:ps_normal", "photometric stereo's normals, the fit's start"},
                     {"spax:albedo", "photometric stereo's albedo, in the images' channels"},
                     {"spax:residual", lambert || options.dichromatic ? "photometric stereo's RMS residual over the albedo"
                                                                      : "the fit's RMS relative residual (spax scan's metric)"}};
    write_channel_exr(normals_out->temporary(), im);
  }
  write_spax(out, material);
  if (normals_out) normals_out->commit();
  if (!args.flag("--quiet"))
    std::cout << out.string() << ": " << store.width << "x" << store.height << " pixels, " << images.size() << " images, " << nb << " band"
              << (nb == 1 ? "" : "s") << ", " << material.metadata["model"] << "\n";
  return 0;
}

}  // namespace spax::cli
