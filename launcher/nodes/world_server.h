// antsar-world's work as a class: the world-server of the emulation. It
// owns the maze, the beacon field, every agent's true position and the
// clock; applies moves (a move into a wall becomes a stay), tells each agent
// what it senses and which peers its radio reaches (the medium), notices
// dead agents by DDS liveliness and the launcher's word, and assembles the
// run's result.
//
// A WorldServer keeps references to the ProcessOptions and the Scenario it
// is given: both must outlive it.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "launcher/dds/dds.h"
#include "launcher/dds/protocol.h"
#include "launcher/dds/topics.h"
#include "launcher/nodes/process.h"
#include "launcher/sim/medium.h"
#include "launcher/sim/radio_cuts.h"
#include "launcher/sim/recorder.h"
#include "launcher/sim/result.h"
#include "launcher/sim/world_state.h"
#include "world/grid.h"
#include "world/link_table.h"

namespace antsar::emu {

// Installs the SIGUSR1 handler by which the launcher says "read the deaths
// file again"; a main calls it first of all (the signal must never end the
// world).
void listen_for_deaths_signal();

// What the world writes at the end, and what it is told by the launcher.
struct WorldOutputs {
  std::string json, svg, summary;
  // Where the launcher writes the processes that ended: "first last" lines
  // for agent processes, "relay" for a relay it starts again.
  std::string deaths_file;
  bool progress = false;
  int per_process = 1;
};

class WorldServer {
 public:
  // s: the run's scenario (opt.scenario()); out: where the result goes.
  // Joins the run's domain (throws Refused / dds::Error) and opens every
  // topic of the world.
  WorldServer(const ProcessOptions& opt, const Scenario& s, const WorldOutputs& out);

  // Publishes the setup, waits for every process, runs the clock until the
  // relay says Done (or the run fails), then writes the outputs and the
  // RunResult sample. Returns the exit code (0 ok, 1 a failed run).
  int run();

 private:
  // A pheromone message held by the medium between receipt and forwarding:
  // its entries are [first .. first + count) of held_entries_ (a deposit)
  // or of its receiver's process's delivery entries (a catch-up, copied
  // there as it comes).
  struct Held {
    uint16_t sender, receiver;
    uint8_t kind;
    uint32_t first, count;
  };
  // What one tick's exchange must carry, in flat lists (a std::set and a
  // std::map of pairs cost a tenth of a packed run's medium): per sender
  // its deposit, and a catch-up for each of its newcomers in the medium's
  // (ascending) order.
  class Expected {
   public:
    enum State : uint8_t { kNo, kWanted, kHere };
    // Every sharing agent's deposit if it has peers in range, and its
    // catch-ups; for agents that do not share, nothing.
    void reset(const Medium& medium, const std::vector<char>& sharing);
    // Strikes the message off; false if the tick did not expect it (or it
    // was given up), counted once per message.
    bool arrived(int sender, int receiver, bool deposit, const Medium& medium);
    // Gives up on everything still wanted from the sender.
    void give_up(int sender);
    size_t missing() const { return missing_; }
    // Whether anything is still wanted from the sender.
    bool wants(int sender) const;
    // The first message still missing, as (sender, receiver or kBroadcast).
    std::pair<int, int> first_missing(const Medium& medium) const;

   private:
    std::vector<uint8_t> deposit_;
    std::vector<size_t> begin_;     // sender i's catch-ups: catch_up_[begin_[i] .. begin_[i + 1])
    std::vector<uint8_t> catch_up_;
    std::set<std::pair<int, int>> unexpected_;  // seen, not expected: each counted once
    size_t missing_ = 0;
  };

  struct Report {
    bool have = false;
    antsar_AgentReport r{};
    std::vector<uint32_t> known;
  };

  int n() const { return s_.agents; }
  void publish_setup();
  void await_ready();
  void poll_status();
  void declare_deaths(Clk::time_point tick_start);
  void collect_moves(int64_t tick);
  void publish_tick(int64_t tick, Phase phase, const std::vector<Dir>& done);
  bool await_orders(int64_t tick);
  void collect_reports();
  // Forwards the tick's messages; false if it waited for the tick's carried
  // orders for the whole deadline in vain (run() then does not wait again).
  bool forward_pheromones(int64_t tick);
  RunResult assemble(int64_t ticks);
  nlohmann::json emulation_figures(int64_t ticks);  // the result's "emulation" object
  void progress(int64_t tick, Phase phase, bool force);

