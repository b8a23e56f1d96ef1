// What a reference code can express, as an allow-list of case features. A case that uses a feature
// the code has not declared is `unavailable` with the reason, before the code is asked to run it:
// the registry fails closed, so a cohesion law, shape or test kind added later never runs silently
// through a code that ignores it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "demcheck/core/case.h"

namespace demcheck {

// Feature names, one per thing a case may use (case_features):
//   kind:<test kind>           the test kind, by its registered name
//   normal:<model>             the normal force model
//   tangential:<mode>          the tangential history mode
//   coulomb_reset:<rule>       what the Coulomb clip does to the stored displacement
//   no_tension                 the F_n >= 0 clamp
//   flores_impact_speed:<rule> Flores' v_o (a Flores case only)
//   coulomb_load:<rule>        the load of the Coulomb limit (a case with cohesion only)
//   shape:<shape>              a body of that shape
//   motion:<motion>            a body of that motion (free, fixed, prescribed)
//   plates:many                more than one plate
//   lock_rotation              a body that translates only
//   cohesion:<model>           a material with that cohesion law (none is not a feature)
//   rolling_friction           a material with mu_r > 0
//   spinning_friction          a material with mu_t > 0
//   settle                     a [settle] phase before the launch
//   gravity_start              gravity switched on after t = 0
//   stop_when_settled          a [stop] on kinetic energy
struct Capabilities {
  std::vector<std::string> features;               // the allow-list
  std::map<std::string, std::string> reasons;      // feature -> why the code does not have it (optional)
};

// Every feature `c` uses, sorted, each once.
std::vector<std::string> case_features(const Case& c);

// "" when every feature of `c` is declared; else one line naming the first undeclared features
// and, where the code gives one, why it does not have them.
std::string undeclared_features(const std::string& code, const Capabilities& capabilities, const Case& c);

}  // namespace demcheck
