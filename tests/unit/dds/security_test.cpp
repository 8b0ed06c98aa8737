// --secure: participant names map to credential identities, and a complete
// credentials directory becomes the Fast DDS 2.9.1 dds.sec.* properties.

#include "shoal/dds/security.hpp"

#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "shoal/dds/dds_error.hpp"

namespace shoal::dds {
namespace {

class CredentialsDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("shoal-security-test-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    for (const char* f : {"identity_ca.cert.pem", "permissions_ca.cert.pem", "governance.p7s", "agent_3/cert.pem",
                          "agent_3/key.pem", "agent_3/permissions.p7s"}) {
      touch(dir_ / f);
    }
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  static void touch(const std::filesystem::path& p) {
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << "x";
  }
  std::map<std::string, std::string> properties(const std::string& participant) {
    std::map<std::string, std::string> out;
    for (auto& [k, v] : security_properties(SecurityOptions{dir_}, participant)) out[k] = v;
    return out;
  }
  std::filesystem::path dir_;
};

TEST(SecurityIdentity, GivenTheShoalParticipantNamesThenEachHasItsIdentity) {
  EXPECT_EQ(security_identity("shoal-world"), "world");
  EXPECT_EQ(security_identity("shoal-observer"), "observer");
  EXPECT_EQ(security_identity("shoal-agent-12"), "agent_12");
  EXPECT_THROW(security_identity("shoal-agent-"), DdsError);
  EXPECT_THROW(security_identity("shoal-agent-1x"), DdsError);
  EXPECT_THROW(security_identity("shoal-audit"), DdsError);
}

TEST(SecurityProperties, GivenSecurityOffThenThereAreNoProperties) {
  EXPECT_TRUE(security_properties(SecurityOptions{}, "shoal-world").empty());
}

TEST_F(CredentialsDir, GivenACompleteDirectoryThenEveryPluginIsConfiguredWithAbsoluteUris) {
  const auto p = properties("shoal-agent-3");
  EXPECT_EQ(p.at("dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(p.at("dds.sec.access.plugin"), "builtin.Access-Permissions");
  EXPECT_EQ(p.at("dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  EXPECT_EQ(p.at("dds.sec.auth.builtin.PKI-DH.identity_certificate"), "file://" + (dir_ / "agent_3/cert.pem").string());
  EXPECT_EQ(p.at("dds.sec.access.builtin.Access-Permissions.permissions"),
            "file://" + (dir_ / "agent_3/permissions.p7s").string());
  EXPECT_EQ(p.at("dds.sec.access.builtin.Access-Permissions.governance"), "file://" + (dir_ / "governance.p7s").string());
  EXPECT_FALSE(p.contains("dds.sec.auth.builtin.PKI-DH.identity_crl"));
}

TEST_F(CredentialsDir, GivenARevocationListThenItIsUsed) {
  touch(dir_ / "identity_ca.crl.pem");
  EXPECT_EQ(properties("shoal-agent-3").at("dds.sec.auth.builtin.PKI-DH.identity_crl"),
            "file://" + (dir_ / "identity_ca.crl.pem").string());
}

TEST_F(CredentialsDir, GivenAnIdentityWithoutFilesThenSecurityRefusesToStart) {
  EXPECT_THROW(properties("shoal-agent-4"), DdsError);
  std::filesystem::remove(dir_ / "governance.p7s");
  EXPECT_THROW(properties("shoal-agent-3"), DdsError);
}

TEST(PluginProperties, GivenNoAccessControlThenOnlyAuthenticationAndCryptoAreConfigured) {
  security::SecurityFiles files = security::files_for_identity("/creds", "agent_1");
  files.identity_crl.reset();
  std::map<std::string, std::string> p;
  for (auto& [k, v] : plugin_properties(files, /*access_control=*/false)) p[k] = v;
  EXPECT_EQ(p.at("dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(p.at("dds.sec.auth.builtin.PKI-DH.private_key"), "file:///creds/agent_1/key.pem");
  EXPECT_EQ(p.at("dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  EXPECT_FALSE(p.contains("dds.sec.access.plugin"));
  EXPECT_FALSE(p.contains("dds.sec.access.builtin.Access-Permissions.permissions"));
  EXPECT_FALSE(p.contains("dds.sec.auth.builtin.PKI-DH.identity_crl"));
}

TEST(PluginProperties, GivenACrlThenItAndTheAccessControlPluginAreConfigured) {
  security::SecurityFiles files = security::files_for_identity("/creds", "agent_1");
  files.identity_crl = "/creds/identity_ca.crl.pem";
  std::map<std::string, std::string> p;
  for (auto& [k, v] : plugin_properties(files)) p[k] = v;
  EXPECT_EQ(p.at("dds.sec.auth.builtin.PKI-DH.identity_crl"), "file:///creds/identity_ca.crl.pem");
  EXPECT_EQ(p.at("dds.sec.access.plugin"), "builtin.Access-Permissions");
}

}  // namespace
}  // namespace shoal::dds
