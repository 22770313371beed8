// The sriController: end-effector velocity commands to joint velocities through the
// singularity-robust inverse of the task Jacobian (Nakamura & Hanafusa), with weighted
// DOFs (baseCost, chainCost, simChainCost), null-space joint-limit avoidance and joint speed
// limits. Pure math on Eigen; the equations and the rules chosen are in docs/controllers.md.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <utility>
#include <vector>

namespace d2k {

// p-file variables of the sriController (tutorial defaults)
struct SriParams {
  double mu = 0.1;                   // mu: manipulability ratio w / w_ref below which the SRI damps
  double lambda0 = 0.0003;           // lambda0: damping at a singularity, as a fraction of sigma_max^2
  double min_rate = 0.0001;          // minrate: generalized speed below which the robot is still (m/s, rad/s mixed)
  int do_gradient_descent = 1;       // doGradientDescent: bit 0 set = avoid joint limits in the null space
  double ignore_limit_thresh = 0.1;  // ignoreLimitThresh: |grad H| at or below this is ignored (1/rad or 1/m)
  double gradient_step_size = 0.001; // gradientStepSize: qdot_null = -k P grad H (rad^2/s or m^2/s)
};

// pathEvaluator p-file costs of motion (relative weights, > 0); cost c makes a DOF's speed
// cost c qdot^2 in the weighted least-norm solution
struct SriCosts {
  double base = 1.0;       // baseCost: base DOFs in Normal mode
  double sim_chain = 1.0;  // simChainCost: serial-chain DOFs in Normal mode
  double chain = 1.0;      // chainCost: serial-chain DOFs in FindMechPose mode
};

// how the robot's DOFs are used (sriController::FIND_BASE_POSE, FIND_MECH_POSE, NORMAL)
enum class SriMode {
  FindBasePose,  // only base DOFs move, at cost 1
  FindMechPose,  // base at cost 1, chains at SriCosts::chain
  Normal,        // base at SriCosts::base, chains at SriCosts::sim_chain
};

// the robot's DOFs, one entry per Jacobian column; fixed for a design
struct SriJoints {
  Eigen::VectorXd lower;      // lower position limit (rad or m), used where limited
  Eigen::VectorXd upper;      // upper position limit (rad or m), > lower where limited
  Eigen::VectorXd qdot_max;   // speed limit (rad/s or m/s), > 0; +inf for none
  std::vector<bool> limited;  // the joint has position limits
  std::vector<bool> is_base;  // the DOF belongs to the base, not a serial chain
};

enum class SriStatus {
  Ok,
  InvalidParams,     // an SriParams value is negative or not finite
  InvalidJoints,     // SriJoints sizes differ, a limit range is empty or not finite, a speed limit <= 0
  InvalidCosts,      // a cost is not finite and > 0
  BadDimensions,     // J, xdot or q do not match each other or the joints
  NonFiniteInput,    // J, xdot or q holds a NaN or infinity
  NonFiniteResult,   // the solution overflowed (absurdly large Jacobian entries)
};

// a sentence for an Evaluation message, e.g. "the joint velocities overflowed"
const char* to_string(SriStatus s);

struct SriResult {
  Eigen::VectorXd qdot;          // joint velocities (rad/s or m/s); zero unless status is Ok
  double manipulability = 0;     // w: product of the rank's leading singular values of the weighted J
  int rank = 0;                  // number of singular values above 1e-9 of the largest
  double lambda = 0;             // damping added to J J^T (units of J^2); 0 = pseudo-inverse
  double velocity_scale = 1;     // factor (0, 1] applied to qdot to respect qdot_max
  double rate = 0;               // |J qdot|: achieved generalized speed (m/s, rad/s mixed)
  SriStatus status = SriStatus::Ok;
  bool ok() const { return status == SriStatus::Ok; }
};

// a pair of columns (first < second) that one Jacobi rotation makes orthogonal
using JacobiPair = std::pair<Eigen::Index, Eigen::Index>;

// every pair of k columns once, in k - 1 rounds (k rounds for odd k) of k / 2 pairs that share
// no column, round after round: the order of the SVD's sweeps
std::vector<JacobiPair> jacobi_rounds(Eigen::Index k);

class SriSolver;

// the controller; its state is the reference manipulability w_ref (largest w since the last
// reset or mode change) and reused scratch, so a step allocates nothing once sizes are stable
class SriController {
 public:
  // invalid params, joints or costs make every solve() report InvalidParams / InvalidJoints /
  // InvalidCosts (a failed design, not an exception)
  SriController(const SriParams& params, SriJoints joints, const SriCosts& costs = {});

  // J: m x n stacked task Jacobian ([linear; angular] per end effector with a path, world frame);
  // xdot: m desired stacked twist; q: n joint positions. The reference is valid until the next call.
  const SriResult& solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                         const Eigen::Ref<const Eigen::VectorXd>& xdot,
                         const Eigen::Ref<const Eigen::VectorXd>& q);

  // changes the column weights, so it also forgets w_ref
  void set_mode(SriMode m);
  SriMode mode() const;
  // forgets w_ref (call at the start of each path group)
  void reset();

  const SriParams& params() const;

  ~SriController();
  SriController(const SriController& other);
  SriController& operator=(const SriController& other);
  SriController(SriController&&) noexcept;
  SriController& operator=(SriController&&) noexcept;

 private:
  std::unique_ptr<SriSolver> solver_;  // the numerics and their scratch (src/sim/sri_solver.h)
};

// joint-limit cost of Zghal et al.: H = sum over limited joints of
// (qmax - qmin)^2 / (4 (qmax - q)(q - qmin)), 1 per joint at mid-range, infinite at a limit;
// writes dH/dq (1/rad or 1/m) into grad, zero for unlimited joints. q is first clamped to
// [qmin + 1e-3 range, qmax - 1e-3 range] so the gradient stays finite at and beyond a limit.
void joint_limit_gradient(const Eigen::Ref<const Eigen::VectorXd>& q, const SriJoints& joints,
                          Eigen::Ref<Eigen::VectorXd> grad);

// Stuck detection: the robot is stuck when the achieved generalized speed (SriResult::rate)
// has stayed below min_rate for window_steps consecutive steps while its path is not done.
class StuckDetector {
 public:
  StuckDetector(double min_rate, int window_steps) : min_rate_(min_rate), window_(window_steps) {}
  // @returns true while stuck; a done path or a rate >= min_rate restarts the count
  bool update(double rate, bool path_done);
  void reset() { still_ = 0; }
  int still_steps() const { return still_; }

 private:
  double min_rate_;  // m/s, rad/s mixed
  int window_;       // steps
  int still_ = 0;    // consecutive still steps so far
};

}  // namespace d2k
