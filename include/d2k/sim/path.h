// The trajectory generator of Darwin2K's `path` and `relativePath` (tutorial 5.2): a TCP
// follows via points in straight lines under speed and acceleration bounds; computeVel becomes
// PathFollower::compute_velocity. Pure math: no MuJoCo, no p-file reading. See docs/path.md.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "d2k/io/path_file.h"

namespace d2k {

// a rigid-body pose in world coordinates (or in the frame of a relative path)
using Pose = Eigen::Isometry3d;

// a spatial velocity; both parts in the same coordinates as the pose they belong to
struct Twist {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   // m/s, velocity of the point (TCP, origin)
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  // rad/s, angular velocity
};

// the coordinates via points are given in
enum class PathFrame {
  world,     // `path`: world coordinates
  relative,  // `relativePath`: a moving body's frame, supplied at each call (FrameMotion)
};

// a path's via points and velocity profile (tutorial: path p-file variables and task parameters)
struct PathSpec {
  std::vector<ViaPoint> points;  // points[0] is the start of the path
  // the p-file's tolerances (useSameTol = 1), for every via point that carries none
  std::optional<double> tol;        // m, a via point is reached closer than this
  std::optional<double> angle_tol;  // rad, ... and with an orientation error below this
  std::optional<double> v_tol;      // m/s, ... and, at a stop point, with a TCP speed below this
  double vel = 0;                // m/s, largest linear speed command (maxVel)
  double omega = 0;              // rad/s, largest angular speed command (maxOmega)
  double max_acc = 0;            // m/s^2, largest change rate of the linear command (maxAcc)
  double max_omega_dot = 0;      // rad/s^2, largest change rate of the angular command (maxOmegaDot)
  double ki_multiplier = -1;     // 1/s, KImultiplier: ki = ki_multiplier * kp when > 0, else ki = 0
  PathFrame frame = PathFrame::world;  // coordinates of the via points
  // computeLinkPath (relative paths only): between via points the frame link's centre of mass
  // moves on a straight line as seen from the TCP, instead of the TCP on a straight line in
  // the frame (docs/path.md)
  bool link_path = false;
};

// checks that spec can be followed: at least one via point, finite positions, non-zero
// quaternions, positive finite bounds, finite ki_multiplier, link_path only on a relative
// path, and for every via point tolerances (its own or the path's) that are positive and finite
// @throws std::invalid_argument naming the first offending field, e.g.
//   "path: vel must be positive and finite, found 0"
void validate(const PathSpec& spec);

// the control gains Darwin2K computes from vel, omega, maxAcc, maxOmegaDot (docs/path.md)
struct PathGains {
  double kp = 0;         // 1/s, position gain: speed kp * distance near a stop point
  double ki = 0;         // 1/s^2, position integral gain
  double qkp = 0;        // 1/s, orientation gain: angular speed qkp * angle near a stop point
  double pd_thresh = 0;  // m, pdThresh: distance to a stop point below which kp governs
  double qp_thresh = 0;  // rad, qpThresh: angle to a stop orientation below which qkp governs
};

// kp = 2 max_acc / vel, pd_thresh = vel^2 / (2 max_acc), likewise for orientation;
// ki = ki_multiplier * kp when ki_multiplier > 0
// @throws std::invalid_argument as validate() does for the bounds
PathGains path_gains(const PathSpec& spec);

// largest speed from which a command lowered by max_acc * dt per step of dt, each step moving
// speed * dt, comes to rest after exactly `distance` (the discrete form of sqrt(2 a d));
// 0 for distance <= 0
double braking_speed(double distance, double max_acc, double dt);

// a distance beyond which braking_speed(distance, max_acc, dt) exceeds cap by far more than
// rounding (about sqrt(2) cap), so a limit min(cap, braking_speed(...)) is cap there without
// evaluating the braking formula
double braking_cap_distance(double cap, double max_acc, double dt);

// pose and twist of a relative path's frame, in world coordinates; twist.linear is the
// velocity of the frame's origin
struct FrameMotion {
  Pose pose = Pose::Identity();
  Twist twist;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // m, the frame link's centre of mass in its frame (link_path)
};

// the per-evaluation state of one path: which via point was reached last, which is targeted,
// the integral of the position error and the last command
class PathFollower {
 public:
  // @throws std::invalid_argument when validate(spec) does
  explicit PathFollower(PathSpec spec);

  // back to the state before the first call: no via point reached, command zero
  void reset();

  // velocity command for the TCP for the next step of dt seconds (Darwin2K computeVel), in
  // world coordinates. tcp and tcp_velocity are the TCP's current pose and measured twist in
  // world coordinates. A relative path needs frame (the moving frame now); the command is
  // then the frame's velocity at the TCP plus the rotated relative command (with link_path,
  // the linear part is changed so that the frame's com heads straight for its goal as seen
  // from the TCP).
  // @throws std::invalid_argument when dt is not positive and finite, when a pose or twist is
  //   not finite, or when frame is given for a world path or missing for a relative one
  Twist compute_velocity(const Pose& tcp, const Twist& tcp_velocity, double dt,
                         const std::optional<FrameMotion>& frame = std::nullopt);

