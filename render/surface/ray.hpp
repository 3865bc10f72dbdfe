// A ray for the surfaces' intersection queries.
#pragma once
#include "render/brdf/local_frame.hpp"

namespace spax {

struct Ray {
  Vec3 origin, direction;  // direction need not be unit length; t is in its units
};

}  // namespace spax
