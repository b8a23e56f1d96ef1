// Bodies of the paper's two-body tests as a Case holds them (BodySpec): a 1 kg sphere of radius 0.5 m
// and a fixed plate, each of a named material.
#pragma once

#include <string>

#include "demcheck/core/case.h"

namespace demcheck::test {

// A free 1 kg sphere of radius 0.5 m.
inline BodySpec paper_sphere(const std::string& name, const std::string& material, const Vec3& position,
                             const Vec3& velocity = Vec3::Zero()) {
  BodySpec b;
  b.name = name;
  b.material = material;
  b.radius = 0.5;
  b.mass = 1.0;
  b.position = position;
  b.velocity = velocity;
  return b;
}

// A fixed plate through the origin, normal +z.
inline BodySpec fixed_plate(const std::string& material) {
  BodySpec b;
  b.name = "plate";
  b.shape = Shape::plate;
  b.motion = Motion::fixed;
  b.material = material;
  return b;
}

}  // namespace demcheck::test
