#include "shoal/security/security_diagnosis.hpp"

#include <openssl/bio.h>
#include <openssl/core_names.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>
#include <tinyxml2.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>

namespace shoal::security {
namespace {

namespace fs = std::filesystem;

template <auto Free>
struct Deleter {
  template <typename T>
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO_free_all>>;
using Cert = std::unique_ptr<X509, Deleter<X509_free>>;
using Crl = std::unique_ptr<X509_CRL, Deleter<X509_CRL_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE_free>>;
using StoreCtx = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7_free>>;

std::string drain_openssl_errors() {
  std::string text;
  while (const unsigned long code = ERR_get_error()) {
    char buf[256];
    ERR_error_string_n(code, buf, sizeof buf);
    if (!text.empty()) text += "; ";
    text += buf;
  }
  return text;
}

std::string bio_text(BIO* bio) {
  BUF_MEM* mem = nullptr;
  BIO_get_mem_ptr(bio, &mem);
  return mem == nullptr ? std::string{} : std::string(mem->data, mem->length);
}

std::string name_rfc2253(const X509_NAME* name) {
  Bio out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), name, 0, XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB);
  return bio_text(out.get());
}

std::string subject_of(const X509* cert) { return name_rfc2253(X509_get_subject_name(cert)); }

std::string asn1_time_text(const ASN1_TIME* t) {
  Bio out(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(out.get(), t);
  return bio_text(out.get());
}

std::optional<std::string> read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<Cert> read_certificates(const std::string& pem) {
  std::vector<Cert> certs;
  Bio in(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
  while (X509* cert = PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr)) certs.emplace_back(cert);
  ERR_clear_error();  // the read that ends the loop always "fails"
  return certs;
}

int refuse_password(char*, int, int, void*) { return 0; }  // never prompt on a terminal

// The RDNs of an RFC 2253 string, whitespace around ',' and '=' removed, in order.
std::vector<std::string> rdns(const std::string& dn) {
  std::vector<std::string> parts;
  std::string cur;
  bool escaped = false;
  for (const char c : dn) {
    if (escaped) { cur += c; escaped = false; continue; }
    if (c == '\\') { cur += c; escaped = true; continue; }
    if (c == ',' || c == '+') { parts.push_back(cur); cur.clear(); continue; }
    cur += c;
  }
  parts.push_back(cur);
  for (auto& p : parts) {
    const auto eq = p.find('=');
    auto trim = [](std::string s) {
      const auto b = s.find_first_not_of(" \t\r\n");
      const auto e = s.find_last_not_of(" \t\r\n");
      return b == std::string::npos ? std::string{} : s.substr(b, e - b + 1);
    };
    p = eq == std::string::npos ? trim(p) : trim(p.substr(0, eq)) + "=" + trim(p.substr(eq + 1));
  }
  return parts;
}

std::time_t to_time_t(std::chrono::system_clock::time_point t) { return std::chrono::system_clock::to_time_t(t); }

// "2026-12-12T08:42:10" (UTC, optional suffix ignored) -> time_t.
std::optional<std::time_t> parse_xml_time(const char* text) {
  if (text == nullptr) return std::nullopt;
  std::tm tm{};
  std::istringstream in(text);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  if (in.fail()) return std::nullopt;
  return timegm(&tm);
}

std::string time_text(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::ostringstream out;
  out << std::put_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return out.str();
}

// Does a <domains> element (children <id>n</id> or <id_range><min/><max/></id_range>) hold domain?
bool domains_hold(const tinyxml2::XMLElement* domains, std::uint32_t domain) {
  if (domains == nullptr) return false;
  for (auto* e = domains->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "id") {
      if (e->UnsignedText(~0U) == domain) return true;
    } else if (tag == "id_range") {
      const auto* lo = e->FirstChildElement("min");
      const auto* hi = e->FirstChildElement("max");
      const unsigned min = lo != nullptr ? lo->UnsignedText(0) : 0;
      const unsigned max = hi != nullptr ? hi->UnsignedText(~0U) : ~0U;
      if (domain >= min && domain <= max) return true;
    }
  }
  return false;
}

class Diagnosis {
 public:
  Diagnosis(const SecurityFiles& files, std::uint32_t domain, std::chrono::system_clock::time_point now)
      : files_(files), domain_(domain), now_(to_time_t(now)) {}

