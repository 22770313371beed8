#include "d2k/io/param_reader.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace d2k {

ParamReader::ParamReader(const PFile& p, std::string ctx, const std::vector<ParamSpec>& specs)
    : p_(p), ctx_(std::move(ctx)), specs_(specs) {}

const ParamSpec& ParamReader::spec(const std::string& name) const {
  const ParamSpec* s = find_param(specs_, name);
  if (!s) throw std::logic_error("p-file variable `" + name + "` read without a declaration");
  return *s;
}

void ParamReader::check_range(const ParamSpec& s, double v, const std::string& shown) const {
  if (s.range.contains(v)) return;
  const ParamRange& r = s.range;
  const bool positive = r.min == 0 && r.min_open && !std::isfinite(r.max);
  const bool floor_only = !r.min_open && !std::isfinite(r.max);
  std::string expected;
  if (positive) expected = "a positive `" + s.name + "`";
  else if (floor_only) expected = "`" + s.name + "` of at least " + number_text(r.min);
  else expected = "`" + s.name + "` in " + r.text();
  throw InputError(p_.value_location(ctx_of(s), s.name), "expected " + expected + ", found " + shown);
}

int ParamReader::integer_unchecked(const std::string& name) const {
  const ParamSpec& s = spec(name);
  return s.required || !s.has_default ? p_.get_int(ctx_of(s), name)
                                      : p_.get_int(ctx_of(s), name, static_cast<int>(s.number));
}

double ParamReader::real_unchecked(const std::string& name) const {
  const ParamSpec& s = spec(name);
  return s.required || !s.has_default ? p_.get_double(ctx_of(s), name) : p_.get_double(ctx_of(s), name, s.number);
}

int ParamReader::integer(const std::string& name) const {
  const int v = integer_unchecked(name);
  check_range(spec(name), v, std::to_string(v));
  return v;
}

double ParamReader::real(const std::string& name) const {
  const double v = real_unchecked(name);
  check_range(spec(name), v, std::to_string(v));
  return v;
}

bool ParamReader::flag(const std::string& name) const {
  const ParamSpec& s = spec(name);
  if (s.required || !s.has_default) {
    if (!p_.has(ctx_of(s), name)) p_.get_int(ctx_of(s), name);  // the missing-variable error
  }
  return p_.get_flag(ctx_of(s), name, s.number != 0);
}

std::string ParamReader::text(const std::string& name) const {
  const ParamSpec& s = spec(name);
  return s.required || !s.has_default ? p_.get_string(ctx_of(s), name) : p_.get_string(ctx_of(s), name, s.fallback);
}

Eigen::Vector3d ParamReader::vector(const std::string& stem) const {
  const ParamSpec& s = spec(stem);
  return s.required ? p_.get_vector(ctx_of(s), stem) : p_.get_vector(ctx_of(s), stem, Eigen::Vector3d::Zero());
}

Eigen::Quaterniond ParamReader::quaternion(const std::string& stem) const {
  const ParamSpec& s = spec(stem);
  return s.required ? p_.get_quaternion(ctx_of(s), stem)
                    : p_.get_quaternion(ctx_of(s), stem, Eigen::Quaterniond::Identity());
}

bool ParamReader::given(const std::string& name) const {
  const ParamSpec& s = spec(name);
  return p_.has(ctx_of(s), name);
}

}  // namespace d2k
