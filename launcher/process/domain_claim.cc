#include "launcher/process/domain_claim.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <stdexcept>

namespace antsar {

DomainClaim::~DomainClaim() {
  if (fd_ >= 0) close(fd_);
}

bool DomainClaim::claim(int domain, std::string* holder) {
  const std::string path = "/tmp/antsar-domain-" + std::to_string(domain) + ".lock";
  int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);  // another user's file: lock it read-only
  if (fd < 0) {
    *holder = "unknown (cannot open " + path + ")";
    return false;
  }
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char buf[32] = {};
    const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
    *holder = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "unknown";
    close(fd);
    return false;
  }
  const std::string me = std::to_string(getpid());
  if (ftruncate(fd, 0) == 0 && pwrite(fd, me.data(), me.size(), 0) < 0) {
    // the pid is only for the message of a clashing run
  }
  fd_ = fd;
  domain_ = domain;
  return true;
}

void claim_domain(DomainClaim& claim, int requested) {
  std::string holder;
  if (requested >= 0) {
    if (!claim.claim(requested, &holder))
      throw std::invalid_argument("--domain " + std::to_string(requested) +
                                  ": another antsar run on this host is using it (pid " + holder +
                                  "); two runs on one domain would hear each other");
    return;
  }
  const int start = static_cast<int>(getpid() % 200);
  for (int k = 0; k < 200; ++k)
    if (claim.claim(1 + (start + k) % 200, &holder)) return;
  throw std::runtime_error("every DDS domain 1..200 is held by another antsar run on this host");
}

}  // namespace antsar
