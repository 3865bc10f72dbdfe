#include "formats/measured/bonn_btf.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

#include <Eigen/Core>

#include "formats/base/atomic_file.hpp"
#include "spax/version.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

constexpr char kSignature[] = "!DFMF08FCR";
constexpr char kFmfSignature[] = "!FMF12FCER";
constexpr std::size_t kSignatureSize = 10;

template <typename T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));  // x86 and ARM are little-endian, as the format
}
void put_text(std::string& out, const std::string& s, std::size_t field) {  // char[field], zero-padded
  std::string f = s.substr(0, field);
  f.resize(field, '\0');
  out += f;
}
void put_factor(std::string& out, float v, bool half) {
  if (half) put(out, Eigen::half(v).x);
  else put(out, v);
}

// The file read front to back through a 1 MiB buffer (a Bonn BTF runs to gigabytes, and the
// factors it decodes to are all the memory a read should take), every read checked against the
// file's size so a short file is named at the byte where it ends.
class Reader {
public:
  explicit Reader(const std::filesystem::path& path) : path_(path.string()) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path_ + ": is a directory, not a file");
    file_.open(path, std::ios::binary);
    if (!file_) throw InputError(path_ + ": cannot open: " + std::strerror(errno));
    size_ = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(path_ + ": cannot read its size: " + ec.message());
  }
  template <typename T>
  T get(const char* what) {
    T v;
    read(&v, sizeof(T), what);
    return v;
  }
  std::string text(std::size_t n, const char* what) {
    need(n, what);
    std::string s(n, '\0');
    read(s.data(), n, what);
    return s;
  }
  void skip(std::size_t n, const char* what) {
    need(n, what);
    const std::size_t buffered = std::min(n, end_ - at_);
    at_ += buffered, pos_ += buffered, n -= buffered;
    if (n == 0) return;
    file_.seekg(static_cast<std::streamoff>(pos_ + n)), pos_ += n, at_ = end_ = 0;
    if (!file_) fail(std::string("cannot seek past ") + what);
  }
  float factor(std::uint8_t size, const char* what) {
    if (size == 2) return static_cast<float>(Eigen::numext::bit_cast<Eigen::half>(get<std::uint16_t>(what)));
    return get<float>(what);
  }
  [[noreturn]] void fail(const std::string& problem) const { throw InputError(path_ + ": at byte " + std::to_string(pos_) + ": " + problem); }
  std::size_t pos() const { return pos_; }
  std::size_t left() const { return size_ - pos_; }

private:
  void need(std::size_t n, const char* what) const {
    if (n > size_ - pos_) fail(std::string("the file ends inside ") + what + " (" + std::to_string(size_) + " bytes in all)");
  }
  void read(void* out, std::size_t n, const char* what) {
    need(n, what);
    auto* to = static_cast<char*>(out);
    while (n > 0) {
      if (at_ == end_) {
        file_.read(buffer_.data(), static_cast<std::streamsize>(std::min<std::size_t>(buffer_.size(), size_ - pos_)));
        at_ = 0, end_ = static_cast<std::size_t>(file_.gcount());
        if (end_ == 0) fail(std::string("the file could not be read inside ") + what);
      }
      const std::size_t chunk = std::min(n, end_ - at_);
      std::memcpy(to, buffer_.data() + at_, chunk);
      at_ += chunk, pos_ += chunk, to += chunk, n -= chunk;
    }
  }
  std::ifstream file_;
  std::string path_;
  std::size_t size_ = 0, pos_ = 0;  // pos_: the next byte's offset in the file
  std::vector<char> buffer_ = std::vector<char>(std::size_t(1) << 20);
  std::size_t at_ = 0, end_ = 0;     // buffer_[at_, end_) holds bytes pos_ onward
};

