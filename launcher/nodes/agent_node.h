// antsar-agent's work as a class: one or more agents (each with its own
// controller, RNG, map and identity) in one OS process with one DDS
// participant. The decision logic is agent/controller.h, untouched; this is
// transport: it turns world ticks into Sense values, ferries pheromone
// entries to and from peers the world's radio medium lists, applies the
// relay's orders, and filters, counts and drops anything malformed.
//
// An AgentNode keeps references to the ProcessOptions and the Scenario it
// is given: both must outlive it.
#pragma once

#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "agent/controller.h"
#include "launcher/dds/dds.h"
#include "launcher/dds/faults.h"
#include "launcher/dds/protocol.h"
#include "launcher/dds/topics.h"
#include "launcher/nodes/process.h"
#include "launcher/sim/exchange.h"
#include "launcher/sim/recorder.h"
#include "launcher/sim/scenario.h"

namespace antsar::emu {

class AgentNode {
 public:
  // Hosts agents first .. first + count - 1 of s (s is opt.scenario()),
  // with fault decisions f, a crash or stall at those ticks (-1: none);
  // rejoin: a restarted process (its agents dead until the world admits
  // them). Joins the run's domain (throws Refused / dds::Error).
  AgentNode(const ProcessOptions& opt, const Scenario& s, int first, int count, const Faults& f, int64_t crash_at,
            int64_t stall_at, bool rejoin);

  // Waits for the world's Setup and for its peers, says ready (a restarted
  // process: once the world admits its agents), then runs its agents one
  // tick per world tick until the world says Done; reports at the end.
  // Returns the exit code.
  int run();

 private:
  enum class Hearing : uint8_t { Lost, Expected, Got };
  struct Hosted {
    explicit Hosted(const AgentConfig& c) : ctrl(c) {}
    AgentController ctrl;
    Sense sense;  // sense.pos is where the agent stands
    bool alive = true;
    bool lived = true;  // alive at some time in this process (a restarted process's agents: once rejoined)
    std::vector<int> neighbours, newcomers;  // of the tick being processed
    // The radio filter of the tick being received, one entry per neighbour
    // (its deposit) and per newcomer (its catch-up): the world's view says
    // who is in range, the fault layer may have lost the message.
    std::vector<Hearing> deposits, catch_ups;
    AgentAccount account;  // energies at discovery and closing, strandings
    std::vector<uint32_t> known_at_disc;
    uint64_t sent = 0, bytes = 0, dropped_entries = 0, hovers = 0;
  };

  // A message taken for a tick not yet heard: its entries are its tick's
  // Inbox::entries[first .. first + count).
  struct Inbound {
    int sender, receiver, kind;
    size_t first, count;
  };
  struct Inbox {
    std::vector<Inbound> messages;
    std::vector<PheromoneEntry> entries;
  };

  // One tick's view of the hosted agents, owned (a sample's storage is only
  // lent while it is read).
  struct ViewAgent {
    uint16_t id;
    Cell pos;
    uint8_t done, open_mask;
    double rssi;
    bool on_target, alive, sharing;
    std::vector<uint16_t> neighbours, newcomers;
  };
  struct View {
    int64_t tick = 0;
    uint8_t phase = 0;
    bool reports_due = false;
    std::vector<ViewAgent> agents;
  };

  // The agent side of the radio over DDS (launcher/sim/exchange.h): a
  // tick's messages of every hosted agent go to the medium (the world) in
  // one batch; what the medium delivers passes the radio filter and the
  // fault layer and is merged as it arrives (holding a tick's messages
  // until all are in cost a packed process 3 MB of RSS).
  class DdsRadio final : public Radio {
   public:
    explicit DdsRadio(AgentNode& node) : node_(node) {}
    void begin(uint32_t tick) override;
    void send(AgentController& a) override;
    void carry() override;
    // Writes the copies of this tick's batch again (none sent: nothing).
    void again();

   private:
    struct Out {
      uint16_t sender, receiver;
      uint8_t kind;
      size_t first, count;  // entries_[first .. first + count)
    };
    void add(Hosted& h, int receiver, uint8_t kind, size_t first, size_t count);
    void write();
    AgentNode& node_;
    int64_t tick_ = 0;
    std::vector<PheromoneEntry> entries_;  // this tick's batch: entries first,
    std::vector<Out> out_;                 // then the messages pointing into them
    std::vector<uint32_t> starts_;
    WireEntries wire_;  // entries_ in the wire's two arrays, while write() sends them
    std::vector<antsar_Pheromone> msgs_;  // the batch's messages, kept (with wire_) for again()
    antsar_Delivery sent_{};              // the batch as written, lending msgs_ and wire_
    dds_time_t stamp_ = 0;                // its write's stamp (0: none this tick)
  };

  struct Delayed {
    Clk::time_point when;
    int receiver;
    std::vector<PheromoneEntry> entries;
  };

