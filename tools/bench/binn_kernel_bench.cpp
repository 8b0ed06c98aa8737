// shoal-bench-binn: BINN neuron updates per second of the shipped kernel
// (ShuntingGrid::step) against the plain scalar reference loop, for the
// 70 x 70 arena map and the 17 x 17 local map, in double. BM_KernelMoving
// moves the inputs every control step, so every cell is computed: the
// kernel's own rate. BM_Kernel holds them still on a settled map, where the
// large map skips the cells that cannot change: updates/s there count every
// cell of the map, computed or not. Before measuring it checks that kernel and
// reference give bit-identical activity, both ways. BM_Division* time the kernel's one division per neuron
// alone (vector and scalar): the ceiling it puts on both.
//   shoal-bench-binn [--benchmark_format=json] [--benchmark_min_time=0.5]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <benchmark/benchmark.h>

#include "division_floor.hpp"
#include "scalar_shunting.hpp"
#include "shoal/agent/shunting_grid.hpp"
#include "shoal/cli/version.hpp"

namespace {

using shoal::agent::ShuntingGrid;
using shoal::agent::ShuntingParams;
using shoal::bench::ScalarShunting;

constexpr double kDt = 0.01;       // BinnParams::dt
constexpr int kIterations = 10;    // BinnParams::iterations: steps per control step
constexpr double kE = 70.0;
constexpr int kSettleSteps = 300;  // start from a developed landscape, as in a run

struct MapCase {
  const char* name;
  int size;
};

// The inputs of a typical control step: a threat (+E), obstacle cells and
// nearby robots (-E). Positions scale with the map so both sizes have some.
template <class Grid>
void stamp_inputs(Grid& g, int size) {
  const auto at = [size](double f) { return static_cast<int>(f * (size - 1)); };
  g.set_input(at(0.2), at(0.2), kE);
  for (int k = 0; k < 4; ++k) g.set_input(at(0.6) + k / 2, at(0.4) + k % 2, -kE);
  g.set_input(at(0.5), at(0.7), -kE);
  g.set_input(at(0.8), at(0.3), -kE);
}

template <class Grid>
Grid settled(int size, const ShuntingParams& params = ShuntingParams{}) {
  Grid g(size, size, params);
  stamp_inputs(g, size);
  for (int i = 0; i < kSettleSteps; ++i) g.step(kDt);
  return g;
}

/// @return the number of cells whose activity differs in any bit
int mismatches(const ShuntingGrid& a, const ScalarShunting& b, int size) {
  int bad = 0;
  for (int iy = 0; iy < size; ++iy) {
    for (int ix = 0; ix < size; ++ix) {
      const double u = a.activity(ix, iy), v = b.activity(ix, iy);
      if (std::memcmp(&u, &v, sizeof u) != 0) ++bad;
    }
  }
  return bad;
}

// A control step of a moving robot: its inputs move by a cell before the 10
// steps (a robot-centred map recentres and the robots in view move), so every
// cell is computed. The benchmark cycles through kPlaces placements.
constexpr int kPlaces = 4;

template <class Grid>
void stamp_moved(Grid& g, int size, int place) {
  for (int ix = 0; ix < size; ++ix)
    for (int iy = 0; iy < size; ++iy) g.set_input(ix, iy, 0.0);
  const auto at = [size, place](double f) { return std::min(size - 1, static_cast<int>(f * (size - 1)) + place); };
  g.set_input(at(0.2), at(0.2), kE);
  for (int k = 0; k < 4; ++k) g.set_input(at(0.6) + k / 2 - 1, at(0.4) + k % 2, -kE);
  g.set_input(at(0.5), at(0.7), -kE);
  g.set_input(at(0.8), at(0.3), -kE);
}

/// The same as same_results after 20 control steps of moving inputs.
bool same_results_moving(int size) {
  ShuntingGrid a = settled<ShuntingGrid>(size);
  ScalarShunting b = settled<ScalarShunting>(size);
  for (int k = 0; k < 20; ++k) {
    stamp_moved(a, size, k % kPlaces);
    stamp_moved(b, size, k % kPlaces);
    for (int i = 0; i < kIterations; ++i) {
      a.step(kDt);
      b.step(kDt);
    }
  }
  const int bad = mismatches(a, b, size);
  if (bad != 0) std::fprintf(stderr, "shoal-bench-binn: %dx%d, moving inputs: %d cells differ\n", size, size, bad);
  return bad == 0;
}

bool same_results(int size) {
  ShuntingGrid a = settled<ShuntingGrid>(size);
  ScalarShunting b = settled<ScalarShunting>(size);
  const int bad = mismatches(a, b, size);
  if (bad != 0) std::fprintf(stderr, "shoal-bench-binn: %dx%d: %d cells differ between kernel and reference\n", size, size, bad);
  return bad == 0;
}

template <class Grid>
void BM_Updates(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  Grid g = settled<Grid>(size);
  for (auto _ : state) {
    for (int i = 0; i < kIterations; ++i) g.step(kDt);
    benchmark::DoNotOptimize(g.activity(size / 2, size / 2));
    benchmark::ClobberMemory();
  }
  const double cells = static_cast<double>(size) * size;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kIterations * size * size);
  state.counters["cells"] = cells;
  state.counters["ns_per_update"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kIterations * cells,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

template <class Grid>
void BM_MovingUpdates(benchmark::State& state, const ShuntingParams& params = ShuntingParams{}) {
  const int size = static_cast<int>(state.range(0));
  Grid g = settled<Grid>(size, params);
  int place = 0;
  for (auto _ : state) {
    stamp_moved(g, size, place);
    place = (place + 1) % kPlaces;
    if constexpr (std::is_same_v<Grid, ShuntingGrid>) {
      g.integrate(kDt, kIterations);  // as the controller: one control step's steps in one call
    } else {
      for (int i = 0; i < kIterations; ++i) g.step(kDt);
    }
    benchmark::DoNotOptimize(g.activity(size / 2, size / 2));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kIterations * size * size);
}

void BM_Kernel(benchmark::State& state) { BM_Updates<ShuntingGrid>(state); }
void BM_KernelMoving(benchmark::State& state) { BM_MovingUpdates<ShuntingGrid>(state); }
void BM_ScalarMoving(benchmark::State& state) { BM_MovingUpdates<ScalarShunting>(state); }
// binn.float_local_maps: the local map integrated in float (not bit-identical to double)
void BM_KernelFloatMoving(benchmark::State& state) {
  ShuntingParams p;
  p.single_precision = true;
  BM_MovingUpdates<ShuntingGrid>(state, p);
}
void BM_ScalarReference(benchmark::State& state) { BM_Updates<ScalarShunting>(state); }

// Divisions of a 70 x 70 map's worth of (numerator, denominator) pairs with
// the kernel's magnitudes: numerators in [-1, 1], denominators in [1, 2].
template <void (*Divide)(std::size_t, const double*, const double*, double*)>
void BM_Division(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0) * state.range(0));
  std::vector<double> num(n), den(n), out(n);
  for (std::size_t i = 0; i < n; ++i) {
    num[i] = std::sin(static_cast<double>(i));
    den[i] = 1.5 + 0.5 * std::cos(static_cast<double>(i));
  }
  for (auto _ : state) {
    for (int i = 0; i < kIterations; ++i) Divide(n, num.data(), den.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kIterations * static_cast<std::int64_t>(n));
}

BENCHMARK(BM_Kernel)->Arg(70)->Arg(17);
BENCHMARK(BM_KernelMoving)->Arg(70)->Arg(17);
BENCHMARK(BM_ScalarMoving)->Arg(70)->Arg(17);
BENCHMARK(BM_KernelFloatMoving)->Arg(17);
BENCHMARK(BM_Division<shoal::bench::divide_vector>)->Name("BM_DivisionVector")->Arg(70);
BENCHMARK(BM_Division<shoal::bench::divide_scalar>)->Name("BM_DivisionScalar")->Arg(70);
BENCHMARK(BM_ScalarReference)->Arg(70)->Arg(17);

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--version") {
      std::printf("shoal-bench-binn %s\n", shoal::version_text().c_str());
      return 0;
    }
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::printf(
          "shoal-bench-binn: BINN neuron updates/s, kernel vs scalar reference (70x70 and 17x17, double)\n"
          "Usage: shoal-bench-binn [--benchmark_<flag>=<value>]...\n"
          "Options are Google Benchmark's, e.g. --benchmark_format=json, --benchmark_min_time=0.5,\n"
          "--benchmark_repetitions=3. Exit 1 when kernel and reference disagree in any bit.\n");
      benchmark::Initialize(&argc, argv);  // prints the library's own flags too
      return 0;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    std::fprintf(stderr, "Usage: shoal-bench-binn [--benchmark_<flag>=<value>]...\nRun with --help for more information.\n");
    return 2;
  }
  if (!same_results(70) || !same_results(17) || !same_results_moving(70) || !same_results_moving(17)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
