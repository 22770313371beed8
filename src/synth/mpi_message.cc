// The byte form of the MPI run's messages: fixed-size fields copied as they are, strings and
// lists preceded by their lengths, the file names of source locations once per message (a
// design's modules mostly share one); every read checked against the end.
#include "d2k/synth/mpi_message.h"

#include <cstring>
#include <map>
#include <type_traits>

namespace d2k {
namespace {

class Writer {
 public:
  template <class T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put(const std::string& s) {
    put<std::uint64_t>(s.size());
    out_ += s;
  }
  void put(const SourceLocation& w) {
    const auto [it, added] = file_ids_.emplace(w.file, static_cast<std::uint32_t>(files_.size()));
    if (added) files_.push_back(w.file);
    put<std::uint32_t>(it->second);
    put<std::int32_t>(w.line);
    put<std::int32_t>(w.column);
  }
  void put(const Parameter& p) {
    put<std::uint8_t>(p.is_const);
    put(p.min);
    put(p.max);
    put<std::int32_t>(p.bits);
    put(p.ival);
  }
  template <class T>
  void put_list(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    for (const T& x : v) put(x);
  }
  // the message: the file names its locations use, then what was put
  std::string take() {
    Writer head;
    head.put_list(files_);
    return head.out_ + out_;
  }

 private:
  std::string out_;
  std::vector<std::string> files_;              // of the locations put, in first-use order
  std::map<std::string, std::uint32_t> file_ids_;  // index in files_
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {
    files_.resize(count(8));
    for (std::string& f : files_) f = text();
  }
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string text() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  SourceLocation location() {
    SourceLocation w;
    const auto file = get<std::uint32_t>();
    if (file >= files_.size()) throw BadMessage("a source location naming no file of its message");
    w.file = files_[file];
    w.line = get<std::int32_t>();
    w.column = get<std::int32_t>();
    return w;
  }
  Parameter parameter() {
    Parameter p;
    p.is_const = get<std::uint8_t>() != 0;
    p.min = get<double>();
    p.max = get<double>();
    p.bits = get<std::int32_t>();
    p.ival = get<std::uint64_t>();
    return p;
  }
  // a list length, each element at least min_bytes long: a corrupt length cannot allocate
  std::size_t count(std::size_t min_bytes) {
    const auto n = get<std::uint64_t>();
    if (n > (in_.size() - at_) / min_bytes) throw BadMessage("a list longer than its message");
    return n;
  }
  void end() const {
    if (at_ != in_.size()) throw BadMessage("bytes after the end of a message");
  }

 private:
  void need(std::size_t n) const {
    if (n > in_.size() - at_) throw BadMessage("a message cut short");
  }
  const std::string& in_;
  std::size_t at_ = 0;
  std::vector<std::string> files_;  // the message's file names
};

void put_attachment(Writer& w, const Attachment& a) {
  w.put<std::int32_t>(a.parent_connector);
  w.put<std::int32_t>(a.child_module);
  w.put<std::int32_t>(a.child_connector);
  w.put<std::uint8_t>(a.is_const);
  w.put<std::uint8_t>(static_cast<std::uint8_t>(a.handedness));
  w.put(a.twist);
  w.put(a.where);
}

Attachment get_attachment(Reader& r) {
  Attachment a;
  a.parent_connector = r.get<std::int32_t>();
  a.child_module = r.get<std::int32_t>();
  a.child_connector = r.get<std::int32_t>();
  a.is_const = r.get<std::uint8_t>() != 0;
  const auto h = r.get<std::uint8_t>();
  if (h > static_cast<std::uint8_t>(Handedness::Inherit)) throw BadMessage("a handedness out of range");
  a.handedness = static_cast<Handedness>(h);
  a.twist = r.parameter();
  a.where = r.location();
  return a;
}

void put_configuration(Writer& w, const Configuration& c) {
  w.put<std::uint64_t>(c.modules.size());
  for (const Module& m : c.modules) {
    w.put(m.type);
    w.put(m.context);
    w.put_list(m.params);
    w.put<std::uint64_t>(m.attachments.size());
    for (const Attachment& a : m.attachments) put_attachment(w, a);
    w.put(m.where);
  }
  w.put_list(c.task_params);
}

Configuration get_configuration(Reader& r) {
  Configuration c;
  c.modules.resize(r.count(8));
  for (Module& m : c.modules) {
    m.type = r.text();
    m.context = r.text();
    m.params.resize(r.count(8));
    for (Parameter& p : m.params) p = r.parameter();
    m.attachments.resize(r.count(8));
    for (Attachment& a : m.attachments) a = get_attachment(r);
    m.where = r.location();
  }
  c.task_params.resize(r.count(8));
  for (Parameter& p : c.task_params) p = r.parameter();
  return c;
}

}  // namespace

std::string pack_designs(const std::vector<Individual>& batch, std::size_t first, std::size_t count) {
  Writer w;
  w.put<std::uint64_t>(first);
  w.put<std::uint64_t>(count);
  for (std::size_t i = first; i < first + count; ++i) put_configuration(w, batch[i].config);
  return w.take();
}

std::vector<Individual> unpack_designs(const std::string& bytes, std::size_t& first) {
  Reader r(bytes);
  first = r.get<std::uint64_t>();
  std::vector<Individual> part(r.count(8));
  for (Individual& ind : part) ind.config = get_configuration(r);
  r.end();
  return part;
}

std::string pack_results(const std::vector<Individual>& part, std::size_t first) {
  Writer w;
  w.put<std::uint64_t>(first);
  w.put<std::uint64_t>(part.size());
  for (const Individual& ind : part) {
    w.put<std::uint8_t>(ind.failed);
    w.put(ind.reason);
    w.put(ind.seconds);
    w.put_list(ind.raw);
  }
  return w.take();
}

void unpack_results(const std::string& bytes, std::vector<Individual>& batch, std::size_t first, std::size_t count) {
  Reader r(bytes);
  if (r.get<std::uint64_t>() != first || r.count(8) != count || first + count > batch.size()) {
    throw BadMessage("results of other designs than the ones sent");
  }
  for (std::size_t i = first; i < first + count; ++i) {
    Individual& ind = batch[i];
    ind.failed = r.get<std::uint8_t>() != 0;
    ind.reason = r.text();
    ind.seconds = r.get<double>();
    ind.raw.resize(r.count(8));
    for (double& v : ind.raw) v = r.get<double>();
  }
  r.end();
}

std::string pack_source(const EvaluationSource& source) {
  Writer w;
  w.put(source.pm_file);
  w.put_list(source.plugins);
  return w.take();
}

EvaluationSource unpack_source(const std::string& bytes) {
  Reader r(bytes);
  EvaluationSource s;
  s.pm_file = r.text();
  s.plugins.resize(r.count(8));
  for (std::string& p : s.plugins) p = r.text();
  r.end();
  return s;
}

std::string pack_ready(const RankReady& ready) {
  Writer w;
  w.put(ready.host);
  w.put(ready.error);
  w.put<std::int32_t>(ready.threads);
  w.put_list(ready.hashes);
  return w.take();
}

RankReady unpack_ready(const std::string& bytes) {
  Reader r(bytes);
  RankReady ready;
  ready.host = r.text();
  ready.error = r.text();
  ready.threads = r.get<std::int32_t>();
  ready.hashes.resize(r.count(8));
  for (auto& h : ready.hashes) h = r.get<std::uint64_t>();
  r.end();
  return ready;
}

}  // namespace d2k
