// Registry<T>: the types of one kind (module types, metrics, controllers, ...) by their
// Darwin2K class names, each with its declared parameters, a one-line doc and where it came
// from. Built-ins register the way plugins do; a name registered twice is an error naming
// both origins.
#pragma once

#include <cstddef>
#include <deque>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "d2k/base/param_spec.h"

namespace d2k {

// what `d2k types` and docs/ show of one registered type
struct TypeInfo {
  std::string name;                 // the class name a p-file or `.l` file writes
  std::string doc;                  // one line
  std::vector<ParamSpec> params;    // declared parameters, in reading order
  std::vector<std::pair<std::string, std::string>> facts;  // kind-specific: {"unit", "m"}, ...
  std::string origin;               // "built in" or "plugin PATH"; set by the registry
};

// a name taken twice, or another registration the loader refuses; what() names both origins
class RegistryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// the origin new registrations get: "built in", or "plugin PATH" while a plugin's entry
// point runs (set by OriginScope). Registration happens before any thread starts.
const std::string& registration_origin();

// while alive, registrations are credited to `origin`
class OriginScope {
 public:
  explicit OriginScope(std::string origin);
  ~OriginScope();
  OriginScope(const OriginScope&) = delete;
  OriginScope& operator=(const OriginScope&) = delete;

 private:
  std::string before_;
};

template <class T>
class Registry {
 public:
  // kind as messages say it: "module type", "metric", "cfgFilter"
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  // registers impl under info.name, credited to registration_origin()
  // @throws RegistryError when the name is already registered (both origins named)
  const T& add(TypeInfo info, T impl) {
    info.origin = registration_origin();
    auto it = index_.find(info.name);
    if (it != index_.end()) {
      throw RegistryError(kind_ + " `" + info.name + "` from " + info.origin + " is already registered by " +
                          infos_[it->second].origin);
    }
    index_.emplace(info.name, impls_.size());
    infos_.push_back(std::move(info));
    impls_.push_back(std::move(impl));
    return impls_.back();
  }

  // the type with this name, or nullptr (pointers stay valid as types are added)
  const T* find(const std::string& name) const {
    auto it = index_.find(name);
    return it == index_.end() ? nullptr : &impls_[it->second];
  }
  const TypeInfo* info(const std::string& name) const {
    auto it = index_.find(name);
    return it == index_.end() ? nullptr : &infos_[it->second];
  }

  // in registration order
  const std::deque<T>& items() const { return impls_; }
  const std::deque<TypeInfo>& infos() const { return infos_; }
  std::size_t size() const { return impls_.size(); }
  const std::string& kind() const { return kind_; }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& i : infos_) out.push_back(i.name);
    return out;
  }
  // "a, b, c" for messages
  std::string names_text() const {
    std::string out;
    for (const auto& i : infos_) out += (out.empty() ? "" : ", ") + i.name;
    return out;
  }

 private:
  std::string kind_;
  std::deque<TypeInfo> infos_;  // deques: find()'s pointers survive later add()s
  std::deque<T> impls_;
  std::unordered_map<std::string, std::size_t> index_;
};

}  // namespace d2k
