#include "d2k/sim/sri_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace d2k {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// planar serial arm with revolute joints: link lengths l, joint angles q (relative)
Eigen::Vector2d planar_fk(const Eigen::VectorXd& l, const Eigen::VectorXd& q) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double a = 0;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    a += q(i);
    p += l(i) * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  return p;
}

// analytic 2 x n Jacobian of the tip position: column j = sum over links i >= j of
// l_i (-sin a_i, cos a_i), a_i = q_0 + ... + q_i
Eigen::MatrixXd planar_jacobian(const Eigen::VectorXd& l, const Eigen::VectorXd& q) {
  const Eigen::Index n = q.size();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2, n);
  double a = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    a += q(i);
    for (Eigen::Index j = 0; j <= i; ++j) {
      J(0, j) -= l(i) * std::sin(a);
      J(1, j) += l(i) * std::cos(a);
    }
  }
  return J;
}

SriJoints free_joints(int n) {
  SriJoints j;
  j.lower = Eigen::VectorXd::Constant(n, -kInf);
  j.upper = Eigen::VectorXd::Constant(n, kInf);
  j.qdot_max = Eigen::VectorXd::Constant(n, kInf);
  j.limited.assign(static_cast<std::size_t>(n), false);
  j.is_base.assign(static_cast<std::size_t>(n), false);
  return j;
}

SriJoints limited_joints(int n, double lo, double hi) {
  SriJoints j = free_joints(n);
  j.lower.setConstant(lo);
  j.upper.setConstant(hi);
  j.limited.assign(static_cast<std::size_t>(n), true);
  return j;
}

Eigen::VectorXd pinv_solution(const Eigen::MatrixXd& J, const Eigen::VectorXd& xdot, double lambda = 0) {
  const Eigen::MatrixXd A = J * J.transpose() + lambda * Eigen::MatrixXd::Identity(J.rows(), J.rows());
  return J.transpose() * A.fullPivLu().solve(xdot);
}

SriParams no_gradient() {
  SriParams p;
  p.do_gradient_descent = 0;
  return p;
}

const Eigen::Vector2d kL2(1.0, 0.5);
const Eigen::Vector3d kL3(1.0, 0.5, 0.25);

TEST(SriController, TwoLinkHandCheckedInverse) {
  // q = (0, pi/2): J = [[-0.5, -0.5], [1, 0]]; xdot = (0, 1) needs qdot = (1, -1)
  SriController c(no_gradient(), free_joints(2));
  const Eigen::Vector2d q(0, kPi / 2);
  const Eigen::MatrixXd J = planar_jacobian(kL2, q);
  const SriResult& r = c.solve(J, Eigen::Vector2d(0, 1), q);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.qdot(0), 1.0, 1e-15);
  EXPECT_NEAR(r.qdot(1), -1.0, 1e-15);
  EXPECT_EQ(r.lambda, 0.0);
  EXPECT_NEAR(r.manipulability, 0.5, 1e-15);  // |det J| = l1 l2 sin q2
  EXPECT_NEAR(r.rate, 1.0, 1e-15);
  EXPECT_EQ(r.velocity_scale, 1.0);
}

TEST(SriController, JacobianMatchesFiniteDifferences) {
  const Eigen::Vector3d q(0.3, 0.8, -0.5);
  const Eigen::MatrixXd J = planar_jacobian(kL3, q);
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d dq = Eigen::Vector3d::Zero();
    dq(j) = 1e-6;
    const Eigen::Vector2d fd = (planar_fk(kL3, q + dq) - planar_fk(kL3, q - dq)) / 2e-6;
    EXPECT_NEAR((fd - J.col(j)).norm(), 0.0, 1e-9);
  }
}

TEST(SriController, EqualsPseudoInverseAwayFromSingularities) {
  SriController c(no_gradient(), free_joints(3));
  const Eigen::Vector3d q(0.3, 0.8, -0.5);
  const Eigen::MatrixXd J = planar_jacobian(kL3, q);
  const Eigen::Vector2d xdot(0.2, -0.1);
  const SriResult& r = c.solve(J, xdot, q);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.lambda, 0.0);
  EXPECT_NEAR((r.qdot - pinv_solution(J, xdot)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((J * r.qdot - xdot).norm(), 0.0, 1e-12);
}

TEST(SriController, RedundantSixBySevenTracksTwist) {
  Eigen::MatrixXd J(6, 7);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 7; ++j) J(i, j) = std::sin(1.0 + i + 3.0 * j) + (i == j ? 2.0 : 0.0);
  }
  Eigen::VectorXd xdot(6);
  xdot << 0.1, -0.2, 0.3, 0.05, -0.4, 0.25;
  SriController c(no_gradient(), free_joints(7));
  const SriResult& r = c.solve(J, xdot, Eigen::VectorXd::Zero(7));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.lambda, 0.0);
  EXPECT_NEAR((J * r.qdot - xdot).norm(), 0.0, 1e-9);
  EXPECT_NEAR((r.qdot - pinv_solution(J, xdot)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.manipulability, std::sqrt((J * J.transpose()).determinant()), 1e-12);
}

