#include "d2k/base/param_spec.h"

#include <cmath>
#include <cstdio>

namespace d2k {
std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

namespace {

ParamSpec make(const std::string& name, ParamType type, const std::string& unit, const std::string& doc) {
  ParamSpec s;
  s.name = name;
  s.type = type;
  s.unit = unit;
  s.doc = doc;
  return s;
}

}  // namespace

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::Int: return "int";
    case ParamType::Real: return "double";
    case ParamType::Flag: return "flag";
    case ParamType::Text: return "char[]";
    case ParamType::Vector: return "vector";
    case ParamType::Quaternion: return "quaternion";
    case ParamType::Component: return "component";
  }
  return "?";
}

std::string ParamRange::text() const {
  const bool low = std::isfinite(min), high = std::isfinite(max);
  if (low && high && !min_open && !max_open) return number_text(min) + ".." + number_text(max);
  std::string out;
  if (low) out = (min_open ? "> " : ">= ") + number_text(min);
  if (high) out += (out.empty() ? "" : ", ") + std::string(max_open ? "< " : "<= ") + number_text(max);
  return out;
}

ParamSpec& ParamSpec::fallback_to(double v) {
  number = v;
  fallback = type == ParamType::Flag ? (v != 0 ? "1" : "0") : number_text(v);
  required = false;
  has_default = true;
  return *this;
}

ParamSpec& ParamSpec::fallback_text(const std::string& v) {
  fallback = v;
  required = false;
  has_default = true;
  return *this;
}

ParamSpec& ParamSpec::require() {
  required = true;
  has_default = false;
  fallback.clear();
  return *this;
}

ParamSpec& ParamSpec::positive() {
  range = ParamRange{0, std::numeric_limits<double>::infinity(), true, true};
  return *this;
}

ParamSpec& ParamSpec::at_least(double lo) {
  range = ParamRange{lo, std::numeric_limits<double>::infinity(), false, false};
  return *this;
}

ParamSpec& ParamSpec::within(double lo, double hi) {
  range = ParamRange{lo, hi, false, false};
  return *this;
}

ParamSpec& ParamSpec::in(const std::string& ctx) {
  context = ctx;
  return *this;
}

ParamSpec& ParamSpec::settable() {
  task_param = true;
  return *this;
}

ParamSpec& ParamSpec::task_only() {
  task_param = true;
  in_pfile = false;
  return *this;
}

ParamSpec int_param(const std::string& name, const std::string& doc) { return make(name, ParamType::Int, "", doc); }
ParamSpec real_param(const std::string& name, const std::string& unit, const std::string& doc) {
  return make(name, ParamType::Real, unit, doc);
}
ParamSpec flag_param(const std::string& name, const std::string& doc) {
  ParamSpec s = make(name, ParamType::Flag, "", doc);
  s.range = ParamRange{0, 1, false, false};
  return s;
}
ParamSpec text_param(const std::string& name, const std::string& doc) { return make(name, ParamType::Text, "", doc); }
ParamSpec vector_param(const std::string& stem, const std::string& unit, const std::string& doc) {
  return make(stem, ParamType::Vector, unit, doc);
}
ParamSpec quaternion_param(const std::string& stem, const std::string& doc) {
  return make(stem, ParamType::Quaternion, "", doc);
}
ParamSpec component_param(const std::string& name, const std::string& component, const std::string& doc) {
  ParamSpec s = make(name, ParamType::Component, "", doc);
  s.component = component;
  return s;
}

const ParamSpec* find_param(const std::vector<ParamSpec>& specs, const std::string& name) {
  for (const auto& s : specs)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> variable_names(const ParamSpec& s) {
  if (s.type == ParamType::Vector) return {s.name + "X", s.name + "Y", s.name + "Z"};
  if (s.type == ParamType::Quaternion) return {s.name + "R", s.name + "I", s.name + "J", s.name + "K"};
  return {s.name};
}

std::string default_text(const ParamSpec& s) {
  if (s.required) return "required";
  if (!s.has_default) return "optional";
  return "default " + (s.type == ParamType::Text ? "\"" + s.fallback + "\"" : s.fallback);
}

}  // namespace d2k
