// d2k synth: the population manager on a pm p-file (default: the bundled arm_path task).
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>

#include "commands.h"
#include "d2k/io/pfile.h"
#include "d2k/sim/task.h"
#include "d2k/synth/filters.h"
#include "d2k/synth/mpi_run.h"
#include "d2k/synth/pm_settings.h"
#include "d2k/synth/run_summary.h"
#include "d2k/synth/synthesizer.h"
#include "options.h"

namespace d2k::cli {
namespace {

// a thread count beyond any machine d2k runs on: each thread gets a workspace
constexpr std::uint64_t kMaxThreads = 1024;

// the value of an integer option in [lo, hi], or fallback when not given: every digit is
// checked, so 4294967297 is refused, not cut to 1
std::uint64_t integer_option(const Options& o, const std::string& name, std::uint64_t fallback, std::uint64_t lo,
                             std::uint64_t hi) {
  if (!o.values.count(name)) return fallback;
  const std::string& text = o.get(name);
  std::uint64_t v = 0;
  bool ok = !text.empty();
  for (const char ch : text) {
    const unsigned digit = static_cast<unsigned char>(ch) - '0';
    if (digit > 9 || v > (UINT64_MAX - digit) / 10) {
      ok = false;
      break;
    }
    v = v * 10 + digit;
  }
  if (ok && v >= lo && v <= hi) return v;
  throw UsageError("expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + " for " + name +
                   ", found " + (text.empty() ? "an empty value" : "`" + text + "`"));
}

// --strict: the pm and evaluator p-files read as the run reads them, and a variable no reader
// asks for stops the run before anything is written
void check_strictly(const std::string& pm) {
  PFile p = PFile::read(pm);
  const PmSettings s = read_pm_settings(p);
  make_cfg_filters(s.filters, p);
  PFile task = PFile::read(s.eval_param_file);
  read_task(task);
  const int unknown = report_unused_variables(p, true) + report_unused_variables(task, true);
  if (unknown > 0) throw ReportedError("variables d2k does not read");
}

// the signal that asked the run to stop; a second one ends the process at once (every file
// the run writes is replaced atomically or checked on resume, so none is left damaged)
std::atomic<int> g_interrupt{0};

extern "C" void on_interrupt(int signal) {
  if (g_interrupt.exchange(signal) != 0) _exit(128 + signal);
}

void catch_interrupts() {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sa.sa_flags = SA_RESTART;  // writes in progress go on; the run checks the flag between them
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// a word as the shell reads it back
std::string shell_word(const std::string& w) {
  const bool plain = !w.empty() && std::all_of(w.begin(), w.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_./-+=:,@%", c);
  });
  if (plain) return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// the command that goes on with the run in out; ranks: the MPI job's, 0 outside one
std::string resume_command(const Options& o, const std::string& out, int ranks) {
  std::string cmd = (ranks > 1 ? "mpirun -n " + std::to_string(ranks) + " " : "") + "d2k synth --resume --out " + shell_word(out);
  for (const char* option : {"--threads", "--rank-timeout"})
    if (o.values.count(option)) cmd += std::string(" ") + option + " " + shell_word(o.get(option));
  for (const char* flag : {"--pm-only", "--quiet"})
    if (o.has(flag)) cmd += std::string(" ") + flag;
  return cmd + (ranks > 1 ? " (any number of ranks will do, or d2k alone)" : "");
}

// the stop: what the folder holds and the command that goes on; exit 128 + signal (130, 143),
// or kRankLost; ranks: the MPI job's, 0 outside one
int report_interrupt(const RunInterrupted& e, const Options& o, const std::string& out, int ranks) {
  const std::string name = e.signal == SIGINT ? "SIGINT" : e.signal == SIGTERM ? "SIGTERM" : "a signal";
  // mpirun sends SIGTERM to every rank when one of them ends
  const std::string why = !e.lost.empty() ? e.lost
                          : ranks > 1     ? "stopped by " + name + " (from mpirun when a rank ended, or from you)"
                                          : "stopped by " + name;
  const int status = e.lost.empty() ? 128 + e.signal : kRankLost;
  if (!e.checkpointed) {
    std::fprintf(stderr, "\nd2k synth: %s before the first batch was checkpointed: nothing to resume; "
                         "start the run again with --force\n", why.c_str());
    return status;
  }
  std::fprintf(stderr, "\nd2k synth: %s; the batch in flight was dropped and %s/checkpoint.json holds "
                       "%lld evaluations\nresume with: %s\n", why.c_str(), out.c_str(),
               static_cast<long long>(*e.checkpointed), resume_command(o, out, ranks).c_str());
  return status;
}

// under mpirun or srun: MPI started, for one run over every rank; none outside a launcher
std::optional<MpiRun> start_mpi(const Options& o, int threads) {
  const bool mpi_options = o.has("--pm-only") || o.values.count("--rank-timeout");
  if (launched_ranks() <= 1) {
    if (mpi_options) throw UsageError("--pm-only and --rank-timeout are for a run over several MPI ranks (mpirun -n R, docs/scale-out.md)");
    return std::nullopt;
  }
  MpiRunOptions m;
  m.threads = threads;
  m.pm_evaluates = !o.has("--pm-only");
  m.rank_timeout = static_cast<double>(integer_option(o, "--rank-timeout", 600, 1, 1000000));
  m.interrupt = &g_interrupt;
  try {
    return std::optional<MpiRun>(std::in_place, m);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "d2k synth: %s\n", e.what());
    throw ReportedError("no MPI");
  }
}

// the end of a run: why it stopped, the verdict, the optimal designs and what to run next
void print_result(const SynthSummary& s, const std::string& out) {
  std::printf("stopped: %s\n", s.stop.c_str());
  std::printf("%lld evaluations in %.1f s (%.0f/s on %d threads; evaluation %.0f%% of thread time)\n",
              static_cast<long long>(s.evaluations), s.seconds, s.seconds > 0 ? s.evaluations / s.seconds : 0.0,
              s.threads,
              s.seconds > 0 ? 100.0 * s.evaluation_seconds / (s.seconds * std::max(1, s.threads)) : 0.0);
  std::printf("requirement group %d (of 0..%d); feasibly-optimal set of %zu\n", s.group, s.last_group, s.optimal.size());
  std::printf("%s\n", run_verdict(s).c_str());
  std::printf("%s", optimal_table(s).c_str());
  std::printf("wrote %s/summary.json, pop.l, optimal.l, evaluations.csv, designs.l and %zu files in %s/optimal/\n",
              out.c_str(), s.exported.size(), out.c_str());
  if (!s.designs.empty()) {
    const ExportedDesign& first = s.designs.front();
    const std::string cfg = out + "/" + first.file;
    std::printf("next: d2k eval %s %s\n      d2k report %s\n      d2k view %s --task %s -o %s/view\n",
                s.eval_file.c_str(), cfg.c_str(), out.c_str(), cfg.c_str(), s.eval_file.c_str(),
                out.c_str());
  }
}

}  // namespace

int run_synth(const Args& args) {
  const Options o = parse_options(args, {"--threads", "--seed", "--out", "--budget", "--search", "--rank-timeout"},
                                  {"--quiet", "--resume", "--strict", "--force", "--pm-only"});
  if (o.positional.size() > 1) throw UsageError("expected at most one pm p-file");
  const bool resume = o.has("--resume");
  if (resume && (!o.positional.empty() || o.values.count("--seed") || o.values.count("--budget") ||
                 o.values.count("--search"))) {
    throw UsageError("--resume continues the run in --out with its own pm file, seed, budget and search: give only --out, --threads, --quiet (and --pm-only, --rank-timeout under MPI)");
  }
  if (resume && o.has("--force")) throw UsageError("expected --resume or --force, found both");
  const std::string pm = o.positional.empty() ? data_dir() + "/tasks/arm_path/pm.p" : o.positional[0];
  SynthOptions so;
  so.threads = static_cast<int>(integer_option(o, "--threads", 0, 0, kMaxThreads));
  // without --seed the run takes the pm p-file's randomSeed, else 1 (a resumed run keeps its own)
  if (o.values.count("--seed")) so.seed = integer_option(o, "--seed", 1, 0, UINT64_MAX);
  // under mpirun: rank 0 goes on to run the pm, the other ranks evaluate what it sends them
  std::optional<MpiRun> mpi = start_mpi(o, so.threads);
  if (mpi && mpi->rank() != 0) return mpi->serve();
  if (mpi) so.distribute = mpi->distribute();
  if (o.has("--strict") && !resume) check_strictly(pm);
  so.out_dir = o.get("--out", "out");
  if (so.out_dir.empty()) throw UsageError("expected a folder for --out, found an empty name");
  if (o.values.count("--budget")) so.budget = static_cast<int>(integer_option(o, "--budget", 0, 1, INT_MAX));
  so.progress = !o.has("--quiet");
  const std::string search = o.get("--search", "ga");
  if (search != "ga" && search != "random") throw UsageError("expected --search ga or --search random, found " + search);
  so.random_search = search == "random";
  so.force = o.has("--force");
  if (o.positional.empty() && !resume) std::cout << "d2k synth: the bundled default task, " << pm << "\n";
  catch_interrupts();
  so.interrupt = &g_interrupt;
  // mpirun ends every rank when one dies, often before rank 0's last words get out: said now
  if (mpi) {
    std::fprintf(stderr, "d2k synth: over %d MPI ranks; should one die, mpirun stops them all, and the run goes on with: %s\n",
                 mpi->size(), resume_command(o, so.out_dir, mpi->size()).c_str());
  }
  SynthSummary s;
  try {
    s = resume ? resume_synthesis(so.out_dir, so) : synthesize(pm, so);
  } catch (const RunInterrupted& e) {
    const int status = report_interrupt(e, o, so.out_dir, mpi ? mpi->size() : 0);
    if (mpi && !e.lost.empty()) mpi->abort(status);  // a rank that hangs cannot be waited for
    return status;
  } catch (const EvaluationLost& e) {  // a rank that did not answer the set-up: nothing written yet
    std::fprintf(stderr, "d2k synth: %s; the run wrote nothing\n", e.what());
    if (mpi) mpi->abort(kRankLost);
    return kRankLost;
  }
  if (so.progress && isatty(2)) std::fprintf(stderr, "\n");
  print_result(s, so.out_dir);
  return kOk;
}

}  // namespace d2k::cli