TEST(SriController, FewerDofsThanTaskRowsGivesLeastSquares) {
  // 6 x 3: least-squares solution (J^T J)^-1 J^T xdot; w = sqrt(det(J^T J))
  Eigen::MatrixXd J(6, 3);
  J << 1, 0, 0.5,  0, 1, 0,  0, 0, 1,  0.2, 0, 0,  0, 0.3, 0,  0, 0, 0.1;
  Eigen::VectorXd xdot(6);
  xdot << 1, 2, 3, 4, 5, 6;
  SriController c(no_gradient(), free_joints(3));
  const SriResult& r = c.solve(J, xdot, Eigen::VectorXd::Zero(3));
  ASSERT_TRUE(r.ok());
  const Eigen::VectorXd ls = (J.transpose() * J).ldlt().solve(J.transpose() * xdot);
  EXPECT_NEAR((r.qdot - ls).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.manipulability, std::sqrt((J.transpose() * J).determinant()), 1e-12);
  EXPECT_EQ(r.lambda, 0.0);
}

TEST(SriController, FewerDofsThanRowsNearASingularityFollowTheReferenceEveryStep) {
  // a planar 2-link arm in six rows straightening out (q2 to 1e-3): from some step on
  // sigma2^2 / sigma1^2 < lambda0 and the SVD decides (Js^T decomposed, with two columns),
  // warm-started from the step before. mu = 0 leaves only the conditioning rule, so every
  // step can be checked against Eigen's SVD and the damped least squares.
  SriParams p = no_gradient();
  p.mu = 0;
  SriController c(p, free_joints(2));
  const Eigen::VectorXd xdot = (Eigen::VectorXd(6) << 0.4, -0.3, 0.2, 0.1, -0.2, 0.5).finished();
  int damped = 0;
  for (int step = 0; step <= 40; ++step) {
    const Eigen::Vector2d q(0.2, 0.3 * std::pow(1e-3 / 0.3, step / 40.0));
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, 2);
    J.topRows(2) = planar_jacobian(kL2, q);
    J.row(5) << 0.1, 0.05;  // a little of every row, so that none is exactly zero
    const SriResult& r = c.solve(J, xdot, q);
    ASSERT_TRUE(r.ok());
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
    const double s1 = svd.singularValues()(0), s2 = svd.singularValues()(1);
    const double t = s2 * s2 / (s1 * s1);
    const double lambda = t < p.lambda0 ? p.lambda0 * s1 * s1 * (1 - t / p.lambda0) * (1 - t / p.lambda0) : 0.0;
    damped += lambda > 0;
    EXPECT_EQ(r.rank, 2) << "step " << step;
    EXPECT_NEAR(r.manipulability, s1 * s2, 1e-12 * s1 * s1) << "step " << step;
    EXPECT_NEAR(r.lambda, lambda, 1e-12 * s1 * s1) << "step " << step;
    const Eigen::VectorXd ref =
        (J.transpose() * J + lambda * Eigen::Matrix2d::Identity()).ldlt().solve(J.transpose() * xdot);
    EXPECT_NEAR((r.qdot - ref).norm(), 0.0, 1e-9 * ref.norm()) << "step " << step;
  }
  EXPECT_GT(damped, 5);
  EXPECT_LT(damped, 35);
}

TEST(SriController, PlanarArmInSixRowsIgnoresRowsNoJointMoves) {
  // rows (vx, vy, vz, wx, wy, wz) of a planar 3-link arm: vz, wx, wy are zero rows;
  // the arm is square in (vx, vy, wz), so those components are tracked exactly, undamped
  const Eigen::Vector3d q(0.3, 0.8, -0.5);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, 3);
  J.topRows(2) = planar_jacobian(kL3, q);
  J.row(5).setOnes();
  Eigen::VectorXd xdot(6);
  xdot << 0.2, -0.1, 0.7, 0.3, -0.3, 0.4;
  SriController c(no_gradient(), free_joints(3));
  const SriResult& r = c.solve(J, xdot, q);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.lambda, 0.0);
  const Eigen::VectorXd v = J * r.qdot;
  EXPECT_NEAR(v(0), 0.2, 1e-12);
  EXPECT_NEAR(v(1), -0.1, 1e-12);
  EXPECT_NEAR(v(5), 0.4, 1e-12);
  EXPECT_EQ(r.rank, 3);
  Eigen::Matrix3d Jp;
  Jp << J.row(0), J.row(1), J.row(5);
  EXPECT_NEAR(r.manipulability, std::abs(Jp.determinant()), 1e-12);
}

