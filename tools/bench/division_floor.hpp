#pragma once
// The ceiling that one double division per neuron puts on the BINN kernel:
// out[i] = num[i] / den[i] over a map's worth of cells, vectorised with the
// kernel's own clone set (divide_vector) and as a scalar loop (divide_scalar).

#include <cstddef>

namespace shoal::bench {

void divide_vector(std::size_t n, const double* num, const double* den, double* out);
void divide_scalar(std::size_t n, const double* num, const double* den, double* out);

}  // namespace shoal::bench
