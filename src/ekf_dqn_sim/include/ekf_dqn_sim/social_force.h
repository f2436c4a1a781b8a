// Social-force pedestrians (Helbing and Molnar 1995), ROS-free: the acceleration of one
// person from its goal, the walls and obstacles, the other people and the robot, and the
// step that keeps a person out of walls and obstacles.
#pragma once

#include <vector>

#include "ekf_dqn_sim/world_config.h"

namespace ekf_dqn_sim {

// Model constants per unit mass. Defaults: Helbing and Molnar's V0 = 2.1 m^2/s^2 and
// sigma = 0.3 m between people, R = 0.2 m for walls, a 200 degree field of view with weight
// 0.5 outside it, a 0.5 s relaxation time and a top speed of 1.3 times the desired speed.
// Their wall strength U0 = 10 m^2/s^2 is lowered to 2: at 10 the two jambs of a 1.2 m door
// push a walker back harder than its goal pulls it, and nobody gets through. The robot is
// seen like a moving obstacle (README "People").
struct SocialForceParams {
  double relaxation = 0.5;         // s, tau: how fast a person returns to its desired velocity
  double person_strength = 2.1;    // m^2/s^2, V0 of the person-person potential
  double person_range = 0.3;       // m, sigma
  double obstacle_strength = 2.0;  // m^2/s^2, U0 of the wall and obstacle potential
  double obstacle_range = 0.2;     // m, R
  double robot_strength = 3.0;     // m^2/s^2, times the person's attention
  double robot_range = 0.3;        // m
  double robot_lookahead = 1.0;    // s: a person also avoids where the robot will be then
  double view_half_angle = 1.7453292519943295;  // rad (100 deg)
  double behind_weight = 0.5;                   // weight of what lies outside the field of view
  // Share of the repulsion of whatever is ahead that pushes sideways, toward the goal's side
  // (to the right when the goal is straight on): two people meeting head-on, or a person
  // facing a box or a standing robot, would otherwise be pushed straight back and stand
  // still (the symmetric deadlock of the plain model).
  double pass_right = 1.0;
  double max_speed_factor = 1.3;  // |v| <= factor * desired speed
  double arrive_distance = 0.25;  // m from a waypoint that counts as reached
  double cutoff = 3.0;            // m of surface distance beyond which no box or robot repels
  double person_cutoff = 2.0;     // m, the same for people (their force there: 0.009 m/s^2)
};

// A box footprint with its rotation worked out once: the force asks for the nearest point of
// every box for every person at every substep.
struct BoxShape {
  explicit BoxShape(const BoxSpec& b);
  Vec2 closest(const Vec2& p) const;  // the footprint's point nearest to p (p when inside)
  Vec2 center;
  double c, s, hx, hy;
  double bound;  // radius of the circle around the footprint
};

struct Walker {
  Vec2 position;
  Vec2 velocity;
  double radius = 0.2;
};

// The robot as people see it: its footprint now and its planar velocity.
struct RobotBody {
  BoxSpec footprint;
  Vec2 velocity;
};

// The robot's footprint now and robot_lookahead seconds ahead along its velocity, worked
// out once per substep for everyone.
struct RobotShapes {
  RobotShapes(const RobotBody& robot, double lookahead);
  BoxShape now, later;
};

std::vector<BoxShape> boxShapes(const std::vector<BoxSpec>& boxes);

// Acceleration of walkers[self]: toward `desired_velocity` within the relaxation time, away
// from every box, every other walker and (scaled by `attention`) the robot. `heading` is
// the direction the person looks in (unit, or zero: looks everywhere).
Vec2 socialAcceleration(size_t self, const std::vector<Walker>& walkers,
                        const Vec2& desired_velocity, const Vec2& heading, double attention,
                        const std::vector<BoxShape>& boxes, const RobotShapes* robot,
                        const SocialForceParams& p);

// Moves a walker by its velocity over dt and takes it out of any box it would enter
// (sliding along the face): people never walk through walls or obstacles.
void moveOutsideBoxes(Walker& w, double dt, const std::vector<BoxShape>& boxes);

}  // namespace ekf_dqn_sim