// An FMF body (one factorisation of all channels: U's row (view · nL + light) · channels + c),
// into one DFMF channel per colour channel sharing SxV, colour model none, or per-channel
// logarithms where the file's dynamic range was reduced.
void read_fmf_body(Reader& in, DfmfBtf& b, std::size_t channels) {
  const auto header_version = in.get<std::uint8_t>("the FMF header version");
  if (header_version >= 3) in.fail("FMF header version " + std::to_string(header_version) + " (spax reads up to 2)");
  std::uint32_t reduction = 0;
  if (header_version >= 1) reduction = in.get<std::uint32_t>("the dynamic-range reduction method");
  if (header_version >= 2) {
    const auto hw = in.get<std::uint32_t>("the height map width"), hh = in.get<std::uint32_t>("the height map height");
    if (static_cast<double>(hw) * hh * 2 > static_cast<double>(in.left())) in.fail("a height map of " + std::to_string(hw) + " × " + std::to_string(hh) + " cannot fit in the file");
    in.skip(std::size_t(hw) * hh * 2, "the height map");
  }
  in.get<std::uint32_t>("the component count");
  const auto size = in.get<std::uint8_t>("the scalar size");
  if (size != 2 && size != 4) in.fail("scalar size " + std::to_string(size) + " (spax reads 2, half, and 4, float)");
  const auto k = in.get<std::uint32_t>("the component count"), rows = in.get<std::uint32_t>("the rows"), cols = in.get<std::uint32_t>("the columns");
  const std::size_t expected_rows = b.views.size() * b.lights.size() * channels;
  if (rows != expected_rows || cols != b.width * b.height)
    in.fail("the FMF matrix is " + std::to_string(rows) + " × " + std::to_string(cols) + ", not views × lights × channels = " + std::to_string(expected_rows) +
            " by width × height = " + std::to_string(b.width * b.height));
  if (static_cast<double>(k) * (1.0 + rows + cols) * size > static_cast<double>(in.left()))
    in.fail(std::to_string(k) + " components of " + std::to_string(rows) + " + " + std::to_string(cols) + " values cannot fit in the " + std::to_string(in.left()) + " bytes left");
  Eigen::VectorXf S(k);
  Eigen::MatrixXf U(rows, k), SxV(cols, k);
  for (std::uint32_t j = 0; j < k; ++j) S(j) = in.factor(size, "S");
  for (std::uint32_t r = 0; r < rows; ++r)
    for (std::uint32_t j = 0; j < k; ++j) U(r, j) = in.factor(size, "U");
  for (std::uint32_t r = 0; r < cols; ++r)
    for (std::uint32_t j = 0; j < k; ++j) SxV(r, j) = in.factor(size, "SxV");
  if (in.left() != 0) in.fail(std::to_string(in.left()) + " bytes follow the factors");
  b.colour_model = reduction != 0 ? kColourModelLogChannels : kColourModelNone;
  for (std::size_t c = 0; c < channels; ++c) {
    DfmfChannel f;
    f.S = S, f.SxV = SxV, f.U.resize(static_cast<Eigen::Index>(b.rows()), k);
    for (std::size_t r = 0; r < b.rows(); ++r) f.U.row(static_cast<Eigen::Index>(r)) = U.row(static_cast<Eigen::Index>(r * channels + c));
    b.channels.push_back(std::move(f));
  }
}

}  // namespace

