// d2k synth: the population manager on a pm p-file (default: the bundled arm_path task).
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "commands.h"
#include "d2k/io/pfile.h"
#include "d2k/sim/task.h"
#include "d2k/synth/filters.h"
#include "d2k/synth/pm_settings.h"
#include "d2k/synth/synthesizer.h"
#include "options.h"

namespace d2k::cli {
namespace {

long long integer_option(const Options& o, const std::string& name, long long fallback, long long lo) {
  if (!o.values.count(name)) return fallback;
  try {
    size_t used = 0;
    const long long v = std::stoll(o.get(name), &used);
    if (used == o.get(name).size() && v >= lo) return v;
  } catch (const std::exception&) {
  }
  throw UsageError("expected an integer of at least " + std::to_string(lo) + " for " + name + ", found " + o.get(name));
}

// the pm p-file's settings as the run reads them; with strict, the pm and evaluator p-files
// are also read as the run reads them and a variable no reader asks for stops the run
PmSettings read_pm(const std::string& pm, bool strict) {
  PFile p = PFile::read(pm);
  const PmSettings s = read_pm_settings(p);
  if (!strict) return s;
  make_cfg_filters(s.filters, p);
  PFile task = PFile::read(s.eval_param_file);
  read_task(task);
  const int unknown = report_unused_variables(p, true) + report_unused_variables(task, true);
  if (unknown > 0) throw ReportedError("variables d2k does not read");
  return s;
}

}  // namespace

int run_synth(const Args& args) {
  const Options o =
      parse_options(args, {"--threads", "--seed", "--out", "--budget"}, {"--quiet", "--resume", "--strict"});
  if (o.positional.size() > 1) throw UsageError("expected at most one pm p-file");
  const bool resume = o.has("--resume");
  if (resume && (!o.positional.empty() || o.values.count("--seed") || o.values.count("--budget"))) {
    throw UsageError("--resume continues the run in --out with its own pm file, seed and budget: give only --out, --threads, --quiet");
  }
  const std::string pm = o.positional.empty() ? data_dir() + "/tasks/arm_path/pm.p" : o.positional[0];
  SynthOptions so;
  so.threads = static_cast<int>(integer_option(o, "--threads", 0, 0));
  // the seed: --seed, else the pm p-file's randomSeed, else 1 (a resumed run keeps its own)
  const int pm_seed = resume ? -1 : read_pm(pm, o.has("--strict")).random_seed;
  so.seed = static_cast<std::uint64_t>(integer_option(o, "--seed", pm_seed >= 0 ? pm_seed : 1, 0));
  so.out_dir = o.get("--out", "out");
  if (o.values.count("--budget")) so.budget = static_cast<int>(integer_option(o, "--budget", 0, 1));
  so.progress = !o.has("--quiet");
  if (o.positional.empty() && !resume) std::cout << "d2k synth: the bundled default task, " << pm << "\n";
  const SynthSummary s = resume ? resume_synthesis(so.out_dir, so) : synthesize(pm, so);
  if (so.progress && isatty(2)) std::fprintf(stderr, "\n");
  std::printf("stopped: %s\n", s.stop.c_str());
  std::printf("%lld evaluations in %.1f s (%.0f/s on %s threads; evaluation %.0f%% of thread time)\n",
              static_cast<long long>(s.evaluations), s.seconds, s.seconds > 0 ? s.evaluations / s.seconds : 0.0,
              so.threads > 0 ? std::to_string(so.threads).c_str() : "all",
              s.seconds > 0 ? 100.0 * s.evaluation_seconds / (s.seconds * std::max(1, so.threads)) : 0.0);
  std::printf("requirement group %d; feasibly-optimal set of %zu (%s)\n", s.group, s.optimal.size(),
              s.feasible ? "feasible" : "none feasible yet");
  for (size_t i : s.optimal) {
    const Individual& ind = s.population[i];
    std::printf("  design%llu:", static_cast<unsigned long long>(ind.birth));
    for (double v : ind.raw) std::printf(" %.4g", v);
    std::printf("%s%s\n", ind.reason.empty() ? "" : "  - ", ind.reason.c_str());
  }
  std::printf("wrote %s/pop.l, %s/optimal.l, %s/evaluations.csv and %zu files in %s/optimal/\n", so.out_dir.c_str(),
              so.out_dir.c_str(), so.out_dir.c_str(), s.exported.size(), so.out_dir.c_str());
  return kOk;
}

}  // namespace d2k::cli
