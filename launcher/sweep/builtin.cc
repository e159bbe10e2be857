// The built-in experiments: the paper's study, as the same TOML a user would
// write (`antsar sweep --show NAME` prints one to start a variant from).
#include "launcher/sweep/experiment.h"

#include <string>
#include <vector>

namespace antsar::sweep {

namespace {

constexpr const char* kTable1 = R"TOML(name = "table1"
title = "Table 1: maze complexity of the presets"
description = """Complexity (90-degree turns along the BFS shortest path from S to T) \
of the presets M1-M5 over their layouts, beside the paper's mean. Mazes only, no simulation."""
kind = "maze"
layouts = 10
metrics = ["complexity", "open_cells"]

[grid]
preset = ["M1", "M2", "M3", "M4", "M5"]

[reference]
key = "preset"
metric = "complexity"
label = "paper"
values = { M1 = 22, M2 = 47, M3 = 81, M4 = 129, M5 = 210 }

[[figure]]
name = "table1_complexity"
title = "Maze complexity per preset"
kind = "bars"
x = "preset"
y = ["complexity"]
y_label = "complexity (turns on the shortest path)"
)TOML";

constexpr const char* kModels = R"TOML(name = "models"
title = "Fig. 7: the five movement models"
description = """Team steps until the victim is found for the five models on M1, M3 and M5 \
with 100 agents."""
layouts = 1
repetitions = 30
metrics = ["phase1.team_steps", "phase1.ticks", "phase1.team_energy", "phase1.coverage"]
success = "found"

[fixed]
stop_after = "search"  # the figure needs nothing after this phase
agents = 100

[grid]
preset = ["M1", "M3", "M5"]
model = ["random", "AA", "iAA", "iAA-B", "iAA-R"]

[[figure]]
name = "fig7_models"
title = "Team steps by model (100 agents)"
kind = "bars"
x = "preset"
series = ["model"]
y = ["phase1.team_steps"]
log_y = true
y_label = "team steps"
)TOML";

constexpr const char* kSize = R"TOML(name = "size"
title = "Fig. 9: maze size"
description = "iAA with 100 agents on M1-M5: maze complexity and team steps."
layouts = 10
repetitions = 3
metrics = ["complexity", "phase1.team_steps", "phase1.ticks", "phase1.team_energy"]
success = "found"

[fixed]
stop_after = "search"  # the figure needs nothing after this phase
agents = 100
model = "iAA"

[grid]
preset = ["M1", "M2", "M3", "M4", "M5"]

[[figure]]
name = "fig9_size"
title = "Maze size: iAA, 100 agents"
kind = "bars"
x = "preset"
y = ["complexity", "phase1.team_steps"]
)TOML";

constexpr const char* kAgents = R"TOML(name = "agents"
title = "Fig. 10: number of agents"
description = "iAA with 100 to 600 agents on M1-M5: team steps and team energy."
layouts = 1
repetitions = 10
metrics = ["phase1.team_steps", "phase1.team_energy", "phase1.ticks"]
success = "found"

[fixed]
stop_after = "search"  # the figure needs nothing after this phase
model = "iAA"

[grid]
preset = ["M1", "M2", "M3", "M4", "M5"]
agents = [100, 200, 300, 400, 500, 600]

[[figure]]
name = "fig10_agents"
title = "Agent count: iAA"
kind = "lines"
x = "agents"
series = ["preset"]
y = ["phase1.team_steps", "phase1.team_energy"]
x_label = "agents"
)TOML";

constexpr const char* kBenchmark = R"TOML(name = "benchmark"
title = "Fig. 11: benchmark mazes"
description = "iAA and iAA-B (beacon prior) on the benchmark mazes B8 and B15 with 2, 5 and 10 agents."
layouts = 1
repetitions = 30
metrics = ["phase1.team_steps", "phase1.ticks"]
success = "found"

[fixed]
stop_after = "search"  # the figure needs nothing after this phase

[grid]
preset = ["B8", "B15"]
model = ["iAA", "iAA-B"]
agents = [2, 5, 10]