TEST(SriController, DampsByManipulabilityRatio) {
  // w_ref = 0.5 at q2 = pi/2; at sin q2 = 0.25, w = 0.125, rho = 0.25 < mu = 0.5:
  // lambda = lambda0 sigma1^2 (1 - 0.25 / 0.5)^2 = 0.25 lambda0 sigma1^2
  SriParams p = no_gradient();
  p.mu = 0.5;
  SriController c(p, free_joints(2));
  const Eigen::Vector2d q0(0, kPi / 2);
  EXPECT_EQ(c.solve(planar_jacobian(kL2, q0), Eigen::Vector2d(0, 1), q0).lambda, 0.0);

  const Eigen::Vector2d q(0, std::asin(0.25));
  const Eigen::MatrixXd J = planar_jacobian(kL2, q);
  const Eigen::Vector2d xdot(1, 0.5);
  const SriResult& r = c.solve(J, xdot, q);
  ASSERT_TRUE(r.ok());
  const double s1sq = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(J * J.transpose()).eigenvalues()(1);
  EXPECT_NEAR(r.manipulability, 0.125, 1e-15);
  EXPECT_NEAR(r.lambda, 0.25 * p.lambda0 * s1sq, 1e-15);
  EXPECT_NEAR((r.qdot - pinv_solution(J, xdot, r.lambda)).norm(), 0.0, 1e-12);

  // a mode change forgets w_ref: the same pose is then the reference, undamped
  c.set_mode(SriMode::Normal);
  EXPECT_EQ(c.solve(J, xdot, q).lambda, 0.0);
}

TEST(SriController, DampsIllConditionedFirstStep) {
  // first call, so rho = 1; sigma2^2 / sigma1^2 ~ 4e-8 < lambda0 triggers the conditioning rule
  SriController c(no_gradient(), free_joints(2));
  const Eigen::Vector2d q(0, 1e-3);
  const Eigen::MatrixXd J = planar_jacobian(kL2, q);
  const Eigen::Vector2d xdot(1, 0);  // radial: the direction the arm cannot move in
  const SriResult& r = c.solve(J, xdot, q);
  ASSERT_TRUE(r.ok());
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const double s1 = svd.singularValues()(0), s2 = svd.singularValues()(1);
  const double t = s2 * s2 / (s1 * s1) / 3e-4;
  EXPECT_NEAR(r.lambda, 3e-4 * s1 * s1 * (1 - t) * (1 - t), 1e-15);
  EXPECT_NEAR((r.qdot - pinv_solution(J, xdot, r.lambda)).norm(), 0.0, 1e-9);
  EXPECT_GT(pinv_solution(J, xdot).norm(), 1e3);  // the pseudo-inverse blows up here
  EXPECT_LT(r.qdot.norm(), 1.07 / std::sqrt(3e-4) / s1);
}

TEST(SriController, StaysBoundedThroughStretchedOutSingularity) {
  // sweep q2 from 1 rad to exactly 0 (stretched out) and on to -0.2, commanding a radial speed
  SriController c(no_gradient(), free_joints(2));
  double worst = 0;
  for (int k = 0; k <= 1200; ++k) {
    const Eigen::Vector2d q(0.1, 1.0 - k / 1000.0);
    const Eigen::MatrixXd J = planar_jacobian(kL2, q);
    const Eigen::Vector2d radial = planar_fk(kL2, q).normalized();
    const SriResult& r = c.solve(J, radial, q);
    ASSERT_TRUE(r.ok());
    ASSERT_TRUE(r.qdot.allFinite());
    worst = std::max(worst, r.qdot.norm());
  }
  // ||J#|| <= 1.07 / (sqrt(lambda0) sigma1), and sigma1 >= 1.39 along the sweep (1.396 at q2 = 1)
  EXPECT_LT(worst, 1.07 / std::sqrt(3e-4) / 1.39);
}

