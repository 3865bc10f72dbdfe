// A closed mesh's texture atlas: charts (mesh_charts), each flattened by least-squares conformal
// maps (chart_flattening; a chart the map folds or stretches too far is split in two and
// flattened again), scaled so a
// texel is `pitch_mm` on the surface, and packed with gutters (chart_packing). Reports what a
// parameterisation is judged by: Sander et al.'s L2 stretch, the share of the image the charts
// use, the texel count.
#pragma once
#include <cstdint>
#include <vector>

#include "fit/atlas/mesh_charts.hpp"
#include "render/surface/triangle_mesh.hpp"

namespace spax {

struct AtlasOptions {
  double pitch_mm = 0.5;       // a texel's side on the surface
  // A chart owns the texels whose centres lie within ½ + gutter_texels of it (per axis): ½ are
  // the texels it touches, and bilinear filtering reads up to 1 from any point of it.
  double gutter_texels = 0.5;
  ChartOptions charts;
  double max_chart_stretch = 1.1;  // a chart the map stretches more (L2) is split in two, as one it folds
  std::size_t max_texels = std::size_t{1} << 28;  // refuse an atlas larger than this (256 M texels)
};

struct TextureAtlas {
  // The input's faces in order, their vertices split along chart seams (positions, normals and
  // tangents copied); UVs put texel centres at (column / (width − 1), row / (height − 1)), as
  // spax's renderer reads a texture over UVs.
  TriangleMesh mesh;
  std::vector<std::uint32_t> source_vertex;  // per vertex: the input's vertex it copies
  std::vector<std::uint32_t> face_chart;     // per face
  std::uint32_t width = 0, height = 0, charts = 0;
  double pitch_mm = 0;
  double l2_stretch = 1;    // Sander et al. 2001: √(Σ L2²·A / Σ A) over the faces, 1 for an isometry
  double max_stretch = 1;   // the largest L∞ stretch of a face (faces of no area in the plane left out)
  std::size_t texels = 0;   // texels whose centre lies on a face
  double utilisation = 0;   // texels / (width · height)
  std::size_t overlapping_texels = 0;  // texels faces of two charts claim (atlas_texels; 0)
};

// InputError for a mesh with no faces, or an atlas past max_texels at this pitch.
TextureAtlas build_atlas(const TriangleMesh& mesh, const AtlasOptions& options);

// Every texel's surface point: the face whose UV triangle holds the texel's centre and its
// barycentric coordinates (b1, b2 for the second and third corner); face = UINT32_MAX for texels
// on no face. `overlaps` counts texels claimed by faces of two different charts (0 for a valid atlas).
struct AtlasTexel {
  std::uint32_t face = UINT32_MAX;
  float b1 = 0, b2 = 0;
};
std::vector<AtlasTexel> atlas_texels(const TextureAtlas& atlas, std::size_t* overlaps = nullptr);

}  // namespace spax
