#include "formats/capture/frame_tiff.hpp"

#include <tiffio.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <memory>
#include <string>

#include "formats/base/atomic_file.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

// libtiff reports through global handlers; keep the last message per thread for our errors.
thread_local std::string tiff_message;
void capture_message(const char* module, const char* format, va_list args) {
  char buffer[512];
  std::vsnprintf(buffer, sizeof buffer, format, args);
  tiff_message = std::string(module ? module : "tiff") + ": " + buffer;
}
void ignore_warning(const char*, const char*, va_list) {}

struct TiffCloser {
  void operator()(TIFF* t) const { TIFFClose(t); }
};
using TiffFile = std::unique_ptr<TIFF, TiffCloser>;

TiffFile open_tiff(const std::filesystem::path& path, const char* mode) {
  TIFFSetErrorHandler(capture_message);
  TIFFSetWarningHandler(ignore_warning);
  tiff_message.clear();
  TiffFile t(TIFFOpen(path.c_str(), mode));
  if (!t) throw InputError(path.string() + ": cannot open as TIFF" + (tiff_message.empty() ? "" : ": " + tiff_message));
  return t;
}

}  // namespace

void write_frame_stack(const std::filesystem::path& path, const std::vector<Frame16>& pages) {
  AtomicOutput out(path);
  {
    TiffFile t = open_tiff(out.temporary(), "w");
    for (std::size_t p = 0; p < pages.size(); ++p) {
      const Frame16& f = pages[p];
      if (f.pixels.size() != std::size_t(f.width) * f.height || f.width == 0) throw std::invalid_argument("write_frame_stack: page size");
      TIFFSetField(t.get(), TIFFTAG_IMAGEWIDTH, f.width);
      TIFFSetField(t.get(), TIFFTAG_IMAGELENGTH, f.height);
      TIFFSetField(t.get(), TIFFTAG_BITSPERSAMPLE, 16);
      TIFFSetField(t.get(), TIFFTAG_SAMPLESPERPIXEL, 1);
      TIFFSetField(t.get(), TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
      TIFFSetField(t.get(), TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
      TIFFSetField(t.get(), TIFFTAG_COMPRESSION, COMPRESSION_ADOBE_DEFLATE);
      TIFFSetField(t.get(), TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL);
      TIFFSetField(t.get(), TIFFTAG_ROWSPERSTRIP, std::min<std::uint32_t>(f.height, 64));
      TIFFSetField(t.get(), TIFFTAG_SUBFILETYPE, FILETYPE_PAGE);
      TIFFSetField(t.get(), TIFFTAG_PAGENUMBER, static_cast<std::uint16_t>(p), static_cast<std::uint16_t>(pages.size()));
      std::vector<std::uint16_t> row(f.width);  // libtiff may modify the buffer (predictor)
      for (std::uint32_t y = 0; y < f.height; ++y) {
        std::copy_n(&f.pixels[std::size_t(y) * f.width], f.width, row.data());
        if (TIFFWriteScanline(t.get(), row.data(), y, 0) < 0) throw InputError(path.string() + ": writing the TIFF failed: " + tiff_message);
      }
      if (!TIFFWriteDirectory(t.get())) throw InputError(path.string() + ": writing the TIFF failed: " + tiff_message);
    }
  }
  out.commit();
}

std::size_t frame_stack_pages(const std::filesystem::path& path) {
  TiffFile t = open_tiff(path, "r");
  std::size_t pages = 1;
  while (TIFFReadDirectory(t.get())) ++pages;
  return pages;
}

Frame16 read_frame(const std::filesystem::path& path, std::size_t page) {
  TiffFile t = open_tiff(path, "r");
  if (page > 65535 || !TIFFSetDirectory(t.get(), static_cast<tdir_t>(page)))
    throw InputError(path.string() + ": has no page " + std::to_string(page));
  std::uint32_t w = 0, h = 0;
  std::uint16_t bits = 0, samples = 1;
  TIFFGetField(t.get(), TIFFTAG_IMAGEWIDTH, &w);
  TIFFGetField(t.get(), TIFFTAG_IMAGELENGTH, &h);
  TIFFGetFieldDefaulted(t.get(), TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(t.get(), TIFFTAG_SAMPLESPERPIXEL, &samples);
  const std::string where = path.string() + " page " + std::to_string(page) + ": ";
  if (bits != 16 || samples != 1) throw InputError(where + std::to_string(samples) + " × " + std::to_string(bits) + "-bit samples; frames must be 16-bit monochrome");
  if (w == 0 || h == 0 || w > 65536 || h > 65536) throw InputError(where + "implausible size " + std::to_string(w) + "x" + std::to_string(h));
  Frame16 f{w, h, std::vector<std::uint16_t>(std::size_t(w) * h)};
  for (std::uint32_t y = 0; y < h; ++y)
    if (TIFFReadScanline(t.get(), &f.pixels[std::size_t(y) * w], y, 0) < 0) throw InputError(where + "unreadable row " + std::to_string(y) + ": " + tiff_message);
  return f;
}

std::vector<std::uint16_t> read_capture_frame(const std::filesystem::path& folder, const Capture& capture, std::size_t index) {
  const CaptureFrame& f = capture.frames.at(index);
  const CaptureCamera& cam = capture_item(capture.cameras, f.camera, "camera");
  Frame16 frame = read_frame(folder / f.file, f.subimage);
  if (frame.width != cam.width || frame.height != cam.height)
    throw InputError((folder / f.file).string() + " page " + std::to_string(f.subimage) + ": " + std::to_string(frame.width) + "x" +
                     std::to_string(frame.height) + ", but camera " + cam.id + " is " + std::to_string(cam.width) + "x" + std::to_string(cam.height));
  return std::move(frame.pixels);
}

}  // namespace spax
