// Where a process's Cyclone sockets listen.
//
// Cyclone 0.10.2 binds every unicast receive socket to 0.0.0.0 (ddsi_udp.c;
// no configuration option binds it to the interface's address, and the
// versions after it do so only with several interfaces): although traffic
// is pinned to one interface, the sockets can be reached on every
// interface of the host. Once bind_unicast_to(address) is called, this
// process's bind() puts every IPv4 socket bound to 0.0.0.0 without
// SO_REUSEADDR (Cyclone's unicast sockets) on that address instead. Its
// multicast sockets set SO_REUSEADDR and stay on 0.0.0.0: a socket bound to
// a unicast address receives no group traffic.
//
// The interposition works because the executables that link antsar_dds
// define bind(), which the dynamic linker then prefers over libc's for
// libddsc's calls; it touches nothing until bind_unicast_to() is called.
#pragma once

#include <string>

namespace antsar::dds {

// Throws std::invalid_argument unless ipv4 is a dotted IPv4 address. Call
// before the process's first participant is created.
void bind_unicast_to(const std::string& ipv4);
// The address set (0 if none), in network byte order.
unsigned bound_unicast_address() noexcept;

}  // namespace antsar::dds