TEST(SriController, ExactSingularityAndZeroJacobianAreFinite) {
  // stretched out at q = (0.1, 0) and (0, 0): J has rank 1, J = c (1.5, 0.5) with |c| = 1 and
  // sigma1 = sqrt(2.5). Radial speed is unreachable (no motion); tangential speed 1 gets the
  // minimum-norm qdot = (1.5, 0.5) / 2.5 = (0.6, 0.2)
  for (const double q1 : {0.1, 0.0}) {
    SriController c(no_gradient(), free_joints(2));
    const Eigen::Vector2d q(q1, 0);
    const Eigen::MatrixXd J = planar_jacobian(kL2, q);
    const SriResult& radial = c.solve(J, Eigen::Vector2d(std::cos(q1), std::sin(q1)), q);
    ASSERT_TRUE(radial.ok());
    EXPECT_EQ(radial.rank, 1);
    EXPECT_NEAR(radial.manipulability, std::sqrt(2.5), 1e-15);
    EXPECT_NEAR(radial.qdot.norm(), 0.0, 1e-15);
    const SriResult& tangential = c.solve(J, Eigen::Vector2d(-std::sin(q1), std::cos(q1)), q);
    EXPECT_EQ(tangential.lambda, 0.0);
    EXPECT_NEAR(tangential.qdot(0), 0.6, 1e-15);
    EXPECT_NEAR(tangential.qdot(1), 0.2, 1e-15);
  }

  SriController c(no_gradient(), free_joints(2));
  const Eigen::Vector2d q(0, 0);
  const SriResult& z = c.solve(Eigen::MatrixXd::Zero(2, 2), Eigen::Vector2d(1, 0), q);
  ASSERT_TRUE(z.ok());
  EXPECT_EQ(z.qdot, Eigen::Vector2d::Zero());
  EXPECT_EQ(z.manipulability, 0.0);
  EXPECT_EQ(z.rank, 0);

  const SriResult& e = c.solve(Eigen::MatrixXd::Zero(0, 2), Eigen::VectorXd::Zero(0), q);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e.qdot, Eigen::Vector2d::Zero());
}

TEST(SriController, NonFiniteInputIsAStatusNotANaN) {
  SriController c(SriParams{}, free_joints(2));
  const Eigen::Vector2d q(0, 1);
  Eigen::MatrixXd J = planar_jacobian(kL2, q);
  J(1, 0) = std::nan("");
  const SriResult& r = c.solve(J, Eigen::Vector2d(1, 0), q);
  EXPECT_EQ(r.status, SriStatus::NonFiniteInput);
  EXPECT_EQ(r.qdot, Eigen::Vector2d::Zero());
  EXPECT_STREQ(to_string(r.status), "the Jacobian, twist or joint positions hold a NaN or infinity");

  const Eigen::Vector2d bad_q(0, kInf);
  EXPECT_EQ(c.solve(planar_jacobian(kL2, q), Eigen::Vector2d(1, 0), bad_q).status,
            SriStatus::NonFiniteInput);
  EXPECT_EQ(c.solve(planar_jacobian(kL2, q), Eigen::Vector3d(1, 0, 0), q).status,
            SriStatus::BadDimensions);
  EXPECT_STREQ(to_string(SriStatus::BadDimensions), "the Jacobian, twist and joint vectors differ in size");
}

TEST(SriController, InvalidSetupIsReportedOnEverySolve) {
  const Eigen::Vector2d q(0, 1);
  const Eigen::MatrixXd J = planar_jacobian(kL2, q);

  SriJoints empty_range = limited_joints(2, -1, 1);
  empty_range.upper(1) = -1;
  SriController a(SriParams{}, empty_range);
  EXPECT_EQ(a.solve(J, Eigen::Vector2d(1, 0), q).status, SriStatus::InvalidJoints);
  EXPECT_STREQ(to_string(SriStatus::InvalidJoints),
               "the joint description is inconsistent (sizes, empty limit range or speed limit <= 0)");

  SriJoints no_speed = free_joints(2);
  no_speed.qdot_max(0) = 0;
  EXPECT_EQ(SriController(SriParams{}, no_speed).solve(J, Eigen::Vector2d(1, 0), q).status,
            SriStatus::InvalidJoints);

  SriCosts costs;
  costs.chain = 0;
  EXPECT_EQ(SriController(SriParams{}, free_joints(2), costs).solve(J, Eigen::Vector2d(1, 0), q).status,
            SriStatus::InvalidCosts);
  EXPECT_STREQ(to_string(SriStatus::InvalidCosts), "a motion cost is not a finite positive number");

  SriParams p;
  p.mu = -1;
  EXPECT_EQ(SriController(p, free_joints(2)).solve(J, Eigen::Vector2d(1, 0), q).status,
            SriStatus::InvalidParams);
  EXPECT_STREQ(to_string(SriStatus::InvalidParams), "an sriController parameter is negative or not finite");
}

