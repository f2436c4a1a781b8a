// ekf_node's private parameters (every key: the package README), read strictly.
#include "ekf_node.h"
#include "node_params.h"

namespace ekf_dqn_estimation {

void EkfNode::loadParameters() {
  // Every value is checked here: a bad one throws std::invalid_argument naming the
  // resolved parameter, and main() exits non-zero with it.
  StrictParams p(pnh_, "the ekf_dqn_estimation README");
  const std::string mode = p.value("mode", "lockstep");
  if (mode != "lockstep" && mode != "event") {
    p.fail("mode", "'lockstep' or 'event', got '" + mode + "'");
  }
  mode_ = mode == "event" ? Mode::kEvent : Mode::kLockstep;
  map_frame_ = p.value("map_frame", "map");
  odom_frame_ = p.value("odom_frame", "odom");
  base_frame_ = p.value("base_frame", "base_link");
  publish_tf_ = p.value("publish_tf", true);
  horizon_ = p.atLeast("prediction/horizon", 2, 1);
  period_ = predictionPeriod(p, "prediction/period");
  publish_rate_ = p.nonNegative("event/publish_rate", 0.0);
  reorder_window_ = p.nonNegative("event/reorder_window", 0.05);
  flush_timeout_ = p.nonNegative("event/flush_timeout", reorder_window_);
  reorder_ = ReorderBuffer(secondsToStamp(reorder_window_));
  stall_warning_ = p.positive("lockstep/stall_warning", 5.0);
  queue_size_ = p.atLeast("queue_size", 1000, 1);
  diag_period_ = p.positive("diagnostics_period", 1.0);

  datum_ = DatumPublisher(nh_, mapDatum(p, "datum"), name_, map_frame_);
  time_guard_ = TimeGuard(p.nonNegative("time/future_tolerance", 1.0),
                          p.nonNegative("time/jump_back_tolerance", 0.5));
  limits_.max_wheel_speed = p.nonNegative("robot/max_wheel_speed", 0.0);
  if (limits_.known()) {
    limits_.wheel_radius = p.positive("robot/wheel_radius", 0.0);
    limits_.wheel_separation = p.positive("robot/wheel_separation", 0.0);
  }
  // config/robot.yaml is shared with the simulator; of it the EKF uses the limits above.
  for (const char* key : {"robot/wheel_radius", "robot/wheel_separation", "robot/length",
                          "robot/width", "robot/height", "robot/mass"}) {
    p.accept(key);
  }

  EkfConfig c;
  ProcessNoise& q = c.process_noise;
  q.x = p.nonNegative("process_noise/x", q.x);
  q.y = p.nonNegative("process_noise/y", q.y);
  q.yaw = p.nonNegative("process_noise/yaw", q.yaw);
  q.v = p.nonNegative("process_noise/v", q.v);
  q.omega = p.nonNegative("process_noise/omega", q.omega);
  q.v_without_command = p.nonNegative("process_noise/v_without_command", q.v_without_command);
  q.omega_without_command =
      p.nonNegative("process_noise/omega_without_command", q.omega_without_command);
  c.command.use = commandUse(p, "command/enabled");
  if (mode_ == Mode::kLockstep && c.command.use == CommandUse::kWhileFresh) {
    // The protocol delivers the command of every tick: always fresh.
    c.command.use = CommandUse::kAlways;
  }
  c.command.timeout = p.positive("command/timeout", c.command.timeout);
  c.command.time_constant = p.nonNegative("command/time_constant", c.command.time_constant);
  c.command.v_sigma = p.nonNegative("command/v_sigma", c.command.v_sigma);
  c.command.omega_sigma = p.nonNegative("command/omega_sigma", c.command.omega_sigma);
  c.min_variance = p.positive("min_variance", c.min_variance);
  c.initial_pose << p.finite("initial/x", 0.0), p.finite("initial/y", 0.0),
      p.finite("initial/yaw", 0.0);
  const double sigma_xy = p.nonNegative("initial/sigma_xy", 10.0);
  c.initial_sigma << sigma_xy, sigma_xy, p.nonNegative("initial/sigma_yaw", 3.14159);
  c.initial_twist_sigma << p.nonNegative("initial/sigma_v", 0.5),
      p.nonNegative("initial/sigma_omega", 0.5);
  loadSensorParameters(p, c);
  core_ = EkfCore(c);

  enabled_[kInitialPose] = p.value("initialpose/enabled", true);
  // Names as the simulator writes them in MissionStatus.sensors (its own topic names,
  // before any remapping on this node).
  manifest_names_[p.value("manifest/initialpose", "initialpose")] = kInitialPose;
  manifest_names_[p.value("manifest/gps", "gps/fix")] = kGps;
  manifest_names_[p.value("manifest/imu", "imu/data")] = kImu;
  manifest_names_[p.value("manifest/wheel_odom", "wheel_odom")] = kOdom;
  p.rejectUnknown();
}

void EkfNode::loadSensorParameters(StrictParams& p, EkfConfig& c) {
  c.gps_gate = p.positive("gps/gate", c.gps_gate);
  c.gps_reinit_after = p.atLeast("gps/reinit_after", c.gps_reinit_after, 0);
  c.imu_gate = p.positive("imu/gate", c.imu_gate);
  c.imu_rate_gate = p.positive("imu/rate_gate", c.imu_rate_gate);
  c.odom_gate = p.positive("wheel_odom/gate", c.odom_gate);
  c.odom_gate_1dof = p.positive("wheel_odom/gate_1dof", c.odom_gate_1dof);

  overrides_.gps_sigma = p.nonNegative("gps/sigma", 0.0);
  overrides_.gps_sigma_if_unknown = p.nonNegative("gps/sigma_if_unknown", 1.0);
  overrides_.gyro_sigma = p.nonNegative("imu/yaw_rate_sigma", 0.0);
  overrides_.yaw_sigma = p.nonNegative("imu/yaw_sigma", 0.0);
  overrides_.odom_v_sigma = p.nonNegative("wheel_odom/v_sigma", 0.0);
  overrides_.odom_omega_sigma = p.nonNegative("wheel_odom/omega_sigma", 0.0);
  if (pnh_.hasParam("imu/use_yaw")) {
    p.fail("imu/use_yaw", "replaced by imu/fuse [x, y, yaw, v, omega]");
  }
  // [x, y, yaw, v, omega]: what each sensor contributes; all false = not fused.
  const FuseMask gps =
      fuseMask(p, "gps/fuse", {true, true, false, false, false}, {true, true, false, false, false});
  if (gps[kX] != gps[kY]) {
    p.fail("gps/fuse", "x and y together");
  }
  const FuseMask imu =
      fuseMask(p, "imu/fuse", {false, false, true, false, true}, {false, false, true, false, true});
  const FuseMask odom = fuseMask(p, "wheel_odom/fuse", {false, false, false, true, true},
                                 {false, false, false, true, true});
  overrides_.use_imu_yaw = imu[kYaw];
  overrides_.use_imu_yaw_rate = imu[kOmega];
  overrides_.use_odom_v = odom[kV];
  overrides_.use_odom_omega = odom[kOmega];
  enabled_[kGps] = p.value("gps/enabled", true) && gps[kX];
  enabled_[kImu] = p.value("imu/enabled", true) && (imu[kYaw] || imu[kOmega]);
  enabled_[kOdom] = p.value("wheel_odom/enabled", true) && (odom[kV] || odom[kOmega]);
}

}  // namespace ekf_dqn_estimation
