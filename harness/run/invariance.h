// Transformed copies of a scene that must leave every observable unchanged: the bodies listed in
// reverse order, the whole scene rotated (an exact axis permutation, and a general rotation), and a
// Galilean boost. Each is a pure function of the Case, generic for any bodies, plates, boxes and
// gravity; a transformation the Case cannot express says why. The rows that hold each code's
// transformed run to its untransformed one: harness/compare/invariance.h.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "demcheck/core/case.h"
#include "harness/run/matrix.h"

namespace demcheck::invariance {

enum class Transform {
  swap,         // Case::bodies in reverse order
  permutation,  // the axes permuted cyclically, x -> y -> z -> x (a proper rotation, exact)
  rotation,     // kRotationDegrees about kRotationAxis (round-off in every component)
  boost,        // kBoost added to every body's velocity
};

inline constexpr Transform kTransforms[] = {Transform::swap, Transform::permutation, Transform::rotation,
                                            Transform::boost};

// "swap", "permutation", "rotation", "boost"
const char* to_string(Transform t);
// The rows' reference: "invariance/<transform>".
std::string reference_of(Transform t);

// The general rotation: 30 deg about (1, 2, 3) / |(1, 2, 3)|, no axis of it along a coordinate axis.
inline constexpr double kRotationDegrees = 30.0;
inline const Vec3 kRotationAxis{1.0, 2.0, 3.0};
// The boost velocity [m/s]: every component nonzero, binary fractions (exact to add), of the order of
// the scenes' own speeds.
inline const Vec3 kBoost{0.25, -0.5, 0.375};

// The matrix of the cyclic permutation, x -> y -> z -> x: R e_x = e_y, R e_y = e_z, R e_z = e_x.
Mat3 permutation_matrix();
// The matrix of the general rotation (Rodrigues' formula).
Mat3 rotation_matrix();

// The transformed copy of a case, or why the Case cannot express it (`unavailable` non-empty, `c`
// then the untransformed case). Rotations map every position, velocity, angular velocity, plate
// normal and the gravity; a box has no orientation in BodySpec, so only the permutation, which
// permutes its half extents alike, can turn it. The boost adds kBoost to every body, a fixed one
// becoming prescribed at kBoost; a plate cannot move, and a settle phase holds the free bodies at rest
// in the unboosted frame, so neither can be boosted.
struct Transformed {
  Case c;
  std::string unavailable;
};
Transformed transform_case(const Case& c, Transform t);

// Whether a case is a scene of a few bodies the invariance rows hold (Case::container false).
inline bool holds_invariance(const Case& c) { return !c.container; }

// One transformation of a group of scenarios: `scenarios[s]` holds the expressible transformed
// copies of the cases of input scenario `s` that hold invariance; `index[s][k]` is the input case of
// its case k; `unavailable[s]` pairs the input cases the Case cannot transform with the reason.
struct TransformedScenarios {
  Transform transform = Transform::swap;
  std::vector<Scenario> scenarios;
  std::vector<std::vector<std::size_t>> index;
  std::vector<std::vector<std::pair<std::size_t, std::string>>> unavailable;
};
TransformedScenarios transform_scenarios(const std::vector<Scenario>& scenarios, Transform t);

// Every transformed copy run through the same codes as `options` says (its work folder gets a folder
// per transformation); the matrix of each, aligned with TransformedScenarios::scenarios.
struct InvarianceRun {
  TransformedScenarios cases;
  std::vector<std::vector<CodeResults>> matrix;
  double wall_seconds = 0.0;
};
std::vector<InvarianceRun> run_invariance(const std::vector<Scenario>& scenarios, const MatrixOptions& options);

}  // namespace demcheck::invariance