  const ProcessOptions& opt_;
  const Scenario& s_;
  WorldOutputs out_;
  Grid grid_;
  LinkTable links_;
  RadioCuts cuts_;  // the links of each tick under the schedule's cuts (the medium's)
  Eigen::ArrayXXd beacon_;
  WorldState world_;
  Medium medium_;
  Recorder recorder_;  // the discovery and closing snapshots; the result at the end
  dds::Participant p_;
  dds::Topic<antsar_Setup> setup_t_;
  dds::Topic<antsar_WorldTick> tick_t_;
  dds::Topic<antsar_Move> move_t_;
  dds::Topic<antsar_AgentStatus> status_t_;
  dds::Topic<antsar_Orders> orders_t_;
  dds::Topic<antsar_AgentReport> report_t_;
  dds::Topic<antsar_RunResult> result_t_;
  dds::Topic<antsar_Delivery> delivery_t_;
  dds::Writer<antsar_Setup> setup_;
  dds::CopiedWriter<antsar_WorldTick> ticks_;
  dds::CopiedReader<antsar_Move> moves_;
  dds::Reader<antsar_AgentStatus> status_;
  dds::CopiedReader<antsar_Orders> orders_;        // the relay's orders, to everyone
  dds::CopiedReader<antsar_Orders> world_orders_;  // those of lockstep ticks without reports due (kWorldOrders)
  dds::Reader<antsar_AgentReport> reports_;
  dds::Writer<antsar_RunResult> results_;

