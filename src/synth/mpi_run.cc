// A synthesis run over the ranks of an MPI job. Rank 0's pm hands each batch out in shares of
// as many designs as a rank has threads, first come first served, and takes shares itself
// between polls; results go back into the batch at their designs' places, so the pm sees the
// batch as one process would have evaluated it. The only file with MPI in it.
#include <mpi.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <list>
#include <optional>
#include <thread>

#include "d2k/base/plugin_loader.h"
#include "d2k/synth/checkpoint.h"
#include "d2k/synth/mpi_message.h"
#include "d2k/synth/mpi_run.h"

namespace d2k {

// what rank 0 knows of the ranks: where they run, how many threads, the share each holds
struct MpiRanks {
  struct Rank {
    std::string host;
    int threads = 0;
    bool busy = false;          // holds a share whose results have not come back
    size_t first = 0, count = 0;  // the share: designs [first, first + count) of the batch
    std::chrono::steady_clock::time_point sent;
  };
  std::vector<Rank> all;  // by rank; all[0] is rank 0
  // shares sent, with their bytes, until their sends complete: kept beyond a dropped batch,
  // since MPI may still read them
  std::list<std::pair<MPI_Request, std::string>> sends;

  // forgets the sends that are complete
  void sent() {
    sends.remove_if([](std::pair<MPI_Request, std::string>& s) {
      int done = 0;
      MPI_Test(&s.first, &done, MPI_STATUS_IGNORE);
      return done != 0;
    });
  }
};

namespace {

using Clock = std::chrono::steady_clock;

enum Tag : int { kSetup = 1, kReady, kWork, kResult, kStop };

// polling interval of rank 0 while it waits: short beside an evaluation (milliseconds)
constexpr auto kPoll = std::chrono::microseconds(200);

void send(int to, Tag tag, const std::string& bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

std::string receive(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_BYTE, &n);
  std::string bytes(static_cast<size_t>(n), '\0');
  MPI_Recv(bytes.data(), n, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

// a message with tag from any rank, if one has come
std::optional<std::pair<int, std::string>> poll(Tag tag) {
  int flag = 0;
  MPI_Status st;
  MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &flag, &st);
  if (!flag) return std::nullopt;
  return std::make_pair(st.MPI_SOURCE, receive(st));
}

std::string host_name() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

// the files whose contents every rank must share, and their hashes: the pm p-file, its
// evaluator p-file and its component DB
std::vector<std::pair<std::string, std::uint64_t>> input_hashes(const std::string& pm_file, const PmSettings& s) {
  std::vector<std::pair<std::string, std::uint64_t>> out;
  for (const std::string& f : {pm_file, s.eval_param_file, s.component_db_filename})
    out.emplace_back(f, text_hash(read_text_file(f)));
  return out;
}

// a worker's answer to the set-up: its inputs read, or why they could not be
RankReady prepare(const EvaluationSource& source, int threads, std::optional<EvaluationInputs>& inputs,
                  std::optional<LocalEvaluator>& local) {
  RankReady ready;
  ready.host = host_name();
  try {
    for (const std::string& plugin : source.plugins) load_plugin(plugin);
    const PFile pm = PFile::read(source.pm_file);
    const PmSettings s = read_pm_settings(pm);
    inputs.emplace(read_evaluation_inputs(pm, s, false));
    local.emplace(*inputs, threads, nullptr);
    ready.threads = local->threads();
    for (const auto& h : input_hashes(source.pm_file, s)) ready.hashes.push_back(h.second);
  } catch (const std::exception& e) {
    ready.error = e.what();
  }
  return ready;
}

// D2K_TEST_RANK_FAULT=exit:R:K or hang:R:K (tests only, docs/scale-out.md): rank R exits without
// a word, or stops answering, once it has evaluated K designs, before sending their results
struct FaultHook {
  enum class Kind { None, Exit, Hang } kind = Kind::None;
  int rank = -1;
  long designs = 0;

  static FaultHook from_environment(int rank) {
    FaultHook h;
    const char* v = std::getenv("D2K_TEST_RANK_FAULT");
    char kind[8] = {};
    int r = -1;
    long k = 0;
    if (!v || std::sscanf(v, "%7[a-z]:%d:%ld", kind, &r, &k) != 3 || r != rank) return h;
    h.kind = std::string(kind) == "exit" ? Kind::Exit : std::string(kind) == "hang" ? Kind::Hang : Kind::None;
    h.rank = r;
    h.designs = k;
    return h;
  }
  void after(long evaluated) const {
    if (kind == Kind::None || evaluated < designs) return;
    std::fprintf(stderr, "d2k synth: rank %d: D2K_TEST_RANK_FAULT: %s after %ld designs\n", rank,
                 kind == Kind::Exit ? "exiting" : "hanging", evaluated);
    if (kind == Kind::Exit) std::_Exit(1);
    for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
  }
};

class MpiEvaluator final : public BatchEvaluator {
 public:
  MpiEvaluator(BatchEvaluator& local, MpiRanks& ranks, const MpiRunOptions& o) : local_(local), ranks_(ranks), o_(o) {}

  void evaluate(std::vector<Individual>& batch) override {
    size_t next = 0, done = 0;
    while (done < batch.size()) {
      if (o_.interrupt && o_.interrupt->load() != 0) return;  // the batch is dropped
      bool any = false;
      while (auto m = poll(kResult)) done += take_results(batch, m->first, m->second), any = true;
      for (size_t r = 1; r < ranks_.all.size() && next < batch.size(); ++r)
        if (!ranks_.all[r].busy) next += hand_out(batch, next, r);
      if (o_.pm_evaluates && next < batch.size()) {
        const size_t k = std::min<size_t>(local_.threads(), batch.size() - next);
        evaluate_here(batch, next, k);
        next += k, done += k;
      } else if (!any) {
        check_timeouts();
        std::this_thread::sleep_for(kPoll);
      }
    }
    ranks_.sent();
  }

  int threads() const override {
    int n = o_.pm_evaluates ? local_.threads() : 0;
    for (size_t r = 1; r < ranks_.all.size(); ++r) n += ranks_.all[r].threads;
    return n;
  }

 private:
  // designs [first, ...) to rank r, as many as it has threads; returns how many
  size_t hand_out(const std::vector<Individual>& batch, size_t first, size_t r) {
    MpiRanks::Rank& rank = ranks_.all[r];
    const size_t k = std::min<size_t>(rank.threads, batch.size() - first);
    auto& [request, bytes] = ranks_.sends.emplace_back(MPI_Request{}, pack_designs(batch, first, k));
    MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, static_cast<int>(r), kWork, MPI_COMM_WORLD, &request);
    rank.busy = true, rank.first = first, rank.count = k, rank.sent = Clock::now();
    return k;
  }

  void evaluate_here(std::vector<Individual>& batch, size_t first, size_t k) {
    std::vector<Individual> part(std::make_move_iterator(batch.begin() + static_cast<long>(first)),
                                 std::make_move_iterator(batch.begin() + static_cast<long>(first + k)));
    local_.evaluate(part);
    std::move(part.begin(), part.end(), batch.begin() + static_cast<long>(first));
  }

  size_t take_results(std::vector<Individual>& batch, int from, const std::string& bytes) {
    MpiRanks::Rank& rank = ranks_.all.at(static_cast<size_t>(from));
    if (!rank.busy) throw BadMessage("results from rank " + std::to_string(from) + ", which holds no designs");
    unpack_results(bytes, batch, rank.first, rank.count);
    rank.busy = false;
    return rank.count;
  }

  void check_timeouts() const {
    const auto now = Clock::now();
    for (size_t r = 1; r < ranks_.all.size(); ++r) {
      const MpiRanks::Rank& rank = ranks_.all[r];
      if (rank.busy && std::chrono::duration<double>(now - rank.sent).count() > o_.rank_timeout) {
        char why[512];
        std::snprintf(why, sizeof why, "rank %zu (on %s) sent no results for its %zu design%s within %g s (--rank-timeout)",
                      r, rank.host.c_str(), rank.count, rank.count == 1 ? "" : "s", o_.rank_timeout);
        throw EvaluationLost(why);
      }
    }
  }

  BatchEvaluator& local_;
  MpiRanks& ranks_;
  MpiRunOptions o_;
};

// every rank read the inputs, and the same ones as rank 0, or the run stops naming the first that did not
void check_ready(const EvaluationSource& source, const std::vector<std::optional<RankReady>>& ready, MpiRanks& ranks) {
  const PFile pm = PFile::read(source.pm_file);
  const auto mine = input_hashes(source.pm_file, read_pm_settings(pm));
  for (size_t r = 1; r < ready.size(); ++r) {
    const RankReady& a = *ready[r];
    const std::string who = "rank " + std::to_string(r) + " (on " + a.host + ")";
    if (!a.error.empty()) {
      throw InputError({source.pm_file, 0, 0}, "expected every rank of the MPI job to read the run's inputs, found " +
                                                   who + " could not: " + a.error);
    }
    for (size_t k = 0; k < mine.size(); ++k) {
      if (k >= a.hashes.size() || a.hashes[k] != mine[k].second) {
        throw InputError({mine[k].first, 0, 0}, "expected the same file on every rank of the MPI job, found " + who +
                                                    " read one that differs from rank 0's");
      }
    }
    ranks.all[r].host = a.host;
    ranks.all[r].threads = a.threads;
  }
}

}  // namespace

std::string mpi_library() {
  char text[MPI_MAX_LIBRARY_VERSION_STRING];
  int n = 0;
  MPI_Get_library_version(text, &n);
  std::string s(text, static_cast<size_t>(n));
  return s.substr(0, s.find_first_of(",\n"));
}

MpiRun::MpiRun(const MpiRunOptions& options) : options_(options) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("expected an MPI library that lets threads run beside MPI (MPI_THREAD_FUNNELED)");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  ranks_ = std::make_unique<MpiRanks>();
  ranks_->all.resize(static_cast<size_t>(size_));
}

