#include "d2k/model/mobility.h"

#include <Eigen/SVD>
#include <cmath>
#include <random>
#include <vector>

namespace d2k {
namespace {

constexpr double kPi = 3.14159265358979323846;

// a joint's position for one draw: within its limits, a full turn for an unlimited hinge,
// 0.1 m of an unlimited slide
double draw(const BodyJoint& j, std::mt19937_64& gen) {
  const bool limited = j.lower < j.upper;
  const double lo = limited ? j.lower : j.kind == Joint::Kind::Hinge ? -kPi : 0.0;
  const double hi = limited ? j.upper : j.kind == Joint::Kind::Hinge ? kPi : 0.1;
  const double u = static_cast<double>(gen() >> 11) * 0x1.0p-53;  // [0, 1), the same on every platform
  return lo + u * (hi - lo);
}

// the Jacobian's columns of the joints moving the tool, at one draw of joint positions
Eigen::MatrixXd tool_jacobian(const Mechanism& mech, const EndEffector& tool, bool include_base,
                              std::mt19937_64& gen) {
  std::vector<bool> moves_tool(mech.bodies.size(), false);
  for (int b = tool.body; b >= 0; b = mech.bodies[b].parent) moves_tool[b] = true;
  struct Axis {
    Joint::Kind kind;
    Eigen::Vector3d axis, point;
  };
  std::vector<Axis> axes;
  std::vector<Pose> world(mech.bodies.size());
  for (size_t b = 0; b < mech.bodies.size(); ++b) {
    const Body& body = mech.bodies[b];
    Pose t = (body.parent < 0 ? Pose::Identity() : world[body.parent]) * body.pose;
    for (const BodyJoint& j : body.joints) {
      const double q = draw(j, gen);
      const bool counted = moves_tool[b] && (include_base || mech.instances[j.instance].parent >= 0);
      if (counted) axes.push_back({j.kind, t.linear() * j.axis, t * j.pos});
      if (j.kind == Joint::Kind::Hinge) {
        t = t * Eigen::Translation3d(j.pos) * Eigen::AngleAxisd(q, j.axis) * Eigen::Translation3d(-j.pos);
      } else if (j.kind == Joint::Kind::Slide) {
        t = t * Eigen::Translation3d(q * j.axis);
      }
    }
    world[b] = t;
  }
  const Eigen::Vector3d tip = (world[tool.body] * mech.bodies[tool.body].sites[tool.site].pose).translation();
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(6, 0);
  for (const Axis& a : axes) {
    if (a.kind == Joint::Kind::Free) {
      // three translations and three rotations of the body: every direction
      jac.conservativeResize(6, jac.cols() + 6);
      jac.rightCols(6).setIdentity();
      continue;
    }
    jac.conservativeResize(6, jac.cols() + 1);
    if (a.kind == Joint::Kind::Hinge) {
      jac.col(jac.cols() - 1) << a.axis.cross(tip - a.point), a.axis;
    } else {
      jac.col(jac.cols() - 1) << a.axis, Eigen::Vector3d::Zero();
    }
  }
  return jac;
}

int rank_of(const Eigen::MatrixXd& jac) {
  if (jac.cols() == 0) return 0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(jac);
  const auto& s = svd.singularValues();
  // columns mix metres and unit axes; aligned axes leave singular values at rounding level
  const double tol = 1e-9 * std::max(1.0, s[0]);
  int rank = 0;
  for (int i = 0; i < s.size(); ++i) rank += s[i] > tol;
  return rank;
}

}  // namespace

int tool_mobility(const Mechanism& mech, const EndEffector& tool, bool include_base) {
  std::mt19937_64 gen(0x6d6f62696c697479ULL);  // "mobility": the same draws for every design
  int best = 0;
  for (int k = 0; k < kMobilitySamples && best < 6; ++k) best = std::max(best, rank_of(tool_jacobian(mech, tool, include_base, gen)));
  return best;
}

}  // namespace d2k
