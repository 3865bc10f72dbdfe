/* The C interface between spax and its Open3D plugin (libspax_poisson.so, poisson_plugin.cpp):
   screened Poisson surface reconstruction (Kazhdan & Hoppe 2013, as Open3D 0.16 ships it) and
   quadric decimation. Debian 12's Open3D links some 100 libraries and costs a process 70 ms to
   start, so spax does not link it: fit/geometry/poisson_mesh.cpp opens the plugin with dlopen
   when a whole object's mesh is built. A C struct, so nothing C++ crosses the boundary. */
#ifndef SPAX_POISSON_PLUGIN_H
#define SPAX_POISSON_PLUGIN_H
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SPAX_POISSON_PLUGIN_VERSION 2

struct SpaxPoissonInput {
  const double* points;   /* count × 3, mm */
  const double* normals;  /* count × 3, unit, outward */
  size_t count;
  int depth;               /* the octree's depth */
  double scale;            /* the octree's cube over the points' largest side (Open3D's default 1.1) */
  size_t target_triangles; /* quadric decimation to this many (0: none) */
  int threads;
};

struct SpaxPoissonMesh {
  double* vertices; /* vertex_count × 3 */
  double* densities; /* per vertex: the samples' density there (Open3D's), low where nothing was seen */
  size_t vertex_count;
  uint32_t* faces; /* face_count × 3 */
  size_t face_count;
};

/* 0 on success; otherwise 1 with a message in error[0..error_size). */
typedef int (*SpaxPoissonBuild)(const struct SpaxPoissonInput* in, struct SpaxPoissonMesh* out, char* error, size_t error_size);
typedef void (*SpaxPoissonFree)(struct SpaxPoissonMesh* mesh);
typedef int (*SpaxPoissonVersion)(void);

int spax_poisson_build(const struct SpaxPoissonInput* in, struct SpaxPoissonMesh* out, char* error, size_t error_size);
void spax_poisson_free(struct SpaxPoissonMesh* mesh);
int spax_poisson_version(void);

#ifdef __cplusplus
}
#endif
#endif