TEST(SriController, JointLimitGradientByHand) {
  SriJoints j = limited_joints(3, -1, 1);
  j.limited[2] = false;
  Eigen::VectorXd g(3);
  joint_limit_gradient(Eigen::Vector3d(0.5, 0.0, 0.9), j, g);
  // range^2 (2q - hi - lo) / (4 (hi - q)^2 (q - lo)^2) = 4 * 1 / (4 * 0.25 * 2.25) = 16/9
  EXPECT_NEAR(g(0), 16.0 / 9.0, 1e-15);
  EXPECT_EQ(g(1), 0.0);
  EXPECT_EQ(g(2), 0.0);  // unlimited
  // at and beyond a limit the gradient is the one at 1e-3 of the range inside it
  Eigen::VectorXd at(3), inside(3);
  joint_limit_gradient(Eigen::Vector3d(1.0, 5.0, 0), j, at);
  joint_limit_gradient(Eigen::Vector3d(0.998, 0.998, 0), j, inside);
  EXPECT_EQ(at(0), inside(0));
  EXPECT_EQ(at(1), inside(0));
  EXPECT_GT(at(0), 0.0);
  EXPECT_TRUE(std::isfinite(at(0)));
}

TEST(SriController, NullSpaceMotionKeepsTaskAndLeavesLimit) {
  // redundant 3-link arm, joint 3 at 0.9 of its range [-1, 1]
  const Eigen::Vector3d q(0.2, 0.5, 0.9);
  const Eigen::MatrixXd J = planar_jacobian(kL3, q);
  const Eigen::Vector2d xdot(0.1, 0.05);
  const SriJoints joints = limited_joints(3, -1, 1);
  SriController with(SriParams{}, joints);
  const SriResult& r = with.solve(J, xdot, q);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR((J * r.qdot - xdot).norm(), 0.0, 1e-9);

  // qdot - J# xdot = -k (I - J# J) grad H exactly
  Eigen::VectorXd g(3);
  joint_limit_gradient(q, joints, g);
  EXPECT_GT(g.norm(), 0.1);
  const Eigen::MatrixXd Jp = J.transpose() * (J * J.transpose()).inverse();
  const Eigen::VectorXd null_part = -0.001 * (Eigen::Matrix3d::Identity() - Jp * J) * g;
  const Eigen::VectorXd diff = r.qdot - pinv_solution(J, xdot);
  EXPECT_NEAR((diff - null_part).norm(), 0.0, 1e-12);
  EXPECT_NEAR((J * diff).norm(), 0.0, 1e-12);
  EXPECT_LT(diff(2), 0.0);        // joint 3 moves away from its upper limit
  EXPECT_LT(diff.dot(g), 0.0);    // H decreases

  // holding the tip still (xdot = 0), the joint keeps leaving its limit and the tip stays
  SriController hold(SriParams{}, joints);
  Eigen::VectorXd qq = q;
  const Eigen::Vector2d tip = planar_fk(kL3, q);
  for (int k = 0; k < 2000; ++k) {
    const SriResult& h = hold.solve(planar_jacobian(kL3, qq), Eigen::Vector2d::Zero(), qq);
    ASSERT_TRUE(h.ok());
    qq += 0.01 * h.qdot;
  }
  EXPECT_LT(qq(2), 0.8);
  EXPECT_NEAR((planar_fk(kL3, qq) - tip).norm(), 0.0, 1e-4);
}

TEST(SriController, SmallGradientIsIgnored) {
  // all joints near mid-range 0.5 of [-1, 2]: |grad H| < ignoreLimitThresh, so qdot is the
  // pseudo-inverse
  const Eigen::Vector3d q(0.5, 0.52, 0.48);
  const Eigen::MatrixXd J = planar_jacobian(kL3, q);
  const SriJoints joints = limited_joints(3, -1, 2);
  Eigen::VectorXd g(3);
  joint_limit_gradient(q, joints, g);
  ASSERT_LT(g.norm(), 0.1);
  ASSERT_GT(g.norm(), 0.0);
  SriController c(SriParams{}, joints);
  const SriResult& r = c.solve(J, Eigen::Vector2d(0.1, 0.2), q);
  EXPECT_EQ(r.lambda, 0.0);
  EXPECT_NEAR((r.qdot - pinv_solution(J, Eigen::Vector2d(0.1, 0.2))).norm(), 0.0, 1e-12);
}

