#pragma once
// Revocation while a run goes on. Fast DDS 2.9.1 reads the CRL once, when a
// participant is created, and has no call to drop an authenticated peer; so the
// world re-reads the CRL itself and stops serving a robot whose certificate it
// lists. The world knows the agents' certificates (public, in its credentials
// bundle under peers/), which map a revoked serial to the robot and subject.
//
// The identity a command's writer authenticated with is checked too: PKI-DH
// makes the first 47 bits of a secure participant's GUID prefix the SHA-256 of
// its certificate's subject name (DDS-Security 9.3.3; PKIDH.cpp,
// adjust_participant_key), so the writer GUID in every sample's info names the
// subject it authenticated as.

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace shoal::world_app {

/// A robot whose certificate the CRL now lists.
struct Revocation {
  std::size_t index = 0;  ///< robot index (scenario order)
  std::string subject;    ///< RFC 2253 subject of the revoked certificate
  std::string serial;     ///< its serial number, hex
};

class RevocationWatch {
 public:
  using Clock = std::chrono::steady_clock;

  /// `certificates[i]`: robot i's certificate (nullopt: not known, never revoked here).
  /// @throws std::runtime_error when the Identity CA or a named certificate cannot be read
  RevocationWatch(const std::filesystem::path& identity_ca, std::filesystem::path crl,
                  const std::vector<std::optional<std::filesystem::path>>& certificates,
                  Clock::duration poll_interval = std::chrono::milliseconds(200));
  ~RevocationWatch();
  RevocationWatch(const RevocationWatch&) = delete;
  RevocationWatch& operator=(const RevocationWatch&) = delete;

  /// Re-reads the CRL when its file changed (at most once per poll interval).
  /// A CRL that does not parse or is not signed by the Identity CA is ignored
  /// (logged) and read again once it changes. @return robots newly revoked
  std::vector<Revocation> poll();

  /// Whether a writer with this GUID prefix (the first 12 bytes of a GUID)
  /// authenticated with robot `index`'s subject. True when the subject is not known.
  bool writer_has_subject(std::size_t index, const std::array<std::uint8_t, 16>& writer_guid) const;

  /// Robot `index`'s subject, empty when its certificate is not known.
  const std::string& subject(std::size_t index) const;

  /// The 6 bytes PKI-DH puts at the start of the GUID prefix of a participant
  /// whose certificate has `subject_der_sha256` as the SHA-256 of its subject.
  static std::array<std::uint8_t, 6> guid_bits_of(const std::array<std::uint8_t, 32>& subject_der_sha256);

 private:
  struct Peer {
    std::string subject;
    std::string serial;
    std::array<std::uint8_t, 6> guid_bits{};
    bool known = false;
  };
  struct FileStamp {
    std::filesystem::file_time_type mtime{};
    std::uintmax_t size = 0;
    bool operator==(const FileStamp&) const = default;
  };

  std::vector<Peer> peers_;
  std::set<std::size_t> revoked_;
  std::filesystem::path crl_;
  std::optional<FileStamp> read_stamp_;  ///< the CRL file as last read successfully
  Clock::duration poll_interval_;
  Clock::time_point next_poll_{};
  void* ca_public_key_ = nullptr;  ///< EVP_PKEY of the Identity CA (no OpenSSL in this header)
};

}  // namespace shoal::world_app
