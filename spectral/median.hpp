// The median of a set of numbers (the upper one of the middle two for an even count), by
// selection rather than a sort.
#pragma once
#include <algorithm>
#include <vector>

namespace spax {

inline double median(std::vector<double> values, double if_empty) {
  if (values.empty()) return if_empty;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace spax
