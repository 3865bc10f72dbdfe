#include "cli/ranks.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>

#include "cli/mpi_plugin.h"
#include "formats/install_layout.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

struct Mpi {
  SpaxMpiBarrier barrier = nullptr;
  SpaxMpiAllGather all_gather = nullptr;
  SpaxMpiAbort abort = nullptr;
  SpaxMpiFinalize finalize = nullptr;
  Ranks ranks;
  bool running = false;
};

Mpi& state() {
  static Mpi m;
  return m;
}

template <typename F>
F symbol(void* handle, const char* name, const std::string& path) {
  auto f = reinterpret_cast<F>(dlsym(handle, name));
  if (!f) throw InputError(path + " is not spax's MPI plugin (no " + name + ")");
  return f;
}

void start() {
  Mpi& m = state();
  const std::filesystem::path path = spax_plugin_folder() / "libspax_mpi.so";
  if (!std::filesystem::exists(path))
    throw InputError("spax was started by mpirun or srun, but this spax was built without MPI (no " + path.string() +
                     "; scripts/setup installs Open MPI, then rebuild); run it without mpirun, or use --shard (docs/cluster.md)");
  // RTLD_GLOBAL: Open MPI opens its own components, which need libmpi's symbols.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!handle) throw InputError("cannot load " + path.string() + ": " + dlerror());
  if (symbol<SpaxMpiVersion>(handle, "spax_mpi_version", path)() != SPAX_MPI_PLUGIN_VERSION) throw InputError(path.string() + " is not spax's MPI plugin of this version");
  m.barrier = symbol<SpaxMpiBarrier>(handle, "spax_mpi_barrier", path);
  m.all_gather = symbol<SpaxMpiAllGather>(handle, "spax_mpi_all_gather", path);
  m.abort = symbol<SpaxMpiAbort>(handle, "spax_mpi_abort", path);
  m.finalize = symbol<SpaxMpiFinalize>(handle, "spax_mpi_finalize", path);
  int rank = 0, size = 1, local = 1;
  if (symbol<SpaxMpiInit>(handle, "spax_mpi_init", path)(&rank, &size, &local) != 0) throw InputError("MPI_Init failed");
  m.ranks = {static_cast<std::size_t>(rank), static_cast<std::size_t>(size), static_cast<std::size_t>(local)};
  m.running = true;
}

}  // namespace

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (const char* e = std::getenv(v); e && *e) return true;
  return false;
}

const Ranks& ranks() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (launched_by_mpi()) start();
  });
  return state().ranks;
}

void barrier() {
  if (state().running && state().barrier() != 0) throw std::runtime_error("MPI_Barrier failed");
}

std::vector<std::string> all_gather(const std::string& mine) {
  const Mpi& m = state();
  if (!m.running) return {mine};
  std::string all(mine.size() * m.ranks.size, '\0');
  if (m.all_gather(mine.data(), mine.size(), all.data()) != 0) throw std::runtime_error("MPI_Allgather failed");
  std::vector<std::string> out;
  for (std::size_t r = 0; r < m.ranks.size; ++r) out.push_back(all.substr(r * mine.size(), mine.size()));
  return out;
}

void abort_ranks(int code) {
  if (state().running && state().ranks.size > 1) state().abort(code);
}

void finalize_ranks() {
  if (state().running) state().finalize(), state().running = false;
}

}  // namespace spax::cli