  std::vector<Finding> run() {
    check_identity();
    check_documents();
    return std::move(findings_);
  }

 private:
  void add(const fs::path& file, std::string cause, std::string remedy) {
    findings_.push_back({file.string(), std::move(cause), std::move(remedy)});
  }

  std::optional<std::string> load(const fs::path& path, const char* what) {
    auto text = read_file(path);
    if (!text) {
      add(path, std::string("missing or unreadable ") + what,
          "check the path (the file:// URI must name an existing file readable by this user); "
          "deploy/security/make-credentials.sh N DIR makes every file");
    }
    return text;
  }

  std::optional<Cert> load_one_certificate(const fs::path& path, const char* what) {
    const auto text = load(path, what);
    if (!text) return std::nullopt;
    auto certs = read_certificates(*text);
    if (certs.empty()) {
      add(path, std::string(what) + " is not a PEM certificate", "use the PEM file make-credentials.sh wrote");
      return std::nullopt;
    }
    return std::move(certs.front());
  }

  void check_validity(const X509* cert, const fs::path& path, const char* what) {
    if (X509_cmp_time(X509_get0_notAfter(cert), &now_) < 0) {
      add(path, std::string(what) + " expired on " + asn1_time_text(X509_get0_notAfter(cert)),
          "issue a new one (make-credentials.sh --force, or a longer --days)");
    }
    if (X509_cmp_time(X509_get0_notBefore(cert), &now_) > 0) {
      add(path, std::string(what) + " is not valid before " + asn1_time_text(X509_get0_notBefore(cert)),
          "check this host's clock (date -u); certificates start at the moment they were issued");
    }
  }

  void check_key_type(const EVP_PKEY* key) {
    const int type = EVP_PKEY_get_base_id(key);
    if (type == EVP_PKEY_EC) {
      char group[64] = {};
      std::size_t len = 0;
      if (EVP_PKEY_get_utf8_string_param(key, OSSL_PKEY_PARAM_GROUP_NAME, group, sizeof group, &len) == 1 &&
          std::string(group) != "prime256v1" && std::string(group) != "P-256") {
        add(files_.private_key, std::string("EC key on curve ") + group + ": the builtin PKI-DH plugin takes P-256 only",
            "make keys with -pkeyopt ec_paramgen_curve:prime256v1");
      }
    } else if (type == EVP_PKEY_RSA) {
      if (EVP_PKEY_get_bits(key) != 2048) {
        add(files_.private_key, "RSA key of " + std::to_string(EVP_PKEY_get_bits(key)) +
                                    " bits: the builtin PKI-DH plugin takes RSA-2048 or EC P-256",
            "make a P-256 key (make-credentials.sh does)");
      }
    } else {
      add(files_.private_key, "key type is neither EC P-256 nor RSA-2048", "make a P-256 key (make-credentials.sh does)");
    }
  }