[[figure]]
name = "fig11_benchmark"
title = "Benchmark mazes"
kind = "bars"
x = "agents"
series = ["model"]
panel = "preset"
y = ["phase1.team_steps"]
x_label = "agents"
y_label = "team steps"
)TOML";

constexpr const char* kCoverage = R"TOML(name = "coverage"
title = "Fig. 12: coverage against the victim's position"
description = """iAA with 100 agents on M3, the victim near the base (5,5), midway (25,25) \
and at the far corner (49,49): share of open cells visited and mapped at discovery."""
layouts = 1
repetitions = 30
metrics = ["phase1.coverage", "phase1.mapped_coverage", "phase1.team_steps"]
success = "found"

[fixed]
stop_after = "search"  # the figure needs nothing after this phase
preset = "M3"
agents = 100
model = "iAA"

[grid]
target = [[5, 5], [25, 25], [49, 49]]

[[figure]]
name = "fig12_coverage"
title = "Coverage at discovery (M3, iAA, 100 agents)"
kind = "bars"
x = "target"
y = ["phase1.coverage", "phase1.mapped_coverage"]
combine = true
x_label = "victim position"
y_label = "share of open cells"
labels = { "5,5" = "near base (5,5)", "25,25" = "midway (25,25)", "49,49" = "far corner (49,49)", "phase1.coverage" = "coverage", "phase1.mapped_coverage" = "mapped coverage" }
)TOML";

constexpr const char* kRelay = R"TOML(name = "relay"
title = "Fig. 17: the relay chain"
description = """Phase II (from discovery to a closed relay chain): ticks, hops and cost \
against the agent count on M1 and M3, with impenetrable and penetrable walls (iAA), \
under SPEC's default readings: the home stopping rule and recruiting motion. A chain \
still open 30000 ticks after discovery fails and counts in n_failed."""
layouts = 1
repetitions = 10
metrics = ["success_share", "phase2.ticks", "phase2.hops", "phase2.cost", "phase1.team_steps"]
success = "phase2.closed"

[fixed]
stop_after = "relay"  # the figure needs nothing after this phase
model = "iAA"
relay_rule = "home"        # SPEC's defaults, named so the report shows them
relay_motion = "recruit"
max_relay_ticks = 30000

[grid]
preset = ["M1", "M3"]
walls = ["impenetrable", "penetrable"]
agents = [100, 200, 300, 400, 500, 600]

[[figure]]
name = "fig17_relay"
title = "Relay chain (home rule, recruiting motion)"
kind = "lines"
x = "agents"
series = ["preset", "walls"]
y = ["phase2.ticks", "phase2.hops", "phase2.cost"]
x_label = "agents"
)TOML";

// One maze of the relay-rules study: every rule x motion pair, both wall
// models, 50..300 agents.
#define ANTSAR_RELAY_RULES_PART(PRESET)                                                              \
  "name = \"relay-rules-" PRESET "\"\n"                                                            \
  "title = \"Relay rules and motions on " PRESET "\"\n"                                            \
  "description = \"\"\"The three stopping rules (home, paper, strict) and two motions (recruit, "   \
  "model) on " PRESET ", iAA, both wall models, 50 to 300 agents: the share of chains closed "       \
  "within 30000 ticks of discovery, and of the closed ones the Phase II ticks (also per step of "   \
  "the S-T maze path), hops and cost.\"\"\"\n"                                                      \
  "layouts = 5\nrepetitions = 2\n"                                                                  \
  "metrics = [\"success_share\", \"phase2.ticks\", \"phase2.ticks_per_path\", \"phase2.hops\", "   \
  "\"phase2.cost\", \"phase2.stopped\", \"path_length\"]\n"                                        \
  "success = \"phase2.closed\"\n\n"                                                                 \
  "[fixed]\npreset = \"" PRESET "\"\nmodel = \"iAA\"\nstop_after = \"relay\"\n"                   \
  "max_relay_ticks = 30000\n\n"                                                                     \
  "[grid]\nwalls = [\"impenetrable\", \"penetrable\"]\nagents = [50, 100, 200, 300]\n"             \
  "relay_rule = [\"home\", \"paper\", \"strict\"]\nrelay_motion = [\"recruit\", \"model\"]\n\n"   \
  "[[figure]]\nname = \"relay_rules_" PRESET "\"\ntitle = \"Relay rules on " PRESET "\"\n"         \
  "kind = \"lines\"\nx = \"agents\"\nseries = [\"relay_rule\", \"relay_motion\"]\n"               \
  "panel = \"walls\"\ny = [\"success_share\", \"phase2.ticks\", \"phase2.hops\"]\n"               \
  "x_label = \"agents\"\n"

