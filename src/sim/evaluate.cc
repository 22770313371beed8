// The pathEvaluator's simulation loop. Each step: tool poses and Jacobians from MuJoCo, a
// velocity command from every active path, joint rates from the SRI, then either kinematic
// integration (with inverse dynamics for the effort metrics) or a dynamic step with the PID
// driving the actuators. Everything a design can do wrong ends as a failed Evaluation.
#include "d2k/sim/evaluate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "d2k/mjcf/mujoco_guard.h"
#include "d2k/sim/free_floating.h"
#include "d2k/sim/inverse_dynamics.h"
#include "d2k/sim/kinematics.h"

namespace d2k {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// a design failure found while simulating: ends the evaluation with this reason
struct Failure {
  std::string reason;
};

enum class Phase { FindBase, FindMech, Follow };

Pose site_pose(const mjData* d, int site) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
  p.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
  return p;
}

Pose body_pose(const mjData* d, int body) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
  p.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body);
  return p;
}

class Simulation {
 public:
  Simulation(const Design& d, mjData* data, const WallClock& clock, Trace* trace)
      : d_(d), t_(*d.task), m_(d.model->get()), data_(data), clock_(clock), trace_(trace),
        sri_(t_.sri, sri_joints(d), t_.costs),
        stuck_(t_.sri.min_rate, std::max(1, static_cast<int>(std::ceil(t_.stuck_time / t_.dt)))),
        pid_(t_.pid), dynamics_scratch_(make_inverse_dynamics_scratch(m_)) {
    const int nv = m_->nv;
    site_jac_.resize(6, nv);
    q_.resize(nv);
    qdot_.resize(nv);
    effort_ = Eigen::VectorXd::Zero(nv);
    for (const auto& dof : d.dofs) {
      if (dof.actuator < 0) continue;
      actuated_.push_back(dof.dof);
      actuated_info_.push_back(&dof);
      actuated_qpos_.push_back(m_->jnt_qposadr[m_->dof_jntid[dof.dof]]);
      actuator_.push_back(dof.actuator);
    }
    const Eigen::Index na = static_cast<Eigen::Index>(actuated_.size());
    for (Eigen::VectorXd* v : {&pid_qdot_, &pid_q_, &pid_qd_, &pid_inertia_, &pid_bias_, &pid_peak_}) v->resize(na);
    for (Eigen::Index i = 0; i < na; ++i) pid_peak_[i] = actuated_info_[i]->peak;
    // reciprocals of the ratings: the saturation metrics multiply every step; 0 (no rating) never raises a max
    inv_peak_.resize(na);
    inv_continuous_.resize(na);
    for (Eigen::Index i = 0; i < na; ++i) {
      const DesignDof& f = *actuated_info_[i];
      inv_peak_[i] = f.peak > 0 ? 1 / f.peak : 0;
      inv_continuous_[i] = f.continuous > 0 ? 1 / f.continuous : 0;
    }
    const Eigen::Index nb = static_cast<Eigen::Index>(d.beams.size());
    beam_tip_deflection_.resize(nb);
    beam_tip_slope_.resize(nb);
    for (Eigen::Index b = 0; b < nb; ++b) {
      beam_tip_deflection_[b] = d.beams[b].tip_deflection;
      beam_tip_slope_[b] = d.beams[b].tip_slope;
    }
    beam_across2_.resize(nb);
    beam_reach2_.resize(nb);
    beam_tip_world_.resize(3, nb);
    relative_paths_ = std::any_of(t_.paths.begin(), t_.paths.end(),
                                  [](const TaskPath& p) { return p.spec.frame == PathFrame::relative; });
    if (const int base = free_base_dof(m_); t_.free_flying && base >= 0) free_.emplace(m_, base);
    completion_.assign(t_.paths.size(), 0.0);
    start_distance_.assign(t_.paths.size(), std::numeric_limits<double>::infinity());
    if (trace_) start_trace();
  }

  Evaluation run() {
    start_ = clock_();
    try {
      guarded([&] {
        if (m_->nkey > 0) mj_resetDataKeyframe(m_, data_, 0);
        else mj_resetData(m_, data_);
        follow_all_groups();
      });
    } catch (const Failure& f) {
      return failed(f.reason);
    } catch (const MujocoError& e) {
      return failed(std::string("MuJoCo error: ") + e.what());
    } catch (const std::invalid_argument& e) {
      return failed(std::string("non-finite state: ") + e.what());
    }
    finish_metrics();
    return std::move(ev_);
  }