  void check_identity() {
    const auto ca_text = load(files_.identity_ca, "Identity CA certificate");
    const auto cert = load_one_certificate(files_.identity_certificate, "identity certificate");
    std::vector<Cert> cas;
    if (ca_text) {
      cas = read_certificates(*ca_text);
      if (cas.empty()) add(files_.identity_ca, "Identity CA file holds no PEM certificate", "use identity_ca.cert.pem");
    }
    for (const auto& ca : cas) check_validity(ca.get(), files_.identity_ca, "Identity CA certificate");

    if (const auto key_text = load(files_.private_key, "private key")) {
      Bio in(BIO_new_mem_buf(key_text->data(), static_cast<int>(key_text->size())));
      Key key(PEM_read_bio_PrivateKey(in.get(), nullptr, refuse_password, nullptr));
      if (!key) {
        add(files_.private_key, "private key cannot be read (" + drain_openssl_errors() + ")",
            "use an unencrypted PEM key, or set dds.sec.auth.builtin.PKI-DH.password");
      } else {
        check_key_type(key.get());
        if (cert && X509_check_private_key(cert->get(), key.get()) != 1) {
          ERR_clear_error();
          add(files_.private_key, "private key does not belong to " + files_.identity_certificate.string(),
              "give the key.pem from the same identity directory as cert.pem");
        }
      }
    }

    std::optional<Crl> crl;
    if (files_.identity_crl) {
      if (const auto crl_text = load(*files_.identity_crl, "CRL")) {
        Bio in(BIO_new_mem_buf(crl_text->data(), static_cast<int>(crl_text->size())));
        Crl parsed(PEM_read_bio_X509_CRL(in.get(), nullptr, nullptr, nullptr));
        if (!parsed) {
          add(*files_.identity_crl, "CRL is not a PEM CRL", "use identity_ca.crl.pem from make-credentials.sh");
        } else {
          const ASN1_TIME* next = X509_CRL_get0_nextUpdate(parsed.get());
          if (next != nullptr && X509_cmp_time(next, &now_) < 0) {
            add(*files_.identity_crl, "CRL expired on " + asn1_time_text(next) + ": every identity check fails",
                "re-run make-credentials.sh (it issues a fresh CRL)");
          }
          crl = std::move(parsed);
        }
      }
    }

    if (!cert) return;
    check_validity(cert->get(), files_.identity_certificate, "identity certificate");
    if ((X509_get_extension_flags(cert->get()) & EXFLAG_CA) != 0) {
      add(files_.identity_certificate, "identity certificate is a CA certificate (CA:true)",
          "identities must be CA:false; issue it with make-credentials.sh");
    }
    if (cas.empty()) return;

    Store store(X509_STORE_new());
    for (const auto& ca : cas) X509_STORE_add_cert(store.get(), ca.get());
    if (crl) {
      X509_STORE_add_crl(store.get(), crl->get());
      X509_STORE_set_flags(store.get(), X509_V_FLAG_CRL_CHECK);
    }
    StoreCtx ctx(X509_STORE_CTX_new());
    X509_STORE_CTX_init(ctx.get(), store.get(), cert->get(), nullptr);
    X509_STORE_CTX_set_time(ctx.get(), 0, now_);
    if (X509_verify_cert(ctx.get()) == 1) return;
    const int err = X509_STORE_CTX_get_error(ctx.get());
    ERR_clear_error();
    const std::string subject = subject_of(cert->get());
    switch (err) {
      case X509_V_ERR_CERT_REVOKED:
        add(files_.identity_certificate, "identity '" + subject + "' is revoked in the CRL",
            "this identity is retired; issue a new one under another name");
        break;
      case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY:
      case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT:
      case X509_V_ERR_CERT_SIGNATURE_FAILURE:
      case X509_V_ERR_DEPTH_ZERO_SELF_SIGNED_CERT:
        add(files_.identity_certificate,
            "identity certificate, issuer '" + name_rfc2253(X509_get_issuer_name(cert->get())) +
                "', was not issued by the Identity CA '" + subject_of(cas.front().get()) + "'",
            "use the identity_ca.cert.pem of the directory the certificate came from");
        break;
      case X509_V_ERR_CERT_HAS_EXPIRED:
      case X509_V_ERR_CERT_NOT_YET_VALID:
        break;  // reported by check_validity
      case X509_V_ERR_UNABLE_TO_GET_CRL:
        add(files_.identity_crl ? *files_.identity_crl : fs::path{}, "the CRL is not from the Identity CA",
            "use identity_ca.crl.pem from the same credentials directory");
        break;
      case X509_V_ERR_CRL_HAS_EXPIRED:
        break;  // reported above
      default:
        add(files_.identity_certificate,
            std::string("identity certificate does not verify: ") + X509_verify_cert_error_string(err),
            "re-issue it with make-credentials.sh");
    }
  }

