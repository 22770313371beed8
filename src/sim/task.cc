// Reading the evaluator p-file (tutorial 5.2) into a Task. Each evComponent section names its
// class; unknown classes, missing required variables and files that do not read are errors at
// the variable that caused them.
#include "d2k/sim/task.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "d2k/io/named_file.h"
#include "d2k/io/path_file.h"
#include "d2k/io/problems.h"
#include "d2k/io/suggest.h"

namespace d2k {
namespace {

[[noreturn]] void fail_at(const PFile& p, const std::string& ctx, const std::string& name, const std::string& msg) {
  throw InputError(p.value_location(ctx, name), msg);
}

// a file named in the p-file, relative to the p-file's folder
std::string beside(const PFile& p, const std::string& name) {
  std::filesystem::path f(name);
  if (f.is_absolute()) return name;
  return (std::filesystem::path(p.file()).parent_path() / f).string();
}

double positive(const PFile& p, const std::string& ctx, const std::string& name, double fallback) {
  const double v = p.get_double(ctx, name, fallback);
  if (!(v > 0) || !std::isfinite(v)) {
    fail_at(p, ctx, name, "expected a positive `" + name + "`, found " + std::to_string(v));
  }
  return v;
}

double positive(const PFile& p, const std::string& ctx, const std::string& name) {
  if (!p.has(ctx, name)) p.get_double(ctx, name);  // throws the missing-variable error
  return positive(p, ctx, name, 0);
}

// simulation steps a duration may take at most: the evaluator counts steps in an int (the
// stuck window) and a long (the timeout), and no evaluation could finish more anyway
constexpr double kMaxSimSteps = 1e9;

// where a variable's value is, or its context when it takes its default
SourceLocation at_value(const PFile& p, const std::string& ctx, const std::string& name) {
  const SourceLocation v = p.value_location(ctx, name);
  return v.line > 0 ? v : p.context_location(ctx);
}

// a duration that is at most kMaxSimSteps steps of dt
void check_steps(const PFile& p, const std::string& ctx, const std::string& name, double duration, double dt) {
  if (duration / dt > kMaxSimSteps) {
    char found[64];
    std::snprintf(found, sizeof found, "%.6g", duration / dt);
    fail_at(p, ctx, name, "expected `" + name + "` to be at most 1e9 steps of dt, found " + found + " steps");
  }
}

void read_path(const PFile& p, const std::string& ctx, bool relative, Task& t) {
  TaskPath path;
  path.context = ctx;
  path.label = p.get_string(ctx, "label", ctx);
  path.path_num = p.get_int(ctx, "pathNum", 0);
  path.end_point = p.get_int(ctx, "endPtNum", 0);
  if (path.path_num < 0) fail_at(p, ctx, "pathNum", "expected a pathNum of at least 0");
  if (path.end_point < 0) fail_at(p, ctx, "endPtNum", "expected an endPtNum of at least 0");
  PathSpec& s = path.spec;
  s.frame = relative ? PathFrame::relative : PathFrame::world;
  s.vel = positive(p, ctx, "vel");
  s.omega = positive(p, ctx, "omega");
  s.max_acc = positive(p, ctx, "maxAcc");
  s.max_omega_dot = positive(p, ctx, "maxOmegaDot");
  s.ki_multiplier = p.get_double(ctx, "KImultiplier", -1);
  const bool same_tol = p.get_flag(ctx, "useSameTol", true);
  if (same_tol) {
    s.tol = positive(p, ctx, "tol");
    s.v_tol = positive(p, ctx, "vTol");
    s.angle_tol = positive(p, ctx, "angleTol");
  }
  if (!p.get_flag(ctx, "readPath", true)) {
    fail_at(p, ctx, "readPath", "expected readPath = 1: d2k reads via points from pathFilename only");
  }
  const std::string file = p.get_string(ctx, "pathFilename");
  const std::string path_file = beside(p, file);
  s.points = read_named_file(p, ctx, "pathFilename", path_file, [&] { return read_path_file(path_file, same_tol); });
  if (p.has(ctx, "np") && p.get_int(ctx, "np") != static_cast<int>(s.points.size())) {
    fail_at(p, ctx, "np", "expected np to match the " + std::to_string(s.points.size()) + " via points of " + file +
                              ", found " + std::to_string(p.get_int(ctx, "np")));
  }
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    fail_at(p, ctx, "pathFilename", e.what());
  }
  if (p.get_flag(ctx, "usePayload", false)) {
    path.payload = p.get_string(ctx, "payloadLabel");
    path.align_payload = p.get_flag(ctx, "alignPayload", false);
    path.payload_connector = p.get_int(ctx, "payloadConnectorID", 0);
  }
  path.applied_force = p.get_flag(ctx, "useAppliedForce", false);
  path.tool_force = p.get_vector(ctx, "toolForce", Eigen::Vector3d::Zero());
  path.tool_torque = p.get_vector(ctx, "toolTorque", Eigen::Vector3d::Zero());
  if (relative) {
    path.relative_to = p.get_string(ctx, "relativePayloadLabel", "");
    s.link_path = p.get_flag(ctx, "computeLinkPath", false);
  }
  t.paths.push_back(std::move(path));
}

void read_payload(const PFile& p, const std::string& ctx, Task& t) {
  TaskPayload pl;
  pl.label = p.get_string(ctx, "label", ctx);
  const bool per_poly = p.get_flag(ctx, "perPolyColors", false);
  const std::string shape_file = beside(p, p.get_string(ctx, "payloadFilename"));
  pl.shape = read_named_file(p, ctx, "payloadFilename", shape_file,
                             [&] { return read_polyhedra_file(shape_file, per_poly); });
  pl.mass = mass_properties(pl.shape);
  pl.origin = Pose::Identity();
  pl.origin.translation() = p.get_vector(ctx, "originPos", Eigen::Vector3d::Zero());
  pl.origin.linear() = p.get_quaternion(ctx, "initialQ", Eigen::Quaterniond::Identity()).toRotationMatrix();
  // tutorial: float color{R,G,B}, yellow by default
  const double fallback[3] = {1, 1, 0};
  const char* const channel[3] = {"colorR", "colorG", "colorB"};
  for (int k = 0; k < 3; ++k) {
    const double v = p.get_double(ctx, channel[k], fallback[k]);
    if (!(v >= 0 && v <= 1)) fail_at(p, ctx, channel[k], std::string("expected ") + channel[k] + " in 0..1, found " + std::to_string(v));
    pl.rgba[k] = static_cast<float>(v);
  }
  pl.rgba[3] = 1.0f;
  t.payloads.push_back(std::move(pl));
}

void read_collisions(const PFile& p, const std::string& ctx, Task& t) {
  TaskCollisions& c = t.collisions;
  c.enabled = true;
  c.check_self = p.get_int(ctx, "checkSelfCollisions");
  if (c.check_self < 0 || c.check_self > 2) {
    fail_at(p, ctx, "checkSelfCollisions", "expected checkSelfCollisions 0 (all), 1 (ignore joints) or 2 (none)");
  }
  c.check_joint_limits = p.get_flag(ctx, "checkJointLimits", false);
  c.label = p.get_string(ctx, "label", "");
  if (!p.get_flag(ctx, "addCfgLinks", true)) {
    fail_at(p, ctx, "addCfgLinks", "expected addCfgLinks = 1: the robot's links are always checked");
  }
  if (p.get_flag(ctx, "readObstacles", false)) {
    const std::string file = beside(p, p.get_string(ctx, "obstacleFilename"));
    c.obstacles =
        read_named_file(p, ctx, "obstacleFilename", file, [&] { return read_polyhedra_file(file, false); }).polyhedra;
  }
}

void read_component(const PFile& p, int n, Task& t, bool& have_solver, bool& have_controller) {
  const std::string ctx = "evComponent" + std::to_string(n);
  if (p.context_location(ctx).line == 0) {
    fail_at(p, "evaluator", "numComponents",
            "expected a context #" + ctx + " (numComponents is " + std::to_string(p.get_int("evaluator", "numComponents")) +
                "), found none");
  }
  if (!p.get_flag(ctx, "enabled", true)) return;
  const std::string cls = p.get_string(ctx, "class");
  if (cls == "path" || cls == "relativePath") {
    read_path(p, ctx, cls == "relativePath", t);
  } else if (cls == "payload") {
    read_payload(p, ctx, t);
  } else if (cls == "collisionDetector") {
    read_collisions(p, ctx, t);
  } else if (cls == "sriController") {
    have_controller = true;
    t.sri.mu = positive(p, ctx, "mu", t.sri.mu);
    t.sri.lambda0 = positive(p, ctx, "lambda0", t.sri.lambda0);
    t.sri.min_rate = positive(p, ctx, "minrate", t.sri.min_rate);
    t.sri.ignore_limit_thresh = p.get_double(ctx, "ignoreLimitThresh", t.sri.ignore_limit_thresh);
    t.sri.gradient_step_size = p.get_double(ctx, "gradientStepSize", t.sri.gradient_step_size);
    t.sri.do_gradient_descent = p.get_int(ctx, "doGradientDescent", t.sri.do_gradient_descent);
    t.stuck_time = positive(p, ctx, "stuckTime", t.stuck_time);
    check_steps(p, ctx, "stuckTime", t.stuck_time, t.dt);
    t.sri_label = p.get_string(ctx, "label", "");
  } else if (cls == "pidController") {
    t.pid.kp = positive(p, ctx, "kp", t.pid.kp);
    t.pid.kd = positive(p, ctx, "kd", t.pid.kd);
    t.pid.ki = p.get_double(ctx, "ki", t.pid.ki);
    p.get_string(ctx, "label", "");
  } else if (cls == "rungeKutta4" || cls == "DEsolver") {
    have_solver = true;
    const std::string label = p.get_string(ctx, "label", "");
    if (label != "kinematicSolver" && label != "dynamicSolver" && label != "plannerSolver") {
      fail_at(p, ctx, "label", "expected the solver's label kinematicSolver, dynamicSolver or plannerSolver, found " +
                                   d2k::quoted(label));
    }
    if (label == "dynamicSolver") t.integrator = cls == "rungeKutta4" ? "RK4" : "Euler";
  } else {
    fail_at(p, ctx, "class",
            "expected an evComponent class (path, relativePath, payload, collisionDetector, sriController, "
            "pidController, rungeKutta4, DEsolver), found " + d2k::quoted(cls) +
                did_you_mean(cls, {"path", "relativePath", "payload", "collisionDetector", "sriController",
                                   "pidController", "rungeKutta4", "DEsolver"}));
  }
}

// a task parameter for the sriController names its label (tutorial: taskParamComponentLabel),
// or, as d2k has always accepted, the words sriController or controller
bool is_sri_label(const Task& t, const std::string& label) {
  return (!t.sri_label.empty() && label == t.sri_label) || label == "sriController" || label == "controller";
}

// task parameter variables each component class accepts
const std::map<std::string, std::vector<std::string>>& settable() {
  static const std::map<std::string, std::vector<std::string>> s = {
      {"pathEvaluator", {"originPosX", "originPosY", "originPosZ", "originOrientationR", "originOrientationI",
                         "originOrientationJ", "originOrientationK", "originHeading"}},
      {"path", {"vel", "omega", "maxOmegaDot", "maxAcc"}},
      {"sriController", {"mu", "lambda0", "ignoreLimitThresh", "gradientStepSize", "doGradientDescent"}},
      {"payload", {"originX", "originY", "originZ", "initialR", "initialI", "initialJ", "initialK"}},
  };
  return s;
}

}  // namespace

