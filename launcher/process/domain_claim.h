// A DDS domain held for one run on this host: an exclusive lock on
// /tmp/antsar-domain-N.lock, which the kernel drops when this process ends
// however it ends, so two runs on one host never share a domain.
#pragma once

#include <string>

namespace antsar {

class DomainClaim {
 public:
  DomainClaim() = default;
  DomainClaim(const DomainClaim&) = delete;
  DomainClaim& operator=(const DomainClaim&) = delete;
  ~DomainClaim();
  // Claims `domain`; false if another run holds it (its pid in *holder).
  bool claim(int domain, std::string* holder);
  int domain() const { return domain_; }

 private:
  int fd_ = -1;
  int domain_ = -1;
};

// The run's domain: the one asked for (an error if another run on this host
// holds it), else the first free one from 1 + pid % 200 on.
void claim_domain(DomainClaim& claim, int requested);

}  // namespace antsar
