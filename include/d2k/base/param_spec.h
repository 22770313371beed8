// A declared parameter: what a registered type reads from a p-file (or a task parameter may
// set, or a `.l` module takes), declared once. Readers, validation, `d2k types` and the
// reference tables in docs/ all come from these declarations.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace d2k {

enum class ParamType {
  Int,         // p-file `int`
  Real,        // p-file `double` (or `float`, or `int`)
  Flag,        // p-file `int`, 0 or 1
  Text,        // p-file `char[]`
  Vector,      // three reals NAMEX, NAMEY, NAMEZ
  Quaternion,  // four reals NAMER, NAMEI, NAMEJ, NAMEK (R is w)
  Component,   // a module parameter selecting a component of `component`'s type
};

// "int", "double", "flag", "char[]", "vector", "quaternion", "component"
const char* to_string(ParamType t);

// the values a number may take: min..max, either end open or infinite
struct ParamRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // min itself is outside
  bool max_open = false;

  bool bounded() const {
    return min != -std::numeric_limits<double>::infinity() || max != std::numeric_limits<double>::infinity();
  }
  bool contains(double v) const {
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
  // "> 0", ">= 0", "0..1", "1..1000", "" when unbounded
  std::string text() const;
};

struct ParamSpec {
  std::string name;            // the p-file variable (a Vector's or Quaternion's stem)
  ParamType type = ParamType::Real;
  bool required = false;       // the p-file must give it
  bool has_default = false;    // absent means `fallback` (else absent means "not given")
  std::string fallback;        // the default as a p-file would write it (a char[]'s text)
  double number = 0;           // the default of a number or flag
  std::string unit;            // "m", "rad/s", "" when none
  ParamRange range;            // what validation accepts
  std::string doc;             // one line
  std::string context;         // the p-file context it lives in when not the type's own ("evaluator")
  bool in_pfile = true;        // read from the p-file (false: only a task parameter sets it)
  bool task_param = false;     // a task parameter (taskParamVariableName) may set it
  std::string component;       // Component parameters: the component type selected ("gearBox")

  // declaration helpers, chained: real("mu", "-", "damping").fallback_to(0.01).positive()
  ParamSpec& fallback_to(double v);
  ParamSpec& fallback_text(const std::string& v);
  ParamSpec& require();
  ParamSpec& positive();                     // > 0 and finite
  ParamSpec& at_least(double lo);            // >= lo
  ParamSpec& within(double lo, double hi);   // lo..hi, both included
  ParamSpec& in(const std::string& ctx);     // lives in context ctx
  ParamSpec& settable();                     // a task parameter may set it
  ParamSpec& task_only();                    // only a task parameter sets it
};

ParamSpec int_param(const std::string& name, const std::string& doc);
ParamSpec real_param(const std::string& name, const std::string& unit, const std::string& doc);
ParamSpec flag_param(const std::string& name, const std::string& doc);
ParamSpec text_param(const std::string& name, const std::string& doc);
ParamSpec vector_param(const std::string& stem, const std::string& unit, const std::string& doc);
ParamSpec quaternion_param(const std::string& stem, const std::string& doc);
ParamSpec component_param(const std::string& name, const std::string& component, const std::string& doc);

// the declaration named `name` in specs, or nullptr
const ParamSpec* find_param(const std::vector<ParamSpec>& specs, const std::string& name);

// the p-file variable names a declaration stands for: the name, or the stem with X, Y, Z
// (Vector) or R, I, J, K (Quaternion)
std::vector<std::string> variable_names(const ParamSpec& s);

// a number as declarations and their messages show it: up to 15 significant digits
std::string number_text(double v);

// "default 0.5", "default \"\"", "required" or "optional": how it reads in docs and `d2k types`
std::string default_text(const ParamSpec& s);

}  // namespace d2k
