#include "d2k/synth/run_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>

#include "d2k/sim/evaluation_json.h"
#include "d2k/synth/selection.h"

namespace d2k {
namespace {

std::string number(double v, int digits = 4) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// the unit of the metric's values in its mode (energyMetric: W, but J for INTEGRAL)
std::string unit_of(const MetricSpec& m) {
  const MetricInfo* info = find_metric(m.name);
  return info ? d2k::unit_of(*info, m.mode) : "-";
}

std::string requirement_text(const MetricSpec& m) {
  return m.op == Comparison::Nop ? "NOP" : std::string(to_string(m.op)) + " " + number(m.thresh, 6);
}

double mass_of(const ExportedDesign& d) {
  return d.evaluation.ok() ? d.evaluation.value(MetricId::Mass, MetricMode::None) : std::nan("");
}

// the optimal design that comes closest: the best fitness when every requirement counts
std::size_t best_member(const SynthSummary& s, const GroupScoring& all) {
  std::size_t best = s.optimal.front();
  double top = -INFINITY;
  for (std::size_t i : s.optimal) {
    const double f = all.log_fitness(s.population[i].raw);
    if (f > top) top = f, best = i;
  }
  return best;
}

// the first requirement the design misses, by group then metric order; npos when none
std::size_t first_missed(const SynthSummary& s, const std::vector<double>& raw) {
  const std::vector<int> groups = requirement_groups(s.metrics, s.selection_mode);
  std::size_t missed = std::string::npos;
  for (std::size_t k = 0; k < s.metrics.size(); ++k) {
    if (satisfies(s.metrics[k], raw[k])) continue;
    if (missed == std::string::npos || groups[k] < groups[missed]) missed = k;
  }
  return missed;
}

std::string not_feasible_verdict(const SynthSummary& s) {
  const std::string advice = "; try --budget " + std::to_string(std::max<std::int64_t>(2 * s.evaluations, 100)) +
                             " or another --seed";
  if (s.optimal.empty()) return "not feasible: no design was evaluated" + advice;
  const GroupScoring all(s.metrics, s.selection_mode, s.last_group);
  const Individual& best = s.population[best_member(s, all)];
  const std::size_t k = first_missed(s, best.raw);
  std::string text = "not feasible: the best design (design" + std::to_string(best.birth) + ")";
  if (best.failed) return text + " failed to evaluate: " + best.reason + advice;
  if (k == std::string::npos) return text + " meets every requirement but is not in the optimal set" + advice;
  const MetricSpec& m = s.metrics[k];
  const std::vector<int> groups = requirement_groups(s.metrics, s.selection_mode);
  text += " fails " + m.name + (m.mode == MetricMode::None ? "" : std::string(" ") + to_string(m.mode)) + " " +
          number(best.raw[k]) + ", required " + requirement_text(m) + " (group " + std::to_string(groups[k]) + ")";
  if (!best.reason.empty()) text += " - " + best.reason;
  return text + advice;
}

const ExportedDesign* lightest_feasible(const SynthSummary& s) {
  const ExportedDesign* lightest = nullptr;
  for (const ExportedDesign& d : s.designs)
    if (d.feasible && (!lightest || mass_of(d) < mass_of(*lightest))) lightest = &d;
  return lightest;
}

// the verdict's design as summary.json's "best": every requirement it misses, with its margin
nlohmann::json best_json(const SynthSummary& s) {
  using nlohmann::json;
  const std::size_t i = verdict_member(s);
  if (i == std::string::npos) return nullptr;
  const Individual& ind = s.population[i];
  const std::vector<int> groups = requirement_groups(s.metrics, s.selection_mode);
  json misses = json::array();
  for (std::size_t k = 0; k < s.metrics.size() && k < ind.raw.size(); ++k) {
    const MetricSpec& m = s.metrics[k];
    if (satisfies(m, ind.raw[k])) continue;
    const double margin = requirement_margin(m, ind.raw[k]);
    misses.push_back({{"column", metric_column(m)}, {"unit", unit_of(m)}, {"value", std::isfinite(ind.raw[k]) ? json(ind.raw[k]) : json(nullptr)},
                      {"op", to_string(m.op)}, {"thresh", m.thresh}, {"group", groups[k]},
                      {"margin", std::isfinite(margin) ? json(margin) : json(nullptr)}});
  }
  json best = {{"birth", ind.birth}, {"file", nullptr}, {"feasible", false}, {"failed", ind.failed},
               {"reason", ind.reason}, {"misses", misses}};
  for (const ExportedDesign& d : s.designs) {
    if (d.member != i) continue;
    best["file"] = d.file;
    best["feasible"] = d.feasible;
  }
  return best;
}

// 16 hexadecimal digits
std::string hex_hash(std::uint64_t h) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string pad(const std::string& text, std::size_t width) {
  return text.size() >= width ? text + "  " : text + std::string(width - text.size() + 2, ' ');
}

}  // namespace

std::size_t verdict_member(const SynthSummary& s) {
  if (s.optimal.empty()) return std::string::npos;
  if (s.feasible) {
    const ExportedDesign* d = lightest_feasible(s);
    if (d) return d->member;
  }
  return best_member(s, GroupScoring(s.metrics, s.selection_mode, s.last_group));
}

std::string utc_timestamp(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string run_verdict(const SynthSummary& s) {
  if (!s.feasible) return not_feasible_verdict(s);
  int count = 0;
  for (const ExportedDesign& d : s.designs) count += d.feasible;
  const ExportedDesign* lightest = lightest_feasible(s);
  std::string text = "feasible: " + std::to_string(count) + (count == 1 ? " design meets" : " designs meet") +
                     " every requirement";
  if (s.first_feasible) text += " (the first at evaluation " + std::to_string(*s.first_feasible) + ")";
  return text + "; lightest " + lightest->file + ", " + number(mass_of(*lightest), 3) + " kg";
}

std::string optimal_table(const SynthSummary& s) {
  // rows of cells: the head (metric, its unit and requirement), then one row per design
  std::vector<std::vector<std::string>> rows(2);
  rows[0] = {"design", "feasible"};
  rows[1] = {"", "all groups"};
  for (const MetricSpec& m : s.metrics) {
    rows[0].push_back(metric_column(m) + " (" + unit_of(m) + ")");
    rows[1].push_back(requirement_text(m));
  }
  rows[0].push_back("files");
  rows[1].push_back("");
  for (const ExportedDesign& d : s.designs) {
    const Individual& ind = s.population[d.member];
    std::vector<std::string> row = {"design" + std::to_string(ind.birth), d.feasible ? "yes" : "no"};
    for (std::size_t k = 0; k < s.metrics.size(); ++k) {
      const double margin = requirement_margin(s.metrics[k], ind.raw[k]);
      std::string cell = number(ind.raw[k]);
      if (!std::isnan(margin)) cell += std::string(" (") + (margin >= 0 ? "+" : "") + number(margin, 3) + ")";
      row.push_back(cell);
    }
    row.push_back(d.file + (d.mjcf.empty() ? "" : ", " + d.mjcf));
    rows.push_back(std::move(row));
  }
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::string out;
  for (const auto& row : rows) {
    std::string line = "  ";
    for (std::size_t c = 0; c < row.size(); ++c) line += c + 1 == row.size() ? row[c] : pad(row[c], width[c]);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

std::string summary_json(const SynthSummary& s) {
  using nlohmann::json;
  const std::vector<int> groups = requirement_groups(s.metrics, s.selection_mode);
  json requirements = json::array();
  for (std::size_t k = 0; k < s.metrics.size(); ++k) {
    const MetricSpec& m = s.metrics[k];
    requirements.push_back({{"column", metric_column(m)}, {"unit", unit_of(m)}, {"op", to_string(m.op)},
                            {"thresh", m.op == Comparison::Nop ? json(nullptr) : json(m.thresh)}, {"group", groups[k]}});
  }
  json designs = json::array();
  for (const ExportedDesign& d : s.designs) {
    const Individual& ind = s.population[d.member];
    json values = json::object();
    for (std::size_t k = 0; k < s.metrics.size(); ++k)
      values[metric_column(s.metrics[k])] = std::isfinite(ind.raw[k]) ? json(ind.raw[k]) : json(nullptr);
    designs.push_back({{"file", d.file}, {"mjcf", d.mjcf.empty() ? json(nullptr) : json(d.mjcf)},
                       {"birth", ind.birth}, {"feasible", d.feasible}, {"values", values},
                       {"metrics", metrics_json(d.evaluation)}, {"status", to_string(d.evaluation.status)},
                       {"reason", d.evaluation.reason}});
  }
  json group_counts = json::array();
  for (const GroupCounts& n : s.groups) {
    group_counts.push_back({{"made", n.made}, {"invalid", n.invalid}, {"duplicate", n.duplicate}, {"filtered", n.filtered},
                      {"evaluated", n.evaluated}, {"completed", n.completed}, {"stuck", n.stuck},
                      {"timeout", n.timeout}, {"failed", n.failed}, {"feasible", n.feasible}});
  }
  const json j = {{"feasible", s.feasible},
                  {"verdict", run_verdict(s)},
                  {"evaluations", s.evaluations},
                  {"first_feasible_evaluation", s.first_feasible ? json(*s.first_feasible) : json(nullptr)},
                  {"requirement_group", s.group},
                  {"last_requirement_group", s.last_group},
                  {"seconds", s.seconds},
                  {"stop", s.stop},
                  {"search", s.random_search ? "random" : "ga"},
                  {"seed", s.seed},
                  {"threads", s.threads},
                  {"d2k_version", D2K_VERSION},
                  {"pm_hash", hex_hash(s.pm_hash)},
                  {"date", s.date.empty() ? json(nullptr) : json(s.date)},
                  {"best", best_json(s)},
                  {"requirements", requirements},
                  {"designs", designs},
                  {"groups", group_counts}};
  return j.dump(1) + "\n";
}

}  // namespace d2k
