#pragma once
// The two case-seed sets of the generalization study, kept apart on
// purpose: parameters and rules are tuned on the tuning set; the evaluation
// set is run once, after the last change, and its rates are the ones to
// report. Both are far from the seeds the paper's studies and earlier tuning
// used (1-30, 1001-3200, 5001-5200), and from each other for any case count
// the command accepts.

#include <cstdint>
#include <optional>
#include <string_view>

namespace shoal::study {

enum class SeedSet { Tuning, Evaluation };

/// Largest number of cases per family: the two sets never overlap.
inline constexpr int kMaxSeedSetCases = 100000;

std::optional<SeedSet> seed_set_from_string(std::string_view s);
std::string_view to_string(SeedSet s);

/// Case k (0-based) of a family in the set has seed first_seed(set) + k:
/// tuning 100001, 100002, ...; evaluation 900001, 900002, ...
std::uint64_t first_seed(SeedSet s);

}  // namespace shoal::study
