#pragma once
// The optimiser of a calibration: NLopt's derivative-free algorithms on the
// unit box [0, 1]^n, with a fixed budget of objective evaluations. Every
// algorithm offered is deterministic for a given seed, so a search asked the
// same questions again (a resumed search answered from its log) takes the
// same path.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shoal::study {

enum class SearchAlgorithm {
  DirectL,  ///< NLOPT_GN_DIRECT_L: global, deterministic rectangle division (the default)
  Crs2,     ///< NLOPT_GN_CRS2_LM: controlled random search, seeded
  Sbplx,    ///< a Latin-hypercube design, then NLOPT_LN_SBPLX from its best point
};

std::optional<SearchAlgorithm> search_algorithm_from_string(std::string_view name);
std::string_view to_string(SearchAlgorithm a);

struct SearchOptions {
  SearchAlgorithm algorithm = SearchAlgorithm::DirectL;
  int budget = 50;             ///< objective evaluations in all, the start point included
  int initial_design = 0;      ///< Sbplx: design points besides the start (0: 2 (n + 1))
  std::uint64_t seed = 1;      ///< Latin hypercube and CRS2
  std::vector<double> start;   ///< evaluated first (empty: the box centre)
};

struct SearchOutcome {
  int evaluations = 0;
  std::string stop_reason;     ///< NLopt's result, e.g. "budget reached"
};

/// Minimises `objective` over [0, 1]^n; calls it at most `budget` times,
/// first at `start`. An exception from `objective` stops the search and is
/// rethrown.
SearchOutcome run_search(std::size_t n, const SearchOptions& opt,
                         const std::function<double(const std::vector<double>&)>& objective);

/// `points` points of a Latin hypercube in [0, 1]^n (each coordinate hits each
/// of `points` strata once, at the stratum's centre), shuffled by `seed`.
std::vector<std::vector<double>> latin_hypercube(std::size_t n, int points, std::uint64_t seed);

}  // namespace shoal::study
