#include <catch2/catch.hpp>

#include <Imath/half.h>

#include <sys/resource.h>

#include <cstring>

#include "formats/base/sha256.hpp"
#include "formats/material/spax_container.hpp"
#include "formats/material/spax_material.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/material/dichromatic.hpp"
#include "render/material/svbrdf_ward.hpp"
#include "spectral/error.hpp"
#include "spax_test_files.hpp"
#include "test_support.hpp"
#include "under_asan.hpp"

using namespace spax;
using Catch::Matchers::Contains;
using spax::test::manifest_of;
using spax::test::with_manifest;

namespace {
const SvbrdfWard& svbrdf(const Material& m) { return dynamic_cast<const SvbrdfWard&>(m.primary()); }

std::vector<std::uint8_t> bytes_of(const std::filesystem::path& p) {
  const std::string s = test::read_text(p);
  return {s.begin(), s.end()};
}
void write_bytes(const std::filesystem::path& p, const std::vector<std::uint8_t>& b) {
  test::write_text(p, std::string(b.begin(), b.end()));
}
std::string read_error(const std::filesystem::path& p) {
  try {
    read_spax(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("SHA-256 of the FIPS 180-4 examples") {
  auto hex = [](const std::string& s) { return to_hex(sha256({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()})); };
  CHECK(hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  Sha256 h;  // streaming in odd pieces equals one shot
  const std::string million(1000000, 'a');
  for (std::size_t i = 0; i < million.size(); i += 777)
    h.update({reinterpret_cast<const std::uint8_t*>(million.data()) + i, std::min<std::size_t>(777, million.size() - i)});
  CHECK(to_hex(h.finish()) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE(".spax round trip: f32 bitwise, f16 within half precision, deterministic bytes") {
  test::TempDir dir;
  const Material tile = builtin_material("tile", {40, 7, nullptr});
  SpaxWriteOptions small_tiles;
  small_tiles.tile = 16;  // several tiles per map, ragged at the edges
  write_spax(dir / "a.spax", tile, small_tiles);
  write_spax(dir / "b.spax", tile, small_tiles);
  CHECK(bytes_of(dir / "a.spax") == bytes_of(dir / "b.spax"));

  const Material back = read_spax(dir / "a.spax");
  CHECK(back.name == tile.name);
  CHECK(back.heightfield.heights() == tile.heightfield.heights());
  CHECK(back.heightfield.pitch() == tile.heightfield.pitch());
  CHECK(back.regions == tile.regions);
  CHECK(back.region_names == tile.region_names);
  CHECK(back.metadata == tile.metadata);
  const SvbrdfWard& a = svbrdf(tile);
  test::check_same_svbrdf(a, svbrdf(back));

  SpaxWriteOptions half;
  half.half = true;
  write_spax(dir / "h.spax", tile, half);
  const Material half_back = read_spax(dir / "h.spax");  // keep it alive: c refers into it
  const SvbrdfWard& c = svbrdf(half_back);
  for (std::size_t i = 0; i < a.kd.size(); ++i) REQUIRE(c.kd[i] == static_cast<float>(Imath::half(a.kd[i])));
  for (std::size_t i = 0; i < a.phi.size(); ++i) REQUIRE(std::abs(c.phi[i] - a.phi[i]) <= 1e-3f * (1 + std::abs(a.phi[i])));
  CHECK(std::filesystem::file_size(dir / "h.spax") < std::filesystem::file_size(dir / "a.spax"));
}

TEST_CASE("one tile of one map reads without the others") {
  test::TempDir dir;
  const Material tile = builtin_material("tile", {64, 2, nullptr});
  SpaxWriteOptions o;
  o.tile = 32;
  write_spax(dir / "t.spax", tile, o);
  // Damage the ks map's chunks: kd tiles must still read.
  auto file = bytes_of(dir / "t.spax");
  const SpaxReader clean(dir / "t.spax");
  for (std::uint32_t c : clean.map("ks").chunks) file[clean.chunks()[c].offset + 3] ^= 0x55;
  write_bytes(dir / "damaged.spax", file);
  const SpaxReader reader(dir / "damaged.spax");
  const MapInfo& kd = reader.map("kd");
  const auto t = reader.read_tile(kd, 1, 0);
  REQUIRE(t.size() == 32u * 32 * 41 * 4);
  float first;
  std::memcpy(&first, t.data(), 4);
  CHECK(first == svbrdf(tile).kd[(0 * 64 + 32) * 41]);
  CHECK_THROWS_WITH(reader.read_tile(reader.map("ks"), 0, 0), Contains("checksum mismatch") && Contains("map ks"));
}

TEST_CASE("truncation at every 1/64 of the file gives a clear error") {
  test::TempDir dir;
  write_spax(dir / "t.spax", builtin_material("tile", {32, 1, nullptr}));
  const auto file = bytes_of(dir / "t.spax");
  for (int k = 0; k < 64; ++k) {
    const std::size_t size = file.size() * k / 64;
    write_bytes(dir / "cut.spax", std::vector<std::uint8_t>(file.begin(), file.begin() + static_cast<long>(size)));
    const std::string e = read_error(dir / "cut.spax");
    INFO("cut at " << size << " of " << file.size() << ": " << e);
    CHECK(e != "no error");
    CHECK_THAT(e, Contains("cut.spax"));
  }
}

TEST_CASE("byte flips in header, chunks, manifest and table are caught") {
  test::TempDir dir;
  write_spax(dir / "t.spax", builtin_material("tile", {32, 1, nullptr}));
  const auto file = bytes_of(dir / "t.spax");
  std::uint64_t m_off, t_off;
  std::memcpy(&m_off, &file[16], 8);
  std::memcpy(&t_off, &file[32], 8);
  const std::pair<const char*, std::vector<std::size_t>> places[] = {
      {"header", {0, 5, 8, 9, 12, 17, 25, 33, 41, 50, 60}},
      {"chunks", {64, 100, 1000, static_cast<std::size_t>(m_off - 1)}},
      {"manifest", {static_cast<std::size_t>(m_off), static_cast<std::size_t>(m_off + 40), static_cast<std::size_t>(t_off - 2)}},
      {"table", {static_cast<std::size_t>(t_off), static_cast<std::size_t>(t_off + 20), file.size() - 1}}};
  for (const auto& [part, offsets] : places)
    for (std::size_t at : offsets) {
      for (std::uint8_t mask : {0x01, 0x80, 0xff}) {
        auto damaged = file;
        damaged[at] ^= mask;
        write_bytes(dir / "flip.spax", damaged);
        const std::string e = read_error(dir / "flip.spax");
        INFO(part << " byte " << at << " ^ " << int(mask) << ": " << e);
        CHECK(e != "no error");
      }
    }
}

TEST_CASE("versions: a newer major is refused, a newer minor with unknown elements is read") {
  test::TempDir dir;
  write_spax(dir / "t.spax", builtin_material("tile", {24, 1, nullptr}));
  const auto file = bytes_of(dir / "t.spax");
  std::string manifest = manifest_of(file);
  write_bytes(dir / "major.spax", with_manifest(file, manifest, 2, 0));
  CHECK_THAT(read_error(dir / "major.spax"), Contains("version 2.0") && Contains("reads 1.x"));

  const std::string marker = "    <units ";
  manifest.insert(manifest.find(marker), "    <future-thing colour=\"octarine\"><nested/></future-thing>\n");
  write_bytes(dir / "minor.spax", with_manifest(file, manifest, 1, 7));
  const Material m = read_spax(dir / "minor.spax");
  CHECK(m.heightfield.width() == 24);

  std::string hostile = manifest_of(file);
  hostile.replace(0, hostile.find("<spax"), "<?xml version=\"1.0\"?>\n<!DOCTYPE spax [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;\">]>\n");
  write_bytes(dir / "dtd.spax", with_manifest(file, hostile, 1, 0));
  CHECK_THAT(read_error(dir / "dtd.spax"), Contains("DOCTYPE"));

  std::string bad_grid = manifest_of(file);
  bad_grid.replace(bad_grid.find("count=\"41\""), 10, "count=\"-3\"");
  write_bytes(dir / "grid.spax", with_manifest(file, bad_grid, 1, 0));
  CHECK_THAT(read_error(dir / "grid.spax"), Contains("<grid>") && Contains("manifest line"));

  std::string broken = manifest_of(file);
  broken.resize(broken.size() / 2);
  write_bytes(dir / "xml.spax", with_manifest(file, broken, 1, 0));
  CHECK_THAT(read_error(dir / "xml.spax"), Contains("XML line"));
}

TEST_CASE("not a .spax file, empty file, missing file") {
  test::TempDir dir;
  test::write_text(dir / "text.spax", std::string(200, 'x'));
  CHECK_THAT(read_error(dir / "text.spax"), Contains("bad magic"));
  test::write_text(dir / "empty.spax", "");
  CHECK_THAT(read_error(dir / "empty.spax"), Contains("shorter than the 64-byte"));
  CHECK_THAT(read_error(dir / "none.spax"), Contains("cannot open"));
}

TEST_CASE("SHA-256 with the CPU's extensions equals the portable rounds") {
  INFO("SHA extensions in use: " << sha256_uses_cpu_extensions());
  std::vector<std::uint8_t> data(100003);
  std::uint32_t x = 12345;
  for (auto& b : data) b = static_cast<std::uint8_t>((x = x * 1664525u + 1013904223u) >> 24);
  for (std::size_t length : {0, 1, 55, 56, 63, 64, 65, 1000, 100003}) {
    Sha256 fast, portable(true);
    fast.update({data.data(), length});
    portable.update({data.data(), length});
    CHECK(fast.finish() == portable.finish());
  }
}

TEST_CASE("a 2048² × 41-band f16 map streams through writer and reader in bounded memory", "[slow]") {
  test::TempDir dir;
  auto peak_mb = [] {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
  };
  const double before = peak_mb();
  MapInfo info{"kd", "test pattern", Dtype::F16, 2048, 2048, 41, 256, {}};
  auto value = [](std::size_t x, std::size_t y, std::size_t c) { return static_cast<float>((x * 7 + y * 3 + c) % 1000) / 1000.f; };
  {
    SpaxWriter writer(dir / "big.spax", 1);
    writer.add_map(info, [&](std::uint32_t tx, std::uint32_t ty) {
      std::vector<std::uint8_t> tile(info.tile_bytes(tx, ty));
      std::size_t k = 0;
      for (std::size_t y = 0; y < info.tile_height(ty); ++y)
        for (std::size_t x = 0; x < info.tile_width(tx); ++x)
          for (std::size_t c = 0; c < 41; ++c) {
            const std::uint16_t bits = Imath::half(value(tx * 256 + x, ty * 256 + y, c)).bits();
            std::memcpy(&tile[k], &bits, 2), k += 2;
          }
      return tile;
    });
    writer.finish("<spax major=\"1\" minor=\"0\"><material name=\"stream\">\n" + map_elements_xml(writer.maps(), "") + "</material></spax>\n");
  }
  const SpaxReader reader(dir / "big.spax");
  const MapInfo& kd = reader.map("kd");
  std::size_t checked = 0;
  reader.read_tiles(kd, [&](std::uint32_t tx, std::uint32_t ty, std::span<const std::uint8_t> tile) {
    std::uint16_t bits;
    std::memcpy(&bits, &tile[(5 * 256 + 9) * 41 * 2 + 2 * 2], 2);
    Imath::half h;
    h.setBits(bits);
    if (static_cast<float>(h) == static_cast<float>(Imath::half(value(tx * 256 + 9, ty * 256 + 5, 2)))) ++checked;
  });
  CHECK(checked == 64);
  // The map is 344 MB raw; writing and reading it tile by tile must not hold it all. (CTest runs
  // each test case in its own process, so the peak is this test's own.)
  INFO("peak RSS grew by " << peak_mb() - before << " MB");
#ifdef SPAX_UNDER_ASAN
  WARN("AddressSanitizer keeps freed blocks in quarantine (256 MB), so peak memory is not measured here");
#else
  CHECK(peak_mb() - before < 150);
#endif
}

TEST_CASE(".spax round trip of a dichromatic (Blinn-Phong) material with auxiliary maps") {
  const test::TempDir dir;
  const WavelengthGrid grid = WavelengthGrid::range(400, 700, 50);
  Material m;
  m.name = "dichromatic";
  m.heightfield = Heightfield(5, 4, 0.5, std::vector<float>(20, 0.25f));
  auto d = std::make_shared<DichromaticBlinnPhong>(5, 4, grid);
  for (std::size_t t = 0; t < 20; ++t) {
    for (std::size_t k = 0; k < grid.count; ++k) d->kd[t * grid.count + k] = 0.01f * static_cast<float>(t + k), d->ks[t * grid.count + k] = 3.5f + static_cast<float>(k);
    d->exponent[t] = 10.0f + static_cast<float>(t);
    d->normal[t] = Eigen::Vector3f(0.1f, -0.2f, 1.0f).normalized();
  }
  m.representations.push_back(d);
  m.auxiliary.push_back({"fit_flag", "flags", std::vector<float>(20, 2.0f)});
  write_spax(dir / "d.spax", m);
  const Material back = read_spax(dir / "d.spax");
  const auto* r = dynamic_cast<const DichromaticBlinnPhong*>(&back.primary());
  REQUIRE(r);
  CHECK(std::vector<float>(r->kd.begin(), r->kd.end()) == std::vector<float>(d->kd.begin(), d->kd.end()));
  CHECK(std::vector<float>(r->ks.begin(), r->ks.end()) == std::vector<float>(d->ks.begin(), d->ks.end()));
  CHECK(std::vector<float>(r->exponent.begin(), r->exponent.end()) == std::vector<float>(d->exponent.begin(), d->exponent.end()));
  CHECK(r->normal[7] == d->normal[7]);
  REQUIRE(back.auxiliary.size() == 1);
  CHECK(back.auxiliary[0].name == "fit_flag");
  CHECK(back.auxiliary[0].values == std::vector<float>(20, 2.0f));
  // The weights are the model's: 1/π and (n·h)^Ke in the shading frame.
  std::vector<double> c(2);
  const Vec3 n = Vec3(0.1, -0.2, 1.0).normalized(), i = Vec3(0.3, 0.1, 1).normalized(), o = Vec3(-0.2, 0.2, 1).normalized();
  r->weights(2, 1, i, o, c);
  const LocalFrame f = LocalFrame::from_normal(n);
  CHECK(c[0] == Approx(1 / M_PI));
  CHECK(c[1] == Approx(std::pow(f.to_local((i + o).normalized()).z(), 17.0)).epsilon(1e-5));
}

namespace {
// A 40 × 40 vertex grid over the tile (1600 vertices, 3042 faces: the mesh maps take several
// rows of 1024), UVs on the texels, normals up, tangents along x.
std::shared_ptr<TriangleMesh> grid_mesh(double extent_mm) {
  auto m = std::make_shared<TriangleMesh>();
  const int n = 40;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const float u = static_cast<float>(x) / (n - 1), v = static_cast<float>(y) / (n - 1);
      m->positions.emplace_back(u * static_cast<float>(extent_mm), v * static_cast<float>(extent_mm), 0.3f * std::sin(7.0f * u) * v);
      m->normals.emplace_back(0, 0, 1), m->tangents.emplace_back(1, 0, 0), m->uvs.emplace_back(u, v);
    }
  for (int y = 0; y + 1 < n; ++y)
    for (int x = 0; x + 1 < n; ++x) {
      const auto i = static_cast<std::uint32_t>(y * n + x);
      m->faces.push_back({i, i + 1, i + n + 1}), m->faces.push_back({i, i + n + 1, i + n});
    }
  return m;
}
}  // namespace

TEST_CASE(".spax 1.1 round trip of a scanned object: the mesh bit for bit, its texels over UVs; bad meshes refused by name") {
  test::TempDir dir;
  Material object = builtin_material("tile", {16, 3, nullptr});
  auto mesh = grid_mesh(object.heightfield.extent_x());
  object.mesh = mesh;
  SpaxWriteOptions small_tiles;
  small_tiles.tile = 16;
  write_spax(dir / "o.spax", object, small_tiles);
  const Material back = read_spax(dir / "o.spax");
  REQUIRE(back.mesh);
  CHECK(back.mesh->positions == mesh->positions);
  CHECK(back.mesh->normals == mesh->normals);
  CHECK(back.mesh->tangents == mesh->tangents);
  CHECK(back.mesh->uvs == mesh->uvs);
  CHECK(back.mesh->faces == mesh->faces);
  test::check_same_svbrdf(svbrdf(object), svbrdf(back));
  CHECK(manifest_of(bytes_of(dir / "o.spax")).find("<mesh vertices=\"1600\" faces=\"3042\"") != std::string::npos);
  // A flat material has no mesh and stays one.
  write_spax(dir / "flat.spax", builtin_material("tile", {16, 3, nullptr}));
  CHECK_FALSE(read_spax(dir / "flat.spax").mesh);

  auto broken = std::make_shared<TriangleMesh>(*mesh);
  broken->uvs[77] = {1.5f, 0.2f};
  object.mesh = broken;
  write_spax(dir / "uv.spax", object);
  CHECK_THAT(read_error(dir / "uv.spax"), Contains("uv.spax: mesh vertex 77: its UV lies outside"));
  broken = std::make_shared<TriangleMesh>(*mesh);
  broken->faces[2000][1] = 1600;
  object.mesh = broken;
  write_spax(dir / "index.spax", object);
  CHECK_THAT(read_error(dir / "index.spax"), Contains("index.spax: mesh") && Contains("2000"));
}