  std::vector<bool> alive_, ready_;
  bool relay_ready_ = false;
  std::vector<AgentState> states_;
  std::vector<Dir> move_;
  std::vector<bool> have_move_;
  std::vector<double> last_energy_;
  std::vector<Report> reports_in_;
  std::vector<int> deaths_;  // (id) in order of notice
  std::vector<int64_t> death_ticks_;
  std::vector<double> death_ms_;          // notice delay after the agent's last move
  std::vector<Clk::time_point> last_heard_;
  std::vector<bool> suspect_;
  std::vector<bool> gone_;  // the launcher saw its process end (until a restart brings it back)
  size_t deaths_taken_ = 0;  // lines of the deaths file already taken
  void take_launcher_deaths();
  // Restart faults: a dead agent whose new process is ready is alive again
  // from the end of the fault's tick (readmit), told by a Rejoin sample.
  bool restarts_ = false;  // the schedule has a restart
  std::optional<dds::Topic<antsar_Rejoin>> rejoin_t_;
  std::map<int, dds::Writer<antsar_Rejoin>> rejoin_;  // per process (first id); kept: transient_local
  std::vector<int64_t> restart_ticks_;             // per fault: the tick a restart acted (-1: not yet)
  std::vector<std::vector<int>> restarted_;        // per fault: the agents it brought back
  std::vector<std::pair<int, int64_t>> comebacks_;  // (agent, tick) in order
  void readmit(int64_t tick);
  static constexpr double kSilenceMs = 1000;
  // Relay restarts (restart relay faults): the last orders carry the
  // relay's state; when the launcher says the relay ended, the world hands
  // that state to the new relay (RelayCheckpoint) and waits for it to say
  // ready before it counts the orders' deadline again.
  struct RelayRestart {
    int64_t tick;       // the last tick the dead relay answered
    double back_ms;     // from the launcher's word to the new relay's ready (-1: never came)
  };
  void relay_lost();
  // Made only when the schedule has a restart relay.
  std::optional<dds::Topic<antsar_RelayCheckpoint>> checkpoint_t_;
  std::optional<dds::Writer<antsar_RelayCheckpoint>> checkpoint_;
  bool relay_waiting_ = false;  // a new relay is coming
  bool running_ = false;        // between tick 1 and the last tick (a relay may end only then)
  uint32_t relay_pid_ = 0, dead_relay_pid_ = 0;
  Clk::time_point relay_lost_at_{};
  std::vector<RelayRestart> relay_back_;
  // The medium: pheromone messages in, one Delivery per agent process out.
  dds::CopiedReader<antsar_Delivery> pher_in_;  // the agent processes' batches of messages, in the medium partition
  // Per agent process, in its partition: each tick's view of its agents
  // (ticks_ carries every agent, to the relay) and each tick's delivery.
  std::vector<std::unique_ptr<dds::CopiedWriter<antsar_Delivery>>> deliver_;
  uint64_t medium_in_ = 0, medium_out_ = 0, medium_bad_ = 0, deliveries_ = 0;
  uint64_t orders_carried_ = 0;  // ticks whose orders the deliveries carried (no reports due)
  uint64_t medium_missing_ = 0, medium_unexpected_ = 0;  // expected but not there in time / not expected
  // Reused from tick to tick: the messages the medium holds, the deposits'
  // entries, each agent process's delivery entries, and what the tick
  // expects.
  std::vector<Held> held_;
  WireEntries held_entries_;
  std::vector<WireEntries> to_process_;
  Expected expected_;
  // Lockstep under loss (copies): what the world wrote last, kept so that a
  // wait that lasts can write it again (dds::Resend): each process's view
  // and delivery of the tick (to those whose batch or moves are missing)
  // and the relay's tick (while its orders are missing). Stamps are 0
  // where nothing was written.
  struct Sent {
    antsar_WorldTick tick{};  // the views; lends views, nb, fresh
    std::vector<antsar_AgentTick> views;
    std::vector<std::vector<uint16_t>> nb, fresh;
    antsar_WorldTick relay{};  // the relay's tick; lends bare
    std::vector<antsar_AgentTick> bare;
    dds_time_t relay_stamp = 0;
    std::vector<dds_time_t> view_stamp, delivery_stamp;  // per process
    std::vector<std::vector<antsar_Pheromone>> msgs;      // per process's delivery (entries: to_process_)
    std::optional<OrdersSample> carried;                  // the deliveries' orders, if they carry them
  } sent_;
  // orders_wait_: orders the deliveries carry (no reports due, quick);
  // reports_wait_: those of a tick with reports due (the agents report to
  // the relay first), timed apart.
  dds::Resend moves_wait_{opt_.asks_repair()}, batches_wait_{opt_.asks_repair()}, orders_wait_{opt_.asks_repair()},
      reports_wait_{opt_.asks_repair()};
  uint64_t resends_ = 0;  // writes again: a process's view (and delivery), or the relay's tick
  // Process p's Delivery of the last published view (slice: its storage),
  // and of the tick's pheromone messages (after forward_pheromones).
  antsar_Delivery view_for(size_t p, antsar_WorldTick& slice) const;
  antsar_Delivery delivery_for(size_t p) const;
  // Writes process p's view (and, with_delivery, its delivery once
  // written) again, in that order: a copy goes on only after its writer's
  // earlier samples.
  void again_to(size_t p, bool with_delivery);
  // The same as new samples (new stamps): for a process that came up after
  // the first write, which would drop the copies of a write it never had.
  void write_anew_to(size_t p);
  // Writes the relay's tick again (it then writes its orders again).
  void ask_relay();
  // again_to() every process with an agent behind(id), unless this is the
  // wait's first resend and more than a quarter of them (at least 2) are.
  void ask_stragglers(const std::function<bool(int)>& behind, bool with_delivery, int resend);
  // With asks_repair(): waits (within --startup-ms) until the twins that
  // carry the asks and their answers have matched every agent process:
  // best-effort moves and batches have no other repair.
  void await_copies();
  double neighbour_sum_ = 0, sharing_sum_ = 0;
  int64_t tick_ = 0;
  OrdersMsg last_orders_;
  bool reports_due_ = false;  // the tick's, as published: the agents report home after its exchange
  uint64_t hovers_ = 0, bad_moves_ = 0, bad_orders_ = 0, other_run_ = 0;
  std::string nondeterminism_;  // why the run may differ from antsar sim's ("": it does not)
  // Samples from a writer that is no agent process's, whose ids are not
  // its process's, or of a participant that does not hold the partition
  // (see Senders): dropped whole.
  Senders senders_;
  uint64_t foreign_ = 0;
  // Whether a valid sample of `reader` naming agent ids lo..hi came from the
  // process that hosts them; counts it in foreign_ if not. `claim`: the
  // sample may claim the partition for its participant (AgentStatus, the
  // first word of every agent process).
  template <class R>
  bool from_owner(const R& reader, const dds::SampleInfo& info, int lo, int hi, bool claim = false) {
    const std::optional<Senders::Sender> s = senders_.of(reader, info.publication);
    const int per = out_.per_process;
    if (s && s->first % per == 0 && lo >= s->first && hi < s->first + per &&
        (claim ? senders_.claim(*s) : senders_.holds(*s)))
      return true;
    note_foreign(lo, hi);
    return false;
  }
  void note_foreign(int lo, int hi);  // counts (and logs the first few) dropped samples
  double discovery_seconds_ = 0;
  Clk::time_point start_ = Clk::now(), last_progress_{}, run_start_{};
  int64_t ticks_at_start_ = 0;
  uint64_t msgs_at_start_ = 0;
  std::string failure_;
};

}  // namespace antsar::emu
