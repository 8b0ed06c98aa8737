#include "calibration_search.hpp"

#include <nlopt.h>

#include <algorithm>
#include <exception>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "shoal/world/random_placement.hpp"

namespace shoal::study {
namespace {

struct Callback {
  const std::function<double(const std::vector<double>&)>* objective = nullptr;
  int budget = 0;
  int calls = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
  std::exception_ptr error;
  nlopt_opt opt = nullptr;
};

double call(Callback& cb, const std::vector<double>& x) {
  const double f = (*cb.objective)(x);
  ++cb.calls;
  if (f < cb.best) {
    cb.best = f;
    cb.best_x = x;
  }
  return f;
}

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  auto& cb = *static_cast<Callback*>(data);
  if (grad != nullptr) std::fill(grad, grad + n, 0.0);  // derivative-free algorithms never ask
  if (cb.error || cb.calls >= cb.budget) {
    nlopt_force_stop(cb.opt);
    return cb.best;
  }
  try {
    return call(cb, std::vector<double>(x, x + n));
  } catch (...) {
    cb.error = std::current_exception();
    nlopt_force_stop(cb.opt);
    return cb.best;
  }
}

std::string result_text(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "converged";
    case NLOPT_STOPVAL_REACHED: return "target reached";
    case NLOPT_FTOL_REACHED: return "converged (objective tolerance)";
    case NLOPT_XTOL_REACHED: return "converged (step tolerance)";
    case NLOPT_MAXEVAL_REACHED: return "budget reached";
    case NLOPT_MAXTIME_REACHED: return "time limit reached";
    case NLOPT_FORCED_STOP: return "budget reached";
    case NLOPT_ROUNDOFF_LIMITED: return "stopped by round-off";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    default: return fmt::format("NLopt failure {}", static_cast<int>(r));
  }
}

}  // namespace

std::optional<SearchAlgorithm> search_algorithm_from_string(std::string_view name) {
  if (name == "direct-l") return SearchAlgorithm::DirectL;
  if (name == "crs2") return SearchAlgorithm::Crs2;
  if (name == "sbplx") return SearchAlgorithm::Sbplx;
  return std::nullopt;
}

std::string_view to_string(SearchAlgorithm a) {
  switch (a) {
    case SearchAlgorithm::DirectL: return "direct-l";
    case SearchAlgorithm::Crs2: return "crs2";
    case SearchAlgorithm::Sbplx: return "sbplx";
  }
  return "?";
}

std::vector<std::vector<double>> latin_hypercube(std::size_t n, int points, std::uint64_t seed) {
  std::vector<std::vector<double>> out(static_cast<std::size_t>(std::max(0, points)), std::vector<double>(n));
  if (out.empty()) return out;
  world::SplitMix64 rng(seed);
  std::vector<int> strata(out.size());
  for (std::size_t d = 0; d < n; ++d) {
    std::iota(strata.begin(), strata.end(), 0);
    for (std::size_t i = strata.size() - 1; i > 0; --i) {  // Fisher-Yates with our own generator: same on every platform
      std::swap(strata[i], strata[static_cast<std::size_t>(rng.next() % (i + 1))]);
    }
    for (std::size_t p = 0; p < out.size(); ++p) {
      out[p][d] = (strata[p] + 0.5) / static_cast<double>(out.size());
    }
  }
  return out;
}

SearchOutcome run_search(std::size_t n, const SearchOptions& opt,
                         const std::function<double(const std::vector<double>&)>& objective) {
  if (n == 0) throw std::invalid_argument("search: empty space");
  if (opt.budget < 1) throw std::invalid_argument("search: budget must be at least 1");
  Callback cb;
  cb.objective = &objective;
  cb.budget = opt.budget;
  const std::vector<double> start = opt.start.empty() ? std::vector<double>(n, 0.5) : opt.start;
  if (start.size() != n) throw std::invalid_argument("search: start point of the wrong size");
  call(cb, start);

  if (opt.algorithm == SearchAlgorithm::Sbplx) {
    const int design = opt.initial_design > 0 ? opt.initial_design : static_cast<int>(2 * (n + 1));
    for (const auto& x : latin_hypercube(n, design, opt.seed)) {
      if (cb.calls >= cb.budget) break;
      call(cb, x);
    }
  }
  SearchOutcome outcome;
  if (cb.calls >= cb.budget) {
    outcome.evaluations = cb.calls;
    outcome.stop_reason = "budget reached";
    return outcome;
  }

  const nlopt_algorithm alg = opt.algorithm == SearchAlgorithm::DirectL ? NLOPT_GN_DIRECT_L
                              : opt.algorithm == SearchAlgorithm::Crs2  ? NLOPT_GN_CRS2_LM
                                                                        : NLOPT_LN_SBPLX;
  nlopt_srand(opt.seed);
  cb.opt = nlopt_create(alg, static_cast<unsigned>(n));
  if (cb.opt == nullptr) throw std::runtime_error("search: NLopt could not create the optimiser");
  const std::vector<double> lo(n, 0.0), hi(n, 1.0);
  nlopt_set_lower_bounds(cb.opt, lo.data());
  nlopt_set_upper_bounds(cb.opt, hi.data());
  nlopt_set_min_objective(cb.opt, nlopt_objective, &cb);
  nlopt_set_maxeval(cb.opt, cb.budget - cb.calls);
  if (opt.algorithm == SearchAlgorithm::Sbplx) nlopt_set_initial_step1(cb.opt, 0.2);
  std::vector<double> x = cb.best_x;
  double f = 0.0;
  const nlopt_result r = nlopt_optimize(cb.opt, x.data(), &f);
  nlopt_destroy(cb.opt);
  if (cb.error) std::rethrow_exception(cb.error);
  outcome.evaluations = cb.calls;
  outcome.stop_reason = cb.calls >= cb.budget ? "budget reached" : result_text(r);
  return outcome;
}

}  // namespace shoal::study