constexpr const char* kRelayRulesM1 = ANTSAR_RELAY_RULES_PART("M1");
constexpr const char* kRelayRulesM2 = ANTSAR_RELAY_RULES_PART("M2");
constexpr const char* kRelayRulesM3 = ANTSAR_RELAY_RULES_PART("M3");
#undef ANTSAR_RELAY_RULES_PART

constexpr const char* kRelayDefaults = R"TOML(name = "relay-defaults"
title = "Phase II under the default readings"
description = """The home stopping rule with recruiting motion (SPEC's defaults) on M1, M2 and \
M3, 100 and 300 agents, both wall models, iAA: the share of chains closed within 30000 ticks \
of discovery, and Phase II ticks per step of the S-T maze path (target: below 1.5)."""
layouts = 5
repetitions = 2
metrics = ["success_share", "phase2.ticks", "phase2.ticks_per_path", "path_length", "phase2.hops", "phase2.cost"]
success = "phase2.closed"

[fixed]
model = "iAA"
stop_after = "relay"
relay_rule = "home"
relay_motion = "recruit"
max_relay_ticks = 30000

[grid]
preset = ["M1", "M2", "M3"]
walls = ["impenetrable", "penetrable"]
agents = [100, 300]

[[figure]]
name = "relay_defaults"
title = "Default readings: Phase II ticks per maze-path step"
kind = "bars"
x = "preset"
series = ["walls", "agents"]
y = ["success_share", "phase2.ticks_per_path"]
)TOML";

constexpr const char* kRelayRules = R"TOML(name = "relay-rules"
title = "Does the paper's relay procedure work, and what works better"
include = ["relay-rules-M1", "relay-rules-M2", "relay-rules-M3"]
)TOML";

constexpr const char* kPaper = R"TOML(name = "paper"
title = "The paper's study at full scale"
description = "Every figure of the paper with its 50 runs per setting: 10 layouts per preset x 5 repetitions."
include = ["table1", "models", "size", "agents", "benchmark", "coverage", "relay"]
layouts = 10
repetitions = 5
)TOML";

constexpr const char* kFaults = R"TOML(name = "faults"
title = "Faults in-process: agents killed at discovery, a radio partition"
description = """The chain under faults antsar sim can act on, iAA with 100 agents and penetrable \
walls on M1 and M3: 10% or 30% of the team killed when the victim is found, the base's corner \
(cells 0..8 x 0..8) cut off by radio for the first 500 ticks, both, and 10% or 30% killed when \
the chain closes (route repair). Per cell: the share of chains closed within 30000 ticks of \
discovery, ticks to find, Phase II ticks, the share of runs that end ok (every released agent \
home, the route whole), ticks with the route broken, messages. The kinds only processes have \
(loss, delay, pauses) are in faults-dds."""
layouts = 5
repetitions = 2
metrics = ["success_share", "phase1.ticks", "phase2.ticks", "ok", "repair.count", "repair.ticks",
           "messages.sent_per_agent"]
success = "phase2.closed"

[fixed]
model = "iAA"
agents = 100
walls = "penetrable"
stop_after = "return"
max_relay_ticks = 30000

[grid]
preset = ["M1", "M3"]
faults = ["", "kill 10% at discovery", "kill 30% at discovery", "cut rect=0,0,8,8 from 0 to 500",
          "kill 30% at discovery; cut rect=0,0,8,8 from 0 to 500", "kill 10% at closure",
          "kill 30% at closure"]

[[figure]]
name = "faults_inproc"
title = "Chains closed and Phase II ticks under faults"
kind = "bars"
x = "preset"
series = ["faults"]
y = ["success_share", "phase2.ticks"]
)TOML";

