// The public-key pieces DDS Security needs, over OpenSSL's libcrypto: a
// certificate authority, identity certificates it signs, S/MIME-signed
// documents (governance, permissions), and the checks a process makes of
// its own files before it joins a secured run.
//
// Keys are EC prime256v1, certificates X.509 v3 signed with ECDSA-SHA256,
// documents signed as `openssl smime -sign -text` does (detached, text).
// Everything is PEM text a user can inspect with the openssl command line
// and replace with their own CA's.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace antsar::security {

// A bad file, key or signature: what() is one line naming the file (or the
// object) and the reason.
class PkiError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Unix seconds.
struct Validity {
  int64_t not_before = 0;
  int64_t not_after = 0;
};
// From `now - 1 hour` (clocks of other hosts) to `now + days`.
Validity validity_for_days(int days, int64_t now);

// A certificate and its private key, both PEM.
struct Credential {
  std::string cert_pem;
  std::string key_pem;
};

// A self-signed CA (basicConstraints CA:TRUE, keyCertSign) named
// "CN=<common_name>,O=antsar".
Credential make_ca(const std::string& common_name, Validity v);
// An identity "CN=<common_name>,O=antsar" signed by `ca`, with a fresh key.
Credential make_identity(const Credential& ca, const std::string& common_name, Validity v);
// The same, but signed by `ca` for another key's public half (for tests of
// a certificate whose key does not match).
Credential make_identity_with_key(const Credential& ca, const std::string& common_name, Validity v,
                                  const std::string& key_pem);

// A certificate's subject as RFC 2253 (`openssl x509 -noout -subject
// -nameopt RFC2253`), the form permissions' subject_name must equal.
std::string subject_of(const std::string& cert_pem);
// "2026-12-16T17:00:00" (UTC), the form permissions' validity takes.
std::string iso_time(int64_t unix_seconds);

// `document` signed by `signer` as S/MIME (detached, text).
std::string sign_document(const std::string& document, const Credential& signer);

// What a process checks of its own files before it creates a secured
// participant. Each throws PkiError naming the file and the reason.
//
// The CA certificate: readable, self-signed, valid at `now`.
void check_ca(const std::string& ca_file, int64_t now);
// The identity: certificate and key readable, valid at `now` (not expired,
// not yet valid), signed by the CA in ca_file, and the key the
// certificate's own.
void check_identity(const std::string& ca_file, const std::string& cert_file, const std::string& key_file,
                    int64_t now);
// A signed document (.p7s): readable S/MIME whose signature verifies
// against the CA in ca_file (its certificate valid at `now`). Returns the
// document (the signed text).
std::string check_signed_document(const std::string& ca_file, const std::string& p7s_file, int64_t now);
// The subject of the certificate in a file, RFC 2253.
std::string subject_of_file(const std::string& cert_file);

}  // namespace antsar::security
