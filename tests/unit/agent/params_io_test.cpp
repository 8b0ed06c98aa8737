// Agent parameters: YAML loading with file:line: field: reason errors,
// validation ranges, canonical YAML and its SHA-256.
#include "shoal/agent/params_io.hpp"

#include <openssl/evp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace shoal::agent {
namespace {

/// The message of the ParamsError that parsing `yaml` throws ("" if none).
std::string error_of(const std::string& yaml) {
  try {
    parse_params(yaml, "p.yaml");
  } catch (const ParamsError& e) {
    return e.what();
  }
  return "";
}

std::string sha256_hex(const std::string& text) {
  unsigned char d[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_Digest(text.data(), text.size(), d, &n, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < n; ++i) {
    out += hex[d[i] >> 4];
    out += hex[d[i] & 15];
  }
  return out;
}

TEST(ParamsDefaults, GivenTheBuiltInDefaults_WhenValidated_ThenTheyPassAndCarryThePapersValues) {
  const AgentParams p;
  EXPECT_NO_THROW(validate(p));
  EXPECT_EQ(p.binn.A, 15.0);
  EXPECT_EQ(p.binn.B, 1.0);
  EXPECT_EQ(p.binn.D, 1.0);
  EXPECT_EQ(p.binn.mu, 1.0);
  EXPECT_EQ(p.binn.E, 70.0);
  EXPECT_EQ(p.binn.sigma, -0.5);
  EXPECT_EQ(p.binn.cell_size, 1.0);
  EXPECT_DOUBLE_EQ(p.binn.r0, std::sqrt(2.0));
  EXPECT_EQ(p.forces.desired_distance, 3.0);
  EXPECT_EQ(p.max_speed, 1.4);
  EXPECT_EQ(p.adaptive.initial_alpha_A, 0.5);
}

TEST(ParamsParse, GivenAnEmptyDocument_WhenParsed_ThenEverythingKeepsItsDefault) {
  EXPECT_EQ(params_sha256(parse_params("", "p.yaml")), params_sha256(AgentParams{}));
  EXPECT_EQ(params_sha256(parse_params("# only a comment\n", "p.yaml")), params_sha256(AgentParams{}));
}

TEST(ParamsParse, GivenSomeKeys_WhenParsed_ThenTheyAreSetAndTheRestKeepDefaults) {
  const AgentParams p = parse_params(
      "binn:\n  beta: 0.25\n  local_size: 21\nforces:\n  C_A: 3\nalign: separate\nmax_speed: 1.2\n", "p.yaml");
  EXPECT_EQ(p.binn.beta, 0.25);
  EXPECT_EQ(p.binn.local_size, 21);
  EXPECT_EQ(p.forces.C_A, 3.0);
  EXPECT_EQ(p.align, AlignBehaviour::Separate);
  EXPECT_EQ(p.max_speed, 1.2);
  EXPECT_EQ(p.binn.A, 15.0);
}

TEST(ParamsParse, GivenAnUnknownTopLevelKey_WhenParsed_ThenTheErrorNamesFileLineAndKey) {
  EXPECT_EQ(error_of("max_speed: 1.0\nspeeed: 2\n"), "p.yaml:2: speeed: unknown parameter");
}

TEST(ParamsParse, GivenAnUnknownKeyInAGroup_WhenParsed_ThenTheErrorNamesFileLineAndDottedPath) {
  EXPECT_EQ(error_of("binn:\n  A: 15\n  Z: 1\n"), "p.yaml:3: binn.Z: unknown parameter");
}

TEST(ParamsParse, GivenAWrongType_WhenParsed_ThenTheErrorSaysWhatIsWrong) {
  EXPECT_EQ(error_of("binn:\n  A: fifteen\n"), "p.yaml:2: binn.A: 'fifteen' is not a number");
  EXPECT_EQ(error_of("binn:\n  iterations: 2.5\n"), "p.yaml:2: binn.iterations: '2.5' is not an integer");
  EXPECT_EQ(error_of("binn: 3\n"), "p.yaml:1: binn: must be a mapping");
  EXPECT_EQ(error_of("forces:\n  C_R: [1, 2]\n"), "p.yaml:2: forces.C_R: must be a scalar");
  EXPECT_EQ(error_of("align: wander\n"), "p.yaml:1: align: 'wander' is not one of hold, separate");
}

TEST(ParamsParse, GivenValuesOutOfRange_WhenParsed_ThenTheErrorGivesTheAllowedRange) {
  EXPECT_EQ(error_of("binn:\n  beta: 1.5\n"), "p.yaml:2: binn.beta: 1.5 is outside [0, 1]");
  EXPECT_EQ(error_of("binn:\n  A: 0\n"), "p.yaml:2: binn.A: 0 is outside (0, inf]");
  EXPECT_EQ(error_of("binn:\n  sigma: 0.2\n"), "p.yaml:2: binn.sigma: 0.2 is outside [-inf, 0]");
  EXPECT_EQ(error_of("adaptive:\n  initial_alpha_A: -0.1\n"),
            "p.yaml:2: adaptive.initial_alpha_A: -0.1 is outside [0, 1]");
  EXPECT_EQ(error_of("binn:\n  local_size: 16\n"), "p.yaml:2: binn.local_size: 16 must be odd");
  EXPECT_EQ(error_of("\n\nmax_speed: -1\n"), "p.yaml:3: max_speed: -1 is outside (0, inf]");
}

TEST(ParamsParse, GivenNonFiniteNumbers_WhenParsed_ThenTheyAreRejected) {
  EXPECT_EQ(error_of("binn:\n  dt: .nan\n"), "p.yaml:2: binn.dt: must be a finite number");
  EXPECT_EQ(error_of("binn:\n  E: .inf\n"), "p.yaml:2: binn.E: must be a finite number");
}

TEST(ParamsParse, GivenAnR0ThatDoesNotReachTheEightNeighbours_WhenParsed_ThenItIsRejected) {
  const std::string e = error_of("binn:\n  r0: 2.5\n");
  EXPECT_NE(e.find("binn.r0"), std::string::npos) << e;
  EXPECT_NE(error_of("binn:\n  r0: 0.9\n").find("binn.r0"), std::string::npos);
}

TEST(ParamsParse, GivenARuleAcrossFields_WhenBroken_ThenTheErrorNamesTheBlamedFieldsLine) {
  EXPECT_EQ(error_of("# c\nberlinger:\n  lj_b: 6\n  lj_a: 4\n"), "p.yaml:4: berlinger.lj_a: must be > lj_b (got 4.000000)");
  // the blamed field kept its default: the line of its group
  EXPECT_EQ(error_of("# c\nberlinger:\n  lj_b: 20\n"), "p.yaml:2: berlinger.lj_a: must be > lj_b (got 12.000000)");
  EXPECT_EQ(error_of("binn:\n  cell_size: 1\n  r0: 3\n").rfind("p.yaml:3: binn.r0: 3 must lie in", 0), 0u);
}

TEST(ParamsParse, GivenAKeyTwice_WhenParsed_ThenTheSecondIsRejected) {
  EXPECT_EQ(error_of("max_speed: 1.4\nmax_speed: 9\n"), "p.yaml:2: max_speed: duplicate key");
  EXPECT_EQ(error_of("binn:\n  A: 15\n  A: 5\n"), "p.yaml:3: binn.A: duplicate key");
  EXPECT_EQ(error_of("binn: {A: 15}\nbinn: {B: 1}\n"), "p.yaml:2: binn: duplicate key");
}

TEST(ParamsParse, GivenANonScalarOrEmptyKey_WhenParsed_ThenTheKeyIsNamed) {
  EXPECT_EQ(error_of("? {binn: 1}\n: 2\n"), "p.yaml:1: (key): must be a scalar");
  EXPECT_EQ(error_of("binn:\n  ? [A]\n  : 2\n"), "p.yaml:2: binn.(key): must be a scalar");
  EXPECT_EQ(error_of("\"\": 1\n"), "p.yaml:1: \"\": unknown parameter");
  EXPECT_EQ(error_of("binn:\n  \"Z\\x00\": 1\n"), "p.yaml:2: binn.\"Z\\x00\": unknown parameter");
  EXPECT_EQ(error_of("binn:\n  A: \"1\\x00\"\n"), "p.yaml:2: binn.A: '1\\x00' is not a number");
}

TEST(ParamsParse, GivenBrokenYaml_WhenParsed_ThenTheErrorNamesTheLine) {
  const std::string e = error_of("binn:\n  A: [1, 2\n");
  EXPECT_EQ(e.rfind("p.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("(syntax)"), std::string::npos) << e;
}

TEST(ParamsLoad, GivenAMissingFile_WhenLoaded_ThenItThrowsAParamsErrorNamingIt) {
  try {
    load_params("/nonexistent/dir/params.yaml");
    FAIL() << "no error";
  } catch (const ParamsError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/params.yaml: cannot be read");
  }
}

TEST(ParamsValidate, GivenAStructSetInCode_WhenValidated_ThenABadFieldIsNamed) {
  AgentParams p;
  p.adaptive.stride = 2.0;
  try {
    validate(p, "code");
    FAIL() << "no error";
  } catch (const ParamsError& e) {
    EXPECT_EQ(std::string(e.what()), "code: adaptive.stride: 2 is outside [0, 1]");
  }
}

// ---------------------------------------------------------------------------
// Canonical form and fingerprint.

TEST(ParamsCanonical, GivenAnyParams_WhenWrittenCanonicallyAndReadBack_ThenTheyAreTheSame) {
  AgentParams p;
  p.binn.beta = 0.1 + 0.2;  // 0.30000000000000004: needs every digit
  p.binn.dt = 1.0 / 3.0;
  p.forces.safe_distance = 1e-3;
  p.adaptive.average_over = 0;
  p.align = AlignBehaviour::Separate;
  const std::string text = to_canonical_yaml(p);
  const AgentParams q = parse_params(text, "canonical");
  EXPECT_EQ(q.binn.beta, p.binn.beta);
  EXPECT_EQ(q.binn.dt, p.binn.dt);
  EXPECT_EQ(q.forces.safe_distance, p.forces.safe_distance);
  EXPECT_EQ(q.adaptive.average_over, 0);
  EXPECT_EQ(q.align, AlignBehaviour::Separate);
  EXPECT_EQ(to_canonical_yaml(q), text);
}

TEST(ParamsCanonical, GivenTheSameValuesWrittenDifferently_WhenParsed_ThenCanonicalTextAndShaAreEqual) {
  const AgentParams a = parse_params("forces: {C_A: 3, C_R: 2.0}\nbinn:\n  beta: 0.5\n", "a.yaml");
  const AgentParams b = parse_params("# other order, other spelling\nbinn: {beta: 5e-1}\nforces:\n  C_R: 2\n  C_A: 3.000\n",
                                     "b.yaml");
  EXPECT_EQ(to_canonical_yaml(a), to_canonical_yaml(b));
  EXPECT_EQ(params_sha256(a), params_sha256(b));
}

TEST(ParamsCanonical, GivenAChangeInAnyField_WhenFingerprinted_ThenTheShaChanges) {
  const std::string base = params_sha256(AgentParams{});
  AgentParams p;
  p.adaptive.stride = 0.021;
  EXPECT_NE(params_sha256(p), base);
  AgentParams q;
  q.align = AlignBehaviour::Separate;
  EXPECT_NE(params_sha256(q), base);
  AgentParams r;
  r.binn.local_size = 19;
  EXPECT_NE(params_sha256(r), base);
}

TEST(ParamsCanonical, GivenParams_WhenFingerprinted_ThenItIsTheSha256OfTheCanonicalTextInLowerHex) {
  AgentParams p;
  p.forces.C_R = 2.5;
  const std::string sha = params_sha256(p);
  EXPECT_EQ(sha, sha256_hex(to_canonical_yaml(p)));
  EXPECT_EQ(sha.size(), 64u);
  EXPECT_EQ(sha.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(params_sha256(p), sha);  // stable across calls
}

TEST(ParamsCanonical, GivenTheCanonicalText_WhenInspected_ThenEveryParameterAppearsOnce) {
  const std::string text = to_canonical_yaml(AgentParams{});
  for (const char* key : {"  A:", "  B:", "  D:", "  mu:", "  beta:", "  sigma:", "  E:", "  cell_size:", "  r0:", "  dt:",
                          "  iterations:", "  local_size:", "  C_A:", "  C_R:", "  desired_distance:", "  safe_distance:",
                          "  stride:", "  initial_alpha_A:", "  fixed_alpha_A:", "  average_over:", "max_speed:", "align:",
                          "threat_memory_merge:"}) {
    const auto at = text.find(std::string("\n") + key);
    EXPECT_NE(at, std::string::npos) << key;
    EXPECT_EQ(text.find(std::string("\n") + key, at + 1), std::string::npos) << key << " twice";
  }
}

// ---------------------------------------------------------------------------
// The shipped parameters file.

const std::filesystem::path kDefaultParams = std::filesystem::path(SHOAL_SOURCE_DIR) / "deploy/params/default.yaml";

TEST(ParamsFile, GivenTheShippedDefaultYaml_WhenLoaded_ThenItIsValid) {
  ASSERT_TRUE(std::filesystem::exists(kDefaultParams)) << kDefaultParams << " is missing (the default parameters every program loads)";
  EXPECT_NO_THROW(load_params(kDefaultParams));
}

TEST(ParamsFile, GivenTheShippedDefaultYaml_WhenLoaded_ThenItHoldsTheBuiltInDefaults) {
  ASSERT_TRUE(std::filesystem::exists(kDefaultParams)) << kDefaultParams << " is missing (the default parameters every program loads)";
  EXPECT_EQ(to_canonical_yaml(load_params(kDefaultParams)), to_canonical_yaml(AgentParams{}));
}

}  // namespace
}  // namespace shoal::agent
