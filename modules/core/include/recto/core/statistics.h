#pragma once
/// Order statistics of a sample by a partial sort of a copy, without interpolation: robust
/// figures (a median depth, a 98th-percentile contrast) where the exact convention of an
/// even-sized sample does not matter.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace recto {

/// The element of rank q·(n − 1), q clamped to [0, 1]; 0 for an empty sample.
inline double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const auto k = values.begin() + std::ptrdiff_t(std::clamp(q, 0.0, 1.0) * double(values.size() - 1));
  std::nth_element(values.begin(), k, values.end());
  return *k;
}

/// The element of rank ⌊n/2⌋ (of an even-sized sample, the upper middle one); 0 for an empty
/// sample.
inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace recto
