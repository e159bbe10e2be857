#include "launcher/sweep/plan.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "world/seeds.h"

namespace antsar::sweep {

std::string setting_key(Kind kind, const Params& canonical) {
  std::string s = kind == Kind::Maze ? "maze|" : "";
  for (size_t i = 0; i < canonical.size(); ++i) {
    if (i) s += ';';
    s += canonical[i].first + "=" + canonical[i].second;
  }
  return s;
}

uint64_t run_seed(const std::string& experiment, const std::string& key, int layout,
                  int repetition) {
  return sweep_run_seed(experiment.c_str(), key.c_str(), layout, repetition);
}

std::string run_id(const std::string& experiment, const std::string& key, int layout,
                   int repetition) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%016llx-l%03d-r%04d",
                static_cast<unsigned long long>(sweep_setting_hash(experiment.c_str(), key.c_str())), layout, repetition);
  return buf;
}

Plan make_plan(const Experiment& e, const Backend& backend) {
  Plan plan;
  plan.experiment = e.name;
  std::map<std::string, size_t> by_id;
  for (size_t pi = 0; pi < e.parts.size(); ++pi) {
    const Part& part = e.parts[pi];
    PartPlan pp;
    std::set<std::string> seen;
    const auto swept_keys = part.swept_keys();
    for (const GridBlock& block : part.grid) {
      // Odometer over the block's axes, the first axis outermost.
      std::vector<size_t> idx(block.size(), 0);
      while (true) {
        Setting s;
        s.params = part.fixed;
        for (size_t a = 0; a < block.size(); ++a)
          s.params.emplace_back(block[a].key, block[a].values[idx[a]]);
        for (const auto& k : swept_keys) {
          std::string v;
          for (auto& [pk, pv] : s.params)
            if (pk == k) v = pv;
          s.swept.emplace_back(k, v);
        }
        Params canon = backend.canonical ? backend.canonical(s.params) : s.params;
        s.key = setting_key(part.kind, canon);
        if (seen.insert(s.key).second) {
          for (int layout : part.layouts) {
            for (int rep = 0; rep < part.repetitions; ++rep) {
              std::string id = run_id(e.name, s.key, layout, rep);
              auto it = by_id.find(id);
              size_t ri;
              if (it == by_id.end()) {
                PlannedRun r;
                r.run_id = id;
                r.setting_key = s.key;
                r.kind = part.kind;
                r.layout = layout;
                r.repetition = rep;
                r.seed = run_seed(e.name, s.key, layout, rep);
                r.params = s.params;
                ri = plan.runs.size();
                plan.runs.push_back(std::move(r));
                by_id.emplace(id, ri);
              } else {
                ri = it->second;
              }
              auto& parts = plan.runs[ri].parts;
              if (std::find(parts.begin(), parts.end(), pi) == parts.end()) parts.push_back(pi);
              s.runs.push_back(ri);
            }
          }
          pp.settings.push_back(std::move(s));
        }
        // advance
        size_t a = block.size();
        while (a > 0) {
          --a;
          if (++idx[a] < block[a].values.size()) break;
          idx[a] = 0;
          if (a == 0) { a = block.size() + 1; break; }
        }
        if (block.empty() || a == block.size() + 1) break;
      }
    }
    plan.parts.push_back(std::move(pp));
  }
  return plan;
}

}  // namespace antsar::sweep