 private:
  static SriJoints sri_joints(const Design& d) {
    const size_t n = d.dofs.size();
    SriJoints j;
    j.lower = Eigen::VectorXd::Zero(n);
    j.upper = Eigen::VectorXd::Zero(n);
    j.qdot_max = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
    j.limited.assign(n, false);
    j.is_base.assign(n, false);
    for (size_t i = 0; i < n; ++i) {
      const DesignDof& f = d.dofs[i];
      j.limited[i] = f.limited;
      if (f.limited) {
        j.lower[i] = f.lower;
        j.upper[i] = f.upper;
      }
      if (f.max_speed > 0) j.qdot_max[i] = f.max_speed;
      j.is_base[i] = f.is_base;
    }
    return j;
  }

  Evaluation failed(const std::string& reason) {
    Evaluation e;
    e.status = Evaluation::Status::Failed;
    e.reason = reason;
    e.sim_time = time_;
    e.steps = ev_.steps;
    return e;
  }

  void follow_all_groups() {
    // (prepare_design refuses such a design; one made otherwise fails here)
    if (t_.free_flying && !free_) throw Failure{"the " + t_.eval_type + " needs a free-flying base, the design has none"};
    const bool mobile = !t_.free_flying && !t_.base_fixed && std::any_of(d_.dofs.begin(), d_.dofs.end(), [](const DesignDof& f) { return f.is_base; });
    for (int g = 0; g < t_.num_groups(); ++g) {
      const std::vector<const TaskPath*> group = t_.group(g);
      if (group.empty()) continue;
      for (const TaskPath* p : group) {
        if (p->end_point >= static_cast<int>(d_.tcp_site.size())) {
          stop_reason_ = "the design has no end effector " + std::to_string(p->end_point) + " for path " + p->label;
          return;
        }
      }
      // findBasePoses: the base alone, then everything with the chains at chainCost; the
      // search is kinematic and outside the evaluation (no simulated time, steps or metrics)
      if (mobile) {
        run_phase(group, Phase::FindBase);
        run_phase(group, Phase::FindMech);
      }
      if (!run_phase(group, Phase::Follow, mobile)) return;
    }
    ev_.completed = true;
  }

  // one phase over one path group; false when the task stopped short. After a base search
  // the robot starts the group at rest.
  bool run_phase(const std::vector<const TaskPath*>& group, Phase phase, bool searched = false) {
    followers_.clear();
    paths_.clear();
    for (const TaskPath* p : group) {
      PathSpec spec = p->spec;
      if (phase != Phase::Follow) {
        // finding a base pose: move to the path's start only
        spec.points.resize(1);
        spec.points[0].stop = true;
      }
      followers_.emplace_back(std::move(spec));
      paths_.push_back(p);
    }
    sri_.reset();
    sri_.set_mode(phase == Phase::FindBase ? SriMode::FindBasePose
                  : phase == Phase::FindMech ? SriMode::FindMechPose
                                             : SriMode::Normal);
    stuck_.reset();
    const bool dynamic = t_.dynamic && phase == Phase::Follow;
    if (dynamic) {
      if (searched) mju_zero(data_->qvel, m_->nv);
      mj_forward(m_, data_);
      Eigen::VectorXd q0(actuated_.size());
      for (size_t i = 0; i < actuated_.size(); ++i) q0[i] = data_->qpos[m_->jnt_qposadr[m_->dof_jntid[actuated_[i]]]];
      pid_.reset(q0);
    } else {
      mju_zero(data_->qvel, m_->nv);
    }
    const int k = phase == Phase::Follow ? 0 : phase == Phase::FindBase ? 1 : 2;
    const long budget = static_cast<long>(std::ceil(t_.sim_timeout / t_.dt));
    for (long step = 0;; ++step) {
      refresh(dynamic);
      const bool done = std::all_of(followers_.begin(), followers_.end(), [](const PathFollower& f) { return f.done(); });
      if (done && tools_still(k)) break;
      if (phase == Phase::Follow && time_ >= t_.sim_timeout - 1e-12) {
        record_completion();
        stop_reason_ = "simTimeout reached";
        return false;
      }
      if (phase != Phase::Follow && step >= budget) break;
      if ((step & 63) == 0 && clock_() - start_ > t_.max_realtime) {
        throw Failure{"maxRealtime exceeded (" + std::to_string(t_.max_realtime) + " s of wall clock)"};
      }
      const bool stuck = command(done);
      if (stuck) {
        if (phase != Phase::Follow) break;
        record_completion();
        stop_reason_ = "stuck: the tools stopped short of their paths at t = " + std::to_string(time_) + " s";
        return false;
      }
      advance(dynamic, phase == Phase::Follow);
    }
    if (phase == Phase::Follow) record_completion();
    return true;
  }