  // Verifies an S/MIME document against the Permissions CA; returns its XML content when readable.
  std::optional<std::string> check_signed(const fs::path& path, const char* what, const std::vector<Cert>& cas) {
    const auto text = load(path, what);
    if (!text) return std::nullopt;
    const auto first = text->find_first_not_of(" \t\r\n");
    if (first != std::string::npos && (*text)[first] == '<') {
      add(path, std::string(what) + " is plain XML, not S/MIME-signed",
          "sign it with the Permissions CA: openssl smime -sign -text -in X.xml -out X.p7s "
          "-signer permissions_ca.cert.pem -inkey permissions_ca.key.pem");
      return *text;
    }
    auto verify = [&](Store* store, int flags, std::string* content) {
      Bio in(BIO_new_mem_buf(text->data(), static_cast<int>(text->size())));
      BIO* raw_indata = nullptr;
      Pkcs7 p7(SMIME_read_PKCS7(in.get(), &raw_indata));
      Bio indata(raw_indata);
      if (!p7) return -1;
      Bio out(BIO_new(BIO_s_mem()));
      const int ok = PKCS7_verify(p7.get(), nullptr, store != nullptr ? store->get() : nullptr, indata.get(),
                                  out.get(), flags);
      if (content != nullptr) *content = bio_text(out.get());
      if (ok != 1 && store != nullptr) {
        // Name the signer: that is what an operator needs to see.
        if (STACK_OF(X509)* signers = PKCS7_get0_signers(p7.get(), nullptr, 0)) {
          if (sk_X509_num(signers) > 0) signer_ = subject_of(sk_X509_value(signers, 0));
          sk_X509_free(signers);
        }
      }
      ERR_clear_error();
      return ok == 1 ? 1 : 0;
    };
    std::string content;
    int text_flag = PKCS7_TEXT;  // the plugin verifies with PKCS7_TEXT: content must be text/plain MIME
    if (verify(nullptr, PKCS7_NOVERIFY | PKCS7_NOSIGS | PKCS7_TEXT, &content) < 0) {
      add(path, std::string(what) + " is not an S/MIME document", "sign it with openssl smime -sign -text");
      return std::nullopt;
    }
    if (content.empty()) {
      text_flag = 0;
      verify(nullptr, PKCS7_NOVERIFY | PKCS7_NOSIGS, &content);
      add(path, std::string(what) + " was signed without -text (no text/plain MIME header)",
          "sign with openssl smime -sign -text");
    }
    if (cas.empty()) return content;
    Store store(X509_STORE_new());
    for (const auto& ca : cas) X509_STORE_add_cert(store.get(), ca.get());
    signer_.clear();
    if (verify(&store, text_flag, nullptr) != 1) {
      add(path,
          std::string(what) + " is not signed by the Permissions CA '" + subject_of(cas.front().get()) + "'" +
              (signer_.empty() ? std::string{} : " (signer: '" + signer_ + "')"),
          "sign it with the Permissions CA of this deployment; a document signed by any other key or by a CA "
          "that merely has the same name is refused");
    }
    return content;
  }

