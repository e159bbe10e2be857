#include "launcher/sweep/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "launcher/sweep/atomic_file.h"
#include "launcher/sweep/svg_chart.h"

namespace antsar::sweep {

namespace fs = std::filesystem;

namespace {

size_t column_of(const std::vector<std::string>& header, const std::string& name) {
  auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? header.size() : static_cast<size_t>(it - header.begin());
}

std::string value_of(const Params& p, const std::string& key) {
  for (auto& [k, v] : p)
    if (k == key) return v;
  return "";
}

std::string shown(const std::string& v) { return v.empty() ? "(default)" : v; }

// Axis and legend text for the common metrics (the tables keep the names).
std::string metric_text(const std::string& m) {
  static const std::pair<const char*, const char*> kText[] = {
      {"phase1.team_steps", "team steps (Phase I)"},
      {"phase1.team_energy", "team energy (Phase I)"},
      {"phase1.ticks", "ticks to discovery"},
      {"phase1.coverage", "coverage"},
      {"phase1.mapped_coverage", "mapped coverage"},
      {"phase2.ticks", "Phase II ticks (discovery to closed chain)"},
      {"phase2.hops", "hops in the relay route"},
      {"phase2.ticks_per_path", "Phase II ticks per step of the S-T maze path"},
      {"success_share", "share of successful runs"},
      {"phase2.cost", "relay route cost (m)"},
      {"phase2.energy", "Phase II team energy"},
      {"return.ticks", "return ticks"},
      {"total_energy", "total team energy"},
      {"complexity", "maze complexity (turns)"},
  };
  for (auto& [k, t] : kText)
    if (m == k) return t;
  return m;
}

std::string label_for(const Figure& f, const std::string& value) {
  for (auto& [k, l] : f.labels)
    if (k == value) return l;
  return shown(value);
}

std::string metric_label(const Figure& f, const std::string& m) {
  for (auto& [k, l] : f.labels)
    if (k == m) return l;
  return metric_text(m);
}

std::string setting_label(const Setting& s) {
  std::string out;
  for (auto& [k, v] : s.swept) {
    if (!out.empty()) out += ", ";
    out += k + "=" + shown(v);
  }
  return out.empty() ? "(all)" : out;
}

std::string file_safe(const std::string& s) {
  std::string out;
  for (char c : s) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '-' || c == '_';
    char ch = ok ? c : '_';
    if (ch == '_' && !out.empty() && out.back() == '_') continue;  // no "__"
    out += ch;
  }
  return out;
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

// Values of a swept key in grid order (over all blocks).
std::vector<std::string> axis_values(const Part& p, const std::string& key) {
  std::vector<std::string> out;
  for (auto& block : p.grid)
    for (auto& axis : block)
      if (axis.key == key)
        for (auto& v : axis.values)
          if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  // Settings whose block does not sweep the key take the fixed/default value.
  return out;
}

std::vector<std::string> axis_values_from_settings(const Part& p, const PartPlan& pp,
                                                   const std::string& key) {
  std::vector<std::string> out = axis_values(p, key);
  for (auto& s : pp.settings) {
    std::string v = value_of(s.swept, key);
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  return out;
}

std::string cell_text(const Summary& s) {
  if (s.n_used == 0) return "-";
  std::string out = short_number(s.mean);
  if (std::isfinite(s.sd))
    out += " ± " + short_number(s.sd) + " [" + short_number(s.ci_lo) + ", " +
           short_number(s.ci_hi) + "]";
  return out;
}

}  // namespace

std::string short_number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "-" : (v > 0 ? "inf" : "-inf");
  char buf[64];
  double a = std::fabs(v);
  if (a >= 1e7) std::snprintf(buf, sizeof buf, "%.3e", v);
  else if (a >= 100) std::snprintf(buf, sizeof buf, "%.0f", v);
  else if (a >= 10) std::snprintf(buf, sizeof buf, "%.1f", v);
  else if (a >= 1) std::snprintf(buf, sizeof buf, "%.2f", v);
  else if (a == 0) return "0";
  else std::snprintf(buf, sizeof buf, "%.3g", v);
  std::string s = buf;
  if (s == "-0") s = "0";
  return s;
}

static bool is_success(const CsvTable& rows, const CsvRow& row, const std::string& success) {
  if (success == "ok") {
    const size_t c = column_of(rows.header, "status");
    return c < row.size() && row[c] == "ok";
  }
  const size_t c = column_of(rows.header, success);
  double flag;
  return c < row.size() && parse_number(row[c], flag) && flag != 0;
}

Summary summarize_runs(const CsvTable& rows, const std::vector<size_t>& runs,
                       const std::string& metric, const std::string& success) {
  const size_t c_metric = column_of(rows.header, metric);
  std::vector<double> values;
  int failed = 0, present = 0;
  for (size_t i : runs) {
    if (i >= rows.rows.size() || rows.rows[i].empty()) continue;
    const CsvRow& row = rows.rows[i];
    ++present;
    const bool ok = is_success(rows, row, success);
    if (metric == kSuccessShare) {
      failed += !ok;
      values.push_back(ok ? 1.0 : 0.0);
      continue;
    }
    if (!ok) {
      ++failed;
      continue;
    }
    double v;
    if (c_metric < row.size() && parse_number(row[c_metric], v) && std::isfinite(v))
      values.push_back(v);
  }
  Summary s = summarize(values, failed);
  s.n = present;
  return s;
}

std::vector<ChartFile> write_outputs(const std::string& dir_name, const Experiment& e,
                                     const Plan& plan, const CsvTable& rows,
                                     const ReportInfo& info) {
  const fs::path dir(dir_name);
  std::vector<ChartFile> charts;

  // summary.csv
  std::vector<std::string> keys;
  for (auto& part : e.parts)
    for (auto& k : part.swept_keys())
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  {
    CsvRow h = {"part", "setting"};
    for (auto& k : keys) h.push_back(k);
    for (const char* c : {"metric", "n", "n_failed", "mean", "sd", "ci95_lo", "ci95_hi", "min", "max"})
      h.push_back(c);
    std::string text = csv_line(h);
    for (size_t pi = 0; pi < e.parts.size(); ++pi) {
      const Part& part = e.parts[pi];
      for (const Setting& s : plan.parts[pi].settings) {
        for (auto& m : part.metrics) {
          Summary st = summarize_runs(rows, s.runs, m, part.success);
          CsvRow r = {part.name, setting_label(s)};
          auto swept = part.swept_keys();
          for (auto& k : keys)
            r.push_back(std::find(swept.begin(), swept.end(), k) != swept.end() ? value_of(s.swept, k) : "");
          r.push_back(m);
          r.push_back(std::to_string(st.n));
          r.push_back(std::to_string(st.n_failed));
          for (double v : {st.mean, st.sd, st.ci_lo, st.ci_hi, st.min, st.max})
            r.push_back(format_number(v));
          text += csv_line(r);
        }
      }
    }
    write_file_atomic(dir / "summary.csv", text);
  }

  // Charts.
  for (size_t pi = 0; pi < e.parts.size(); ++pi) {
    const Part& part = e.parts[pi];
    const PartPlan& pp = plan.parts[pi];
    for (const Figure& f : part.figures) {
      std::vector<std::string> xs = axis_values_from_settings(part, pp, f.x);
      std::vector<std::string> panels = f.panel.empty()
                                            ? std::vector<std::string>{""}
                                            : axis_values_from_settings(part, pp, f.panel);
      // Series: combinations of the series keys, in order of appearance.
      std::vector<std::vector<std::string>> combos;
      for (auto& s : pp.settings) {
        std::vector<std::string> c;
        for (auto& k : f.series) c.push_back(value_of(s.swept, k));
        if (std::find(combos.begin(), combos.end(), c) == combos.end()) combos.push_back(c);
      }
      if (combos.empty()) combos.push_back({});
      std::vector<std::vector<std::string>> groups;  // y metrics per chart
      if (f.combine) groups.push_back(f.y);
      else
        for (auto& m : f.y) groups.push_back({m});

      for (auto& pv : panels) {
        for (auto& ys : groups) {
          ChartData c;
          c.kind = f.kind;
          c.log_y = f.log_y;
          c.x_label = f.x_label.empty() ? f.x : f.x_label;
          c.y_label = !f.y_label.empty() && (f.combine || f.y.size() == 1) ? f.y_label
                      : f.combine ? "value" : metric_label(f, ys[0]);
          std::string title = f.title.empty() ? (part.title.empty() ? part.name : part.title) : f.title;
          if (!f.combine && f.y.size() > 1) title += ": " + metric_label(f, ys[0]);
          if (!f.panel.empty()) title += " (" + f.panel + "=" + label_for(f, pv) + ")";
          c.title = title;
          c.note = ys.size() == 1 && ys[0] == kSuccessShare ? "share of all runs; error bars: 95% CI"
                                                              : "mean of successful runs; error bars: 95% CI";
          bool numeric = true;
          for (auto& x : xs) {
            c.x.push_back(label_for(f, x));
            double v;
            if (parse_number(x, v)) c.x_values.push_back(v);
            else numeric = false;
          }
          if (!numeric) c.x_values.clear();
          auto add_series = [&](const std::string& name, const std::vector<std::string>& combo,
                                const std::string& metric) {
            ChartSeries s;
            s.name = name;
            for (auto& x : xs) {
              std::vector<size_t> runs;
              for (auto& st : pp.settings) {
                if (value_of(st.swept, f.x) != x) continue;
                if (!f.panel.empty() && value_of(st.swept, f.panel) != pv) continue;
                bool match = true;
                for (size_t k = 0; k < f.series.size(); ++k)
                  if (value_of(st.swept, f.series[k]) != combo[k]) match = false;
                if (!match) continue;
                runs.insert(runs.end(), st.runs.begin(), st.runs.end());
              }
              Summary sm = summarize_runs(rows, runs, metric, part.success);
              s.y.push_back(sm.mean);
              s.lo.push_back(sm.ci_lo);
              s.hi.push_back(sm.ci_hi);
            }
            c.series.push_back(std::move(s));
          };
          if (f.combine) {
            for (auto& m : ys) add_series(metric_label(f, m), {}, m);
          } else {
            for (auto& combo : combos) {
              std::string name;
              for (size_t k = 0; k < combo.size(); ++k) {
                if (k) name += ", ";
                name += label_for(f, combo[k]);
              }
              add_series(name.empty() ? metric_label(f, ys[0]) : name, combo, ys[0]);
            }
          }
          std::string file = f.name;
          if (!f.combine && f.y.size() > 1) file += "_" + file_safe(ys[0]);
          if (!f.panel.empty()) file += "_" + file_safe(pv);
          file += ".svg";
          write_file_atomic(dir / file, render_svg(c));
          charts.push_back({pi, file, c.title});
        }
      }
    }
  }

  // report.md
  std::ostringstream md;
  md << "# " << (e.title.empty() ? e.name : e.title) << "\n\n";
  md << "Experiment `" << e.name << "` (" << e.source << "), engine `" << info.engine << "`";
  if (!info.command.empty()) md << ", run as `" << info.command << "`";
  md << ".\n\n";
  const RunnerStats& st = info.stats;
  md << "- runs: " << st.planned << " planned, " << st.reused << " reused from runs.csv, "
     << st.executed << " executed now";
  if (st.executed)
    md << " in " << format_duration(st.seconds) << " ("
       << short_number(st.seconds > 0 ? st.executed / st.seconds : 0) << " runs/s on " << info.jobs
       << " jobs)";
  md << "\n- failed runs: " << st.failed << "\n";
  if (!st.complete)
    md << "- **incomplete**: " << (st.planned - st.reused - st.executed)
       << " runs are missing; run the same command again to finish (it resumes)\n";
  if (st.unplanned)
    md << "- runs.csv also holds " << st.unplanned << " rows of other plans (kept, not summarised)\n";
  md << "- every run is seeded from (experiment `" << e.name
     << "`, setting, layout, repetition), so the sweep is reproducible; identical settings "
        "shared by several parts are run once.\n";
  md << "- tables: mean ± sample sd [95% CI of the mean, Student t] over the successful runs. "
        "**Failed runs** (victim not found or chain not closed before max_ticks, or an error) "
        "count in n and in the *failed* column, and their metrics are **excluded** from the "
        "statistics.\n";
  md << "- files: `runs.csv` (one row per run, every parameter and metric), `summary.csv` (per "
        "setting and metric: n, n_failed, mean, sd, ci95_lo, ci95_hi, min, max).\n\n";

  for (size_t pi = 0; pi < e.parts.size(); ++pi) {
    const Part& part = e.parts[pi];
    const PartPlan& pp = plan.parts[pi];
    md << "## " << (part.title.empty() ? part.name : part.title) << "\n\n";
    if (!part.description.empty()) md << part.description << "\n\n";
    md << "Part `" << part.name << "`: " << pp.settings.size() << " settings x "
       << part.layouts.size() << " layouts";
    if (part.kind == Kind::Run) md << " x " << part.repetitions << " repetitions";
    else md << " (mazes only, no simulation)";
    if (!part.fixed.empty()) {
      md << "; fixed: ";
      for (size_t i = 0; i < part.fixed.size(); ++i)
        md << (i ? ", " : "") << "`" << part.fixed[i].first << "=" << part.fixed[i].second << "`";
    }
    md << ".\n";
    if (part.success == "ok")
      md << "A run counts as *failed* here unless its whole mission succeeded (status `ok`).\n\n";
    else
      md << "A run counts as *failed* here when `" << part.success
         << "` is 0 (later phases may still have failed: see `status` and `reason` in runs.csv).\n\n";

    auto swept = part.swept_keys();
    md << "|";
    for (auto& k : swept) md << " " << md_cell(k) << " |";
    md << " n | failed |";
    for (auto& m : part.metrics) {
      md << " " << md_cell(m) << " |";
      if (part.reference && part.reference->metric == m) md << " " << md_cell(part.reference->label) << " |";
    }
    md << "\n|";
    size_t ncols = swept.size() + 2 + part.metrics.size() + (part.reference ? 1 : 0);
    for (size_t i = 0; i < ncols; ++i) md << (i < swept.size() ? "---|" : "---:|");
    md << "\n";
    std::map<std::string, int> reasons;
    for (const Setting& s : pp.settings) {
      md << "|";
      for (auto& k : swept) md << " " << md_cell(shown(value_of(s.swept, k))) << " |";
      Summary first = summarize_runs(rows, s.runs, part.metrics.front(), part.success);
      md << " " << first.n << " | " << first.n_failed << " |";
      for (auto& m : part.metrics) {
        md << " " << md_cell(cell_text(summarize_runs(rows, s.runs, m, part.success))) << " |";
        if (part.reference && part.reference->metric == m) {
          std::string key = value_of(s.swept, part.reference->key);
          std::string ref = "-";
          for (auto& [k, v] : part.reference->values)
            if (k == key) ref = format_number(v);
          md << " " << ref << " |";
        }
      }
      md << "\n";
      const size_t c_reason = column_of(rows.header, "reason");
      for (size_t i : s.runs)
        if (i < rows.rows.size() && !rows.rows[i].empty() &&
            !is_success(rows, rows.rows[i], part.success))
          ++reasons[rows.rows[i][c_reason]];
    }
    md << "\n";
    if (!reasons.empty()) {
      md << "Failed runs by reason:";
      for (auto& [r, n] : reasons) md << " `" << md_cell(r) << "` x " << n << ";";
      md << "\n\n";
    }
    for (auto& c : charts)
      if (c.part == pi) md << "![" << c.title << "](" << c.file << ")\n\n";
  }
  write_file_atomic(dir / "report.md", md.str());
  return charts;
}

}  // namespace antsar::sweep
