// spax's public API in one include (docs/api.md lists each header and what it is for). Users
// outside the repository include <spax/spax.hpp>, or the headers below one by one.
#pragma once

#include "spax/version.hpp"

#include "spectral/spectrum.hpp"
#include "spectral/wavelength_grid.hpp"
#include "spectral/observer.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/chromatic_adaptation.hpp"
#include "spectral/delta_e.hpp"
#include "spectral/cct.hpp"
#include "spectral/error.hpp"

#include "render/material/material.hpp"
#include "render/scene/renderer.hpp"
#include "render/scene/audit.hpp"
#include "render/material/builtin_materials.hpp"

#include "formats/material/spax_material.hpp"
#include "formats/spectra/spectra_file.hpp"
#include "formats/material/spectral_exr.hpp"
