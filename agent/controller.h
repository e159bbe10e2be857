// The agent's decision logic: its own pheromone map, its RNG stream, its
// motion and energy. Transport-free and maze-free: it sees only Sense values
// and pheromone entries, and answers with moves and entries, so the same
// object runs inside the in-process engine and inside an agent process.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "agent/energy.h"
#include "agent/home_field.h"
#include "agent/model.h"
#include "agent/pheromone_map.h"
#include "agent/relay_point.h"
#include "agent/sense.h"
#include "world/cell.h"
#include "world/radio.h"
#include "world/rng.h"

namespace antsar {

enum class AgentState : uint8_t {
  Searching = 0,  // moving with the Phase I model (also during Phase II)
  Stopped = 1,    // stopped by the relay procedure, hovering
  Holding = 2,    // on the final route, hovering until the run ends
  Returning = 3,  // released, flying home along its own known cells
  Home = 4,       // released and back at base
};
const char* state_name(AgentState s);

// Whether an agent takes part in a tick's pheromone exchange (SPEC section
// 3): sharing is on for the run, the agent is alive and it is searching.
// The one rule of the engine, the world's medium and the agent processes.
inline bool shares(bool sharing_on, bool alive, AgentState s) {
  return sharing_on && alive && s == AgentState::Searching;
}

// Stamps order map changes: the deposit of tick t is stamp t, merges during
// tick t are stamp t + 1, and a catch-up during tick t sets the pair's
// cursor to t. A catch-up reads the post-deposit map, so it sends the
// deposit of its own tick; the merges of that tick come after it and carry
// t + 1 > t, as does every later deposit: "changed since the last exchange"
// is exactly stamp > cursor, although a merge of tick t and the deposit of
// tick t + 1 share a stamp (tick 0 is the start, before any change).
constexpr uint32_t deposit_stamp(uint32_t tick) { return tick; }
constexpr uint32_t merge_stamp(uint32_t tick) { return tick + 1; }

struct AgentConfig {
  int id = 0;
  int agents = 1;  // team size (peer ids are 0..agents-1)
  int width = 0;   // grid size, told by the world at start
  int height = 0;
  Cell base;
  uint64_t run_seed = 1;
  ModelParams model;
  EnergyParams energy;
  RadioParams radio;  // its own radio: judges which cells of its way home it links to
  // iAA-B: the beacon prior n0 per grid cell (shared, never merged).
  std::shared_ptr<const std::vector<float>> prior;
  // Start the map in its 32-bit form (it starts 16-bit and widens by itself
  // when it must; the values are the same either way). For comparisons.
  bool wide_map = false;
  // Where the map stores its cells (null: plain 8 x 8 tiles). Storage only:
  // no decision depends on it. The in-process engine, which knows the maze,
  // gives the team one compact layout of the open cells.
  std::shared_ptr<const PheromoneMap::Layout> map_layout;
};

class AgentController {
 public:
  explicit AgentController(const AgentConfig& config);

  int id() const { return config_.id; }
  AgentState state() const { return state_; }
  const PheromoneMap& map() const { return map_; }
  double energy() const { return energy_; }
  double return_energy() const { return return_energy_; }
  const Motion& motion() const { return motion_; }

  // Searching: draws the move for this tick from the model (one RNG draw),
  // unless a relay point is named and its map knows it: then the next step
  // towards it (no draw), or Stay once there. Returning: the next step home.
  // Other states: Stay.
  Dir decide(const Sense& here);

  // The world performed `done` (a refused move is Stay) and the agent now
  // stands at `now` at the end of tick `tick`: pays the energy and, when
  // searching, evaporates and deposits.
  void moved(Dir done, Cell now, uint32_t tick);

  // The entry of this tick's own deposit (valid after moved() while searching).
  PheromoneEntry last_deposit() const { return last_deposit_; }
  // Every change since the last catch-up with `peer` (the whole non-zero map
  // the first time), then records this tick as that exchange.
  void catch_up(int peer, uint32_t tick, std::vector<PheromoneEntry>& out);
  // The catch-ups for several peers at once: appends peer k's payload to
  // `payloads` as payloads[starts[k]..starts[k+1]) (starts gets one more
  // entry than peers). Equivalent to calling catch_up() per peer.
  void catch_up(std::span<const int> peers, uint32_t tick, std::vector<PheromoneEntry>& payloads,
                std::vector<uint32_t>& starts);
  // Merges entries received during tick `tick`. Entries naming cells outside
  // the map are ignored; returns how many were ignored.
  int receive(std::span<const PheromoneEntry> entries, uint32_t tick);

  // Where the agent stands (the base until the first moved()).
  Cell position() const { return pos_; }
  // Steps home from where it stands through the cells its map knows
  // (kNoWayHome if none): what it reports to the relay with its state.
  int home_distance();
  // The relay point it would name as the last stopped agent (relay_point.h),
  // from its current way home; nullopt if its map knows no way home.
  std::optional<RelayPoint> relay_point() const;

