#include "run_plan.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "case_generator.hpp"
#include "shoal/agent/params_io.hpp"

namespace shoal::study {

std::vector<StudyCase> generated_cases(const std::string& family, int count, std::uint64_t first_seed) {
  const auto f = family_from_string(family);
  if (!f) throw std::invalid_argument(fmt::format("family '{}' is not one of {}", family, family_names()));
  std::vector<StudyCase> out;
  for (int i = 0; i < count; ++i) {
    const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(i);
    out.push_back({family, seed, fmt::format("{}-{:03d}", family, seed), generate_case(*f, seed)});
  }
  return out;
}

MethodParams method_params_from(const std::filesystem::path& params_file) {
  return [params_file](agent::Method m) { return agent::load_method_params(m, params_file); };
}

void add_runs(std::vector<RunSpec>& plan, const std::vector<StudyCase>& cases, const std::vector<agent::Method>& methods,
              const MethodParams& base_of, const std::vector<std::vector<agent::ParamOverride>>& variants) {
  struct Variant {
    std::string label;
    agent::AgentParams params;
    std::string sha;
  };
  for (const auto& variant : variants) {
    std::vector<Variant> per_method;
    for (const auto m : methods) {
      const agent::AgentParams base = base_of(m);
      const auto effective = agent::effective_overrides(base, variant);
      Variant v{agent::overrides_label(effective), agent::apply_overrides(base, effective), {}};
      if (const auto why = agent::method_params_conflict(m, v.params); !why.empty()) {
        throw std::invalid_argument(fmt::format("{} with {}: {}", agent::to_string(m), v.label, why));
      }
      v.sha = agent::params_sha256(v.params);
      per_method.push_back(std::move(v));
    }
    for (const auto& c : cases) {
      for (std::size_t k = 0; k < methods.size(); ++k) {
        const auto& v = per_method[k];
        std::string leaf(agent::to_string(methods[k]));
        if (!v.label.empty()) leaf += "+" + v.label;
        const std::filesystem::path dir = std::filesystem::path("runs") / c.name / leaf;
        bool known = false;
        for (const auto& r : plan) known = known || r.run_dir == dir;
        if (!known) plan.push_back({c, methods[k], v.label, v.params, v.sha, dir});
      }
    }
  }
}

void write_case_files(const std::filesystem::path& study_dir, const std::vector<RunSpec>& plan) {
  const auto dir = study_dir / "cases";
  std::filesystem::create_directories(dir);
  for (const auto& r : plan) {
    const auto path = dir / (r.scenario.name + ".yaml");
    {
      std::ifstream in(path, std::ios::binary);
      std::stringstream ss;
      if (in) ss << in.rdbuf();
      if (in && ss.str() == r.scenario.yaml) continue;
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << r.scenario.yaml;
    if (!out) throw std::runtime_error(path.string() + ": cannot be written");
  }
}

std::vector<agent::Method> parse_methods(const std::string& list) {
  std::vector<agent::Method> out;
  std::string names = list;
  if (list == "all") {
    names.clear();
    for (const auto m : agent::all_methods()) names += std::string(agent::to_string(m)) + ",";
  }
  std::size_t start = 0;
  while (start <= names.size()) {
    const std::size_t comma = std::min(names.find(',', start), names.size());
    const std::string name = names.substr(start, comma - start);
    start = comma + 1;
    if (name.empty()) continue;
    const auto m = agent::method_from_string(name);
    if (!m) {
      throw std::invalid_argument(
          fmt::format("method '{}' is not one of {} (or all)", name, agent::method_names()));
    }
    bool dup = false;
    for (auto x : out) dup = dup || x == *m;
    if (!dup) out.push_back(*m);
  }
  if (out.empty()) throw std::invalid_argument("no method given");
  return out;
}

}  // namespace shoal::study
