#pragma once
// The parameter registry: the one table of every agent parameter, each with
// its YAML key, the member it sets, unit, allowed range, kind and meaning.
// Loading, validation, the parameter digest, deploy/params/default.yaml
// (`shoal-agent --print-params`) and docs/parameters.md
// (`shoal-agent --print-params-markdown`) all read it. Defaults are not in it:
// they are the initialisers of the structs in params.hpp.

#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "shoal/agent/params.hpp"

namespace shoal::agent {

/// Where a parameter's value comes from.
enum class ParamKind {
  Paper,     ///< the paper gives the value
  Open,      ///< the paper leaves it open: shoal's choice
  Shoal,     ///< belongs to one of shoal's own rules (rules.*)
  Baseline,  ///< a baseline's (novak, berlinger; sources in baseline_params.hpp)
};
std::string_view to_string(ParamKind kind);

/// The allowed values of a number: [lo, hi], an end open when flagged.
struct ParamRange {
  double lo = 0.0;
  double hi = 0.0;
  bool open_lo = false;
  bool open_hi = false;
  bool odd = false;  ///< ints that must be odd
};

struct ParamField {
  std::string key;  ///< "group.key" or "key", as in params.yaml
  std::variant<double*, int*, bool*, AlignBehaviour*> target;
  ParamRange range;        ///< numbers only; bools and the enum take their names
  std::string_view unit;   ///< "" for a pure number
  ParamKind kind;
  std::string_view meaning;  ///< one line: what it is, or why it exists
};

/// Every parameter, pointing into `p`, in file order: a group's fields are
/// contiguous (the YAML writer opens a group where its first field is).
std::vector<ParamField> param_fields(AgentParams& p);

/// A parameter group (`binn:`, ...) and what it holds, in file order.
struct ParamGroup {
  std::string_view name;
  std::string_view meaning;
};
std::span<const ParamGroup> param_groups();

/// "[0, 1]", "(0, inf]" (as errors name the range), "true, false", "hold, separate".
std::string range_text(const ParamField& f);
/// The field's current value as params.yaml writes it.
std::string value_text(const ParamField& f);

}  // namespace shoal::agent
