#include "spax/version.hpp"

namespace spax {
const char* version() { return SPAX_VERSION_STRING; }
}  // namespace spax
