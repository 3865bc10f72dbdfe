// `spax scan` of a whole object: its shape (fit/scan/object_geometry: the device adjusted to its
// own light, one cloud, a Poisson mesh, a texture atlas), then the chosen backend (the Lambert +
// Ward fit, the dichromatic model or the BTF) on the atlas's texels from samples with visibility by
// the mesh, as a Material whose texels lie over the mesh's UVs (Material::mesh).
#pragma once
#include "fit/scan/scan_pipeline.hpp"

namespace spax {

// InputError for what reconstruct_object refuses.
ScanResult scan_object(const Capture& capture, const FrameReader& read, const ScanOptions& options);

// A flat raster (heights 0, confidence 1) of the atlas's size and pitch: what the fit's material
// builder is given for an object, whose texels' frames are already the mesh's.
HeightRaster atlas_raster(std::size_t width, std::size_t height, double pitch_mm);

}  // namespace spax
