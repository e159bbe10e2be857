// Who writes where: the DDS partitions of the emulation. They carry the
// access rules of a secured run (launcher/security/policy.h grants each
// identity its partitions) and tell a reader which process a sample came
// from (its writer's partition), so they are one small header that needs
// no DDS.
#pragma once

#include <optional>
#include <string>

namespace antsar::emu {

// World -> one agent process (first hosted id f): its Delivery stream.
inline std::string delivery_partition(int first_id) { return "a" + std::to_string(first_id); }
// One agent process (first hosted id f) -> world and relay: everything it
// writes (moves, status, reports, its batch of pheromone messages).
inline std::string sender_partition(int first_id) { return "p" + std::to_string(first_id); }
// The readers of every agent process's writes, and of every delivery.
inline constexpr const char* kAnySender = "p*";
inline constexpr const char* kAnyDelivery = "a*";
// The relay's AgentStatus (its readiness) goes here, apart from the agents'.
inline constexpr const char* kRelayPartition = "relay";
// The relay's Orders of a tick without reports due: the world's alone (it
// carries them on inside its deliveries); other ticks' go to the default
// partition, to everyone.
inline constexpr const char* kWorldOrders = "w";

// The first id of the process a sender partition names ("p12" -> 12), or
// nothing for any other name.
inline std::optional<int> sender_of(const std::string& partition) {
  if (partition.size() < 2 || partition.size() > 7 || partition[0] != 'p') return std::nullopt;
  int v = 0;
  for (size_t i = 1; i < partition.size(); ++i) {
    if (partition[i] < '0' || partition[i] > '9') return std::nullopt;
    v = v * 10 + (partition[i] - '0');
  }
  if (partition.size() > 2 && partition[1] == '0') return std::nullopt;  // one spelling per id
  return v;
}

}  // namespace antsar::emu