TEST(SriController, DofThatMovesNoEndEffectorGetsNoCommand) {
  // column 3 is zero (joint on another chain): no task motion, no limit avoidance either
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2, 3);
  const Eigen::Vector2d q2(0.2, 0.5);
  J.leftCols(2) = planar_jacobian(kL2, q2);
  const Eigen::Vector3d q(0.2, 0.5, 0.99);
  SriController c(SriParams{}, limited_joints(3, -1, 1));
  const SriResult& r = c.solve(J, Eigen::Vector2d(0.1, 0), q);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.qdot(2), 0.0);
  EXPECT_NEAR((J * r.qdot - Eigen::Vector2d(0.1, 0)).norm(), 0.0, 1e-12);
}

TEST(SriController, SpeedLimitScalesUniformly) {
  // unscaled qdot = (1, -1); joint 0 limited to 0.5 rad/s: everything halves
  SriJoints j = free_joints(2);
  j.qdot_max << 0.5, 10;
  SriController c(no_gradient(), j);
  const Eigen::Vector2d q(0, kPi / 2);
  const SriResult& r = c.solve(planar_jacobian(kL2, q), Eigen::Vector2d(0, 1), q);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.qdot(0), 0.5, 1e-15);
  EXPECT_NEAR(r.qdot(1), -0.5, 1e-15);
  EXPECT_NEAR(r.velocity_scale, 0.5, 1e-15);
  EXPECT_NEAR(r.rate, 0.5, 1e-15);  // J qdot = (0, 0.5): same direction as xdot
}

// planar arm on a prismatic base sliding along x: column 0 = (1, 0)
Eigen::MatrixXd base_arm_jacobian(const Eigen::Vector2d& q_arm) {
  Eigen::MatrixXd J(2, 3);
  J.col(0) = Eigen::Vector2d(1, 0);
  J.rightCols(2) = planar_jacobian(kL2, q_arm);
  return J;
}

SriJoints base_arm_joints() {
  SriJoints j = free_joints(3);
  j.is_base[0] = true;
  return j;
}

Eigen::VectorXd weighted_solution(const Eigen::MatrixXd& J, const Eigen::VectorXd& cost,
                                  const Eigen::VectorXd& xdot) {
  // minimize sum cost_j qdot_j^2 subject to J qdot = xdot
  const Eigen::MatrixXd Winv = cost.cwiseInverse().asDiagonal();
  return Winv * J.transpose() * (J * Winv * J.transpose()).ldlt().solve(xdot);
}

TEST(SriController, FindBasePoseMovesOnlyTheBase) {
  SriController c(no_gradient(), base_arm_joints());
  c.set_mode(SriMode::FindBasePose);
  const Eigen::Vector2d qa(0.3, 0.9);
  const Eigen::Vector3d q(0, qa(0), qa(1));
  const SriResult& r = c.solve(base_arm_jacobian(qa), Eigen::Vector2d(0.3, 0.7), q);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.qdot(0), 0.3, 1e-15);  // least squares: the base covers x, nothing covers y
  EXPECT_EQ(r.qdot(1), 0.0);
  EXPECT_EQ(r.qdot(2), 0.0);
  EXPECT_NEAR(r.manipulability, 1.0, 1e-15);
}

TEST(SriController, ModesWeightColumnsByCosts) {
  SriCosts costs;
  costs.base = 4;
  costs.sim_chain = 0.5;
  costs.chain = 100;
  SriController c(no_gradient(), base_arm_joints(), costs);
  const Eigen::Vector2d qa(0.3, 0.9);
  const Eigen::Vector3d q(0, qa(0), qa(1));
  const Eigen::MatrixXd J = base_arm_jacobian(qa);
  const Eigen::Vector2d xdot(0.3, 0.7);

  c.set_mode(SriMode::FindMechPose);
  const Eigen::VectorXd mech = c.solve(J, xdot, q).qdot;
  EXPECT_NEAR((mech - weighted_solution(J, Eigen::Vector3d(1, 100, 100), xdot)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((J * mech - xdot).norm(), 0.0, 1e-12);

  c.set_mode(SriMode::Normal);
  const Eigen::VectorXd normal = c.solve(J, xdot, q).qdot;
  EXPECT_NEAR((normal - weighted_solution(J, Eigen::Vector3d(4, 0.5, 0.5), xdot)).norm(), 0.0, 1e-12);
  // an expensive chain makes the base do more of the work
  EXPECT_GT(std::abs(mech(0)), std::abs(normal(0)));
}

TEST(StuckDetector, FiresAfterTheWindowAndNotBefore) {
  StuckDetector s(1e-4, 5);
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(s.update(5e-5, false)) << k;
  EXPECT_TRUE(s.update(5e-5, false));
  EXPECT_TRUE(s.update(0, false));
  EXPECT_EQ(s.still_steps(), 5);
  // moving again, or a finished path, restarts the count
  EXPECT_FALSE(s.update(1e-4, false));
  EXPECT_EQ(s.still_steps(), 0);
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(s.update(0, false));
  EXPECT_FALSE(s.update(0, true));
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(s.update(0, false));
  EXPECT_TRUE(s.update(0, false));
}

}  // namespace
}  // namespace d2k

