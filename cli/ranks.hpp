// The ranks of an MPI launch (mpirun, or srun with PMIx), for `spax scan` (docs/cluster.md).
// Without one, a single rank and no MPI at all. With one, MPI comes from the plugin
// libspax_mpi.so (cli/mpi_plugin.h), opened only then.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace spax::cli {

// Whether mpirun or srun started this process (their environment says so).
bool launched_by_mpi();

struct Ranks {
  std::size_t rank = 0, size = 1, local_size = 1;  // local: the ranks on this machine
};

// MPI initialised on first use (InputError if spax was built without it); a single rank when
// not launched by MPI.
const Ranks& ranks();
void barrier();
// Every rank's bytes (any count on each), by rank.
std::vector<std::string> all_gather(const std::string& mine);
// Collective. How many threads this rank should run while every rank works: its cores (its CPU
// affinity, which mpirun or srun may have bound it to) over the ranks of its machine whose
// cores overlap them. `machine`: the cores of all its machine's ranks together.
struct RankCores {
  std::size_t threads = 1, machine = 1;
};
RankCores share_cores();
// After share_cores, for a rank that works on alone while its machine's other ranks idle:
// this process may run on all their cores (threads started after this inherit it).
void take_machine_cores();
// Ends every rank with this exit code when MPI is running with more than one; else returns.
void abort_ranks(int code);
// Before a normal exit, when MPI was initialised.
void finalize_ranks();

}  // namespace spax::cli