void write_bonn_dfmf(const std::filesystem::path& path, const DfmfBtf& btf, bool half) {
  btf.validate(path.string());
  if (btf.colour_model == kColourModelLogChannels)
    throw InputError(path.string() + ": this BTF came from an FMF file with logarithmic values, which DFMF files cannot hold as they are; convert it to .spax");
  std::string out(kSignature, kSignatureSize);
  std::string h;  // the header after its size field
  put(h, std::uint32_t{4});
  put_text(h, "spax " SPAX_VERSION_STRING, 80), put_text(h, "", 80), put_text(h, "", 80);
  put(h, btf.ppmm);
  for (int c = 0; c < 3; ++c) put(h, 1.0f);
  put(h, std::uint32_t{btf.cosine_in_data ? 1u : 0u});
  put(h, static_cast<std::uint32_t>(btf.xml.size())), h += btf.xml;
  put(h, static_cast<std::uint32_t>(btf.channel_names.size()));
  for (const std::string& n : btf.channel_names) put(h, static_cast<std::uint32_t>(n.size())), h += n;
  put(out, static_cast<std::uint32_t>(h.size() + 4));
  out += h;
  put(out, static_cast<std::uint32_t>(btf.views.size()));
  for (const BtfDirection& v : btf.views) {
    put(out, v.theta), put(out, v.phi), put(out, static_cast<std::uint32_t>(btf.lights.size()));
    for (const BtfDirection& l : btf.lights) put(out, l.theta), put(out, l.phi);
  }
  put(out, static_cast<std::uint32_t>(btf.width)), put(out, static_cast<std::uint32_t>(btf.height));
  put(out, std::uint32_t{0});  // no rotations follow the 'R'
  std::uint32_t components = 0;
  for (const DfmfChannel& c : btf.channels) components = std::max(components, static_cast<std::uint32_t>(c.S.size()));
  put(out, components), put(out, static_cast<std::int32_t>(btf.colour_model));
  for (int i = 0; i < 3; ++i) put(out, 0.0f);
  for (int i = 0; i < 9; ++i) put(out, i % 4 == 0 ? 1.0f : 0.0f);
  for (const DfmfChannel& c : btf.channels) {
    put(out, static_cast<std::uint8_t>(half ? 2 : 4));
    put(out, static_cast<std::uint32_t>(c.S.size())), put(out, static_cast<std::uint32_t>(c.U.rows())), put(out, static_cast<std::uint32_t>(c.SxV.rows()));
    for (Eigen::Index k = 0; k < c.S.size(); ++k) put_factor(out, c.S(k), half);
    for (Eigen::Index r = 0; r < c.U.rows(); ++r)
      for (Eigen::Index k = 0; k < c.U.cols(); ++k) put_factor(out, c.U(r, k), half);
    for (Eigen::Index r = 0; r < c.SxV.rows(); ++r)
      for (Eigen::Index k = 0; k < c.SxV.cols(); ++k) put_factor(out, c.SxV(r, k), half);
  }
  write_file_atomically(path, out);
}

