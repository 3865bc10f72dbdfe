#include "cli/ranks.hpp"

#include <dlfcn.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "cli/mpi_plugin.h"
#include "formats/base/install_layout.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

struct Mpi {
  SpaxMpiBarrier barrier = nullptr;
  SpaxMpiAllGather all_gather = nullptr;
  SpaxMpiAllGatherV all_gather_v = nullptr;
  SpaxMpiAbort abort = nullptr;
  SpaxMpiFinalize finalize = nullptr;
  Ranks ranks;
  bool running = false;
  cpu_set_t machine_cores;  // share_cores: the union of this machine's ranks' affinities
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
  m.all_gather_v = symbol<SpaxMpiAllGatherV>(handle, "spax_mpi_all_gather_v", path);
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
  const std::size_t n = m.ranks.size;
  std::vector<std::uint64_t> counts(n);
  const std::uint64_t my_count = mine.size();
  if (m.all_gather(&my_count, sizeof my_count, counts.data()) != 0) throw std::runtime_error("MPI_Allgather failed");
  std::vector<std::string> out(n);
  for (std::size_t r = 0; r < n; ++r) out[r].reserve(counts[r]);
  // In rounds of at most 1 GiB in all: MPI counts and displacements are ints.
  const std::uint64_t round = std::max<std::uint64_t>(1, (std::uint64_t(1) << 30) / n);
  for (std::uint64_t sent = 0;; sent += round) {
    std::vector<std::size_t> part(n);
    std::size_t total = 0;
    for (std::size_t r = 0; r < n; ++r) total += part[r] = counts[r] > sent ? std::min(round, counts[r] - sent) : 0;
    if (total == 0) break;
    std::string all(total, '\0');
    if (m.all_gather_v(mine.data() + std::min<std::uint64_t>(sent, mine.size()), part.data(), all.data()) != 0) throw std::runtime_error("MPI_Allgatherv failed");
    for (std::size_t r = 0, at = 0; r < n; at += part[r], ++r) out[r].append(all, at, part[r]);
  }
  return out;
}

RankCores share_cores() {
  cpu_set_t mine;
  CPU_ZERO(&mine);
  if (sched_getaffinity(0, sizeof mine, &mine) != 0) CPU_SET(0, &mine);
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  std::string record(host, sizeof host);
  record.append(reinterpret_cast<const char*>(&mine), sizeof mine);
  Mpi& m = state();
  CPU_ZERO(&m.machine_cores);
  std::size_t overlapping = 0;
  for (const std::string& other : all_gather(record)) {
    if (other.compare(0, sizeof host, record, 0, sizeof host) != 0) continue;  // another machine
    cpu_set_t cores, both;
    std::memcpy(&cores, other.data() + sizeof host, sizeof cores);
    CPU_OR(&m.machine_cores, &m.machine_cores, &cores);
    CPU_AND(&both, &cores, &mine);
    overlapping += CPU_COUNT(&both) > 0;
  }
  const std::size_t own = static_cast<std::size_t>(CPU_COUNT(&mine));
  return {std::max<std::size_t>(1, own / std::max<std::size_t>(1, overlapping)), static_cast<std::size_t>(std::max(1, CPU_COUNT(&m.machine_cores)))};
}

void take_machine_cores() {
  if (CPU_COUNT(&state().machine_cores) > 0) sched_setaffinity(0, sizeof(cpu_set_t), &state().machine_cores);
}

void abort_ranks(int code) {
  if (state().running && state().ranks.size > 1) state().abort(code);
}

void finalize_ranks() {
  if (state().running) state().finalize(), state().running = false;
}

}  // namespace spax::cli