  // points[0] has been reached (Darwin2K atStart)
  bool at_start() const { return current_ >= 0; }
  // the last via point has been reached; the command decays to zero and stays there
  bool done() const { return target_ >= static_cast<int>(points_.size()); }
  // index of the most recently reached via point, -1 before points[0] is reached (currentPt)
  int current_point() const { return current_; }
  // index of the via point being moved towards; points.size() once done (targetPt)
  int target_point() const { return target_; }

  // 0..1, the part of the path done: reached segments plus the furthest projection of the TCP
  // onto the current segment, by arc length (by angle when all via points share a position);
  // never decreases, 1 once done
  double completion() const;

  // vector from pos (world) to the closest point of the current segment, in world
  // coordinates (computeCrossTrackError); frame as in compute_velocity, pose only
  // @throws std::invalid_argument when frame is given for a world path or missing for a relative one
  Eigen::Vector3d cross_track_error(const Eigen::Vector3d& pos,
                                    const std::optional<Pose>& frame = std::nullopt) const;

  // axis * angle (rad, world coordinates) of the rotation from q (world) to the goal
  // orientation at the current place on the path: the slerp along the current segment at the
  // progress of completion() (computeOrientationError)
  // @throws std::invalid_argument as cross_track_error does
  Eigen::Vector3d orientation_error(const Eigen::Quaterniond& q,
                                    const std::optional<Pose>& frame = std::nullopt) const;

  const PathSpec& spec() const { return spec_; }
  const PathGains& gains() const { return gains_; }
  // the last command relative to the path's frame, in its coordinates (world for a world path);
  // this is what the acceleration bounds apply to
  const Twist& last_command() const { return last_; }

 private:
  // a via point with its tolerances resolved and its quaternion unit
  struct Point {
    bool stop;
    Eigen::Vector3d position;       // m, path frame
    Eigen::Quaterniond orientation;
    double tol, angle_tol, v_tol;   // m, rad, m/s
  };
  struct Segment {
    Eigen::Vector3d a, b;     // path frame, m: previous point (or start) and target
    Eigen::Quaterniond qa, qb;
  };
  Segment segment() const;
  void require_frame(bool given) const;
  // what remains to the target: straight (e, |e| = d) and as a rotation vector (rot, |rot| = th)
  struct Remainder {
    Eigen::Vector3d e = Eigen::Vector3d::Zero(), rot = Eigen::Vector3d::Zero();
    double d = 0, th = 0;  // m, rad
  };
  // speeds towards the target: the caps (m/s, rad/s) and the laws' speeds within them
  struct SpeedLimits {
    double lin_cap = 0, ang_cap = 0, lin = 0, ang = 0;
  };
  bool is_stop(int i) const;
  Remainder advance(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, double speed);
  void project(const Eigen::Vector3d& p, const Eigen::Quaterniond& q);
  SpeedLimits speed_limits(const Remainder& r, double dt);
  Twist command(const Remainder& r, double dt);
  Eigen::Vector3d link_velocity(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const Remainder& r,
                                const Twist& cmd, const Eigen::Vector3d& com) const;

  PathSpec spec_;
  PathGains gains_;
  std::vector<Point> points_;       // spec_.points resolved
  std::vector<double> rest_len_;    // m, path length from point i to the next stop point
  std::vector<double> rest_angle_;  // rad, rotation from point i to the next stop point
  std::vector<double> done_measure_;  // m (or rad), path measure from points[0] to point i
  double total_measure_ = 0;        // m (or rad), path measure from points[0] to the last point
  bool by_angle_ = false;           // measure rotation: all via points share one position

  bool started_ = false;            // a call has recorded the start pose
  Eigen::Vector3d start_p_ = Eigen::Vector3d::Zero();  // path frame, m: TCP at the first call
  Eigen::Quaterniond start_q_ = Eigen::Quaterniond::Identity();
  int current_ = -1;                // currentPt
  int target_ = 0;                  // targetPt
  double progress_ = 0;             // 0..1, furthest projection onto the current segment
  Eigen::Vector3d ep_ = Eigen::Vector3d::Zero();  // m s, integral of the position error
  Twist last_;                      // path frame: last command
  // braking_cap_distance of vel and omega for the step braking_dt_ (0: none yet); dt is
  // usually the same at every call, so they are computed once
  double braking_dt_ = 0;           // s
  double lin_far_ = 0;              // m
  double ang_far_ = 0;              // rad
};

}  // namespace d2k