  // kinematics (and for dynamics everything position and velocity dependent) at the current
  // state; body velocities only where a relative path's frame needs them, the mass matrix
  // only for a free-flying base. Kinematic steps leave the geoms to the collision check,
  // which places the few it tests.
  void refresh(bool dynamic) {
    if (dynamic) {
      mj_step1(m_, data_);
      return;
    }
    body_kinematics(m_, data_);
    com_positions(m_, data_);
    if (relative_paths_) mj_comVel(m_, data_);
    if (free_) mj_crb(m_, data_);
  }

  // every tool slower than the phase's thresholds
  bool tools_still(int k) {
    for (size_t f = 0; f < followers_.size(); ++f) {
      const Twist tw = tool_twist(d_.tcp_site[paths_[f]->end_point], site_jac_.data(), 6);
      if (tw.linear.norm() > t_.pos_thresh[k] || tw.angular.norm() > t_.orientation_thresh[k]) return false;
    }
    return true;
  }

  // the tool's Jacobian at `site` into the 6 x nv block at jac (leading dimension ld, as for
  // site_jacobian), and the tool's twist
  Twist tool_twist(int site, double* jac, int ld) {
    site_jacobian(m_, data_, site, jac, ld);
    using Block = Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>, 0, Eigen::OuterStride<>>;
    const Eigen::Matrix<double, 6, 1> v =
        Block(jac, 6, m_->nv, Eigen::OuterStride<>(ld)) * Eigen::Map<const Eigen::VectorXd>(data_->qvel, m_->nv);
    return {v.head<3>(), v.tail<3>()};
  }

  // the moving frame of a relative path: a carried payload or the robot's base link
  std::optional<FrameMotion> frame_of(const TaskPath& p) {
    if (p.spec.frame != PathFrame::relative) return std::nullopt;
    int body = d_.base_body;
    if (!p.relative_to.empty()) {
      for (size_t i = 0; i < t_.payloads.size(); ++i)
        if (t_.payloads[i].label == p.relative_to && d_.payload_body[i] > 0) body = d_.payload_body[i];
    }
    FrameMotion fm;
    fm.pose = body_pose(data_, body);
    fm.com = Eigen::Map<const Eigen::Vector3d>(m_->body_ipos + 3 * body);
    mjtNum v[6];
    mj_objectVelocity(m_, data_, mjOBJ_BODY, body, v, 0);
    fm.twist.angular = Eigen::Vector3d(v[0], v[1], v[2]);
    fm.twist.linear = Eigen::Vector3d(v[3], v[4], v[5]);
    return fm;
  }

