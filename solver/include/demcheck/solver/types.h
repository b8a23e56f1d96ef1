// Plain vocabulary of the solver: vectors, model choices, materials.
// Everything here is plain data with no behaviour, so that the scenario value (harness) and the
// reference adapters can name the same choices without depending on the solver's internals.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <string>

namespace demcheck {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// SPEC section 2: the three normal force models.
enum class NormalModel { hooke, hertz, flores };

// SPEC section 3 / 9: the tangential displacement is accumulated ("multistep", the paper's model,
// our default) or rebuilt from one step's sliding ("onestep", Chrono's default, kept as an option).
enum class TangentialMode { multistep, onestep };

// What the Coulomb clip does to the stored tangential displacement when the trial force exceeds the
// limit (SPEC 3). spring: delta_t is rescaled so that the spring alone gives the limit force (the
// paper, sec:chrono_tangential_force: "delta_t is scaled to match the tangential force given by the
// Coulomb friction condition"; our default). spring_and_dashpot: delta_t is set so that spring plus
// dashpot give it (LAMMPS's pair granular). With a strong tangential dashpot (e -> 0) the second
// rule loads the spring against the slip, so a decelerating contact reads as stuck while it still
// slips (v_t < g_t a / k_t): the sliding box of test 5 then travels ~2 mm too far.
enum class CoulombReset { spring, spring_and_dashpot };

// SPEC section 4: cohesion models, all applied along -n while the bodies overlap.
enum class CohesionModel { none, constant, dmt, perko };

struct Cohesion {
  CohesionModel model = CohesionModel::none;
  double constant_force = 0.0;     // C_1 [N]            (P-eq chrono_fc_const)
  double dmt_coefficient = 0.0;    // C_2 [N m^-1/2]     (P-eq chrono_fc_dmt)
  double hamaker = 0.0;            // A   [J]            (P-eq chrono_fc_perko_c)
  double cleanliness = 0.0;        // S   [-]
  double separation = 0.0;         // Omega [m]
};

// One material; a pair's values are mixed by the rules of SPEC section 1 (see material.h).
struct Material {
  std::string name;
  double young = 0.0;              // E  [Pa]
  double poisson = 0.0;            // nu [-], in (-1, 0.5)
  double restitution = 0.0;        // e  [-], in [0, 1]
  double friction = 0.0;           // mu_s [-] (sliding friction)
  double rolling_friction = 0.0;   // mu_r [-]
  double spinning_friction = 0.0;  // mu_t [-]
  Cohesion cohesion;
};

enum class Shape { sphere, plate, box };

// free: integrated; fixed: never moves (infinite mass in the effective mass);
// prescribed: moves with its given constant velocity and angular velocity, unaffected by forces.
enum class Motion { free, fixed, prescribed };

inline const char* to_string(NormalModel m) {
  switch (m) {
    case NormalModel::hooke: return "hooke";
    case NormalModel::hertz: return "hertz";
    case NormalModel::flores: return "flores";
  }
  return "?";
}

inline const char* to_string(CoulombReset r) {
  return r == CoulombReset::spring ? "spring" : "spring_and_dashpot";
}

inline const char* to_string(TangentialMode m) {
  return m == TangentialMode::multistep ? "multistep" : "onestep";
}

}  // namespace demcheck
