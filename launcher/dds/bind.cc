#include "launcher/dds/bind.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <stdexcept>

namespace antsar::dds {
namespace {
std::atomic<in_addr_t> g_address{0};
}

void bind_unicast_to(const std::string& ipv4) {
  in_addr a{};
  if (inet_pton(AF_INET, ipv4.c_str(), &a) != 1)
    throw std::invalid_argument("bind_unicast_to: '" + ipv4 + "' is not an IPv4 address");
  g_address = a.s_addr;
}

unsigned bound_unicast_address() noexcept { return g_address; }

}  // namespace antsar::dds

// The process's bind(): see bind.h. Goes to the kernel directly, as libc's
// does.
extern "C" int bind(int fd, const struct sockaddr* addr, socklen_t len) {
  const in_addr_t to = antsar::dds::g_address;
  if (to != 0 && addr && addr->sa_family == AF_INET && len >= static_cast<socklen_t>(sizeof(sockaddr_in))) {
    const auto* in = reinterpret_cast<const sockaddr_in*>(addr);
    int reuse = 0;
    socklen_t rl = sizeof reuse;
    if (in->sin_addr.s_addr == htonl(INADDR_ANY) && getsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &reuse, &rl) == 0 &&
        reuse == 0) {
      sockaddr_in here = *in;
      here.sin_addr.s_addr = to;
      return static_cast<int>(syscall(SYS_bind, fd, reinterpret_cast<const sockaddr*>(&here), sizeof here));
    }
  }
  return static_cast<int>(syscall(SYS_bind, fd, addr, len));
}
