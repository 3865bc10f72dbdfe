// libspax_poisson.so: Open3D's screened Poisson reconstruction and quadric decimation behind
// poisson_plugin.h's C interface.
#include "fit/geometry/poisson_plugin.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>

#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/utility/Logging.h>

extern "C" {

int spax_poisson_version(void) { return SPAX_POISSON_PLUGIN_VERSION; }

int spax_poisson_build(const SpaxPoissonInput* in, SpaxPoissonMesh* out, char* error, size_t error_size) {
  std::memset(out, 0, sizeof(*out));
  try {
    open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
    open3d::geometry::PointCloud cloud;
    cloud.points_.resize(in->count);
    cloud.normals_.resize(in->count);
    for (size_t i = 0; i < in->count; ++i)
      for (int k = 0; k < 3; ++k) cloud.points_[i][k] = in->points[3 * i + k], cloud.normals_[i][k] = in->normals[3 * i + k];
    auto [mesh, densities] = open3d::geometry::TriangleMesh::CreateFromPointCloudPoisson(cloud, static_cast<size_t>(in->depth), 0.0f, static_cast<float>(in->scale), false, in->threads);
    if (in->target_triangles > 0 && mesh->triangles_.size() > in->target_triangles) {
      // Decimation loses the per-vertex densities: carry them as vertex colours through it.
      mesh->vertex_colors_.resize(mesh->vertices_.size());
      for (size_t v = 0; v < densities.size(); ++v) mesh->vertex_colors_[v] = Eigen::Vector3d(densities[v], 0, 0);
      mesh = mesh->SimplifyQuadricDecimation(static_cast<int>(in->target_triangles), std::numeric_limits<double>::infinity(), 1.0);
      densities.resize(mesh->vertices_.size());
      for (size_t v = 0; v < densities.size(); ++v) densities[v] = v < mesh->vertex_colors_.size() ? mesh->vertex_colors_[v].x() : 0.0;
    }
    mesh->RemoveDegenerateTriangles();
    out->vertex_count = mesh->vertices_.size();
    out->face_count = mesh->triangles_.size();
    out->vertices = static_cast<double*>(std::malloc(sizeof(double) * 3 * out->vertex_count + 1));
    out->densities = static_cast<double*>(std::malloc(sizeof(double) * out->vertex_count + 1));
    out->faces = static_cast<uint32_t*>(std::malloc(sizeof(uint32_t) * 3 * out->face_count + 1));
    if (!out->vertices || !out->densities || !out->faces) throw std::bad_alloc();
    for (size_t v = 0; v < out->vertex_count; ++v) {
      for (int k = 0; k < 3; ++k) out->vertices[3 * v + k] = mesh->vertices_[v][k];
      out->densities[v] = v < densities.size() ? densities[v] : 0.0;
    }
    for (size_t f = 0; f < out->face_count; ++f)
      for (int k = 0; k < 3; ++k) out->faces[3 * f + k] = static_cast<uint32_t>(mesh->triangles_[f][k]);
    return 0;
  } catch (const std::exception& e) {
    spax_poisson_free(out);
    std::snprintf(error, error_size, "%s", e.what());
    return 1;
  }
}

void spax_poisson_free(SpaxPoissonMesh* mesh) {
  std::free(mesh->vertices), std::free(mesh->densities), std::free(mesh->faces);
  std::memset(mesh, 0, sizeof(*mesh));
}

}  // extern "C"
