// Reference values: results of the first engine (the change-log maps and
// per-pair neighbour lists), recorded with `antsar sim FLAGS --json` before
// the log-free maps and bitset medium replaced them. The engine must keep
// giving these to the last bit (ticks, steps, messages, bytes, energy,
// mapped coverage), whatever it does to go faster.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>

#include "launcher/sim/engine.h"

namespace antsar {
namespace {

struct Reference {
  const char* flags;  // antsar sim flags, "--key value" pairs
  int64_t ticks, discovery, team_steps, sent, bytes, phase2_ticks;
  int hops;
  double total_energy, mapped_coverage;
};

const Reference kReferences[] = {
    {"--preset M1 --agents 60 --model random --walls impenetrable --seed 5", 1926, 1119, 44677, 236240, 60452784, 773,
     18, 136643.0, 0.8367952522255193},
    {"--preset M1 --agents 60 --model random --walls penetrable --seed 5", 1199, 1119, 44677, 183374, 66157128, 41, 15,
     84860.5, 0.8367952522255193},
    {"--preset M1 --agents 60 --model AA --walls impenetrable --seed 5", 2717, 1619, 64477, 293987, 73736264, 1053, 18,
     194926.5, 0.7833827893175074},
    {"--preset M1 --agents 60 --model AA --walls penetrable --seed 5", 1692, 1619, 64443, 235996, 88390512, 39, 15,
     121282.0, 0.7685459940652819},
    {"--preset M1 --agents 60 --model iAA --walls impenetrable --seed 5", 526, 379, 15081, 62024, 12344656, 109, 18,
     36005.5, 0.7002967359050445},
    {"--preset M1 --agents 60 --model iAA --walls penetrable --seed 5", 482, 365, 14576, 65000, 21855152, 75, 15,
     32637.5, 0.685459940652819},
    {"--preset M1 --agents 60 --model iAA-B --walls impenetrable --seed 5", 682, 447, 17781, 78204, 17032192, 194, 18,
     47272.0, 0.7210682492581603},
    {"--preset M1 --agents 60 --model iAA-B --walls penetrable --seed 5", 690, 470, 18637, 88499, 31667712, 176, 15,
     47548.0, 0.7596439169139466},
    {"--preset M1 --agents 60 --model iAA-R --walls impenetrable --seed 5", 692, 465, 18528, 77523, 16108296, 177, 18,
     47728.5, 0.7240356083086054},
    {"--preset M1 --agents 60 --model iAA-R --walls penetrable --seed 5", 518, 456, 18211, 72531, 22368384, 21, 15,
     35467.5, 0.7566765578635015},
    {"--preset M3 --agents 100 --evaporation 0.01 --max-ticks 4000 --seed 3", 4000, 0, 0, 736892, 225838888, 0, 0,
     484508.5, 0.0},
    {"--preset M2 --agents 100 --cap 3 --seed 4 --stop-after relay", 7170, 4520, 300267, 1433939, 464452056, 2650, 44,
     864454.5, 0.7517337031900139},
    {"--preset B15 --agents 10 --model iAA-B --seed 12", 6445, 2625, 17365, 12526, 647352, 0, 0, 66110.0,
     0.7906458797327395},
};

Scenario scenario_of(const char* flags) {
  Scenario s;
  std::istringstream in(flags);
  std::string key, value;
  while (in >> key >> value) {
    key = key.substr(2);
    for (char& c : key)
      if (c == '-') c = '_';
    const std::string err = set_param(s, key, value);
    EXPECT_TRUE(err.empty()) << key << ": " << err;
  }
  return s;
}

class ReferenceResults : public testing::TestWithParam<Reference> {};

TEST_P(ReferenceResults, AreKeptToTheLastBit) {
  const Reference& ref = GetParam();
  const RunResult r = run_scenario(scenario_of(ref.flags));
  EXPECT_EQ(r.ticks, ref.ticks);
  EXPECT_EQ(r.phase1.ticks, ref.discovery);
  EXPECT_EQ(r.phase1.team_steps, ref.team_steps);
  EXPECT_EQ(r.messages.sent, ref.sent);
  EXPECT_EQ(r.messages.bytes, ref.bytes);
  EXPECT_EQ(r.phase2.ticks, ref.phase2_ticks);
  EXPECT_EQ(r.phase2.hops, ref.hops);
  EXPECT_EQ(r.total_energy, ref.total_energy);
  EXPECT_EQ(r.phase1.mapped_coverage, ref.mapped_coverage);
}

// The 16-bit maps (the fast path) and the 32-bit ones (the exact fallback)
// give the same result to the last bit; only the "engine" block says which.
TEST_P(ReferenceResults, BothMapFormsGiveTheSameResult) {
  const Scenario s = scenario_of(GetParam().flags);
  RunOptions wide;
  wide.wide_maps = true;
  auto narrow_json = nlohmann::json::parse(result_json(run_scenario(s)));
  auto wide_json = nlohmann::json::parse(result_json(run_scenario(s, wide)));
  EXPECT_EQ(wide_json["engine"]["map_storage"], "32-bit");
  EXPECT_EQ(wide_json["engine"]["widened_because"], "started wide");
  const bool whole = s.model.evaporation == 0.0;
  EXPECT_EQ(narrow_json["engine"]["map_storage"], whole ? "16-bit" : "32-bit");
  narrow_json.erase("engine");
  wide_json.erase("engine");
  EXPECT_EQ(narrow_json.dump(1), wide_json.dump(1));
}

// The compact layout of the open cells (the engine's) and the plain 8 x 8
// tiles (the agent processes') give the same result to the last bit, in
// both map forms.
TEST_P(ReferenceResults, BothMapLayoutsGiveTheSameResult) {
  const Scenario s = scenario_of(GetParam().flags);
  for (const bool wide : {false, true}) {
    RunOptions compact, plain;
    compact.wide_maps = plain.wide_maps = wide;
    plain.plain_map_layout = true;
    EXPECT_EQ(result_json(run_scenario(s, compact)), result_json(run_scenario(s, plain))) << "wide " << wide;
  }
}

// The engine leaves the 16-bit form exactly when it must, and says so.
TEST(MapStorage, TheResultNamesWhenAndWhyTheMapsWidened) {
  struct Want {
    const char* flags;
    const char* because;  // nullptr: 16-bit throughout
    int64_t tick;
  };
  for (const Want& w : std::vector<Want>{
           {"--preset M1 --agents 20 --seed 2", nullptr, -1},
           {"--preset M1 --agents 20 --evaporation 0.01 --max-ticks 300 --seed 2", "evaporation", 1},
           {"--preset M1 --agents 20 --tau 0.5 --max-ticks 300 --seed 2", "fractional value", 1},
           // A run past tick 65,534: stamps (up to tick + 1) leave 16 bits.
           {"--preset M5 --agents 2 --model random --stop-after search --max-ticks 66000 --seed 2",
            "stamp above 65535", 65535},
       }) {
    const Scenario s = scenario_of(w.flags);
    const RunResult r = run_scenario(s);
    SCOPED_TRACE(w.flags);
    if (!w.because) {
      EXPECT_EQ(r.engine.map_storage, "16-bit");
      EXPECT_EQ(r.engine.widened_at_tick, -1);
      continue;
    }
    ASSERT_GT(r.ticks, w.tick);
    EXPECT_EQ(r.engine.map_storage, "32-bit");
    EXPECT_STREQ(widening_text(r.engine.widened_because), w.because);
    // The stamp 65,536 is a merge of tick 65,535 or the deposit of 65,536.
    if (w.tick == 65535) {
      EXPECT_GE(r.engine.widened_at_tick, 65535);
      EXPECT_LE(r.engine.widened_at_tick, 65536);
    } else {
      EXPECT_EQ(r.engine.widened_at_tick, w.tick);
    }
    RunOptions wide;
    wide.wide_maps = true;
    auto a = nlohmann::json::parse(result_json(r));
    auto b = nlohmann::json::parse(result_json(run_scenario(s, wide)));
    a.erase("engine");
    b.erase("engine");
    EXPECT_EQ(a.dump(1), b.dump(1));
  }
}

INSTANTIATE_TEST_SUITE_P(FirstEngine, ReferenceResults, testing::ValuesIn(kReferences), [](const auto& info) {
  return "case" + std::to_string(info.index);
});

}  // namespace
}  // namespace antsar
