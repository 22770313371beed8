// Synthesis speed and quality, measured in one run: evaluations per second with 1 and 2
// threads, the pm's own share of the time, peak memory, the GA against random search on the
// same budget for the arm task, then the same comparison for the payload task.
// usage: bench_synth [PM.p] [BUDGET] [PAYLOAD_PM.p] [PAYLOAD_BUDGET] [PAYLOAD_SEEDS]
//   (defaults: tests/data/synth_run/pm.p, 160, tasks/payload_lift/pm.p, 600, 3)
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <string>
#include <vector>

#include "d2k/io/input_error.h"
#include "d2k/report/run_log.h"
#include "d2k/synth/synthesizer.h"

namespace {

// what a run's evaluation log says about the payload task's requirements
struct PayloadFigures {
  int evaluations = 0;
  int completed = 0;       // designs that completed the path
  int feasible = 0;        // ... with MAX saturation <= 1
  int first_feasible = -1;  // index of the first such evaluation, -1: none
  double best_mass = NAN;  // kg, lightest such design
  double seconds = 0;
};

PayloadFigures payload_figures(const std::string& log_file) {
  PayloadFigures f;
  const d2k::RunLog log = d2k::read_run_log(log_file);
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(log.metrics.begin(), log.metrics.end(), name) - log.metrics.begin());
  };
  const size_t completion = column("pathCompletionMetric"), saturation = column("actuatorSaturationMetric.MAX"),
               mass = column("massMetric");
  if (std::max({completion, saturation, mass}) >= log.metrics.size()) {
    std::fprintf(stderr, "%s: expected pathCompletionMetric, actuatorSaturationMetric.MAX and massMetric columns\n",
                 log_file.c_str());
    return f;
  }
  for (const d2k::RunLogRow& row : log.rows) {
    ++f.evaluations;
    if (!row.ok || row.metrics[completion] < 1) continue;
    ++f.completed;
    if (row.metrics[saturation] > 1) continue;
    ++f.feasible;
    if (f.first_feasible < 0) f.first_feasible = static_cast<int>(row.index);
    const double m = row.metrics[mass];
    if (std::isnan(f.best_mass) || m < f.best_mass) f.best_mass = m;
  }
  return f;
}

d2k::SynthSummary run(const std::string& pm, int threads, std::uint64_t seed, bool random, int budget,
                      PayloadFigures* figures = nullptr) {
  d2k::SynthOptions o;
  o.threads = threads;
  o.seed = seed;
  o.progress = false;
  o.random_search = random;
  o.budget = budget;
  o.out_dir = (std::filesystem::temp_directory_path() / ("d2k_bench_synth_" + std::to_string(::getpid()))).string();
  d2k::SynthSummary s = d2k::synthesize(pm, o);
  if (figures) {
    *figures = payload_figures(o.out_dir + "/evaluations.csv");
    figures->seconds = s.seconds;
  }
  std::filesystem::remove_all(o.out_dir);
  return s;
}

// the best first-metric value and whether any design met every requirement of group 0
double best_first_metric(const d2k::SynthSummary& s) {
  double best = -INFINITY;
  for (const auto& i : s.population)
    if (!i.failed && !i.raw.empty()) best = std::max(best, i.raw[0]);
  return best;
}

void print_payload(const char* who, const PayloadFigures& f) {
  std::printf("  %-13s %4d evaluations in %6.1f s: %4d completed, %4d feasible (saturation <= 1)", who, f.evaluations,
              f.seconds, f.completed, f.feasible);
  if (f.first_feasible >= 0) std::printf(", first at %d, lightest %.2f kg\n", f.first_feasible, f.best_mass);
  else std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string pm = argc > 1 ? argv[1] : D2K_DATA_DIR "/tests/data/synth_run/pm.p";
  const int budget = argc > 2 ? std::atoi(argv[2]) : 160;
  const std::string payload_pm = argc > 3 ? argv[3] : D2K_DATA_DIR "/tasks/payload_lift/pm.p";
  const int payload_budget = argc > 4 ? std::atoi(argv[4]) : 600;
  const int payload_seeds = argc > 5 ? std::atoi(argv[5]) : 3;
  const d2k::SynthSummary one = run(pm, 1, 1, false, budget);
  const d2k::SynthSummary two = run(pm, 2, 1, false, budget);
  const double r1 = one.evaluations / one.seconds, r2 = two.evaluations / two.seconds;
  std::printf("pm file: %s, budget %d evaluations\n", pm.c_str(), budget);
  std::printf("1 thread:  %6.1f evaluations/s\n", r1);
  std::printf("2 threads: %6.1f evaluations/s   speed-up %.2fx (aim >= 1.8x)\n", r2, r2 / r1);
  const double overhead = (one.seconds - one.evaluation_seconds) / one.evaluation_seconds;
  std::printf("pm's own time (selection, operators, logging) / evaluation time, 1 thread: %.1f%% (aim <= 5%%)\n",
              100 * overhead);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("peak memory so far: %.1f MB\n", ru.ru_maxrss / 1024.0);
  int ga_wins = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const double ga = best_first_metric(run(pm, 2, seed, false, budget));
    const double rnd = best_first_metric(run(pm, 2, seed, true, budget));
    std::printf("seed %llu: best %s  GA %.4g  random search %.4g\n", static_cast<unsigned long long>(seed),
                "first metric", ga, rnd);
    ga_wins += ga >= rnd;
  }
  std::printf("GA at least as good as random search on %d of 4 seeds\n", ga_wins);

  // the payload task: does a run find an arm whose motors carry the box (feasible for the
  // saturation group), how soon, and how light
  std::printf("\npayload task: %s, budget %d evaluations, 2 threads\n", payload_pm.c_str(), payload_budget);
  int ga_found = 0, random_found = 0;
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(payload_seeds); ++seed) {
    PayloadFigures ga, rnd;
    run(payload_pm, 2, seed, false, payload_budget, &ga);
    run(payload_pm, 2, seed, true, payload_budget, &rnd);
    std::printf("seed %llu:\n", static_cast<unsigned long long>(seed));
    print_payload("GA", ga);
    print_payload("random search", rnd);
    ga_found += ga.feasible > 0;
    random_found += rnd.feasible > 0;
  }
  std::printf("feasible design found: GA on %d of %d seeds, random search on %d of %d\n", ga_found, payload_seeds,
              random_found, payload_seeds);
  return 0;
}
