#include "revocation_watch.hpp"

#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <system_error>

#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <spdlog/spdlog.h>

namespace shoal::world_app {
namespace {

template <auto Free>
struct Deleter {
  template <class T>
  void operator()(T* p) const {
    Free(p);
  }
};
using X509Ptr = std::unique_ptr<X509, Deleter<X509_free>>;
using CrlPtr = std::unique_ptr<X509_CRL, Deleter<X509_CRL_free>>;
using BioPtr = std::unique_ptr<BIO, Deleter<BIO_free>>;

std::optional<std::string> read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), {});
}

X509Ptr load_certificate(const std::filesystem::path& file) {
  const auto text = read_text(file);
  if (!text) throw std::runtime_error(file.string() + ": cannot read the certificate");
  BioPtr in(BIO_new_mem_buf(text->data(), static_cast<int>(text->size())));
  X509Ptr cert(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
  if (!cert) throw std::runtime_error(file.string() + ": not a PEM certificate");
  return cert;
}

std::string subject_rfc2253(const X509* cert) {
  // The form Fast DDS compares with the permissions' subject names.
  BioPtr out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB);
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string serial_hex(const ASN1_INTEGER* serial) {
  BIGNUM* bn = ASN1_INTEGER_to_BN(serial, nullptr);
  char* hex = BN_bn2hex(bn);
  std::string s(hex);
  OPENSSL_free(hex);
  BN_free(bn);
  return s;
}

}  // namespace

std::array<std::uint8_t, 6> RevocationWatch::guid_bits_of(const std::array<std::uint8_t, 32>& md) {
  // A set first bit, then the first 47 bits of the hash (PKIDH.cpp, adjust_participant_key).
  std::array<std::uint8_t, 6> bits{};
  bits[0] = static_cast<std::uint8_t>(0x80 | (md[0] >> 1));
  for (std::size_t i = 1; i < bits.size(); ++i) {
    bits[i] = static_cast<std::uint8_t>((md[i - 1] << 7) | (md[i] >> 1));
  }
  return bits;
}

RevocationWatch::RevocationWatch(const std::filesystem::path& identity_ca, std::filesystem::path crl,
                                 const std::vector<std::optional<std::filesystem::path>>& certificates,
                                 Clock::duration poll_interval)
    : peers_(certificates.size()), crl_(std::move(crl)), poll_interval_(poll_interval) {
  const X509Ptr ca = load_certificate(identity_ca);
  ca_public_key_ = X509_get_pubkey(ca.get());
  if (!ca_public_key_) throw std::runtime_error(identity_ca.string() + ": no public key");
  for (std::size_t i = 0; i < certificates.size(); ++i) {
    if (!certificates[i]) continue;
    const X509Ptr cert = load_certificate(*certificates[i]);
    Peer& p = peers_[i];
    p.subject = subject_rfc2253(cert.get());
    p.serial = serial_hex(X509_get0_serialNumber(cert.get()));
    std::array<std::uint8_t, 32> md{};
    unsigned int length = 0;
    if (!X509_NAME_digest(X509_get_subject_name(cert.get()), EVP_sha256(), md.data(), &length) || length != md.size()) {
      throw std::runtime_error(certificates[i]->string() + ": cannot hash the subject name");
    }
    p.guid_bits = guid_bits_of(md);
    p.known = true;
  }
}

RevocationWatch::~RevocationWatch() { EVP_PKEY_free(static_cast<EVP_PKEY*>(ca_public_key_)); }

std::vector<Revocation> RevocationWatch::poll() {
  std::vector<Revocation> fresh;
  const auto now = Clock::now();
  if (now < next_poll_) return fresh;
  next_poll_ = now + poll_interval_;
  std::error_code ec;
  const FileStamp stamp{std::filesystem::last_write_time(crl_, ec), std::filesystem::file_size(crl_, ec)};
  if (ec || stamp == read_stamp_) return fresh;
  // A CRL rewritten in place can be read half-written: then it is read again.
  const auto text = read_text(crl_);
  if (!text) return fresh;
  BioPtr in(BIO_new_mem_buf(text->data(), static_cast<int>(text->size())));
  CrlPtr list(PEM_read_bio_X509_CRL(in.get(), nullptr, nullptr, nullptr));
  if (!list) {
    spdlog::warn("{}: not a PEM CRL (yet): revocations unchanged", crl_.string());
    return fresh;
  }
  if (X509_CRL_verify(list.get(), static_cast<EVP_PKEY*>(ca_public_key_)) != 1) {
    spdlog::warn("{}: not signed by the Identity CA: ignored, revocations unchanged", crl_.string());
    read_stamp_ = stamp;
    return fresh;
  }
  read_stamp_ = stamp;
  std::set<std::string> listed;
  const STACK_OF(X509_REVOKED)* revoked = X509_CRL_get_REVOKED(list.get());
  for (int k = 0; k < sk_X509_REVOKED_num(revoked); ++k) {
    listed.insert(serial_hex(X509_REVOKED_get0_serialNumber(sk_X509_REVOKED_value(revoked, k))));
  }
  for (std::size_t i = 0; i < peers_.size(); ++i) {
    // Revocation is permanent: a CRL that no longer lists a serial does not undo it.
    if (!peers_[i].known || revoked_.count(i) || !listed.count(peers_[i].serial)) continue;
    revoked_.insert(i);
    fresh.push_back({i, peers_[i].subject, peers_[i].serial});
  }
  return fresh;
}

bool RevocationWatch::writer_has_subject(std::size_t index, const std::array<std::uint8_t, 16>& writer) const {
  const Peer& p = peers_.at(index);
  if (!p.known) return true;
  for (std::size_t i = 0; i < p.guid_bits.size(); ++i) {
    if (writer[i] != p.guid_bits[i]) return false;
  }
  return true;
}

const std::string& RevocationWatch::subject(std::size_t index) const { return peers_.at(index).subject; }

}  // namespace shoal::world_app
