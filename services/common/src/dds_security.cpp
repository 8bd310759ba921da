#include "gaitdds/service/dds_security.hpp"

#include <openssl/bio.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <array>
#include <ctime>
#include <memory>
#include <regex>

#include "gaitdds/service/dds_session.hpp"

namespace gaitdds::service {
namespace {

namespace fs = std::filesystem;

template <auto Free>
struct Deleter {
  template <typename T>
  void operator()(T* p) const {
    Free(p);
  }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO_free_all>>;
using Certificate = std::unique_ptr<X509, Deleter<X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE_free>>;
using StoreContext = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX_free>>;
using SignedDocument = std::unique_ptr<PKCS7, Deleter<PKCS7_free>>;

[[noreturn]] void refuse(const fs::path& file, const std::string& why) {
  throw StartupError(file.string() + ": " + why);
}

Bio open_file(const fs::path& file) {
  std::error_code error;
  if (!fs::is_regular_file(file, error)) {
    refuse(file, error ? "cannot be read by this user: " + error.message()
                       : "DDS Security file not found (deploy/security/make-identities.sh makes it)");
  }
  Bio bio(BIO_new_file(file.c_str(), "rb"));
  if (!bio) {
    refuse(file, "cannot be read (permissions?)");
  }
  return bio;
}

Certificate read_certificate(const fs::path& file) {
  Bio bio = open_file(file);
  Certificate certificate(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!certificate) {
    refuse(file, "not a PEM X.509 certificate");
  }
  return certificate;
}

Store store_trusting(const fs::path& ca_file) {
  Store store(X509_STORE_new());
  Certificate ca = read_certificate(ca_file);
  if (!store || X509_STORE_add_cert(store.get(), ca.get()) != 1) {
    refuse(ca_file, "cannot be used as a CA certificate");
  }
  return store;
}

void check_issued_by(const fs::path& certificate_file, const fs::path& ca_file) {
  Store store = store_trusting(ca_file);
  Certificate certificate = read_certificate(certificate_file);
  StoreContext context(X509_STORE_CTX_new());
  if (!context || X509_STORE_CTX_init(context.get(), store.get(), certificate.get(), nullptr) != 1) {
    refuse(certificate_file, "cannot be verified (out of memory)");
  }
  if (X509_verify_cert(context.get()) != 1) {
    refuse(certificate_file, std::string("not accepted by the identity CA ") + ca_file.string() + ": " +
                                 X509_verify_cert_error_string(X509_STORE_CTX_get_error(context.get())));
  }
}

void check_key_matches(const fs::path& key_file, const fs::path& certificate_file) {
  Bio bio = open_file(key_file);
  Key key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
  if (!key) {
    refuse(key_file, "not a PEM private key (or one protected by a passphrase)");
  }
  Certificate certificate = read_certificate(certificate_file);
  if (X509_check_private_key(certificate.get(), key.get()) != 1) {
    refuse(key_file, "is not the key of " + certificate_file.string());
  }
}

// "2027-12-15T06:02:24" (UTC) as seconds since the epoch; -1 if unreadable.
std::time_t parse_utc(const std::string& text) {
  std::tm tm{};
  if (::strptime(text.c_str(), "%Y-%m-%dT%H:%M:%S", &tm) == nullptr) {
    return -1;
  }
  return ::timegm(&tm);
}

// The signed XML of a governance or permissions document, once verified as
// Fast DDS does: a signer certificate that chains to the permissions CA.
std::string verified_content(const fs::path& document_file, const fs::path& ca_file) {
  Store store = store_trusting(ca_file);
  Bio bio = open_file(document_file);
  BIO* content_raw = nullptr;
  SignedDocument document(SMIME_read_PKCS7(bio.get(), &content_raw));
  Bio content(content_raw);
  if (!document) {
    refuse(document_file, "not an S/MIME signed document (openssl smime -sign)");
  }
  Bio verified(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(document.get(), nullptr, store.get(), content.get(), verified.get(), PKCS7_TEXT) != 1) {
    refuse(document_file, "signature not valid for the permissions CA " + ca_file.string() +
                              " (signed by another CA, or edited after signing)");
  }
  char* data = nullptr;
  const long size = BIO_get_mem_data(verified.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

void check_permissions_validity(const fs::path& permissions_file, const std::string& xml) {
  static const std::regex not_after(R"(<not_after>\s*([^<\s]+)\s*</not_after>)");
  std::smatch match;
  if (!std::regex_search(xml, match, not_after)) {
    return;  // Fast DDS judges a grant without a validity
  }
  const std::time_t end = parse_utc(match[1].str());
  if (end < 0) {
    refuse(permissions_file, "validity not_after '" + match[1].str() + "' is not a date");
  }
  if (end < std::time(nullptr)) {
    refuse(permissions_file, "permissions expired at " + match[1].str() + " UTC");
  }
}

// Fast DDS takes the path after exactly "file://".
std::string file_url(const fs::path& file) { return "file://" + fs::absolute(file).string(); }

}  // namespace

SecurityFiles SecurityFiles::in(const fs::path& dir, const std::string& role) {
  return {.identity_ca = dir / "identity_ca.pem",
          .identity_certificate = dir / role / "identity.pem",
          .private_key = dir / role / "identity.key",
          .permissions_ca = dir / "permissions_ca.pem",
          .governance = dir / "governance.p7s",
          .permissions = dir / role / "permissions.p7s"};
}

void check_security_files(const SecurityFiles& files) {
  check_issued_by(files.identity_certificate, files.identity_ca);
  check_key_matches(files.private_key, files.identity_certificate);
  (void)verified_content(files.governance, files.permissions_ca);
  check_permissions_validity(files.permissions, verified_content(files.permissions, files.permissions_ca));
}

bool has_security_plugins(const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  static constexpr std::array kPlugins = {"dds.sec.auth.plugin", "dds.sec.access.plugin", "dds.sec.crypto.plugin"};
  for (const char* plugin : kPlugins) {
    if (eprosima::fastrtps::rtps::PropertyPolicyHelper::find_property(qos.properties(), plugin) == nullptr) {
      return false;
    }
  }
  return true;
}

void add_security_files(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& files) {
  auto& properties = qos.properties().properties();
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  properties.emplace_back(auth + "identity_ca", file_url(files.identity_ca));
  properties.emplace_back(auth + "identity_certificate", file_url(files.identity_certificate));
  properties.emplace_back(auth + "private_key", file_url(files.private_key));
  properties.emplace_back(access + "permissions_ca", file_url(files.permissions_ca));
  properties.emplace_back(access + "governance", file_url(files.governance));
  properties.emplace_back(access + "permissions", file_url(files.permissions));
}

}  // namespace gaitdds::service
