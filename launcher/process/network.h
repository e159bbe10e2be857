// The host's network interfaces, as a run needs them: the IPv4 address of
// the one interface a run's DDS uses (loopback unless --interface).
#pragma once

#include <string>

namespace antsar {

// The first IPv4 address of interface `name` ("lo": 127.0.0.1). Throws
// std::invalid_argument naming the interfaces that have one if `name` has
// none or does not exist.
std::string ipv4_of_interface(const std::string& name);

}  // namespace antsar