  // Everything this process writes goes into its own partition, so a reader
  // knows whose it is (and a secured run lets it write nowhere else).
  // Pheromone messages go to the medium (in the world-server) only, and
  // come back as one Delivery per tick in this process's own delivery
  // partition: partitions filter at the source, so no process is sent
  // another's traffic.
  dds::Qos mine(dds::Qos q) const { return q.partition(sender_partition(first_)); }
  // The world's ticks come the same way (Delivery.view), each with this
  // process's agents only.
  static dds::Qos delivery_qos(int first) {
    return dds::topic_qos::lockstep_reader(dds::topic_qos::delivery()).partition(delivery_partition(first));
  }
  bool hosts(int id) const { return id >= first_ && id < first_ + count_; }
  Hosted& agent(int id) { return *team_[id - first_]; }
  void await_setup();
  void await_peers();
  void write_status(bool force);
  void on_tick(const View& t);
  void take_view(const antsar_Delivery& d);
  std::optional<View> parse_view(const antsar_Delivery& d);
  // Restarts (--rejoin): a new process of dead agents waits in standby()
  // until the world admits one of them again (a Rejoin sample); a running
  // process takes Rejoins for its dead agents in take_rejoins().
  void standby();
  void take_rejoins();
  void rejoin(const antsar_Rejoin& r);
  // Acts on the Rejoins taken for this tick and drops older ones (an
  // earlier process's, or stale); later ones wait.
  void rejoin_at(int64_t tick);
  void receive_pheromones(int64_t tick);
  void take_pheromones();
  void take_one(const antsar_Delivery& d, const antsar_Pheromone& m);
  void merge_delayed(int64_t tick, bool all);
  // Queues a valid Orders sample (the relay's, or carried in a delivery)
  // not applied yet; counts an invalid one.
  void take_orders(const antsar_Orders& m);
  // Applies every order up to `tick`; carried: this tick's come in the
  // world's delivery, not from the relay.
  bool await_orders(int64_t tick, bool carried);
  void apply(const OrdersMsg& o);
  void send_moves(int64_t tick);
  void send_move(Hosted& h, int64_t tick);
  void send_home_reports(int64_t tick, bool repairing);
  void report();

  const ProcessOptions& opt_;
  const Scenario& s_;
  int first_, count_;
  Faults faults_;
  int64_t crash_at_, stall_at_;
  int64_t discovered_at_ = -1, closed_at_ = -1;  // the ticks whose orders said so
  dds::Participant p_;
  dds::Topic<antsar_Setup> setup_t_;
  dds::Topic<antsar_Orders> orders_t_;
  dds::Topic<antsar_Move> move_t_;
  dds::Topic<antsar_AgentStatus> status_t_;
  dds::Topic<antsar_AgentReport> report_t_;
  dds::Topic<antsar_HomeReports> home_t_;
  dds::Reader<antsar_Setup> setup_;
  dds::CopiedReader<antsar_Orders> orders_;
  dds::Topic<antsar_Delivery> delivery_t_;
  dds::CopiedReader<antsar_Delivery> deliveries_;
  dds::CopiedWriter<antsar_Delivery> pher_out_;  // one batch a tick: every message its agents send
  dds::CopiedWriter<antsar_Move> moves_;
  dds::Writer<antsar_AgentStatus> status_;
  dds::Writer<antsar_AgentReport> reports_;
  dds::CopiedWriter<antsar_HomeReports> home_out_;  // copies under loss: a lost report holds up the relay's orders
  std::set<int64_t> delivered_;  // ticks whose Delivery has arrived
  DdsRadio radio_{*this};

  int width_ = 0, height_ = 0;
  std::vector<std::unique_ptr<Hosted>> team_;
  std::map<int64_t, Inbox> inbox_;
  // Per hosted agent k and sender j, j's place in k's neighbour list this
  // tick (deposit_slot_[k * agents + j]; -1: not in range), for the radio
  // filter (a binary search per message and agent cost a tenth of a packed
  // process's CPU).
  std::vector<int32_t> deposit_slot_;
  int64_t heard_until_ = 0;  // the last tick whose exchange is done
  std::deque<View> views_;  // ticks taken, not yet acted on
  std::deque<Delayed> delayed_;
  std::map<int64_t, OrdersMsg> orders_in_;
  int64_t tick_ = -1;
  bool done_ = false;
  uint64_t samples_in_ = 0, accepted_ = 0, rejected_ = 0, filtered_ = 0;
  // What made this process's ticks differ from antsar sim's: samples too
  // late for their tick, messages still missing at a deadline, and messages
  // the fault layer lost, delayed or duplicated.
  uint64_t missing_ = 0, faults_acted_ = 0, late_ = 0, views_missing_ = 0;
  Clk::time_point last_status_{};
  bool rejoining_ = false;
  std::optional<dds::Topic<antsar_Rejoin>> rejoin_t_;
  std::optional<dds::Reader<antsar_Rejoin>> rejoin_in_;
  std::map<int, antsar_Rejoin> rejoins_;  // taken, not yet acted on (by id)
  int64_t standby_until_ = -1;            // the tick a restarted process's agents came back at
  int64_t orders_applied_ = 0;            // the last tick whose orders were applied (a restarted relay may repeat it)
  // Lockstep under loss (copies): when the world, still waiting, writes
  // this process's view or delivery again and they are here already
  // (CopiedReader::asked), the world lacks what this process sent last:
  // its batch while it waits for its tick's delivery, its moves while it
  // waits for the next view. True once per such ask.
  bool asked_again();
  uint64_t asked_seen_ = 0;
  uint64_t resends_ = 0;  // answers that wrote something again (a batch, or the moves)
  std::vector<std::pair<antsar_Move, dds_time_t>> moves_sent_;  // the last send_moves(), with their stamps
};

}  // namespace antsar::emu
