#include "d2k/mjcf/model_cache.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iterator>
#include <stdexcept>

#include "d2k/mjcf/model_patch.h"

namespace d2k {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::size_t hash_of(std::string_view text) { return std::hash<std::string_view>{}(text); }

// topologies held for patching: a population's worth of parents, each a small model
constexpr std::size_t kMaxBases = 128;

}  // namespace

bool model_patching_default() {
  const char* v = std::getenv("D2K_MODEL_PATCH");
  return model_patching() && !(v && std::strcmp(v, "0") == 0);
}

// mutex_ held, and for how long: the serialized time the benchmarks report
class ModelCache::TimedLock {
 public:
  explicit TimedLock(ModelCache& c) : cache_(c), lock_(c.mutex_), start_(Clock::now()) {}
  ~TimedLock() {
    if (lock_.owns_lock()) unlock();
  }
  void unlock() {
    cache_.stats_.lock_seconds += seconds_since(start_);
    lock_.unlock();
  }

 private:
  ModelCache& cache_;
  std::unique_lock<std::mutex> lock_;
  Clock::time_point start_;
};

ModelCache::ModelCache(std::size_t capacity, bool patch) : capacity_(capacity), patch_(patch) {
  if (capacity == 0) throw std::invalid_argument("ModelCache capacity must be at least 1");
}

std::shared_ptr<const CompileResult> ModelCache::get_or_compile(const std::string& mjcf) {
  std::promise<std::shared_ptr<const CompileResult>> promise;
  std::uint64_t serial = 0;
  const Key key{mjcf, hash_of(mjcf)};
  Lru evicted;  // freed after the lock: the last owner of a model frees it
  Lru entry;    // the new entry, should the text be a miss: its copy of the text made before the lock
  entry.push_back(Entry{mjcf, key.hash, 0, promise.get_future().share()});
  {
    TimedLock lock(*this);
    auto found = index_.find(key);
    if (found != index_.end()) {
      // a hit, possibly still compiling in another thread: wait outside the lock
      lru_.splice(lru_.begin(), lru_, found->second);
      ++stats_.hits;
      auto result = found->second->result;
      lock.unlock();
      return result.get();
    }

    // a miss: publish the future first so that concurrent callers wait for this compile
    ++stats_.misses;
    serial = ++next_serial_;
    entry.front().serial = serial;
    lru_.splice(lru_.begin(), entry);
    index_.emplace(Key{lru_.front().mjcf, key.hash}, lru_.begin());
    while (lru_.size() > capacity_) {
      // waiters of an evicted entry keep their own copy of its future
      index_.erase(Key{lru_.back().mjcf, lru_.back().hash});
      evicted.splice(evicted.begin(), lru_, std::prev(lru_.end()));
      ++stats_.evictions;
    }
  }

  // compile_mjcf reports design failures in the result; only bad_alloc escapes: the waiters
  // get it too, and the entry goes so that a later request tries again
  try {
    auto result = make(mjcf);
    promise.set_value(result);
    return result;
  } catch (...) {
    promise.set_exception(std::current_exception());
    TimedLock lock(*this);
    auto found = index_.find(key);
    if (found != index_.end() && found->second->serial == serial) {
      lru_.erase(found->second);
      index_.erase(found);
    }
    throw;
  }
}

// the model of a text not held: patched from its topology's model, else compiled
std::shared_ptr<const CompileResult> ModelCache::make(const std::string& mjcf) {
  MjcfNumbers numbers;
  std::size_t skeleton_hash = 0;
  bool had_base = false;
  if (patch_) {
    const Clock::time_point start = Clock::now();
    numbers = read_mjcf_numbers(mjcf);
    skeleton_hash = hash_of(numbers.skeleton);
    if (std::shared_ptr<const CompiledModel> base = base_for({numbers.skeleton, skeleton_hash})) {
      had_base = true;
      if (mjModel* m = patch_model(base->get(), numbers)) {
        auto result = std::make_shared<CompileResult>();
        try {
          result->model = std::make_shared<const CompiledModel>(m, mjcf);
        } catch (...) {
          mj_deleteModel(m);
          throw;
        }
        TimedLock lock(*this);
        ++stats_.patched;
        stats_.patch_seconds += seconds_since(start);
        return result;
      }
    }
    TimedLock lock(*this);
    stats_.patch_seconds += seconds_since(start);
  }
  const Clock::time_point start = Clock::now();
  auto result = std::make_shared<const CompileResult>(compile_mjcf(mjcf));
  const double seconds = seconds_since(start);
  {
    TimedLock lock(*this);
    ++stats_.compiled;
    stats_.refused += had_base;
    if (patch_ && !had_base) stats_.recompiled += !topologies_.insert(skeleton_hash).second;
    stats_.compile_seconds += seconds;
  }
  if (patch_ && result->model && !had_base) keep_base(numbers.skeleton, skeleton_hash, result->model);
  return result;
}

std::shared_ptr<const CompiledModel> ModelCache::base_for(const Key& skeleton) {
  TimedLock lock(*this);
  auto found = base_index_.find(skeleton);
  if (found == base_index_.end()) return nullptr;
  bases_.splice(bases_.begin(), bases_, found->second);
  return found->second->model;
}

void ModelCache::keep_base(const std::string& skeleton, std::size_t hash, std::shared_ptr<const CompiledModel> model) {
  BaseLru b{Base{skeleton, hash, std::move(model)}}, evicted;  // the copy before the lock, the frees after it
  TimedLock lock(*this);
  if (base_index_.count({skeleton, hash})) return;  // another thread's compile of the topology came first
  bases_.splice(bases_.begin(), b);
  base_index_.emplace(Key{bases_.front().skeleton, hash}, bases_.begin());
  while (bases_.size() > kMaxBases) {
    base_index_.erase(Key{bases_.back().skeleton, bases_.back().hash});
    evicted.splice(evicted.begin(), bases_, std::prev(bases_.end()));
  }
  lock.unlock();
}

ModelCacheStats ModelCache::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  ModelCacheStats s = stats_;
  s.size = lru_.size();
  return s;
}

}  // namespace d2k
