// Compiled models by MJCF text, so that identical designs compile once. Failed compiles are
// kept too, so a bad design fails fast the second time. A text of a topology compiled before
// is not compiled at all: its numbers are written into a copy of that model (model_patch.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <future>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "d2k/mjcf/compiled_model.h"

namespace d2k {

// counters since construction
struct ModelCacheStats {
  std::uint64_t hits = 0;       // requests answered from an entry (including ones that waited)
  std::uint64_t misses = 0;     // requests that compiled
  std::uint64_t evictions = 0;  // entries dropped because the cache was full
  std::size_t size = 0;         // entries held now
  std::uint64_t patched = 0;    // misses answered by patch_model, without MuJoCo's compiler
  std::uint64_t compiled = 0;   // misses MuJoCo compiled (first of their topology, or patching off)
  std::uint64_t refused = 0;    // of compiled: a model of the topology was at hand, but patch_model refused the numbers
  std::uint64_t recompiled = 0;  // of compiled: a topology compiled before whose model had been let go
  double lock_seconds = 0;      // this cache's mutex held, summed over threads
  double compile_seconds = 0;   // in compile_mjcf, which holds MuJoCo's global mutex nearly all the time
  double patch_seconds = 0;     // reading numbers and patching, in parallel
};

// whether caches patch models by default: yes, unless the environment sets D2K_MODEL_PATCH=0
// (the same runs either way, bit for bit: a switch for comparing and measuring)
bool model_patching_default();

// a thread-safe LRU cache of compile_mjcf results, keyed by the full MJCF text
class ModelCache {
 public:
  // @throws std::invalid_argument when capacity is 0
  explicit ModelCache(std::size_t capacity, bool patch = model_patching_default());
  ModelCache(const ModelCache&) = delete;
  ModelCache& operator=(const ModelCache&) = delete;

  // the compile result for this text: made by the first caller, while concurrent callers
  // with the same text wait for it; the least recently used entry goes when full. Made means
  // patched from a model of the same topology when one is held, else compiled.
  // @throws std::bad_alloc only
  std::shared_ptr<const CompileResult> get_or_compile(const std::string& mjcf);

  ModelCacheStats stats() const;
  std::size_t capacity() const { return capacity_; }

 private:
  // a text and its hash, computed before the lock is taken
  struct Key {
    std::string_view text;
    std::size_t hash;
    bool operator==(const Key& o) const { return hash == o.hash && text == o.text; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const { return k.hash; }
  };
  struct Entry {
    std::string mjcf;      // the key
    std::size_t hash;
    std::uint64_t serial;  // tells this entry from a later one with the same key
    std::shared_future<std::shared_ptr<const CompileResult>> result;  // ready once compiled
  };
  using Lru = std::list<Entry>;  // most recently used first
  // a compiled model per topology, by skeleton (read_mjcf_numbers)
  struct Base {
    std::string skeleton;
    std::size_t hash;
    std::shared_ptr<const CompiledModel> model;
  };
  using BaseLru = std::list<Base>;

  class TimedLock;
  std::shared_ptr<const CompileResult> make(const std::string& mjcf);
  std::shared_ptr<const CompiledModel> base_for(const Key& skeleton);
  void keep_base(const std::string& skeleton, std::size_t hash, std::shared_ptr<const CompiledModel> model);

  std::size_t capacity_;
  bool patch_;
  mutable std::mutex mutex_;
  Lru lru_;
  std::unordered_map<Key, Lru::iterator, KeyHash> index_;  // views into lru_'s keys
  BaseLru bases_;
  std::unordered_map<Key, BaseLru::iterator, KeyHash> base_index_;  // views into bases_' skeletons
  std::unordered_set<std::size_t> topologies_;  // skeleton hashes ever compiled (for stats_.recompiled)
  ModelCacheStats stats_;
  std::uint64_t next_serial_ = 0;
};

}  // namespace d2k
