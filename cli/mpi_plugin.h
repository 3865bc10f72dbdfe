/* The C interface between spax and its Open MPI plugin (libspax_mpi.so, mpi_plugin.cpp). Linking
   libmpi would cost every spax command some 18 ms to start, so cli/ranks.cpp opens the plugin
   with dlopen only when mpirun or srun launched spax. A C interface, so nothing C++ crosses. */
#ifndef SPAX_MPI_PLUGIN_H
#define SPAX_MPI_PLUGIN_H
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SPAX_MPI_PLUGIN_VERSION 2 /* 2: spax_mpi_all_gather_v */

/* Each returns 0 on success, else an MPI error code. */
typedef int (*SpaxMpiVersion)(void);
typedef int (*SpaxMpiInit)(int* rank, int* size, int* local_size);
typedef int (*SpaxMpiBarrier)(void);
typedef int (*SpaxMpiAllGather)(const void* mine, size_t bytes, void* all); /* all: size × bytes, by rank */
/* counts: every rank's byte count (below 2^31), by rank; all: their sum, the ranks' bytes in rank order. */
typedef int (*SpaxMpiAllGatherV)(const void* mine, const size_t* counts, void* all);
typedef void (*SpaxMpiAbort)(int code);
typedef int (*SpaxMpiFinalize)(void);

int spax_mpi_version(void);
int spax_mpi_init(int* rank, int* size, int* local_size);
int spax_mpi_barrier(void);
int spax_mpi_all_gather(const void* mine, size_t bytes, void* all);
int spax_mpi_all_gather_v(const void* mine, const size_t* counts, void* all);
void spax_mpi_abort(int code);
int spax_mpi_finalize(void);

#ifdef __cplusplus
}
#endif
#endif