namespace d2k {
namespace {

// the decomposition is warm-started from the previous call: along a slowly changing Jacobian,
// and after a jump in it, every solve still equals the (damped) pseudo-inverse, for wide
// (6 x 9), square, tall (6 x 3) and two-tool (12 x 14) tasks
TEST(JacobiRounds, EveryPairOnceInRoundsThatShareNoColumn) {
  for (Eigen::Index k = 1; k <= 13; ++k) {
    const std::vector<JacobiPair> pairs = jacobi_rounds(k);
    ASSERT_EQ(static_cast<Eigen::Index>(pairs.size()), k * (k - 1) / 2) << "k = " << k;
    const Eigen::Index per_round = k / 2;
    std::set<JacobiPair> seen;
    for (std::size_t first = 0; first < pairs.size(); first += static_cast<std::size_t>(per_round)) {
      std::set<Eigen::Index> used;
      for (Eigen::Index p = 0; p < per_round; ++p) {
        const JacobiPair& pair = pairs[first + static_cast<std::size_t>(p)];
        EXPECT_LT(pair.first, pair.second) << "k = " << k;
        EXPECT_GE(pair.first, 0);
        EXPECT_LT(pair.second, k);
        EXPECT_TRUE(used.insert(pair.first).second && used.insert(pair.second).second)
            << "k = " << k << ": a column twice in the round from pair " << first;
        EXPECT_TRUE(seen.insert(pair).second) << "k = " << k << ": pair (" << pair.first << ", " << pair.second << ") again";
      }
    }
  }
}

TEST(SriController, WarmStartedDecompositionStaysThePseudoInverse) {
  for (const auto& [m, n] : {std::pair<int, int>{6, 9}, {6, 6}, {6, 3}, {12, 14}}) {
    std::srand(7);
    const Eigen::MatrixXd J0 = Eigen::MatrixXd::Random(m, n) + 2 * Eigen::MatrixXd::Identity(m, n);
    const Eigen::MatrixXd dJ = 0.01 * Eigen::MatrixXd::Random(m, n);
    SriController c(no_gradient(), free_joints(n));
    for (int step = 0; step < 60; ++step) {
      // at step 20 a jump the previous rotations do not fit
      const Eigen::MatrixXd J = J0 + step * dJ + (step >= 20 ? 0.5 : 0.0) * Eigen::MatrixXd::Identity(m, n).reverse();
      const Eigen::VectorXd xdot = Eigen::VectorXd::Random(m);
      const SriResult& r = c.solve(J, xdot, Eigen::VectorXd::Zero(n));
      ASSERT_TRUE(r.ok());
      // damped least squares (J^T J + lambda I)^-1 J^T xdot at the damping it chose
      const Eigen::VectorXd ref =
          r.lambda > 0 ? Eigen::VectorXd((J.transpose() * J + r.lambda * Eigen::MatrixXd::Identity(n, n)).ldlt().solve(J.transpose() * xdot))
                       : Eigen::VectorXd(J.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(xdot));
      ASSERT_LT((r.qdot - ref).norm(), 1e-10 * ref.norm()) << m << "x" << n << " step " << step;
      ASSERT_EQ(r.rank, std::min(m, n));
    }
  }
}

}  // namespace
}  // namespace d2k

