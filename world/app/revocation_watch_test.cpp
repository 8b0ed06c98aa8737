#include "revocation_watch.hpp"

#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace shoal::world_app {
namespace {

namespace fs = std::filesystem;

/// Credentials of agents 1 and 2 made by the project's own script (openssl).
class RevocationWatchTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("shoal-revocation-watch-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    ASSERT_EQ(make(dir_), 0);
    ASSERT_EQ(make(dir_ / "other"), 0);  // a second Identity CA
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static int make(const fs::path& dir, const std::string& extra = "") {
    const std::string cmd = std::string(SHOAL_SOURCE_DIR) + "/deploy/security/make-credentials.sh 2 " + dir.string() +
                            " " + extra + " > /dev/null 2>&1";
    return std::system(cmd.c_str());
  }

  static RevocationWatch watch(const fs::path& crl) {
    return RevocationWatch(dir_ / "identity_ca.cert.pem", crl,
                           {dir_ / "agent_1" / "cert.pem", dir_ / "agent_2" / "cert.pem", std::nullopt},
                           std::chrono::seconds(0));
  }

  static std::string serial_of(const std::string& identity) {
    const fs::path out = dir_ / "serial.txt";
    const std::string cmd = "openssl x509 -noout -serial -in " + (dir_ / identity / "cert.pem").string() +
                            " | cut -d= -f2 > " + out.string();
    if (std::system(cmd.c_str()) != 0) return "";
    std::ifstream in(out);
    std::string s;
    in >> s;
    return s;
  }

  static inline fs::path dir_;
};

// GUID prefixes Fast DDS 2.9.1 gave the agents' participants in real secure
// runs (world log, "cmd writer ... is gone"): PKI-DH derives the first 6 bytes
// from the subject name, the rest differs per run.
constexpr std::array<std::uint8_t, 16> kAgent1Writer{0x98, 0x3f, 0x02, 0x0c, 0x6a, 0xa4, 0xf0, 0xc9,
                                                     0x6c, 0xd6, 0xb5, 0xf1, 0x00, 0x00, 0x01, 0x03};
constexpr std::array<std::uint8_t, 16> kAgent2Writer{0xde, 0xb1, 0x53, 0x52, 0x1b, 0x07, 0x34, 0x91,
                                                     0x61, 0x0f, 0xf6, 0xa6, 0x00, 0x00, 0x01, 0x03};

TEST_F(RevocationWatchTest, WriterGuidNamesTheSubjectItAuthenticatedWith) {
  auto w = watch(dir_ / "identity_ca.crl.pem");
  EXPECT_EQ(w.subject(0), "CN=agent_1,O=shoal");
  EXPECT_TRUE(w.writer_has_subject(0, kAgent1Writer));
  EXPECT_TRUE(w.writer_has_subject(1, kAgent2Writer));
  EXPECT_FALSE(w.writer_has_subject(0, kAgent2Writer)) << "agent 2's writer on agent 1's topic";
  EXPECT_FALSE(w.writer_has_subject(1, kAgent1Writer));
  std::array<std::uint8_t, 16> plain{};  // a participant without security: no derived bits
  plain[0] = 0x01;
  EXPECT_FALSE(w.writer_has_subject(0, plain));
  EXPECT_TRUE(w.writer_has_subject(2, plain)) << "no certificate known for robot 3: not checked";
}

TEST_F(RevocationWatchTest, ReportsARobotOnceWhenTheCrlBeginsToListIt) {
  const fs::path crl = dir_ / "watched.crl.pem";
  fs::copy_file(dir_ / "identity_ca.crl.pem", crl, fs::copy_options::overwrite_existing);
  auto w = watch(crl);
  EXPECT_TRUE(w.poll().empty()) << "the fresh CRL lists nobody";
  ASSERT_EQ(make(dir_, "--revoke agent_2"), 0);
  fs::copy_file(dir_ / "identity_ca.crl.pem", crl, fs::copy_options::overwrite_existing);
  fs::last_write_time(crl, fs::file_time_type::clock::now() + std::chrono::seconds(1));
  const auto fresh = w.poll();
  ASSERT_EQ(fresh.size(), 1u);
  EXPECT_EQ(fresh[0].index, 1u);
  EXPECT_EQ(fresh[0].subject, "CN=agent_2,O=shoal");
  EXPECT_EQ(fresh[0].serial, serial_of("agent_2"));
  fs::last_write_time(crl, fs::file_time_type::clock::now() + std::chrono::seconds(2));
  EXPECT_TRUE(w.poll().empty()) << "reported once";
}

TEST_F(RevocationWatchTest, IgnoresACrlOfAnotherCaAndAHalfWrittenOne) {
  const fs::path crl = dir_ / "foreign.crl.pem";
  ASSERT_EQ(make(dir_ / "other", "--revoke agent_1"), 0);  // same subjects, another CA
  fs::copy_file(dir_ / "other" / "identity_ca.crl.pem", crl, fs::copy_options::overwrite_existing);
  auto w = watch(crl);
  EXPECT_TRUE(w.poll().empty()) << "a CRL not signed by the Identity CA revokes nothing";
  std::ofstream(crl) << "-----BEGIN X509 CRL-----\nMIIB";
  fs::last_write_time(crl, fs::file_time_type::clock::now() + std::chrono::seconds(1));
  EXPECT_TRUE(w.poll().empty());
  // Our CA's CRL listing agent 1 by the other CA's serial does not revoke our agent 1 either.
  fs::copy_file(dir_ / "identity_ca.crl.pem", crl, fs::copy_options::overwrite_existing);
  fs::last_write_time(crl, fs::file_time_type::clock::now() + std::chrono::seconds(2));
  for (const auto& r : w.poll()) EXPECT_NE(r.index, 0u);
}

}  // namespace
}  // namespace shoal::world_app
