#pragma once
// The runs of a study: every case x method x parameter variant, each with its
// own run directory under <study>/runs/ and its case file under <study>/cases/.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "shoal/agent/param_overrides.hpp"
#include "shoal/agent/controller.hpp"
#include "shoal/agent/params.hpp"

namespace shoal::study {

/// One scenario of a study, as written to <study>/cases/<name>.yaml.
struct StudyCase {
  std::string family;        ///< static, moving, new-threats (case generator) or a study's own family
  std::uint64_t seed = 0;
  std::string name;          ///< file stem, e.g. moving-007
  std::string yaml;          ///< the complete scenario
};

struct RunSpec {
  StudyCase scenario;
  agent::Method method = agent::Method::Shoal;
  std::string overrides;     ///< agent::overrides_label() of the effective overrides ("" for none)
  agent::AgentParams params; ///< base parameters with the overrides applied
  std::string params_sha256;
  std::filesystem::path run_dir;  ///< relative to the study directory: runs/<case>/<method>[+<overrides>]
};

/// The first `count` cases of `family` (seeds first_seed, first_seed+1, ...)
/// from the case generator.
/// @throws std::invalid_argument for an unknown family name
std::vector<StudyCase> generated_cases(const std::string& family, int count, std::uint64_t first_seed = 1);

/// The parameters each method starts from (before a variant's overrides).
using MethodParams = std::function<agent::AgentParams(agent::Method)>;
/// Each method's defaults, overridden by `params_file` when it is not empty.
MethodParams method_params_from(const std::filesystem::path& params_file);

/// Adds case x method x variant runs to `plan`; a run already in the plan
/// (same run directory) is not added twice. Overrides that do not change
/// the method's base are dropped first, so "binn.A=15" with A = 15 is the
/// default run.
/// @throws std::invalid_argument when a method's parameters do not fit it
void add_runs(std::vector<RunSpec>& plan, const std::vector<StudyCase>& cases, const std::vector<agent::Method>& methods,
              const MethodParams& base_of, const std::vector<std::vector<agent::ParamOverride>>& variants);

/// Writes every case of the plan to <study>/cases/<name>.yaml (unchanged files are left alone).
void write_case_files(const std::filesystem::path& study_dir, const std::vector<RunSpec>& plan);

/// Parses "paper,shoal,zhao" (or "all") into methods.
/// @throws std::invalid_argument naming an unknown method
std::vector<agent::Method> parse_methods(const std::string& list);

}  // namespace shoal::study
