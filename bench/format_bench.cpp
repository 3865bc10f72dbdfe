// .spax write/read speed and size for builtin:tile at 1024² × 41 bands, side by side with an
// EXR-map folder (OpenEXR ZIP and PIZ) and HDF5 + gzip (the container of real AxF files), all on
// the same maps in the same run. MB/s are of raw (uncompressed) map bytes.
#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/bench.hpp"
#include "formats/material/exr_maps.hpp"
#include "formats/material/spax_material.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/material/svbrdf_ward.hpp"
#include "spectral/big_buffer.hpp"
#include "spectral/parallel.hpp"

namespace spax::bench {
namespace {

struct Array {
  std::string name;
  const float* data;
  hsize_t channels;
};

std::uint64_t folder_bytes(const std::filesystem::path& p) {
  if (std::filesystem::is_regular_file(p)) return std::filesystem::file_size(p);
  std::uint64_t total = 0;
  for (const auto& e : std::filesystem::directory_iterator(p)) total += e.file_size();
  return total;
}

void write_hdf5(const std::string& path, const std::vector<Array>& arrays, hsize_t w, hsize_t h, bool shuffle) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t group = H5Gcreate2(file, "material", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  for (const Array& a : arrays) {
    const hsize_t dims[3] = {h, w, a.channels}, chunk[3] = {std::min<hsize_t>(256, h), std::min<hsize_t>(256, w), a.channels};
    const hid_t space = H5Screate_simple(3, dims, nullptr);
    const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(props, 3, chunk);
    if (shuffle) H5Pset_shuffle(props);
    H5Pset_deflate(props, 6);
    const hid_t set = H5Dcreate2(group, a.name.c_str(), H5T_NATIVE_FLOAT, space, H5P_DEFAULT, props, H5P_DEFAULT);
    H5Dwrite(set, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.data);
    H5Dclose(set), H5Pclose(props), H5Sclose(space);
  }
  H5Gclose(group), H5Fclose(file);
}

void read_hdf5(const std::string& path, const std::vector<Array>& arrays, hsize_t w, hsize_t h) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  for (const Array& a : arrays) {
    BigBuffer<float> out(w * h * a.channels);  // the same allocation as spax uses, for a fair race
    const hid_t set = H5Dopen2(file, ("material/" + a.name).c_str(), H5P_DEFAULT);
    H5Dread(set, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    H5Dclose(set);
  }
  H5Fclose(file);
}

}  // namespace

int format(int argc, char** argv) {
  const std::size_t size = argc > 1 ? std::stoul(argv[1]) : 1024;
  const int level = argc > 2 ? std::stoi(argv[2]) : SpaxWriteOptions{}.level;
  const Material tile = builtin_material("tile", {size, 1, nullptr});
  const auto& s = dynamic_cast<const SvbrdfWard&>(tile.primary());
  const std::size_t n = size * size;
  std::vector<float> alpha(2 * n);
  for (std::size_t t = 0; t < n; ++t) alpha[2 * t] = s.alpha_x[t], alpha[2 * t + 1] = s.alpha_y[t];
  std::vector<float> regions(tile.regions.begin(), tile.regions.end());
  const std::vector<Array> arrays = {{"height", tile.heightfield.heights().data(), 1}, {"regions", regions.data(), 1},
                                     {"kd", s.kd.data(), s.grid().count},            {"ks", s.ks.data(), s.grid().count},
                                     {"alpha", alpha.data(), 2},                       {"phi", s.phi.data(), 1},
                                     {"f0", s.f0.data(), 1},                           {"normal", s.normal.front().data(), 3}};
  double raw = 0;
  for (const Array& a : arrays) raw += static_cast<double>(n * a.channels * sizeof(float));
  raw -= static_cast<double>(n * 2);  // regions are u16 in .spax; count them at 2 bytes everywhere
  const double raw_mb = raw / 1e6;

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("spax-bench-format-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  struct Row {
    std::string name;
    double write_s, read_s;
    std::uint64_t bytes;
  };
  std::vector<Row> rows;
  auto measure = [&](const std::string& name, const std::filesystem::path& path, auto write, auto read) {
    Stopwatch w;
    write(path);
    const double write_s = w.seconds();
    double read_s = 1e30;
    for (int k = 0; k < 2; ++k) {  // best of two: the first read also warms the page cache
      Stopwatch r;
      read(path);
      read_s = std::min(read_s, r.seconds());
    }
    rows.push_back({name, write_s, read_s, folder_bytes(path)});
  };
  SpaxWriteOptions options;
  options.level = level;
  const unsigned threads = default_thread_count();
  measure("spax (zstd " + std::to_string(level) + ", " + std::to_string(threads) + " threads)", dir / "t.spax",
          [&](const auto& p) { write_spax(p, tile, options); }, [&](const auto& p) { read_spax(p); });
  ::setenv("SPAX_THREADS", "1", 1);
  measure("spax (zstd " + std::to_string(level) + ", 1 thread)", dir / "t1.spax", [&](const auto& p) { write_spax(p, tile, options); },
          [&](const auto& p) { read_spax(p); });
  ::unsetenv("SPAX_THREADS");
  measure("EXR maps, ZIP", dir / "zip", [&](const auto& p) { export_exr_maps(p, tile, false, ExrCompression::Zip); },
          [&](const auto& p) { import_exr_maps(p); });
  measure("EXR maps, PIZ", dir / "piz", [&](const auto& p) { export_exr_maps(p, tile, false, ExrCompression::Piz); },
          [&](const auto& p) { import_exr_maps(p); });
  measure("HDF5, gzip 6", dir / "t.h5", [&](const auto& p) { write_hdf5(p, arrays, size, size, false); },
          [&](const auto& p) { read_hdf5(p, arrays, size, size); });
  measure("HDF5, shuffle + gzip 6", dir / "s.h5", [&](const auto& p) { write_hdf5(p, arrays, size, size, true); },
          [&](const auto& p) { read_hdf5(p, arrays, size, size); });
  std::filesystem::remove_all(dir);

  std::printf("format: builtin:tile %zu² texels × %zu bands, %.1f MB of raw maps; EXR and HDF5 run on one thread\n", size,
              s.grid().count, raw_mb);
  std::printf("  %-26s %9s %9s %12s %7s\n", "container", "write MB/s", "read MB/s", "bytes", "ratio");
  for (const Row& r : rows)
    std::printf("  %-26s %9.1f %9.1f %12llu %7.3f\n", r.name.c_str(), raw_mb / r.write_s, raw_mb / r.read_s,
                static_cast<unsigned long long>(r.bytes), static_cast<double>(r.bytes) / raw);
  const Row &spax = rows[0], &spax1 = rows[1], &zip = rows[2], &piz = rows[3], &h5 = rows[4];
  std::printf("  spax is %.2f× the size of EXR ZIP, %.2f× of EXR PIZ, %.2f× of HDF5 gzip; reads %.1f× as fast as HDF5 (%.1f× on one thread)\n",
              double(spax.bytes) / double(zip.bytes), double(spax.bytes) / double(piz.bytes), double(spax.bytes) / double(h5.bytes),
              h5.read_s / spax.read_s, h5.read_s / spax1.read_s);
  std::printf("{\"bench\":\"format\",\"raw_mb\":%.1f,\"spax_bytes\":%llu,\"exr_zip_bytes\":%llu,\"exr_piz_bytes\":%llu,\"hdf5_gzip_bytes\":%llu,"
              "\"hdf5_shuffle_gzip_bytes\":%llu,\"spax_write_mb_s\":%.1f,\"spax_read_mb_s\":%.1f,\"exr_zip_read_mb_s\":%.1f,"
              "\"hdf5_read_mb_s\":%.1f,\"read_speedup_vs_hdf5\":%.2f,\"read_speedup_vs_hdf5_1thread\":%.2f,\"size_vs_exr_zip\":%.3f,\"size_vs_hdf5\":%.3f}\n",
              raw_mb, static_cast<unsigned long long>(spax.bytes), static_cast<unsigned long long>(zip.bytes),
              static_cast<unsigned long long>(piz.bytes), static_cast<unsigned long long>(h5.bytes),
              static_cast<unsigned long long>(rows[5].bytes), raw_mb / spax.write_s, raw_mb / spax.read_s, raw_mb / zip.read_s,
              raw_mb / h5.read_s, h5.read_s / spax.read_s, h5.read_s / spax1.read_s, double(spax.bytes) / double(zip.bytes),
              double(spax.bytes) / double(h5.bytes));
  return 0;
}

}  // namespace spax::bench
