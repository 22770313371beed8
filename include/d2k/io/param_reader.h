// Reading a p-file context by its declared parameters (d2k/base/param_spec.h): the default,
// whether it is required and the range all come from the declaration, so a reader names only
// the variable it wants.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "d2k/base/param_spec.h"
#include "d2k/io/pfile.h"

namespace d2k {

class ParamReader {
 public:
  // reads context ctx of p (a declaration's own context, when it names one, instead)
  ParamReader(const PFile& p, std::string ctx, const std::vector<ParamSpec>& specs);

  // the value of the declared variable `name`: the p-file's, else its default
  // @throws InputError when required and absent, mistyped, or outside the declared range:
  //         "expected a positive `vel`, found 0.000000", "expected `min` of at least 0, found -1",
  //         "expected `colorR` in 0..1, found 2.000000"
  int integer(const std::string& name) const;
  double real(const std::string& name) const;
  bool flag(const std::string& name) const;
  std::string text(const std::string& name) const;
  // NAMEX, NAMEY, NAMEZ (default zero); NAMER, NAMEI, NAMEJ, NAMEK normalised (default identity)
  Eigen::Vector3d vector(const std::string& stem) const;
  Eigen::Quaterniond quaternion(const std::string& stem) const;
  // the same without the range check, for the readers whose messages say more than the range
  // (they check it themselves; tests/sim/task_types_test.cc holds every declared range enforced)
  int integer_unchecked(const std::string& name) const;
  double real_unchecked(const std::string& name) const;
  // true when the p-file gives it (marks it as read)
  bool given(const std::string& name) const;

  const PFile& pfile() const { return p_; }
  const std::string& context() const { return ctx_; }
  // the declaration of name
  // @throws std::logic_error when the type does not declare it (a broken invariant)
  const ParamSpec& spec(const std::string& name) const;

 private:
  const std::string& ctx_of(const ParamSpec& s) const { return s.context.empty() ? ctx_ : s.context; }
  void check_range(const ParamSpec& s, double v, const std::string& shown) const;

  const PFile& p_;
  std::string ctx_;
  const std::vector<ParamSpec>& specs_;
};

}  // namespace d2k
