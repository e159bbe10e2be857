#include "launcher/security/pki.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>

namespace antsar::security {
namespace {

template <class T, void (*F)(T*)>
struct Deleter {
  void operator()(T* p) const { F(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

// OpenSSL's newest error, as text ("" if none), and the queue cleared.
std::string ssl_reason() {
  const unsigned long e = ERR_peek_last_error();
  ERR_clear_error();
  if (e == 0) return "";
  const char* r = ERR_reason_error_string(e);
  return r ? r : "unknown OpenSSL error";
}

[[noreturn]] void fail(const std::string& what, const std::string& why) {
  const std::string ssl = ssl_reason();
  throw PkiError(what + ": " + why + (ssl.empty() ? "" : " (" + ssl + ")"));
}

Bio memory_of(const std::string& s) { return Bio(BIO_new_mem_buf(s.data(), static_cast<int>(s.size()))); }

std::string text_of(BIO* b) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(b, &data);
  return std::string(data, static_cast<size_t>(n));
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PkiError(path + ": cannot be read");
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

Cert cert_from(const std::string& pem, const std::string& what) {
  Bio b = memory_of(pem);
  Cert c(PEM_read_bio_X509(b.get(), nullptr, nullptr, nullptr));
  if (!c) fail(what, "not a PEM certificate");
  return c;
}

Key key_from(const std::string& pem, const std::string& what) {
  Bio b = memory_of(pem);
  Key k(PEM_read_bio_PrivateKey(b.get(), nullptr, nullptr, nullptr));
  if (!k) fail(what, "not a PEM private key (or it has a passphrase)");
  return k;
}

std::string pem_of(X509* c) {
  Bio b(BIO_new(BIO_s_mem()));
  PEM_write_bio_X509(b.get(), c);
  return text_of(b.get());
}

std::string pem_of(EVP_PKEY* k) {
  Bio b(BIO_new(BIO_s_mem()));
  PEM_write_bio_PrivateKey(b.get(), k, nullptr, nullptr, 0, nullptr, nullptr);
  return text_of(b.get());
}

Key new_key() {
  Key k(EVP_EC_gen("prime256v1"));
  if (!k) fail("key", "EC key generation failed");
  return k;
}

void add_extension(X509* c, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, c, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (!ext) fail("certificate", std::string("cannot make extension ") + value);
  X509_add_ext(c, ext, -1);
  X509_EXTENSION_free(ext);
}

// A serial no two certificates of one CA share in practice.
int64_t next_serial() {
  static int64_t n = 0;
  return (static_cast<int64_t>(std::time(nullptr)) << 16) + (++n & 0xFFFF);
}

Cert new_cert(const std::string& common_name, Validity v, EVP_PKEY* subject_key) {
  Cert c(X509_new());
  X509_set_version(c.get(), 2);
  ASN1_INTEGER_set_int64(X509_get_serialNumber(c.get()), next_serial());
  time_t nb = static_cast<time_t>(v.not_before), na = static_cast<time_t>(v.not_after);
  X509_time_adj_ex(X509_getm_notBefore(c.get()), 0, 0, &nb);
  X509_time_adj_ex(X509_getm_notAfter(c.get()), 0, 0, &na);
  X509_set_pubkey(c.get(), subject_key);
  X509_NAME* name = X509_get_subject_name(c.get());
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8, reinterpret_cast<const unsigned char*>(common_name.c_str()),
                             -1, -1, 0);
  X509_NAME_add_entry_by_txt(name, "O", MBSTRING_UTF8, reinterpret_cast<const unsigned char*>("antsar"), -1, -1, 0);
  return c;
}

Credential issue(const Credential& ca, const std::string& common_name, Validity v, EVP_PKEY* subject_key,
                 const std::string& key_pem) {
  Cert ca_cert = cert_from(ca.cert_pem, "CA certificate");
  Key ca_key = key_from(ca.key_pem, "CA key");
  Cert c = new_cert(common_name, v, subject_key);
  X509_set_issuer_name(c.get(), X509_get_subject_name(ca_cert.get()));
  add_extension(c.get(), ca_cert.get(), NID_basic_constraints, "critical,CA:FALSE");
  add_extension(c.get(), ca_cert.get(), NID_key_usage, "critical,digitalSignature,keyAgreement");
  if (X509_sign(c.get(), ca_key.get(), EVP_sha256()) == 0) fail(common_name, "signing failed");
  return {pem_of(c.get()), key_pem};
}

std::string when(const ASN1_TIME* t) {
  Bio b(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(b.get(), t);
  return text_of(b.get());
}

}  // namespace

Validity validity_for_days(int days, int64_t now) { return {now - 3600, now + int64_t{days} * 86400}; }

Credential make_ca(const std::string& common_name, Validity v) {
  Key k = new_key();
  Cert c = new_cert(common_name, v, k.get());
  X509_set_issuer_name(c.get(), X509_get_subject_name(c.get()));
  add_extension(c.get(), c.get(), NID_basic_constraints, "critical,CA:TRUE");
  add_extension(c.get(), c.get(), NID_key_usage, "critical,keyCertSign,cRLSign,digitalSignature");
  add_extension(c.get(), c.get(), NID_subject_key_identifier, "hash");
  if (X509_sign(c.get(), k.get(), EVP_sha256()) == 0) fail(common_name, "self-signing failed");
  return {pem_of(c.get()), pem_of(k.get())};
}

Credential make_identity(const Credential& ca, const std::string& common_name, Validity v) {
  Key k = new_key();
  return issue(ca, common_name, v, k.get(), pem_of(k.get()));
}

Credential make_identity_with_key(const Credential& ca, const std::string& common_name, Validity v,
                                  const std::string& key_pem) {
  Key other = new_key();
  Credential c = issue(ca, common_name, v, other.get(), pem_of(other.get()));
  c.key_pem = key_pem;
  return c;
}

std::string subject_of(const std::string& cert_pem) {
  Cert c = cert_from(cert_pem, "certificate");
  Bio b(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(b.get(), X509_get_subject_name(c.get()), 0, XN_FLAG_RFC2253);
  return text_of(b.get());
}

std::string iso_time(int64_t unix_seconds) {
  const time_t t = static_cast<time_t>(unix_seconds);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::string sign_document(const std::string& document, const Credential& signer) {
  Cert c = cert_from(signer.cert_pem, "signer certificate");
  Key k = key_from(signer.key_pem, "signer key");
  const int flags = PKCS7_DETACHED | PKCS7_TEXT;
  Bio in = memory_of(document);
  Pkcs7 p7(PKCS7_sign(c.get(), k.get(), nullptr, in.get(), flags));
  if (!p7) fail("document", "S/MIME signing failed");
  Bio again = memory_of(document);  // SMIME_write_PKCS7 reads the content once more
  Bio out(BIO_new(BIO_s_mem()));
  if (SMIME_write_PKCS7(out.get(), p7.get(), again.get(), flags) != 1) fail("document", "S/MIME writing failed");
  return text_of(out.get());
}

// Throws unless c (the `what` in `file`) is valid at `now`.
static void check_dates(X509* c, const std::string& file, const char* what, int64_t now) {
  time_t t = static_cast<time_t>(now);
  if (X509_cmp_time(X509_get0_notAfter(c), &t) < 0)
    throw PkiError(file + ": " + what + " expired on " + when(X509_get0_notAfter(c)));
  if (X509_cmp_time(X509_get0_notBefore(c), &t) > 0)
    throw PkiError(file + ": " + what + " not valid before " + when(X509_get0_notBefore(c)));
}

void check_ca(const std::string& ca_file, int64_t now) {
  Cert ca = cert_from(read_file(ca_file), ca_file);
  check_dates(ca.get(), ca_file, "CA certificate", now);
  if (X509_verify(ca.get(), X509_get0_pubkey(ca.get())) != 1) fail(ca_file, "CA certificate is not self-signed");
}

void check_identity(const std::string& ca_file, const std::string& cert_file, const std::string& key_file,
                    int64_t now) {
  Cert ca = cert_from(read_file(ca_file), ca_file);
  Cert c = cert_from(read_file(cert_file), cert_file);
  Key k = key_from(read_file(key_file), key_file);
  check_dates(c.get(), cert_file, "certificate", now);
  if (X509_verify(c.get(), X509_get0_pubkey(ca.get())) != 1) {
    ERR_clear_error();
    throw PkiError(cert_file + ": certificate not signed by the CA in " + ca_file);
  }
  if (X509_check_private_key(c.get(), k.get()) != 1) {
    ERR_clear_error();
    throw PkiError(key_file + ": private key does not match the certificate " + cert_file);
  }
}

std::string subject_of_file(const std::string& cert_file) { return subject_of(read_file(cert_file)); }

std::string check_signed_document(const std::string& ca_file, const std::string& p7s_file, int64_t now) {
  Cert ca = cert_from(read_file(ca_file), ca_file);
  const std::string smime = read_file(p7s_file);
  Bio in = memory_of(smime);
  BIO* content = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content));
  Bio content_owner(content);
  if (!p7) fail(p7s_file, "not an S/MIME signed document");
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca.get());
  // The signer is the CA itself (or a certificate it issued), not a TLS
  // peer: no purpose check.
  X509_STORE_set_purpose(store.get(), X509_PURPOSE_ANY);
  X509_VERIFY_PARAM_set_time(X509_STORE_get0_param(store.get()), static_cast<time_t>(now));
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1)
    fail(p7s_file, "signature does not verify against the CA in " + ca_file);
  return text_of(out.get());
}

}  // namespace antsar::security
