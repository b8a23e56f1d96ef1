// What a code was given for each contact type of a case: every contact parameter as that code
// defines it (its keyword, value and unit) and normalised to one common definition, so that the
// codes can be set side by side without reading a deck (parameters.json, docs/report-data.md).
// The common definitions are the solver's laws (docs/physics.md); given_definition() states each.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "demcheck/core/case.h"

namespace demcheck {

struct GivenParameter {
  std::string contact;       // the contact type, named by its two bodies: "ball-plate", "s1-s2", "box-plate"
  std::string name;          // the common parameter: one of kGivenParameterNames
  std::string code_keyword;  // the code's own keyword, e.g. "wall/gran hertz/material E"
  double value = std::numeric_limits<double>::quiet_NaN();       // as the code was given it, in `unit`; NaN: a word, not a number (NULL)
  std::string unit;          // of `value`
  double normalised = std::numeric_limits<double>::quiet_NaN();  // in the common definition; NaN: no counterpart
  std::string definition;    // the common definition: its unit and meaning (given_definition)
};

// The parameters, in the order tables list them: normal stiffness, normal damping, the restitution
// the normal law implies, tangential stiffness and damping, sliding, rolling, spinning friction.
inline constexpr std::string_view kGivenParameterNames[] = {"k_n", "g_n", "e_n", "k_t", "g_t", "mu_s", "mu_r", "mu_t"};

// The common definition of `name` for the normal model `model` (its unit, then its meaning, citing
// docs/physics.md); "" for an unknown name.
std::string given_definition(std::string_view name, NormalModel model);

// One contact type of a case: the first pair of bodies (i < j in body order; a plate is always j)
// of each kind of pair that can touch (sphere-sphere, sphere-plate, box-plate). Two pairs are of one
// kind when their bodies agree in shape, motion, material, radius, mass and corner radius (the
// beads of a [cloud] count as one body); so the five spheres of a stack give "s1-s2" and
// "s1-plate". Every code reports the same contact types of a case.
struct ContactType {
  std::size_t i = 0;
  std::size_t j = 0;
  std::string name;          // "<body i>-<body j>"
};
std::vector<ContactType> contact_types(const Case& c);

}  // namespace demcheck
