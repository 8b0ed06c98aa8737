#include "seed_sets.hpp"

namespace shoal::study {

std::optional<SeedSet> seed_set_from_string(std::string_view s) {
  if (s == "tuning") return SeedSet::Tuning;
  if (s == "evaluation") return SeedSet::Evaluation;
  return std::nullopt;
}

std::string_view to_string(SeedSet s) { return s == SeedSet::Tuning ? "tuning" : "evaluation"; }

std::uint64_t first_seed(SeedSet s) { return s == SeedSet::Tuning ? 100001 : 900001; }

}  // namespace shoal::study