MpiRun::~MpiRun() {
  if (aborted_) return;
  if (rank_ == 0) {
    // results of a dropped batch still on their way: taken, so that no rank is left sending
    const auto start = Clock::now();
    for (size_t r = 1; r < ranks_->all.size(); ++r) {
      while (ranks_->all[r].busy && std::chrono::duration<double>(Clock::now() - start).count() < options_.rank_timeout) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(static_cast<int>(r), kResult, MPI_COMM_WORLD, &flag, &st);
        if (flag) receive(st), ranks_->all[r].busy = false;
        else std::this_thread::sleep_for(kPoll);
      }
    }
    for (int r = 1; r < size_; ++r) send(r, kStop, "");
  }
  MPI_Finalize();
}

DistributeEvaluations MpiRun::distribute() {
  return [this](BatchEvaluator& local, const EvaluationSource& source) -> std::unique_ptr<BatchEvaluator> {
    for (int r = 1; r < size_; ++r) send(r, kSetup, pack_source(source));
    std::vector<std::optional<RankReady>> ready(static_cast<size_t>(size_));
    const auto start = Clock::now();
    for (int answered = 1; answered < size_;) {
      if (auto m = poll(kReady)) {
        ready.at(static_cast<size_t>(m->first)) = unpack_ready(m->second), ++answered;
      } else if (std::chrono::duration<double>(Clock::now() - start).count() > options_.rank_timeout) {
        for (int r = 1; r < size_; ++r)
          if (!ready[static_cast<size_t>(r)])
            throw EvaluationLost("rank " + std::to_string(r) + " did not answer the set-up within " +
                                 std::to_string(static_cast<int>(options_.rank_timeout)) + " s (--rank-timeout)");
      } else {
        std::this_thread::sleep_for(kPoll);
      }
    }
    check_ready(source, ready, *ranks_);
    return std::make_unique<MpiEvaluator>(local, *ranks_, options_);
  };
}