  // Relay commands.
  // The relay point in force (nullopt: none): while searching, an agent
  // that knows it flies to it along its known cells and stays there.
  void set_relay_point(std::optional<Cell> point);
  std::optional<Cell> named_point() const { return point_; }
  void stop() { if (state_ == AgentState::Searching) state_ = AgentState::Stopped; }
  // Back to searching: a stopped agent the chain no longer needs, or one
  // called out from S to mend a broken route.
  void resume() {
    if (state_ == AgentState::Stopped || state_ == AgentState::Home) state_ = AgentState::Searching;
  }
  void hold() { state_ = AgentState::Holding; }
  // The agent's process started again (a restart fault): everything it
  // knew is gone (map, exchange records, way home, relay point, heading:
  // at rest; its RNG stream starts over), it searches, and it stands at
  // `at` having spent `energy` (of it `return_energy` flying home): the
  // battery's account outlives the process.
  void restart(Cell at, double energy, double return_energy);
  // Released at cell `here`: plans the way home over its own known cells.
  // False (and the agent stays put) if its map knows no way.
  bool release(Cell here);

 private:
  friend struct InProcessExchange;
  int catch_up_into(int peer, uint32_t tick, PheromoneInbox& inbox);
  int catch_up_kept(uint32_t& cursor, uint32_t tick, PheromoneInbox& inbox) const {
    const int size = map_.offer_since(cursor, inbox);
    cursor = deposit_stamp(tick);
    return size;
  }
  void take(PheromoneInbox& inbox, uint32_t tick) { map_.take(inbox, merge_stamp(tick)); }
  void hear(uint32_t cell, float value, uint32_t tick) {
    if (value > 0.0f) map_.merge(static_cast<int>(cell), value, merge_stamp(tick));
  }
  std::optional<Dir> toward_point(const Sense& here);
  // The model's draw in general, and where the weight is 1 / (c + n)^2
  // (iAA, iAA-B with alpha 2 and no cap: SPEC's defaults) the same draw
  // with the rule reduced to that expression: the same weights to the bit.
  Dir draw_general(const Sense& here);
  Dir draw_inverse_square(const Sense& here);
  double read(int cell) const;  // the model's n_i for a cell (before iAA-R averaging)
  double weight(Cell cell) const;
  double range_mean(Cell cell) const;  // iAA-R's averaged n

  AgentConfig config_;
  bool inverse_square_ = false;  // draw_inverse_square applies
  const float* prior_ = nullptr;  // iAA-B's prior, when it has one
  Rng rng_;
  PheromoneMap map_;
  Motion motion_;
  AgentState state_ = AgentState::Searching;
  double energy_ = 0.0;
  double return_energy_ = 0.0;
  PheromoneEntry last_deposit_{0, 0.0f};
  // Per peer, the stamp of the last catch-up; made on first use (an engine
  // that keeps the records itself never makes it).
  std::vector<uint32_t> last_exchange_;
  uint32_t* exchange_record(int peer);  // nullptr for no such peer
  std::vector<Cell> home_;               // remaining way home, next step first
  size_t home_next_ = 0;
  Cell pos_;
  HomeField home_field_;
  std::optional<Cell> point_;            // the relay point in force
  std::vector<Cell> to_point_;           // planned way to it, next step first
  size_t to_point_next_ = 0;
  bool planned_ = false;
  uint64_t plan_version_ = 0;            // the map's known_version() when planned
  mutable std::optional<RelayPoint> point_cache_;
  mutable bool point_cached_ = false;
  mutable uint64_t point_cache_version_ = 0;
  mutable Cell point_cache_pos_;
};

// The in-process engine's fast path into the exchange of SPEC section 3,
// kept out of the controller's own API: no payload is built, a sender's
// catch-up goes straight into the receiver's inbox and the engine may keep
// each pair's exchange record itself. The outcome equals catch_up() and
// receive() (the agent processes' way) to the bit (tests/agent).
struct InProcessExchange {
  // Offers the sender's catch-up with `peer` to the peer's `inbox`
  // (PheromoneMap::offer_since), returns its size in entries and records
  // this tick as that exchange in the sender.
  static int offer(AgentController& sender, int peer, uint32_t tick, PheromoneInbox& inbox) {
    return sender.catch_up_into(peer, tick, inbox);
  }
  // The same for a pair whose exchange record the caller keeps (the engine
  // keeps them by receiver, where its loop reads them): `cursor` is the
  // stamp of the pair's last catch-up (0: never) and is set to this tick's.
  // The sender's own records are neither read nor written.
  static int offer_kept(const AgentController& sender, uint32_t& cursor, uint32_t tick, PheromoneInbox& inbox) {
    return sender.catch_up_kept(cursor, tick, inbox);
  }
  // Merges everything offered to `inbox` during tick `tick` into the
  // receiver's map and empties it.
  static void take(AgentController& receiver, PheromoneInbox& inbox, uint32_t tick) { receiver.take(inbox, tick); }
  // Merges one deposit heard during tick `tick`: a cell of the map and a
  // value (none if <= 0), both known good (the engine's own record).
  static void hear(AgentController& receiver, uint32_t cell, float value, uint32_t tick) {
    receiver.hear(cell, value, tick);
  }
};

}  // namespace antsar
