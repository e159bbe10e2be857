// The pheromone exchange of SPEC section 3, written once for both engines:
// each tick every sharing agent sends (its deposit to the peers its radio
// reaches, a catch-up to each peer that just came into range), then the
// radio carries the messages and every sharing agent merges what it heard.
// exchange() is that tick code; a Radio is the agent side of the medium
// behind it, in-process (the engine's fast path, in_process_radio.h) or
// over DDS (an agent process's, launcher/nodes/agent_node.h). The agents
// never see which: they hand over entries and take entries back.
#pragma once

#include <concepts>
#include <cstdint>

#include "agent/controller.h"

namespace antsar {

class Radio {
 public:
  virtual ~Radio() = default;
  // Starts tick `tick`'s exchange: nothing sent, nothing heard yet.
  virtual void begin(uint32_t tick) = 0;
  // Agent `a` shares this tick (shares() holds): its deposit goes to every
  // peer in range (when there is one), its catch-up to every newcomer.
  virtual void send(AgentController& a) = 0;
  // Carries everything sent this tick to its receivers, the agents that
  // sent, and merges into each one's map what it heard. Every payload was
  // built in send(), from the post-deposit maps, before any merge.
  virtual void carry() = 0;
};

// Tick `tick`'s exchange among the `count` agents one host runs: agent(k)
// is hosted agent k's controller, sharing(k) whether it takes part this
// tick. A radio of a final class is called directly (the engine's: no
// virtual call per agent and tick).
template <class R, class AgentAt, class Sharing>
  requires std::derived_from<R, Radio>
void exchange(R& radio, uint32_t tick, int count, AgentAt agent, Sharing sharing) {
  radio.begin(tick);
  for (int k = 0; k < count; ++k)
    if (sharing(k)) radio.send(agent(k));
  radio.carry();
}

}  // namespace antsar