namespace d2k {
namespace {

// the step docs/controllers.md defines, from Eigen's SVD of J (unit costs, first step so
// rho = 1 and only the conditioning damps): rank, w, lambda and qdot, with the null-space term
// -k (I - V_r V_r^T) grad H when grad is given
struct ReferenceStep {
  Eigen::VectorXd qdot;
  double w = 1, lambda = 0;
  int rank = 0;
};

ReferenceStep reference_step(const Eigen::MatrixXd& J, const Eigen::VectorXd& xdot, const SriParams& p,
                             const Eigen::VectorXd* grad) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  ReferenceStep ref;
  while (ref.rank < s.size() && s(ref.rank) > 1e-9 * s(0)) ++ref.rank;
  const int r = ref.rank;
  for (int i = 0; i < r; ++i) ref.w *= s(i);
  const double t = (s(r - 1) / s(0)) * (s(r - 1) / s(0));
  ref.lambda = t < p.lambda0 ? p.lambda0 * s(0) * s(0) * (1 - t / p.lambda0) * (1 - t / p.lambda0) : 0.0;
  const Eigen::VectorXd gain = s.head(r).array() / (s.head(r).array().square() + ref.lambda);
  const auto V = svd.matrixV().leftCols(r);
  ref.qdot = V * gain.asDiagonal() * svd.matrixU().leftCols(r).transpose() * xdot;
  if (grad) ref.qdot -= p.gradient_step_size * (*grad - V * (V.transpose() * *grad));
  return ref;
}

// every shape from 1 x 1 to 12 x 12 (the Gram path's K = min(m, n) = 1..6 wide and tall, and
// the SVD alone beyond), each well conditioned, close to a singularity (sigma_k / sigma_1 from
// 1e-2 down to 1e-7: the certificate fails, the SVD damps) and rank deficient (J = A B through
// fewer columns than min(m, n)), with joint-limit avoidance on: every solve equals Eigen's SVD
// put through the documented rules, on the first solve and on a second one warm-started from it
// (6 x 6 and 6 x n run the code compiled for those sizes, min(m, n) <= 6 that for k)
TEST(SriController, EveryShapeMatchesEigensSvdWellConditionedNearSingularAndRankDeficient) {
  SriParams p;  // avoidance on
  int certified = 0, damped = 0, deficient = 0;
  std::srand(11);
  for (int m = 1; m <= 12; ++m) {
    for (int n = 1; n <= 12; ++n) {
      const int k = std::min(m, n);
      for (int kind = 0; kind < 5; ++kind) {
        Eigen::MatrixXd J;
        if (kind < 4) {
          // J = Q1 diag(s) Q2^T with s_k / s_1 = 1, 1e-2, 1e-4, 1e-7 for kind 0..3
          const double ratio = kind == 0 ? 0.5 : kind == 3 ? 1e-7 : std::pow(1e-2, kind);
          const Eigen::MatrixXd q1 = Eigen::MatrixXd::Random(m, m).householderQr().householderQ();
          const Eigen::MatrixXd q2 = Eigen::MatrixXd::Random(n, n).householderQr().householderQ();
          Eigen::MatrixXd s = Eigen::MatrixXd::Zero(m, n);
          for (int i = 0; i < k; ++i) s(i, i) = 2.0 * std::pow(ratio, k == 1 ? 0.0 : i / (k - 1.0));
          J = q1 * s * q2.transpose();
        } else {
          if (k == 1) continue;
          J = Eigen::MatrixXd::Random(m, k - 1) * Eigen::MatrixXd::Random(k - 1, n);
        }
        const Eigen::VectorXd xdot = Eigen::VectorXd::Random(m);
        const SriJoints joints = limited_joints(n, -1, 1);
        const Eigen::VectorXd q = 0.95 * Eigen::VectorXd::Random(n);
        Eigen::VectorXd grad(n);
        joint_limit_gradient(q, joints, grad);
        SriController c(p, joints);
        const SriResult& r = c.solve(J, xdot, q);
        ASSERT_TRUE(r.ok());
        const bool avoid = grad.norm() > p.ignore_limit_thresh;
        const ReferenceStep ref = reference_step(J, xdot, p, avoid ? &grad : nullptr);
        const std::string where = std::to_string(m) + "x" + std::to_string(n) + " kind " + std::to_string(kind);
        ASSERT_EQ(r.rank, ref.rank) << where;
        EXPECT_NEAR(r.manipulability, ref.w, 1e-9 * ref.w) << where;
        EXPECT_NEAR(r.lambda, ref.lambda, 1e-12 * J.squaredNorm()) << where;
        EXPECT_LT((r.qdot - ref.qdot).norm(), 1e-9 * (1 + ref.qdot.norm())) << where;
        // again, the SVD now warm-started from the rotations it just found (same w: rho = 1)
        const SriResult& again = c.solve(J, xdot, q);
        ASSERT_EQ(again.rank, ref.rank) << where << " again";
        EXPECT_NEAR(again.lambda, ref.lambda, 1e-12 * J.squaredNorm()) << where << " again";
        EXPECT_LT((again.qdot - ref.qdot).norm(), 1e-9 * (1 + ref.qdot.norm())) << where << " again";
        certified += kind == 0 && k <= 6;
        damped += r.lambda > 0;
        deficient += r.rank < k;
      }
    }
  }
  EXPECT_GT(certified, 30);
  EXPECT_GT(damped, 200);
  EXPECT_GT(deficient, 100);
}

}  // namespace
}  // namespace d2k