// The DDS fault matrix: every combination of loss, delay, agents killed at
// discovery and a partition, as one fault schedule per cell.
const std::string& faults_dds() {
  static const std::string toml = [] {
    std::string cells;
    for (const char* loss : {"", "loss 0.1", "loss 0.3", "loss 0.5"})
      for (const char* delay : {"", "50", "200"})
        for (const char* kill : {"", "kill 10% at discovery", "kill 30% at discovery"})
          for (const bool cut : {false, true}) {
            std::vector<std::string> f;
            std::string l = loss;
            if (*delay) l = (l.empty() ? "loss 0" : l) + " delay " + delay + "ms";
            if (!l.empty()) f.push_back(l + " from 0 to 2147483647");
            if (*kill) f.push_back(kill);
            if (cut) f.push_back("cut rect=0,0,8,8 from 0 to 300");
            std::string one;
            for (const std::string& x : f) one += (one.empty() ? "" : "; ") + x;
            cells += (cells.empty() ? "\"" : ",\n          \"") + one + "\"";
          }
    return std::string(R"TOML(name = "faults-dds"
title = "The fault matrix over DDS (antsar sweep faults-dds --engine dds)"
description = """Loss 0/10/30/50% and delay 0/50/200 ms on pheromone traffic, 0/10/30% of \
agents killed at discovery, and the base's corner cut off by radio for the first 300 ticks: every \
combination, iAA with 20 agents on B8 with penetrable walls, each run an antsar run emulation. \
Per cell: the share of chains closed, ticks to find, Phase II ticks, messages."""
layouts = 1
repetitions = 2
metrics = ["success_share", "phase1.ticks", "phase2.ticks", "messages.sent_per_agent"]
success = "phase2.closed"

[fixed]
preset = "B8"
model = "iAA"
agents = 20
walls = "penetrable"
stop_after = "relay"
max_relay_ticks = 30000

[grid]
faults = [)TOML") + cells + R"TOML(]
)TOML";
  }();
  return toml;
}

}  // namespace

const std::vector<Builtin>& builtins() {
  static const std::vector<Builtin> list = {
      {"table1", "complexity of M1-M5 over layouts 0-9 beside the paper's 22/47/81/129/210", kTable1},
      {"models", "five models on M1, M3, M5, 100 agents, 30 reps: team steps (Fig. 7)", kModels},
      {"size", "iAA, 100 agents on M1-M5: complexity and team steps (Fig. 9)", kSize},
      {"agents", "iAA, 100..600 agents on M1-M5: team steps and energy (Fig. 10)", kAgents},
      {"benchmark", "iAA and iAA-B on B8, B15 with 2, 5, 10 agents: team steps (Fig. 11)", kBenchmark},
      {"coverage", "iAA, 100 agents, victim near/midway/far: coverage (Fig. 12)", kCoverage},
      {"relay", "Phase II ticks, hops, cost vs agents, M1/M3, both wall models, default readings (Fig. 17)",
       kRelay},
      {"relay-rules", "every relay rule x motion on M1-M3, both walls, 50..300 agents (Phase II study)",
       kRelayRules},
      {"relay-defaults", "home rule + recruiting motion on M1-M3, 100/300 agents, both walls: closed share, "
                         "Phase II ticks per path step", kRelayDefaults},
      {"relay-rules-M1", "relay-rules on M1 only", kRelayRulesM1},
      {"relay-rules-M2", "relay-rules on M2 only", kRelayRulesM2},
      {"relay-rules-M3", "relay-rules on M3 only", kRelayRulesM3},
      {"paper", "table1 to relay at the paper's scale (50 runs per setting: 10 layouts x 5 reps)", kPaper},
      {"faults", "in-process: 0/10/30% killed at discovery, a radio partition, M1/M3, 100 agents: chains "
                 "closed, ticks", kFaults},
      {"faults-dds", "with --engine dds: loss x delay x killed x partition, B8, 20 agents (72 cells)",
       faults_dds().c_str()},
  };
  return list;
}

const Builtin* find_builtin(std::string_view name) {
  for (const auto& b : builtins())
    if (name == b.name) return &b;
  return nullptr;
}

}  // namespace antsar::sweep
