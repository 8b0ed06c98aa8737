#pragma once
// Loading, validating and fingerprinting AgentParams.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "shoal/agent/params.hpp"

namespace shoal::agent {

/// A bad parameter file or value: "file:line: field: reason".
class ParamsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  /// "where: field: reason"; field() and reason() let a file loader put the
  /// field's line in front of a check made on the whole struct.
  ParamsError(const std::string& where, std::string field, std::string reason)
      : std::runtime_error(where + ": " + field + ": " + reason), field_(std::move(field)), reason_(std::move(reason)) {}
  /// The dotted field path ("binn.r0"); empty when the error names no field.
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string field_;
  std::string reason_;
};

/// Parses YAML text; keys absent from the text keep their values in `base`
/// (the method's defaults: default_params() in controller.hpp).
/// @throws ParamsError on syntax errors, unknown keys, wrong types, bad ranges
AgentParams parse_params(std::string_view yaml_text, std::string_view source_name, const AgentParams& base = {});
AgentParams load_params(const std::filesystem::path& file, const AgentParams& base = {});

/// Checks every value against its allowed range.
/// @throws ParamsError naming the field and the range
void validate(const AgentParams& p, std::string_view source_name = "params");

/// The effective parameters as YAML with a fixed key order (the same text for
/// equal values, however they were given).
std::string to_canonical_yaml(const AgentParams& p);
/// SHA-256 of to_canonical_yaml(), lower-case hex.
std::string params_sha256(const AgentParams& p);

}  // namespace shoal::agent