  // velocity commands from the paths and joint rates from the SRI; true when stuck
  bool command(bool done) {
    const int rows = 6 * static_cast<int>(followers_.size());
    jac_.resize(rows, m_->nv);
    xdot_.resize(rows);
    for (size_t f = 0; f < followers_.size(); ++f) {
      const TaskPath& p = *paths_[f];
      const int site = d_.tcp_site[p.end_point];
      const Pose tcp = site_pose(data_, site);
      const Twist tw = tool_twist(site, jac_.data() + 6 * f, rows);
      const Twist cmd = followers_[f].compute_velocity(tcp, tw, t_.dt, frame_of(p));
      xdot_.segment<3>(6 * f) = cmd.linear;
      xdot_.segment<3>(6 * f + 3) = cmd.angular;
    }
    // a free-flying base is moved by the reactions alone: the ffController accounts for them
    // (the generalized Jacobian), the sriController ignores them (the base's columns zero)
    if (free_) {
      free_->update(m_, data_);
      if (t_.free_floating_control) free_->generalize(jac_);
    }
    // baseFixed: a mobile base stays where the task put it (zero columns are inactive DOFs)
    if (t_.base_fixed || free_) {
      for (const DesignDof& f : d_.dofs)
        if (f.is_base) jac_.col(f.dof).setZero();
    }
    for (size_t i = 0; i < d_.dofs.size(); ++i) {
      const DesignDof& f = d_.dofs[i];
      q_[i] = f.scalar ? data_->qpos[f.qpos] : 0.0;
    }
    // a joint at a limit that the solution would drive further is locked (its column
    // removed) and the rest solved again, so the other joints make up for it
    const SriResult* sol = &sri_.solve(jac_, xdot_, q_);
    for (int pass = 0; pass < 3 && sol->ok(); ++pass) {
      bool locked = false;
      for (size_t i = 0; i < d_.dofs.size(); ++i) {
        const DesignDof& f = d_.dofs[i];
        if (!f.limited) continue;
        const double q = q_[i], v = sol->qdot[i];
        if ((q <= f.lower + 1e-9 && v < 0) || (q >= f.upper - 1e-9 && v > 0)) {
          jac_.col(f.dof).setZero();
          locked = true;
        }
      }
      if (!locked) break;
      sol = &sri_.solve(jac_, xdot_, q_);
    }
    const SriResult& r = *sol;
    if (!r.ok()) {
      if (r.status == SriStatus::NonFiniteInput || r.status == SriStatus::NonFiniteResult) {
        throw Failure{std::string("non-finite state in the controller (") + to_string(r.status) + ")"};
      }
      throw Failure{std::string("controller failed: ") + to_string(r.status)};
    }
    qdot_ = r.qdot;
    // a kinematic step moves the free base as the reactions would: momentum stays zero
    if (free_) free_->conserve_momentum(qdot_);
    return !done && stuck_.update(r.rate, done);
  }

  // one step forward; samples the metrics when following
  void advance(bool dynamic, bool sample) {
    const double dt = t_.dt;
    if (dynamic) {
      const size_t na = actuated_.size();
      for (size_t i = 0; i < na; ++i) {
        const int dof = actuated_[i];
        pid_qdot_[i] = qdot_[dof];
        pid_q_[i] = data_->qpos[actuated_qpos_[i]];
        pid_qd_[i] = data_->qvel[dof];
        pid_inertia_[i] = data_->qM[m_->dof_Madr[dof]];
        pid_bias_[i] = data_->qfrc_bias[dof];
      }
      if (!pid_.step(dt, pid_qdot_, pid_q_, pid_qd_, pid_inertia_, pid_bias_, pid_peak_)) {
        throw Failure{"non-finite state in the joint controller"};
      }
      effort_.setZero();
      for (size_t i = 0; i < na; ++i) {
        effort_[actuated_[i]] = pid_.effort()[i];
        data_->ctrl[actuator_[i]] = pid_.effort()[i];
      }
      apply_tool_forces();
      if (sample) sample_metrics(dynamic);
      // the rest of mj_step: what depends on the controls, then the integrator. RK4 goes as
      // mj_step would after its mj_forward (the position and velocity stages came from mj_step1)
      if (m_->opt.integrator == mjINT_RK4) {
        mj_forwardSkip(m_, data_, mjSTAGE_VEL, 0);
        mj_checkAcc(m_, data_);
        mj_RungeKutta(m_, data_, 4);
      } else {
        mj_step2(m_, data_);
      }
      check_stable();
    } else {
      // kinematic: the rates are the motion; inverse dynamics says what it takes
      Eigen::Map<Eigen::VectorXd> qvel(data_->qvel, m_->nv), qacc(data_->qacc, m_->nv);
      qacc = (qdot_ - qvel) / dt;
      qvel = qdot_;
      if (sample) {
        joint_efforts(m_, d_.dynamics_plan, data_, data_->qvel, data_->qacc, dynamics_scratch_, effort_.data());
        for (int i = 0; i < m_->nv; ++i) effort_[i] += m_->dof_armature[i] * qacc[i];
        add_tool_force_efforts();
        sample_metrics(dynamic);
      }
      mj_integratePos(m_, data_->qpos, data_->qvel, dt);
      for (const auto& f : d_.dofs) {
        if (f.limited) data_->qpos[f.qpos] = std::clamp(data_->qpos[f.qpos], f.lower, f.upper);
      }
      for (int i = 0; i < m_->nq; ++i) {
        if (!std::isfinite(data_->qpos[i])) throw Failure{"non-finite joint position at t = " + std::to_string(time_)};
      }
      if (sample) data_->time += dt;
    }
    if (sample) {
      time_ += dt;
      ++ev_.steps;
    }
  }

