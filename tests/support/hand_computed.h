// Effective values, stiffnesses, damping and cohesion computed by hand, the arithmetic beside each.
// The solver (material.h, normal.h, damping.h, tangential.h, cohesion_models.h) and
// references/parameterisation write these formulas separately on purpose, so that a cross-check
// never inherits a solver mistake; both are pinned to these same numbers
// (tests/solver/hand_computed_test.cpp, tests/references/parameterisation_test.cpp).
//
// Tolerance: 1e-12 relative. The values are given to 16 significant digits (the arithmetic was
// carried to 30); a double evaluation of these few operations is good to about 1e-15, while a wrong
// formula is off by far more (the paper's misprinted G* by 37%, physics.md sec. 1.3).
#pragma once

namespace demcheck::hand_computed {

inline constexpr double kRelativeTolerance = 1e-12;

// Both bodies: E = 0.5 MPa, nu = 0.3 (the two-body tests' material). Two spheres r = 0.5 m, m = 1 kg:
// R = (1/0.5 + 1/0.5)^-1 = 0.25 m, M = (1/1 + 1/1)^-1 = 0.5 kg; a sphere on a plate: R = 0.5 m.
inline constexpr double kYoung = 0.5e6;       // [Pa]
inline constexpr double kPoisson = 0.3;       // [-]
inline constexpr double kRadiusPair = 0.25;   // R of two spheres [m]
inline constexpr double kRadiusPlate = 0.5;   // R of a sphere on a plate [m]
inline constexpr double kMass = 0.5;          // M [kg]
inline constexpr double kRestitution = 0.5;   // e [-]
inline constexpr double kCharacteristicVelocity = 1.0;  // v_c [m/s]

// E* = ((1 - nu^2)/E + (1 - nu^2)/E)^-1 = E / (2 (1 - 0.09)) = 0.5e6 / 1.82
inline constexpr double kEffectiveYoung = 274725.2747252747;  // [Pa]

// G* = (2 (2 - nu)(1 + nu)/E * 2)^-1 = E / (4 * 1.7 * 1.3) = 0.5e6 / 8.84 (Mindlin). The paper's
// misprint 2 (2 + nu)(1 - nu) would give 0.5e6 / (4 * 2.3 * 0.7) = 0.5e6 / 6.44 = 77639.75155279503.
inline constexpr double kEffectiveShear = 56561.08597285068;  // [Pa]

// Hertz k_n = 4/3 E* sqrt(R):
//   R = 0.25: 4/3 * 274725.2747252747 * 0.5 = 183150.1831501832
//   R = 0.5:  4/3 * 274725.2747252747 * 0.7071067811865475 = 259013.4729621053
inline constexpr double kHertzStiffnessPair = 183150.1831501832;   // [N/m^1.5]
inline constexpr double kHertzStiffnessPlate = 259013.4729621053;  // [N/m^1.5]

// Hooke k_n = 16/15 E* sqrt(R) (15 M v_c^2 / (16 E* sqrt(R)))^(1/5) at R = 0.25, M = 0.5, v_c = 1:
//   16/15 E* sqrt(R) = 16/15 * 274725.2747252747 * 0.5 = 146520.1465201465
//   15 M v_c^2 / (16 E* sqrt(R)) = 7.5 / (8 E*) = 7.5 * 1.82 / 4e6 = 3.4125e-6, ^(1/5) = 0.08065188682239152
//   k_n = 146520.1465201465 * 0.08065188682239152 = 11817.12627434308
inline constexpr double kHookeStiffness = 11817.12627434308;  // [N/m]

// Hooke g_n = sqrt(4 M k_n / (1 + (pi / ln e)^2)) at e = 0.5:
//   ln 0.5 = -0.6931471805599453, (pi / ln e)^2 = (-4.532360141827194)^2 = 20.54228845522382
//   4 M k_n = 2 * 11817.12627434308 = 23634.25254868616
//   g_n = sqrt(23634.25254868616 / 21.54228845522382) = sqrt(1097.109650063898) = 33.12264557766934
inline constexpr double kHookeDamping = 33.12264557766934;  // [N s/m]

// The Hertz damping factor h(e) = -2 ln e / sqrt(ln^2 e + pi^2) * sqrt(5/6) at e = 0.5:
//   sqrt(0.4804530139182014 + 9.869604401089358) = 3.217150511711810
//   h = 1.386294361119891 / 3.217150511711810 * 0.9128709291752769 = 0.3933629517608732
inline constexpr double kHertzDampingFactor = 0.3933629517608732;  // [-]

// Hertz g_n = h(e) sqrt(3/2 M k_n) at R = 0.25:
//   sqrt(0.75 * 183150.1831501832) = sqrt(137362.6373626374) = 370.6246583305506
//   g_n = 0.3933629517608732 * 370.6246583305506 = 145.7900095962705
inline constexpr double kHertzDamping = 145.7900095962705;  // [N s/m^1.25]

// Mindlin k_t = 8 G* sqrt(R) at R = 0.25: 8 * 56561.08597285068 * 0.5 = 226244.3438914027
inline constexpr double kMindlinStiffness = 226244.3438914027;  // [N/m^1.5]

// Mindlin g_t = h(e) sqrt(M k_t): sqrt(0.5 * 226244.3438914027) = sqrt(113122.1719457014)
//   = 336.3363969981562, g_t = 0.3933629517608732 * 336.3363969981562 = 132.3022779078116
inline constexpr double kMindlinDamping = 132.3022779078116;  // [N s/m^1.25]

// Flores' factor 8/5 k_n (1 - e) / e (c_n = factor / v_o) at R = 0.25, e = 0.5:
//   1.6 * 183150.1831501832 * 0.5 / 0.5 = 293040.2930402930
inline constexpr double kFloresDampingFactor = 293040.2930402930;  // [N/m^1.5]

// One material's cohesion at R = 0.25:
//   DMT  C_2 sqrt(R), C_2 = 4 N m^-1/2: 4 * 0.5 = 2 N
//   Perko A S^2 / (48 Omega^2) R, A = 4.3e-20 J, S = 0.8, Omega = 1.5e-10 m:
//        4.3e-20 * 0.64 / (48 * 2.25e-20) * 0.25 = 2.752e-20 / 1.08e-18 * 0.25 = 0.02548148148148148 * 0.25
inline constexpr double kDmtCoefficient = 4.0;  // C_2 [N m^-1/2]
inline constexpr double kDmtForce = 2.0;        // [N]
inline constexpr double kHamaker = 4.3e-20;     // A [J]
inline constexpr double kCleanliness = 0.8;     // S [-]
inline constexpr double kSeparation = 1.5e-10;  // Omega [m]
inline constexpr double kPerkoForce = 0.006370370370370370;  // [N]

// A pair's cohesion, min(F_a(R), F_b(R)) at R = 0.25 (physics.md sec. 4.3):
//   constant C_1 = 3 N against DMT C_2 = 4: min(3, 4 * 0.5) = 2 N
//   constant C_1 = 3 N against no cohesion: min(3, 0) = 0
inline constexpr double kConstantForce = 3.0;              // C_1 [N]
inline constexpr double kConstantAgainstDmtForce = 2.0;    // [N]
inline constexpr double kConstantAgainstNoneForce = 0.0;   // [N]

// Two Perko materials, Omega = 1e-10 m for both (48 Omega^2 = 4.8e-19 m^2):
//   a: A = 4e-20 J, S = 0.9: 4e-20 * 0.81 / 4.8e-19 * 0.25 = 0.0675 * 0.25 = 0.016875 N
//   b: A = 3e-20 J, S = 1.0: 3e-20 * 1.00 / 4.8e-19 * 0.25 = 0.0625 * 0.25 = 0.015625 N
//   pair: min(0.016875, 0.015625) = 0.015625 N (b's). The weaker A (b's) and the weaker S (a's)
//   taken parameter by parameter would give 3e-20 * 0.81 / 4.8e-19 * 0.25 = 0.01265625 N, below both.
inline constexpr double kPerkoHamakerA = 4e-20, kPerkoCleanlinessA = 0.9;
inline constexpr double kPerkoHamakerB = 3e-20, kPerkoCleanlinessB = 1.0;
inline constexpr double kPerkoSeparationAB = 1e-10;
inline constexpr double kPerkoPairForce = 0.015625;           // [N]
inline constexpr double kPerkoPerParameterForce = 0.01265625;  // [N], the rule not taken

}  // namespace demcheck::hand_computed