std::string task_param_variables() {
  std::string out;
  for (const auto& [cls, vars] : settable()) {
    out += (out.empty() ? "" : "; ") + cls + ":";
    for (const auto& v : vars) out += " " + v;
  }
  return out;
}

std::vector<const TaskPath*> Task::group(int g) const {
  std::vector<const TaskPath*> out;
  for (const auto& p : paths)
    if (p.path_num == g) out.push_back(&p);
  return out;
}

int Task::num_groups() const {
  int n = 0;
  for (const auto& p : paths) n = std::max(n, p.path_num + 1);
  return n;
}

const TaskPayload* Task::payload(const std::string& label) const {
  for (const auto& p : payloads)
    if (p.label == label) return &p;
  return nullptr;
}

namespace {

// evalType and #evaluator; returns numComponents
int read_evaluator(const PFile& p, Task& t) {
  t.eval_type = p.get_string("", "evalType");
  if (t.eval_type != "pathEvaluator") {
    fail_at(p, "", "evalType", "expected evalType \"pathEvaluator\" (the evaluator d2k provides), found " +
                                   d2k::quoted(t.eval_type));
  }
  const std::string ev = "evaluator";
  const int n = p.get_int(ev, "numComponents");
  if (n < 1 || n > 1000) fail_at(p, ev, "numComponents", "expected numComponents in 1..1000");
  t.dt = positive(p, ev, "dt");
  t.sim_timeout = positive(p, ev, "simTimeout");
  check_steps(p, ev, "simTimeout", t.sim_timeout, t.dt);
  t.max_realtime = positive(p, ev, "maxRealtime", t.max_realtime);
  t.random_seed = p.get_int(ev, "randomSeed", 0);
  const int ntp = p.get_int(ev, "numTaskParams", 0);
  if (ntp < 0 || ntp > 1000) fail_at(p, ev, "numTaskParams", "expected numTaskParams in 0..1000");
  for (int i = 0; i < ntp; ++i) {
    t.task_params.push_back({p.get_string(ev, "taskParamVariableName" + std::to_string(i)),
                             p.get_string(ev, "taskParamComponentLabel" + std::to_string(i), "")});
  }
  return n;
}

// #pathEvaluator
void read_path_evaluator(const PFile& p, Task& t) {
  const std::string pe = "pathEvaluator";
  t.dynamic = p.get_flag(pe, "useDynamicSimulation", false);
  if (!p.has(pe, "useDynamicSimulation")) p.get_int(pe, "useDynamicSimulation");
  t.num_end_points = p.get_int(pe, "numEndPoints");
  t.num_base_poses = p.get_int(pe, "numBasePoses");
  t.do_base_moves = p.get_flag(pe, "doBaseMoves", false);
  t.base_fixed = p.get_flag(pe, "baseFixed", false);
  t.costs.base = positive(p, pe, "baseCost", 1.0);
  t.costs.sim_chain = positive(p, pe, "simChainCost", 1.0);
  t.costs.chain = positive(p, pe, "chainCost", 1.0);
  for (int k = 0; k < 3; ++k) {
    t.pos_thresh[k] = positive(p, pe, "posThresh" + std::to_string(k), t.pos_thresh[k]);
    t.orientation_thresh[k] = positive(p, pe, "orientationThresh" + std::to_string(k), t.orientation_thresh[k]);
  }
  t.origin.translation() = p.get_vector(pe, "originPos", Eigen::Vector3d::Zero());
  if (p.has(pe, "originHeading")) {
    t.origin.linear() = Eigen::AngleAxisd(p.get_double(pe, "originHeading"), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  } else {
    t.origin.linear() = p.get_quaternion(pe, "originOrientation", Eigen::Quaterniond::Identity()).toRotationMatrix();
  }
}

// every path's group, end point and payloads exist
void check_path(const PFile& p, const Task& t, const TaskPath& path) {
  if (path.path_num >= t.num_base_poses) {
    throw InputError(at_value(p, path.context, "pathNum"), "expected pathNum below numBasePoses (" +
                                                                      std::to_string(t.num_base_poses) + "), found " +
                                                                      std::to_string(path.path_num));
  }
  if (path.end_point >= t.num_end_points) {
    throw InputError(at_value(p, path.context, "endPtNum"),
                     "expected endPtNum below numEndPoints for path " + d2k::quoted(path.label));
  }
  for (const std::string* label : {&path.payload, &path.relative_to}) {
    if (!label->empty() && !t.payload(*label)) {
      const char* var = label == &path.payload ? "payloadLabel" : "relativePayloadLabel";
      throw InputError(at_value(p, path.context, var), "expected a payload labelled " + d2k::quoted(*label) +
                                                           " for path " + d2k::quoted(path.label) + ", found none");
    }
  }
}

// task parameter i names a variable its component can take
void check_task_param(const PFile& p, const Task& t, size_t i) {
  const std::string ev = "evaluator";
  const TaskParamBinding& b = t.task_params[i];
  std::string cls = "pathEvaluator";
  if (!b.component.empty()) {
    cls.clear();
    for (const auto& path : t.paths)
      if (path.label == b.component) cls = "path";
    if (t.payload(b.component)) cls = "payload";
    if (is_sri_label(t, b.component)) cls = "sriController";
    if (cls.empty()) {
      const bool detector = t.collisions.enabled && b.component == t.collisions.label;
      fail_at(p, ev, "taskParamComponentLabel" + std::to_string(i),
              detector ? "expected the label of a component that takes task parameters (the collisionDetector " +
                             d2k::quoted(b.component) + " takes none)"
                       : "expected the label of a path, payload or sriController" +
                             (t.sri_label.empty() ? std::string() : " (" + d2k::quoted(t.sri_label) + ")") +
                             ", found " + d2k::quoted(b.component));
    }
  }
  const auto& vars = settable().at(cls);
  if (std::find(vars.begin(), vars.end(), b.variable) == vars.end()) {
    fail_at(p, ev, "taskParamVariableName" + std::to_string(i),
            "expected a task parameter variable of " + cls + " (" + task_param_variables() + "), found " +
                d2k::quoted(b.variable));
  }
}

}  // namespace

Task read_task(const PFile& p, std::vector<InputError>* problems) {
  Task t;
  t.file = p.file();
  const int n = read_evaluator(p, t);  // nothing else reads without it
  bool counts = false;  // numEndPoints and numBasePoses read, so paths can be checked against them
  keep_going(problems, [&] {
    read_path_evaluator(p, t);
    counts = true;
  });
  bool have_solver = false, have_controller = false;
  const std::size_t before = problems ? problems->size() : 0;
  for (int i = 0; i < n; ++i) keep_going(problems, [&] { read_component(p, i, t, have_solver, have_controller); });
  // a component that failed to read would show up again as one the list lacks
  if (problems && problems->size() > before) return t;
  // a component the list lacks is reported at the count of the list
  const SourceLocation list = p.value_location("evaluator", "numComponents");
  keep_going(problems, [&] {
    if (!have_controller) throw InputError(list, "expected an sriController evComponent, found none");
  });
  keep_going(problems, [&] {
    if (!have_solver) throw InputError(list, "expected a DEsolver evComponent (kinematicSolver or dynamicSolver), found none");
  });
  keep_going(problems, [&] {
    if (t.paths.empty()) throw InputError(list, "expected at least one path evComponent, found none");
  });
  for (const auto& path : t.paths) {
    if (counts) keep_going(problems, [&] { check_path(p, t, path); });
  }
  for (size_t i = 0; i < t.task_params.size(); ++i) keep_going(problems, [&] { check_task_param(p, t, i); });
  return t;
}

Task read_task(const PFile& p) { return read_task(p, nullptr); }

Task read_task(const std::string& path) { return read_task(PFile::read(path)); }

Task apply_task_params(const Task& task, const std::vector<Parameter>& values, const SourceLocation& where) {
  if (values.size() != task.task_params.size()) {
    throw InputError(where, "expected " + std::to_string(task.task_params.size()) + " task parameters for " +
                                task.file + ", found " + std::to_string(values.size()));
  }
  Task t = task;
  Eigen::Quaterniond origin_q(t.origin.linear());
  bool origin_q_set = false;
  for (size_t i = 0; i < values.size(); ++i) {
    const TaskParamBinding& b = t.task_params[i];
    const double v = values[i].value();
    const std::string& n = b.variable;
    bool done = true;
    if (b.component.empty()) {
      if (n == "originPosX") t.origin.translation().x() = v;
      else if (n == "originPosY") t.origin.translation().y() = v;
      else if (n == "originPosZ") t.origin.translation().z() = v;
      else if (n == "originHeading") origin_q = Eigen::AngleAxisd(v, Eigen::Vector3d::UnitZ()), origin_q_set = true;
      else if (n == "originOrientationR") origin_q.w() = v, origin_q_set = true;
      else if (n == "originOrientationI") origin_q.x() = v, origin_q_set = true;
      else if (n == "originOrientationJ") origin_q.y() = v, origin_q_set = true;
      else if (n == "originOrientationK") origin_q.z() = v, origin_q_set = true;
      else done = false;
    } else if (is_sri_label(t, b.component)) {
      if (n == "mu") t.sri.mu = v;
      else if (n == "lambda0") t.sri.lambda0 = v;
      else if (n == "ignoreLimitThresh") t.sri.ignore_limit_thresh = v;
      else if (n == "gradientStepSize") t.sri.gradient_step_size = v;
      else if (n == "doGradientDescent") t.sri.do_gradient_descent = static_cast<int>(values[i].ival & 1);
      else done = false;
    } else {
      done = false;
      for (auto& path : t.paths) {
        if (path.label != b.component) continue;
        done = true;
        if (n == "vel") path.spec.vel = v;
        else if (n == "omega") path.spec.omega = v;
        else if (n == "maxAcc") path.spec.max_acc = v;
        else if (n == "maxOmegaDot") path.spec.max_omega_dot = v;
        else done = false;
      }
      for (auto& pl : t.payloads) {
        if (pl.label != b.component) continue;
        done = true;
        Eigen::Quaterniond q(pl.origin.linear());
        if (n == "originX") pl.origin.translation().x() = v;
        else if (n == "originY") pl.origin.translation().y() = v;
        else if (n == "originZ") pl.origin.translation().z() = v;
        else if (n == "initialR") q.w() = v;
        else if (n == "initialI") q.x() = v;
        else if (n == "initialJ") q.y() = v;
        else if (n == "initialK") q.z() = v;
        else done = false;
        if (q.norm() > 0) pl.origin.linear() = q.normalized().toRotationMatrix();
      }
    }
    if (!done) throw InputError(where, "task parameter " + std::to_string(i) + " (" + n + ") cannot be set");
  }
  if (origin_q_set) {
    if (!(origin_q.norm() > 0)) throw InputError(where, "expected a non-zero origin orientation from the task parameters");
    t.origin.linear() = origin_q.normalized().toRotationMatrix();
  }
  for (const auto& path : t.paths) {
    try {
      validate(path.spec);
    } catch (const std::invalid_argument& e) {
      throw InputError(where, std::string("task parameters make path ") + d2k::quoted(path.label) + " invalid: " + e.what());
    }
  }
  return t;
}

}  // namespace d2k
