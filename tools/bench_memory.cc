// Memory of a long synthesis run: `d2k synth PM --budget N` in a child process for each budget,
// with the child's peak resident set (getrusage of the child, ru_maxrss), so that memory that
// grows with the number of evaluations shows as a rising KB-per-evaluation column.
// usage: bench_memory [PM.p] [BUDGET...]   (default: tests/data/synth_memory/pm.p, budgets
// 250 500 1000 2000 4000; the pm file should have debugLimit 0 so that --budget decides)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

struct Run {
  long evaluations = -1;  // from the child's summary line
  long peak_kb = 0;       // peak resident set of the child
  double seconds = 0;     // wall clock
  bool ok = false;        // exit status 0
};

// runs d2k synth in a child whose stdout goes to a file; reads the summary line back from it
Run run(const std::string& pm, int budget, const std::string& out_dir) {
  const std::string log = out_dir + ".txt";
  const std::string b = std::to_string(budget);
  const auto t0 = std::chrono::steady_clock::now();
  std::fflush(stdout);  // or the child would write what is still buffered once more
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* f = std::freopen(log.c_str(), "w", stdout);
    if (!f) _exit(127);
    execl(D2K_BINARY, D2K_BINARY, "synth", pm.c_str(), "--budget", b.c_str(), "--out", out_dir.c_str(), "--threads",
          "2", "--seed", "1", "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  Run r;
  int status = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid) return r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  r.peak_kb = usage.ru_maxrss;
  if (std::FILE* f = std::fopen(log.c_str(), "r")) {
    char line[512];
    while (std::fgets(line, sizeof line, f))
      if (std::sscanf(line, "%ld evaluations in", &r.evaluations) == 1) break;
    std::fclose(f);
  }
  std::filesystem::remove(log);
  std::filesystem::remove_all(out_dir);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string pm = argc > 1 ? argv[1] : D2K_DATA_DIR "/tests/data/synth_memory/pm.p";
  std::vector<int> budgets;
  for (int i = 2; i < argc; ++i) budgets.push_back(std::atoi(argv[i]));
  if (budgets.empty()) budgets = {250, 500, 1000, 2000, 4000};
  const std::string scratch =
      (std::filesystem::temp_directory_path() / ("d2k_bench_memory_" + std::to_string(::getpid()))).string();

  std::printf("%s\n%8s %12s %10s %9s %18s\n", pm.c_str(), "budget", "evaluations", "peak MB", "wall s",
              "KB/eval since prev");
  long prev_evals = 0, prev_kb = 0;
  int status = 0;
  for (int b : budgets) {
    const Run r = run(pm, b, scratch);
    if (!r.ok) {
      std::printf("%8d  d2k synth failed\n", b);
      status = 1;
      continue;
    }
    const long de = r.evaluations - prev_evals;
    char growth[32] = "-";
    if (prev_evals > 0 && de > 0) std::snprintf(growth, sizeof growth, "%.1f", static_cast<double>(r.peak_kb - prev_kb) / de);
    std::printf("%8d %12ld %10.1f %9.1f %18s\n", b, r.evaluations, r.peak_kb / 1024.0, r.seconds, growth);
    std::fflush(stdout);
    prev_evals = r.evaluations;
    prev_kb = r.peak_kb;
  }
  return status;
}