  // the robot pushes with toolForce/toolTorque: the world pushes back on its tool body
  void apply_tool_forces() {
    mju_zero(data_->xfrc_applied, 6 * m_->nbody);
    for (size_t f = 0; f < followers_.size(); ++f) {
      const TaskPath& p = *paths_[f];
      if (!p.applied_force) continue;
      const int site = d_.tcp_site[p.end_point];
      const int body = m_->site_bodyid[site];
      const Eigen::Vector3d r = Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * site) -
                                Eigen::Map<const Eigen::Vector3d>(data_->xipos + 3 * body);
      Eigen::Map<Eigen::Vector3d>(data_->xfrc_applied + 6 * body) -= p.tool_force;
      Eigen::Map<Eigen::Vector3d>(data_->xfrc_applied + 6 * body + 3) -= p.tool_torque + r.cross(p.tool_force);
    }
  }

  // kinematic: the joint efforts that exert the tool forces, J^T [F; T]
  void add_tool_force_efforts() {
    for (size_t f = 0; f < followers_.size(); ++f) {
      const TaskPath& p = *paths_[f];
      if (!p.applied_force) continue;
      effort_ += jac_.block(6 * f, 0, 3, m_->nv).transpose() * p.tool_force +
                 jac_.block(6 * f + 3, 0, 3, m_->nv).transpose() * p.tool_torque;
    }
  }

  void check_stable() {
    for (int w : {mjWARN_BADQACC, mjWARN_BADQVEL, mjWARN_BADQPOS, mjWARN_BADCTRL}) {
      if (data_->warning[w].number > 0) {
        throw Failure{std::string("unstable: MuJoCo reported ") + describe_warnings(data_) + " at t = " +
                      std::to_string(time_)};
      }
    }
    check_room();
    for (int i = 0; i < m_->nv; ++i) {
      if (!std::isfinite(data_->qvel[i])) throw Failure{"non-finite joint velocity at t = " + std::to_string(time_)};
    }
  }

  // full contact or constraint buffers: MuJoCo dropped contacts, so what follows is not the
  // design's physics (nor its full collision count)
  void check_room() {
    if (data_->warning[mjWARN_CONTACTFULL].number > 0 || data_->warning[mjWARN_CNSTRFULL].number > 0) {
      throw Failure{std::string("MuJoCo ran out of contact or constraint room: ") + describe_warnings(data_) +
                    " at t = " + std::to_string(time_)};
    }
  }

  void sample_metrics(bool dynamic) {
    const double dt = t_.dt;
    MetricTable& mt = ev_.metrics;
    double path_error = 0, angle_error = 0;
    bool on_a_path = false;
    for (size_t f = 0; f < followers_.size(); ++f) {
      // tracking errors count from the path's start: the way there is not part of the path
      if (!followers_[f].at_start()) continue;
      on_a_path = true;
      const TaskPath& p = *paths_[f];
      const Pose tcp = site_pose(data_, d_.tcp_site[p.end_point]);
      std::optional<Pose> frame;
      if (auto fm = frame_of(p)) frame = fm->pose;
      path_error = std::max(path_error, followers_[f].cross_track_error(tcp.translation(), frame).norm());
      angle_error = std::max(angle_error, followers_[f].orientation_error(Eigen::Quaterniond(tcp.linear()), frame).norm());
    }
    // a step before any path started is no sample: MIN, AVG and RMS are over the paths alone
    // (NaN for a design that never reaches a path's start)
    if (on_a_path) {
      mt[int(MetricId::PathError)].add(path_error, dt);
      mt[int(MetricId::OrientationError)].add(angle_error, dt);
    }
    approach_starts();
    double peak_sat = 0, cont_sat = 0, power = 0;
    for (size_t i = 0; i < actuated_.size(); ++i) {
      const int dof = actuated_[i];
      const DesignDof& f = *actuated_info_[i];
      const double need = dynamic ? pid_.saturation()[i] * f.peak : std::abs(effort_[dof]);
      peak_sat = std::max(peak_sat, need * inv_peak_[i]);
      cont_sat = std::max(cont_sat, need * inv_continuous_[i]);
      power += std::abs(effort_[dof] * data_->qvel[dof]);
    }
    mt[int(MetricId::ActuatorSaturation)].add(peak_sat, dt);
    mt[int(MetricId::ContinuousSaturation)].add(cont_sat, dt);
    mt[int(MetricId::Power)].add(power, dt);
    mt[int(MetricId::Energy)].add(power, dt);
    mt[int(MetricId::LinkDeflection)].add(deflection(), dt);
    if (t_.collisions.enabled) {
      colliding_now_ = dynamic ? colliding() : any_contact(m_, data_, d_.counted_pairs, contact_scratch_);
      collision_steps_ += colliding_now_;
    }
    const bool at_limit = std::any_of(d_.dofs.begin(), d_.dofs.end(), [&](const DesignDof& f) {
      if (!f.limited) return false;
      const double q = data_->qpos[f.qpos];
      return q <= f.lower + 1e-9 || q >= f.upper - 1e-9;
    });
    limit_steps_ += at_limit;
    if (at_limit && t_.collisions.check_joint_limits) collision_steps_ += !colliding_now_;
    if (trace_) trace_row();
  }

  // a contact the collision detector counts among the dynamic step's contacts
  bool colliding() const {
    for (int c = 0; c < data_->ncon; ++c) {
      const mjContact& con = data_->contact[c];
      if (counts_as_collision(d_.robot_body, d_.body_distance, t_.collisions.check_self, m_->geom_bodyid[con.geom1],
                              m_->geom_bodyid[con.geom2]))
        return true;
    }
    return false;
  }

  // tool deflection from the links bending as cantilevers: sum of tip deflections plus each
  // tip slope times the distance on to the farthest tool. Per beam only what needs its
  // body's pose; the distances and square roots then over all beams at once (one beam at a
  // time they are the loop's latency).
  double deflection() {
    for (size_t b = 0; b < d_.beams.size(); ++b) {
      const DesignBeam& beam = d_.beams[b];
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(data_->xmat + 9 * beam.body);
      // |u x z|^2 of the beam's world direction u: its horizontal part
      const double ux = R.row(0).dot(beam.axis), uy = R.row(1).dot(beam.axis);
      beam_across2_[b] = ux * ux + uy * uy;
      beam_tip_world_.col(b) = R * beam.tip + Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * beam.body);
    }
    beam_reach2_.setZero();
    for (int site : d_.tcp_site) {
      const mjtNum* x = data_->site_xpos + 3 * site;
      beam_reach2_ = beam_reach2_.max((beam_tip_world_.row(0) - x[0]).square() + (beam_tip_world_.row(1) - x[1]).square() +
                                      (beam_tip_world_.row(2) - x[2]).square());
    }
    return (beam_across2_.sqrt() * (beam_tip_deflection_ + beam_tip_slope_ * beam_reach2_.sqrt())).sum();
  }

  // the TCP's pose error to the start of a path, in m: the distance plus the angle scaled by
  // the start point's tol / angleTol, so that a tool passing the point turned the wrong way
  // is not counted as there
  double distance_to_start(const TaskPath& p) {
    const ViaPoint& v = p.spec.points[0];
    Pose start = Pose::Identity();
    start.translation() = v.position;
    start.linear() = v.orientation.normalized().toRotationMatrix();
    if (auto fm = frame_of(p)) start = fm->pose * start;
    const Pose tcp = site_pose(data_, d_.tcp_site[p.end_point]);
    const double angle = Eigen::AngleAxisd(tcp.linear().transpose() * start.linear()).angle();
    // (validate(spec) makes both positive, from the point or the path)
    const double tol = v.tol.value_or(p.spec.tol.value_or(0)), angle_tol = v.angle_tol.value_or(p.spec.angle_tol.value_or(0));
    const double per_rad = angle_tol > 0 ? tol / angle_tol : 0;
    return (tcp.translation() - start.translation()).norm() + per_rad * angle;
  }

  // startDistanceMetric: the closest each following tool has come to its path's start
  void approach_starts() {
    for (size_t f = 0; f < followers_.size(); ++f) {
      const size_t index = static_cast<size_t>(paths_[f] - t_.paths.data());
      const double d = followers_[f].at_start() ? 0.0 : distance_to_start(*paths_[f]);
      start_distance_[index] = std::min(start_distance_[index], d);
    }
  }

  void record_completion() {
    for (size_t f = 0; f < followers_.size(); ++f) {
      const size_t index = static_cast<size_t>(paths_[f] - t_.paths.data());
      completion_[index] = std::max(completion_[index], followers_[f].completion());
    }
  }

  void finish_metrics() {
    MetricTable& mt = ev_.metrics;
    double sum = 0;
    for (double c : completion_) sum += c;
    mt[int(MetricId::PathCompletion)].add(completion_.empty() ? 0 : sum / completion_.size(), 0);
    mt[int(MetricId::Mass)].add(d_.robot_mass, 0);
    mt[int(MetricId::Time)].add(time_, 0);
    mt[int(MetricId::Collision)].add(static_cast<double>(collision_steps_), 0);
    mt[int(MetricId::JointLimit)].add(static_cast<double>(limit_steps_), 0);
    mt[int(MetricId::Dof)].add(d_.mechanism.num_dofs, 0);
    // a path whose group never ran: where its tool ended up; a path for an end effector the
    // design lacks adds nothing (the run stopped there, completion says so)
    double start_distance = 0;
    for (size_t i = 0; i < t_.paths.size(); ++i) {
      if (!std::isinf(start_distance_[i])) start_distance += start_distance_[i];
      else if (t_.paths[i].end_point < static_cast<int>(d_.tcp_site.size())) start_distance += distance_to_start(t_.paths[i]);
    }
    mt[int(MetricId::StartDistance)].add(start_distance, 0);
    // a run without a single following step still reports its per-step metrics
    for (auto& s : mt)
      if (s.count == 0) s.add(0, 0);
    // the plugins' metrics, from the design and the values above (none: no allocation)
    for (const MetricInfo* m : plugin_metrics()) {
      ev_.plugin_metrics.emplace_back();
      ev_.plugin_metrics.back().add(m->measure(d_, ev_), 0);
    }
    ev_.sim_time = time_;
    ev_.reason = ev_.completed ? "" : stop_reason_;
  }

  void start_trace() {
    Trace& tr = *trace_;
    tr.columns = {"time"};
    for (int j = 0; j < m_->njnt; ++j) {
      const std::string name = mj_id2name(m_, mjOBJ_JOINT, j);
      const int n = m_->jnt_type[j] == mjJNT_FREE ? 7 : 1;
      for (int k = 0; k < n; ++k) tr.columns.push_back("q:" + name + (n > 1 ? ":" + std::to_string(k) : ""));
    }
    for (int j = 0; j < m_->njnt; ++j) {
      const std::string name = mj_id2name(m_, mjOBJ_JOINT, j);
      const int n = m_->jnt_type[j] == mjJNT_FREE ? 6 : 1;
      for (int k = 0; k < n; ++k) tr.columns.push_back("v:" + name + (n > 1 ? ":" + std::to_string(k) : ""));
    }
    for (int a = 0; a < m_->nu; ++a) tr.columns.push_back(std::string("f:") + mj_id2name(m_, mjOBJ_ACTUATOR, a));
    for (size_t e = 0; e < d_.tcp_site.size(); ++e) {
      const std::string k = std::to_string(e);
      for (const char* c : {".x", ".y", ".z", ".qw", ".qx", ".qy", ".qz"}) tr.columns.push_back("tcp" + k + c);
      for (const char* c : {".x", ".y", ".z"}) tr.columns.push_back("target" + k + c);
      tr.columns.push_back("err" + k + ".pos");
      tr.columns.push_back("err" + k + ".ang");
    }
  }

  void trace_row() {
    std::vector<double> row;
    row.reserve(trace_->columns.size());
    row.push_back(time_);
    for (int i = 0; i < m_->nq; ++i) row.push_back(data_->qpos[i]);
    for (int i = 0; i < m_->nv; ++i) row.push_back(data_->qvel[i]);
    for (int a = 0; a < m_->nu; ++a) row.push_back(effort_[m_->jnt_dofadr[m_->actuator_trnid[2 * a]]]);
    for (size_t e = 0; e < d_.tcp_site.size(); ++e) {
      const Pose tcp = site_pose(data_, d_.tcp_site[e]);
      const Eigen::Quaterniond q(tcp.linear());
      for (double v : {tcp.translation().x(), tcp.translation().y(), tcp.translation().z(), q.w(), q.x(), q.y(), q.z()})
        row.push_back(v);
      Eigen::Vector3d target = Eigen::Vector3d::Constant(kNaN);
      double pos_err = kNaN, ang_err = kNaN;
      for (size_t f = 0; f < followers_.size(); ++f) {
        if (paths_[f]->end_point != static_cast<int>(e)) continue;
        const PathFollower& pf = followers_[f];
        const int i = std::min<int>(pf.target_point(), static_cast<int>(pf.spec().points.size()) - 1);
        std::optional<Pose> frame;
        if (auto fm = frame_of(*paths_[f])) frame = fm->pose;
        target = frame ? Eigen::Vector3d(*frame * pf.spec().points[i].position) : pf.spec().points[i].position;
        pos_err = pf.cross_track_error(tcp.translation(), frame).norm();
        ang_err = pf.orientation_error(q, frame).norm();
      }
      for (int c = 0; c < 3; ++c) row.push_back(target[c]);
      row.push_back(pos_err);
      row.push_back(ang_err);
    }
    trace_->rows.push_back(std::move(row));
  }

  const Design& d_;
  const Task& t_;
  const mjModel* m_;
  mjData* data_;
  const WallClock& clock_;
  Trace* trace_;
  Evaluation ev_;
  SriController sri_;
  std::optional<FreeFloatingCoupling> free_;  // ffEvaluator: the base's zero-momentum coupling
  StuckDetector stuck_;
  PidController pid_;
  InverseDynamicsScratch dynamics_scratch_;  // per-body working space of the effort recursion
  std::vector<PathFollower> followers_;
  std::vector<const TaskPath*> paths_;
  std::vector<int> actuated_;       // dofs with an actuator
  std::vector<const DesignDof*> actuated_info_;  // their ratings
  std::vector<int> actuated_qpos_;  // their qpos addresses
  std::vector<int> actuator_;       // their MuJoCo actuators
  // the joint controller's inputs per actuated dof, reused every step
  Eigen::VectorXd pid_qdot_, pid_q_, pid_qd_, pid_inertia_, pid_bias_, pid_peak_;
  bool relative_paths_ = false;     // some path moves with a body: refresh body velocities
  std::vector<double> completion_;  // per task path
  std::vector<double> start_distance_;  // m per task path, startDistanceMetric; infinite before its group runs
  Eigen::MatrixXd jac_;  // 6 per path x nv: the stacked tool Jacobians the SRI solves with
  Eigen::Matrix<double, 6, Eigen::Dynamic> site_jac_;  // 6 x nv: one tool's, to check it is still
  Eigen::VectorXd xdot_, q_, qdot_, effort_;
  double time_ = 0;
  long collision_steps_ = 0, limit_steps_ = 0;
  bool colliding_now_ = false;
  ContactScratch contact_scratch_;  // the kinematic collision check's
  Eigen::ArrayXd inv_peak_, inv_continuous_;  // 1/N(m) per actuated dof, 0 when not rated
  Eigen::Array<double, 1, Eigen::Dynamic> beam_tip_deflection_, beam_tip_slope_;  // per beam, as in DesignBeam (m, rad)
  // per beam, each step: |u x z|^2 and the squared distance on to the farthest tool (m^2)
  Eigen::Array<double, 1, Eigen::Dynamic> beam_across2_, beam_reach2_;
  Eigen::Array<double, 3, Eigen::Dynamic, Eigen::RowMajor> beam_tip_world_;  // m, world; rows x, y, z
  std::string stop_reason_;
  double start_ = 0;  // s on clock_ when the evaluation began
};

}  // namespace

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

const char* to_string(Evaluation::Status s) { return s == Evaluation::Status::Ok ? "ok" : "failed"; }

const MetricSamples* Evaluation::samples(MetricId id) const {
  const std::size_t k = static_cast<std::size_t>(id);
  if (k < metrics.size()) return &metrics[k];
  return k - metrics.size() < plugin_metrics.size() ? &plugin_metrics[k - metrics.size()] : nullptr;
}

double Evaluation::value(MetricId id, MetricMode mode) const {
  const MetricSamples* s = samples(id);
  if (!ok() || !s) return kNaN;
  return s->collapse(mode);
}

Evaluation evaluate(const Design& design, Workspace& ws, Trace* trace) {
  if (!design.model) {
    Evaluation e;
    e.status = Evaluation::Status::Failed;
    e.reason = "MuJoCo rejected the design: " + design.error;
    return e;
  }
  if (ws.model != design.model || !ws.data) {
    ws.data.reset();
    ws.data = design.model->make_data();
    ws.model = design.model;
  }
  return Simulation(design, ws.data.get(), ws.wall_clock, trace).run();
}

}  // namespace d2k
