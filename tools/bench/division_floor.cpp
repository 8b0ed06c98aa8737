#include "division_floor.hpp"

namespace shoal::bench {

// The same clones as the kernel's step_cells, so both use the same vector width.
[[gnu::target_clones("avx512f", "avx2", "default")]] void divide_vector(std::size_t n, const double* __restrict num,
                                                                        const double* __restrict den,
                                                                        double* __restrict out) {
  for (std::size_t i = 0; i < n; ++i) out[i] = num[i] / den[i];
}

[[gnu::optimize("no-tree-vectorize", "no-tree-slp-vectorize")]] void divide_scalar(std::size_t n, const double* num,
                                                                                   const double* den, double* out) {
  for (std::size_t i = 0; i < n; ++i) out[i] = num[i] / den[i];
}

}  // namespace shoal::bench