  void check_permissions_content(const std::string& xml) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
      add(files_.permissions, std::string("permissions XML does not parse: ") + doc.ErrorStr(),
          "regenerate it with make-credentials.sh");
      return;
    }
    const auto cert = [&]() -> std::optional<Cert> {
      const auto text = read_file(files_.identity_certificate);
      if (!text) return std::nullopt;
      auto certs = read_certificates(*text);
      if (certs.empty()) return std::nullopt;
      return std::move(certs.front());
    }();
    const auto* perms = doc.RootElement() != nullptr ? doc.RootElement()->FirstChildElement("permissions") : nullptr;
    if (perms == nullptr) {
      add(files_.permissions, "permissions document has no <dds><permissions> element", "regenerate it");
      return;
    }
    const std::string subject = cert ? subject_of(cert->get()) : std::string{};
    const auto want = rdns(subject);
    auto sorted = [](std::vector<std::string> v) { std::sort(v.begin(), v.end()); return v; };
    std::vector<std::string> seen;
    const tinyxml2::XMLElement* grant = nullptr;
    for (auto* g = perms->FirstChildElement("grant"); g != nullptr; g = g->NextSiblingElement("grant")) {
      const auto* sn = g->FirstChildElement("subject_name");
      const std::string text = sn != nullptr && sn->GetText() != nullptr ? sn->GetText() : "";
      seen.push_back(text);
      if (cert && rdns(text) == want) grant = g;
    }
    if (!cert) return;
    if (grant == nullptr) {
      const auto order_only = std::find_if(seen.begin(), seen.end(), [&](const std::string& s) {
        return sorted(rdns(s)) == sorted(want);
      });
      if (order_only != seen.end()) {
        add(files_.permissions,
            "wrong subject order: permissions say '" + *order_only + "', the certificate's RFC 2253 name is '" +
                subject + "' (most specific first)",
            "write <subject_name>" + subject + "</subject_name>");
      } else {
        add(files_.permissions,
            "no grant for the certificate's subject '" + subject + "' (grants: " +
                (seen.empty() ? std::string("none") : seen.front()) + (seen.size() > 1 ? ", ..." : "") + ")",
            "give the permissions.p7s of the same identity directory as cert.pem");
      }
      return;
    }
    if (const auto* validity = grant->FirstChildElement("validity")) {
      const auto* nb = validity->FirstChildElement("not_before");
      const auto* na = validity->FirstChildElement("not_after");
      const auto not_before = parse_xml_time(nb != nullptr ? nb->GetText() : nullptr);
      const auto not_after = parse_xml_time(na != nullptr ? na->GetText() : nullptr);
      if (!not_before || !not_after) {
        add(files_.permissions, "grant validity dates do not parse (want YYYY-MM-DDTHH:MM:SS)", "regenerate it");
      } else if (now_ < *not_before) {
        add(files_.permissions, "permissions are not valid before " + time_text(*not_before),
            "check this host's clock (date -u)");
      } else if (now_ > *not_after) {
        add(files_.permissions, "permissions expired on " + time_text(*not_after),
            "re-sign them with a later <not_after> (make-credentials.sh --force --days D)");
      }
    } else {
      add(files_.permissions, "grant has no <validity>", "regenerate it with make-credentials.sh");
    }
    bool domain_allowed = false;
    for (auto* rule = grant->FirstChildElement("allow_rule"); rule != nullptr;
         rule = rule->NextSiblingElement("allow_rule")) {
      domain_allowed = domain_allowed || domains_hold(rule->FirstChildElement("domains"), domain_);
    }
    if (!domain_allowed) {
      add(files_.permissions, "no allow_rule of the grant covers domain " + std::to_string(domain_),
          "use a domain id the permissions allow (make-credentials.sh grants 0..232)");
    }
  }

  void check_governance_content(const std::string& xml) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
      add(files_.governance, std::string("governance XML does not parse: ") + doc.ErrorStr(), "regenerate it");
      return;
    }
    const auto* rules = doc.RootElement() != nullptr ? doc.RootElement()->FirstChildElement("domain_access_rules") : nullptr;
    bool covered = false;
    for (auto* r = rules != nullptr ? rules->FirstChildElement("domain_rule") : nullptr; r != nullptr;
         r = r->NextSiblingElement("domain_rule")) {
      covered = covered || domains_hold(r->FirstChildElement("domains"), domain_);
    }
    if (!covered) {
      add(files_.governance, "no domain_rule of the governance covers domain " + std::to_string(domain_),
          "use a domain id the governance covers (make-credentials.sh covers 0..232)");
    }
  }

  void check_documents() {
    std::vector<Cert> cas;
    if (const auto text = load(files_.permissions_ca, "Permissions CA certificate")) {
      cas = read_certificates(*text);
      if (cas.empty()) add(files_.permissions_ca, "Permissions CA file holds no PEM certificate", "use permissions_ca.cert.pem");
    }
    for (const auto& ca : cas) check_validity(ca.get(), files_.permissions_ca, "Permissions CA certificate");
    if (const auto id_text = read_file(files_.identity_ca); id_text && !cas.empty()) {
      for (const auto& id_ca : read_certificates(*id_text)) {
        if (X509_cmp(id_ca.get(), cas.front().get()) == 0) {
          add(files_.permissions_ca,
              "the Identity CA is also the Permissions CA: with Fast DDS 2.9.1 (CVE-2023-24010 unfixed) any "
              "identity could sign its own permissions",
              "use a separate Permissions CA that never issues identities (make-credentials.sh does)");
        }
      }
    }
    if (const auto gov = check_signed(files_.governance, "governance", cas)) check_governance_content(*gov);
    if (const auto perm = check_signed(files_.permissions, "permissions", cas)) check_permissions_content(*perm);
  }

  const SecurityFiles& files_;
  std::uint32_t domain_;
  std::time_t now_;
  std::string signer_;
  std::vector<Finding> findings_;
};

}  // namespace

std::vector<Finding> diagnose_security_files(const SecurityFiles& files, std::uint32_t domain_id,
                                             std::chrono::system_clock::time_point now) {
  return Diagnosis(files, domain_id, now).run();
}

std::string format_findings(const std::vector<Finding>& findings) {
  if (findings.empty()) {
    return "the security files look consistent (files present, chain, validity, signatures, subject, domain); "
           "see Fast DDS's [SECURITY] log lines above for the refusal";
  }
  std::string text;
  for (const auto& f : findings) {
    if (!text.empty()) text += '\n';
    text += "likely cause: " + f.cause + (f.file.empty() ? "" : " [" + f.file + "]") + "; fix: " + f.remedy;
  }
  return text;
}

}  // namespace shoal::security
