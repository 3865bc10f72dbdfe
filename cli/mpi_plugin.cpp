// libspax_mpi.so: the few MPI calls spax makes (cli/mpi_plugin.h), over MPI_COMM_WORLD.
#include "cli/mpi_plugin.h"

#include <mpi.h>

#include <climits>
#include <vector>

extern "C" {

int spax_mpi_version(void) { return SPAX_MPI_PLUGIN_VERSION; }

int spax_mpi_init(int* rank, int* size, int* local_size) {
  int provided = 0;
  // Only the main thread calls MPI; spax's worker threads never do.
  if (int e = MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided)) return e;
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  MPI_Comm node;  // the ranks on this machine, which share its cores
  if (int e = MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, *rank, MPI_INFO_NULL, &node)) return e;
  MPI_Comm_size(node, local_size);
  MPI_Comm_free(&node);
  return 0;
}

int spax_mpi_barrier(void) { return MPI_Barrier(MPI_COMM_WORLD); }

int spax_mpi_all_gather(const void* mine, size_t bytes, void* all) {
  return MPI_Allgather(mine, static_cast<int>(bytes), MPI_BYTE, all, static_cast<int>(bytes), MPI_BYTE, MPI_COMM_WORLD);
}

int spax_mpi_all_gather_v(const void* mine, const size_t* counts, void* all) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::vector<int> sizes(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size));
  std::size_t offset = 0;
  for (int r = 0; r < size; ++r) {
    if (counts[r] > static_cast<std::size_t>(INT_MAX) || offset > static_cast<std::size_t>(INT_MAX)) return MPI_ERR_COUNT;
    sizes[static_cast<std::size_t>(r)] = static_cast<int>(counts[r]), offsets[static_cast<std::size_t>(r)] = static_cast<int>(offset), offset += counts[r];
  }
  return MPI_Allgatherv(mine, sizes[static_cast<std::size_t>(rank)], MPI_BYTE, all, sizes.data(), offsets.data(), MPI_BYTE, MPI_COMM_WORLD);
}

void spax_mpi_abort(int code) { MPI_Abort(MPI_COMM_WORLD, code); }

int spax_mpi_finalize(void) { return MPI_Finalize(); }
}