DfmfBtf read_bonn_btf(const std::filesystem::path& path) {
  Reader in(path);
  const std::string signature = in.text(kSignatureSize, "the signature");
  const bool fmf = signature == std::string(kFmfSignature, kSignatureSize);
  if (signature != std::string(kSignature, kSignatureSize) && !fmf)
    in.fail("signature '" + signature.substr(0, signature.find('\0')) + "': spax reads " + kSignature + " (DFMF) and " + kFmfSignature + " (FMF) BTF files");
  const std::size_t header_start = in.pos();
  const auto header_size = in.get<std::uint32_t>("the header size");
  const auto version = in.get<std::uint32_t>("the version");
  in.skip(240, "the setup, sensor and light source names");
  DfmfBtf b;
  b.ppmm = in.get<float>("ppmm");
  for (int c = 0; c < 3; ++c) in.get<float>("the RGB scale");
  if (version > 1) b.cosine_in_data = in.get<std::uint32_t>("the cosine flag") != 0;
  if (version > 2) b.xml = in.text(in.get<std::uint32_t>("the XML size"), "the XML");
  std::size_t channels = 3;
  if (version > 3) {
    channels = in.get<std::uint32_t>("the channel count");
    if (channels == 0 || channels > 4096) in.fail(std::to_string(channels) + " channels (1 to 4096)");
    for (std::size_t c = 0; c < channels; ++c) b.channel_names.push_back(in.text(in.get<std::uint32_t>("a channel name's size"), "a channel name"));
  } else {
    b.channel_names = {"R", "G", "B"};
  }
  if (in.pos() - header_start != header_size)
    in.fail("the header says it is " + std::to_string(header_size) + " bytes but holds " + std::to_string(in.pos() - header_start));
  const auto views = in.get<std::uint32_t>("the view count");
  if (views == 0 || views > in.left() / 12) in.fail(std::to_string(views) + " views cannot fit in the file");
  for (std::uint32_t v = 0; v < views; ++v) {
    const auto theta = in.get<float>("a view direction"), phi = in.get<float>("a view direction");
    b.views.push_back({theta, phi});
    const auto lights = in.get<std::uint32_t>("a light count");
    if (lights == 0 || lights > in.left() / 8) in.fail(std::to_string(lights) + " lights cannot fit in the file");
    std::vector<BtfDirection> these;
    for (std::uint32_t l = 0; l < lights; ++l) {
      const auto t = in.get<float>("a light direction"), p = in.get<float>("a light direction");
      these.push_back({t, p});
    }
    if (v == 0) b.lights = these;
    else if (these.size() != b.lights.size() || std::memcmp(these.data(), b.lights.data(), these.size() * sizeof(BtfDirection)) != 0)
      in.fail("view " + std::to_string(v) + " has other lights than view 0; spax reads BTFs with one light set for all views");
  }
  b.width = in.get<std::uint32_t>("the width"), b.height = in.get<std::uint32_t>("the height");
  const auto rotations = in.get<std::uint32_t>("the rotation count");
  if (rotations > in.left() / 36) in.fail(std::to_string(rotations) + " rotations cannot fit in the file");
  in.skip(static_cast<std::size_t>(rotations) * 36, "the rotations");
  if (fmf) {
    read_fmf_body(in, b, channels);
    b.validate(path.string());
    return b;
  }
  in.get<std::uint32_t>("the component count");
  b.colour_model = in.get<std::int32_t>("the colour model");
  in.skip(48, "the colour mean and matrix");
  for (std::size_t c = 0; c < channels; ++c) {
    const auto size = in.get<std::uint8_t>("a channel's scalar size");
    if (size != 2 && size != 4) in.fail("channel " + std::to_string(c) + ": scalar size " + std::to_string(size) + " (spax reads 2, half, and 4, float)");
    const auto k = in.get<std::uint32_t>("a channel's component count"), rows = in.get<std::uint32_t>("a channel's rows"),
               cols = in.get<std::uint32_t>("a channel's columns");
    if (rows != b.views.size() * b.lights.size() || cols != b.width * b.height)
      in.fail("channel " + std::to_string(c) + " is " + std::to_string(rows) + " × " + std::to_string(cols) + ", not views × lights = " +
              std::to_string(b.views.size() * b.lights.size()) + " by width × height = " + std::to_string(b.width * b.height));
    if (static_cast<double>(k) * (1.0 + rows + cols) * size > static_cast<double>(in.left()))
      in.fail("channel " + std::to_string(c) + ": " + std::to_string(k) + " components of " + std::to_string(rows) + " + " + std::to_string(cols) +
              " values cannot fit in the " + std::to_string(in.left()) + " bytes left");
    DfmfChannel f;
    f.S.resize(k), f.U.resize(rows, k), f.SxV.resize(cols, k);
    for (std::uint32_t j = 0; j < k; ++j) f.S(j) = in.factor(size, "S");
    for (std::uint32_t r = 0; r < rows; ++r)
      for (std::uint32_t j = 0; j < k; ++j) f.U(r, j) = in.factor(size, "U");
    for (std::uint32_t r = 0; r < cols; ++r)
      for (std::uint32_t j = 0; j < k; ++j) f.SxV(r, j) = in.factor(size, "SxV");
    b.channels.push_back(std::move(f));
  }
  if (in.left() != 0) in.fail(std::to_string(in.left()) + " bytes follow the last channel");
  b.validate(path.string());
  return b;
}

}  // namespace spax