int MpiRun::serve() {
  const FaultHook hook = FaultHook::from_environment(rank_);
  std::optional<EvaluationInputs> inputs;
  std::optional<LocalEvaluator> local;
  int status = 0;
  long evaluated = 0;
  for (;;) {
    // polled, with sleeps: MPI's blocking probe spins, taking the core from the ranks that evaluate
    MPI_Status st;
    int flag = 0;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    while (!flag) {
      std::this_thread::sleep_for(kPoll);
      MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    }
    const std::string bytes = receive(st);
    if (st.MPI_TAG == kStop) return status;
    if (st.MPI_TAG == kSetup) {
      const RankReady r = prepare(unpack_source(bytes), options_.threads, inputs, local);
      if (!r.error.empty()) status = 2;
      send(0, kReady, pack_ready(r));
    } else if (st.MPI_TAG == kWork && local) {
      size_t first = 0;
      std::vector<Individual> part = unpack_designs(bytes, first);
      local->evaluate(part);
      hook.after(evaluated += static_cast<long>(part.size()));
      send(0, kResult, pack_results(part, first));
    } else {
      throw BadMessage("a message with tag " + std::to_string(st.MPI_TAG) + " from rank 0 out of turn");
    }
  }
}

void MpiRun::abort(int status) {
  aborted_ = true;
  std::fflush(nullptr);
  MPI_Abort(MPI_COMM_WORLD, status);
  std::_Exit(status);
}

}  // namespace d2k
