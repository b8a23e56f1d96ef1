// The vocabulary every layer shares: vectors, model choices, materials, shapes. Plain data with no
// formulas, so that the scenario value, the solver and the reference codes can name the same
// choices while no reference depends on the solver (a reference that computed its inputs with the
// solver's formulas would inherit the solver's mistakes).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace demcheck {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// physics.md sec. 2: the three normal force models.
enum class NormalModel { hooke, hertz, flores };

// physics.md sec. 3.2 / 9: the tangential displacement is accumulated ("multistep", the paper's model,
// our default) or rebuilt from one step's sliding ("onestep", Chrono's default, kept as an option).
enum class TangentialMode { multistep, onestep };

// What the Coulomb clip does to the stored tangential displacement when the trial force exceeds the
// limit (physics.md eqs. (35)-(36)). spring: delta_t is rescaled so that the spring alone gives the limit force (the
// paper, Sunday et al. 2020, sec. 3.2: "delta_t is scaled to match the tangential force given by the
// Coulomb friction condition"; our default). spring_and_dashpot: delta_t is set so that spring plus
// dashpot give it (LAMMPS's pair granular). With a strong tangential dashpot (e -> 0) the second
// rule loads the spring against the slip, so a decelerating contact reads as stuck while it still
// slips (v_t < g_t a / k_t): the sliding box of test 5 then travels ~2 mm too far.
enum class CoulombReset { spring, spring_and_dashpot };

// The normal load the Coulomb limit acts on where the bodies cohere (physics.md eq. (33)). repulsive:
// the elastic plus dissipative force F_n alone; cohesion presses the contact together, so friction
// grows with it (Thornton 1991; our default). net: F_n - F_c, the force the bodies exert on each other.
enum class CoulombLoad { repulsive, net };

// Flores' v_o of physics.md eq. (22): the contact's own approach speed (approach, the paper's "initial
// relative contact velocity"; our default), or that speed floored at v_c (floored_at_vc, Chrono's code).
enum class FloresImpactSpeed { approach, floored_at_vc };

// physics.md sec. 4: cohesion models, all applied along -n while the bodies overlap.
enum class CohesionModel { none, constant, dmt, perko };

struct Cohesion {
  CohesionModel model = CohesionModel::none;
  double constant_force = 0.0;     // C_1 [N]            (physics.md eq. (37))
  double dmt_coefficient = 0.0;    // C_2 [N m^-1/2]     (physics.md eq. (38))
  double hamaker = 0.0;            // A   [J]            (physics.md eq. (41))
  double cleanliness = 0.0;        // S   [-]
  double separation = 0.0;         // Omega [m]
};

// One material; a pair's values are mixed by the rules of physics.md sec. 1 (see material.h).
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

// A seeded random cloud of non-overlapping spheres (random sequential addition; the solver's
// insertion.h places it).
struct CloudSpec {
  long count = 0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // the region the centres may take, minus each radius
  double mean_radius = 0.0;                   // [m]
  double radius_std = 0.0;                    // [m] normal distribution...
  double radius_cutoff = 0.0;                 // ...cut at mean +- cutoff (resampled outside) [m]
  std::uint64_t seed = 1;
  long max_attempts_per_sphere = 10000;
};

// ---- One name table per category: the words of scenario files and results.json ----------
// The parser reads these tables, and to_string writes from them, so the two cannot disagree.
template <class E>
struct Keyword {
  std::string_view name;
  E value;
};

// The word of `value` in `words` ("?" if absent).
template <class E, std::size_t N>
constexpr std::string_view name_of(const std::array<Keyword<E>, N>& words, E value) {
  for (const Keyword<E>& w : words)
    if (w.value == value) return w.name;
  return "?";
}

inline constexpr std::array<Keyword<NormalModel>, 3> kNormalModelNames{{
    {"hooke", NormalModel::hooke},
    {"hertz", NormalModel::hertz},
    {"flores", NormalModel::flores},
}};
inline constexpr std::array<Keyword<TangentialMode>, 2> kTangentialModeNames{{
    {"multistep", TangentialMode::multistep},
    {"onestep", TangentialMode::onestep},
}};
inline constexpr std::array<Keyword<CoulombReset>, 2> kCoulombResetNames{{
    {"spring", CoulombReset::spring},
    {"spring_and_dashpot", CoulombReset::spring_and_dashpot},
}};
inline constexpr std::array<Keyword<CoulombLoad>, 2> kCoulombLoadNames{{
    {"repulsive", CoulombLoad::repulsive},
    {"net", CoulombLoad::net},
}};
inline constexpr std::array<Keyword<FloresImpactSpeed>, 2> kFloresImpactSpeedNames{{
    {"approach", FloresImpactSpeed::approach},
    {"floored_at_vc", FloresImpactSpeed::floored_at_vc},
}};
inline constexpr std::array<Keyword<CohesionModel>, 4> kCohesionModelNames{{
    {"none", CohesionModel::none},
    {"constant", CohesionModel::constant},
    {"dmt", CohesionModel::dmt},
    {"perko", CohesionModel::perko},
}};
inline constexpr std::array<Keyword<Shape>, 3> kShapeNames{{
    {"sphere", Shape::sphere},
    {"plate", Shape::plate},
    {"box", Shape::box},
}};
inline constexpr std::array<Keyword<Motion>, 3> kMotionNames{{
    {"free", Motion::free},
    {"fixed", Motion::fixed},
    {"prescribed", Motion::prescribed},
}};

// The names are string literals, so their data() are terminated.
inline const char* to_string(NormalModel m) { return name_of(kNormalModelNames, m).data(); }
inline const char* to_string(TangentialMode m) { return name_of(kTangentialModeNames, m).data(); }
inline const char* to_string(CoulombReset r) { return name_of(kCoulombResetNames, r).data(); }
inline const char* to_string(CoulombLoad l) { return name_of(kCoulombLoadNames, l).data(); }
inline const char* to_string(FloresImpactSpeed v) { return name_of(kFloresImpactSpeedNames, v).data(); }
inline const char* to_string(CohesionModel m) { return name_of(kCohesionModelNames, m).data(); }
inline const char* to_string(Shape s) { return name_of(kShapeNames, s).data(); }
inline const char* to_string(Motion m) { return name_of(kMotionNames, m).data(); }

}  // namespace demcheck
