// The trajectory type every code produces: time series of bodies and contacts.
// Observables are extracted from this alone, the same way for every code.
#pragma once

#include <string>
#include <vector>

#include "demcheck/core/vocabulary.h"

namespace demcheck {

struct BodySample {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  Vec3 force = Vec3::Zero();       // total force on the body this step (contacts + gravity)
  Vec3 torque = Vec3::Zero();      // total torque about the centre
};

// One contact point. `body_i`, `body_j` index Trajectory::body_names; `point` tells the contact
// points of one pair apart (a box's corners), 0 for sphere contacts.
struct ContactSample {
  int body_i = 0;
  int body_j = 0;
  int point = 0;
  double overlap = 0.0;            // delta_n [m]
  Vec3 normal = Vec3::Zero();      // from i to j
  Vec3 normal_force = Vec3::Zero();      // on j, including damping and cohesion
  Vec3 cohesion_force = Vec3::Zero();    // the cohesive part of normal_force, on j
  Vec3 tangential_force = Vec3::Zero();  // on j
  Vec3 rolling_torque = Vec3::Zero();    // on i
  Vec3 spinning_torque = Vec3::Zero();   // on i
  bool sliding = false;            // the Coulomb limit clipped the tangential force this step
};

struct Frame {
  double time = 0.0;
  std::vector<BodySample> bodies;
  std::vector<ContactSample> contacts;  // active contacts only
};

struct Trajectory {
  std::vector<std::string> body_names;
  std::vector<Frame> frames;
};

}  // namespace demcheck
