// The many-body path (particles.h, neighbor.h): the neighbour list against brute force, history
// across a rebuild, thread-count independence, and System's numbers on two-body cases.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <random>
#include <utility>

#include "harness/run/solver_runner.h"
#include "harness/scenario/scenario.h"
#include "demcheck/solver/particles.h"
#include "support/glass_beads.h"
#include "support/paths.h"

namespace {

using namespace demcheck;
using namespace demcheck::solver;

using demcheck::test::glass;
using demcheck::test::plate;

Body sphere(const Vec3& x, double r, const Material& m) { return demcheck::test::bead(x, r, m); }

// A seeded random cloud of spheres (std::mt19937_64: this test's own, not insertion.h) (radii 0.4 to 0.6 mm) in a 1 cm box, overlapping freely.
std::vector<Body> random_cloud(int count, unsigned seed, bool with_floor) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> coordinate(0.0, 0.01), radius(0.4e-3, 0.6e-3), speed(-0.05, 0.05);
  std::vector<Body> bodies;
  if (with_floor) bodies.push_back(plate(Vec3::Zero(), Vec3::UnitZ(), glass()));
  for (int k = 0; k < count; ++k) {
    Body b = sphere(Vec3(coordinate(random), coordinate(random), coordinate(random)), radius(random), glass());
    b.velocity = Vec3(speed(random), speed(random), speed(random));
    bodies.push_back(b);
  }
  return bodies;
}

Settings hertz_settings() {
  Settings s;
  s.model = NormalModel::hertz;
  s.dt = 1e-6;
  s.gravity = Vec3(0, 0, -9.81);
  return s;
}

TEST(NeighbourList, SameCandidatesAsBruteForceOnRandomClouds) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<Body> bodies = random_cloud(400, seed, false);
    std::vector<int> spheres;
    std::vector<Vec3> x;
    std::vector<double> r;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      spheres.push_back(static_cast<int>(k));
      x.push_back(bodies[k].position);
      r.push_back(bodies[k].radius);
    }
    for (double skin : {0.0, 1e-4, 1e-3}) {
      const auto brute = sphere_pairs_brute_force({&spheres, &x, &r}, skin);
      EXPECT_EQ(sphere_pairs_within({&spheres, &x, &r}, skin, 1), brute) << "seed " << seed << " skin " << skin;
      EXPECT_EQ(sphere_pairs_within({&spheres, &x, &r}, skin, 2), brute) << "seed " << seed << " skin " << skin;
      EXPECT_GT(brute.size(), 100u);
    }
  }
}

TEST(NeighbourList, ANonFinitePositionIsAnError) {
  std::vector<int> spheres{0, 1};
  std::vector<Vec3> x{Vec3::Zero(), Vec3(std::nan(""), 0, 0)};
  std::vector<double> r{1e-3, 1e-3};
  EXPECT_THROW(sphere_pairs_within({&spheres, &x, &r}, 1e-4, 1), std::runtime_error);
}

// Every step of a short run: the touching pairs the list finds are exactly the overlapping pairs
// among all N^2 and all sphere-plate pairs (a missed candidate would show as a missing contact).
TEST(NeighbourList, ContactSetMatchesBruteForceAtEveryStep) {
  std::vector<Body> bodies = random_cloud(300, 7, true);
  for (Body& b : bodies) b.velocity *= 10.0;  // 0.5 m/s: several rebuilds in 400 steps
  ParticleSystem system(bodies, hertz_settings(), {1, 2e-5});
  for (int n = 0; n < 400; ++n) {
    system.compute_forces();
    std::vector<std::pair<int, int>> expected, found;
    for (std::size_t a = 1; a < bodies.size(); ++a) {
      const Vec3 xa = system.position(static_cast<int>(a));
      if (bodies[a].radius - xa.z() > 0.0) expected.emplace_back(static_cast<int>(a), 0);
      for (std::size_t b = a + 1; b < bodies.size(); ++b)
        if (bodies[a].radius + bodies[b].radius - (system.position(static_cast<int>(b)) - xa).norm() > 0.0)
          expected.emplace_back(static_cast<int>(a), static_cast<int>(b));
    }
    for (const ContactRecord& c : system.contacts()) found.emplace_back(c.key.body_i, c.key.body_j);
    std::sort(expected.begin(), expected.end());
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, expected) << "step " << n;
    system.integrate();
  }
  EXPECT_GT(system.rebuilds(), 3);
}

// A tiny skin rebuilds the list every few steps; the tangential springs must come through each
// rebuild, so the run matches System (which keys history by body pair and tests every pair).
// Rolling friction 0: with several resisting contacts per body the guards differ by design.
TEST(ParticleSystem, HistorySurvivesRebuilds) {
  Material m = glass();
  m.rolling_friction = 0.0;
  std::vector<Body> bodies{plate(Vec3::Zero(), Vec3::UnitZ(), m)};
  // three spheres pressed into the floor and into each other, sliding across it at 5 cm/s
  for (int k = 0; k < 3; ++k) {
    Body b = sphere(Vec3(0.999e-3 * k, 0.0, 0.4995e-3), 0.5e-3, m);
    b.velocity = Vec3(0.05, 0.01 * k, 0.0);
    bodies.push_back(b);
  }
  System reference(bodies, hertz_settings());
  ParticleSystem many(bodies, hertz_settings(), {1, 1e-7});
  bool spring_seen = false;
  for (int n = 0; n < 3000; ++n) {
    reference.compute_forces();
    many.compute_forces();
    const auto expected = reference.contacts();
    const auto found = many.contacts();
    ASSERT_EQ(found.size(), expected.size()) << "step " << n;
    for (std::size_t c = 0; c < found.size(); ++c) {
      ASSERT_EQ(found[c].key, expected[c].key) << "step " << n;
      ASSERT_EQ(found[c].tangential_force, expected[c].tangential_force) << "step " << n;
      spring_seen = spring_seen || found[c].tangential_force.norm() > 0.0;
    }
    for (std::size_t k = 0; k < bodies.size(); ++k) ASSERT_EQ(many.loads()[k].force, reference.loads()[k].force);
    reference.integrate();
    many.integrate();
  }
  EXPECT_TRUE(spring_seen);
  EXPECT_GT(many.rebuilds(), 100);
}

// The dt check (physics.md sec. 6.3) sees the same stiffest contact on both paths, here with spheres of two sizes
// and a floor: System over every body pair, ParticleSystem over pairs of body classes.
TEST(ParticleSystem, ShortestContactTimeIsSystems) {
  std::vector<Body> bodies{plate(Vec3::Zero(), Vec3::UnitZ(), glass())};
  for (int k = 0; k < 6; ++k) bodies.push_back(sphere(Vec3(3e-3 * k, 0, 1e-3), k % 2 ? 0.4e-3 : 0.6e-3, glass()));
  bodies.push_back(sphere(Vec3(0, 5e-3, 1e-3), 0.3e-3, glass()));  // a class of one: no pair with itself
  for (NormalModel model : {NormalModel::hooke, NormalModel::hertz}) {
    Settings s = hertz_settings();
    s.model = model;
    for (double speed : {0.0, 20.0})
      EXPECT_EQ(ParticleSystem(bodies, s).shortest_contact_time(speed), System(bodies, s).shortest_contact_time(speed));
  }
}

TEST(ParticleSystem, OneAndTwoThreadsGiveTheSameBits) {
  const std::vector<Body> bodies = random_cloud(1500, 11, true);
  ParticleSystem one(bodies, hertz_settings(), {1, 0.0});
  ParticleSystem two(bodies, hertz_settings(), {2, 0.0});
  std::size_t first_contacts = 0;
  for (int n = 0; n < 150; ++n) {
    one.step();
    two.step();
    if (n == 0) first_contacts = one.sphere_contacts();
  }
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const int b = static_cast<int>(k);
    ASSERT_EQ(one.position(b), two.position(b)) << k;
    ASSERT_EQ(one.velocity(b), two.velocity(b)) << k;
    ASSERT_EQ(one.angular_velocity(b), two.angular_velocity(b)) << k;
  }
  EXPECT_EQ(one.kinetic_energy(), two.kinetic_energy());
  EXPECT_GT(first_contacts, 1000u);  // a crowded cloud: every pass has work for both threads
}

// The sphere pairs W at a time (pair_pass.h, lanes.h) give the bits of one at a time, at every
// width this CPU runs: a polydisperse cloud (each lane its own law), half its spheres with spinning
// friction and DMT cohesion (lanes with and without a coefficient in one chunk), Hertz and Flores,
// with the Coulomb clip and contacts that begin and end; and equal spheres (one law broadcast).
TEST(ParticleSystem, EveryPairWidthGivesTheBitsOfOneAtATime) {
  Material sticky = glass();
  sticky.spinning_friction = 0.05;
  sticky.cohesion.model = CohesionModel::dmt;
  sticky.cohesion.dmt_coefficient = 2e-3;
  std::vector<Body> mixed = random_cloud(1200, 23, true);
  for (std::size_t k = 1; k < mixed.size(); k += 2) mixed[k].material = sticky;
  std::vector<Body> equal = random_cloud(1200, 29, true);
  for (Body& b : equal)
    if (b.shape == Shape::sphere) b = sphere(b.position, 0.5e-3, glass());
  for (NormalModel model : {NormalModel::hertz, NormalModel::flores})
    for (const std::vector<Body>* bodies : {&mixed, &equal}) {
      Settings settings = hertz_settings();
      settings.model = model;
      ParticleSystem one(*bodies, settings, {1, 0.0, 1});
      std::vector<ParticleSystem> wide;
      for (int lanes : available_lanes())
        if (lanes > 1) wide.emplace_back(*bodies, settings, ParticleOptions{1, 0.0, lanes});
      ASSERT_FALSE(wide.empty());  // SSE2's two lanes at least, on every x86-64
      std::size_t sliding = 0, most_contacts = 0;
      for (int n = 0; n < 120; ++n) {
        one.step();
        for (ParticleSystem& w : wide) w.step();
        most_contacts = std::max(most_contacts, one.sphere_contacts());
        for (const ContactRecord& r : one.contacts()) sliding += r.sliding;
      }
      for (const ParticleSystem& w : wide) {
        const std::string label = std::string(to_string(model)) + (bodies == &mixed ? " mixed" : " equal") +
                                  ", " + std::to_string(w.lanes()) + " lanes";
        for (std::size_t k = 0; k < bodies->size(); ++k) {
          const int b = static_cast<int>(k);
          ASSERT_EQ(one.position(b), w.position(b)) << label << ", body " << k;
          ASSERT_EQ(one.velocity(b), w.velocity(b)) << label << ", body " << k;
          ASSERT_EQ(one.angular_velocity(b), w.angular_velocity(b)) << label << ", body " << k;
          ASSERT_EQ(one.loads()[k].torque, w.loads()[k].torque) << label << ", body " << k;
        }
        const std::vector<ContactRecord> a = one.contacts(), c = w.contacts();
        ASSERT_EQ(a.size(), c.size()) << label;
        for (std::size_t k = 0; k < a.size(); ++k) {
          ASSERT_EQ(a[k].normal_force, c[k].normal_force) << label;
          ASSERT_EQ(a[k].cohesion_force, c[k].cohesion_force) << label;
          ASSERT_EQ(a[k].tangential_force, c[k].tangential_force) << label;
          ASSERT_EQ(a[k].rolling_torque, c[k].rolling_torque) << label;
          ASSERT_EQ(a[k].spinning_torque, c[k].spinning_torque) << label;
          ASSERT_EQ(a[k].sliding, c[k].sliding) << label;
        }
      }
      EXPECT_GT(most_contacts, 500u);  // crowded: many full chunks and a short last one
      EXPECT_GT(sliding, 0u);          // the Coulomb clip ran in some lanes
    }
}

// Without contact details the bodies move the same, to the bit; only contacts() is unavailable.
// advance(n) (n times integrate and compute_forces in one parallel region, leaving it for a rebuild)
// gives the bits of the two calls, on 2 threads against 1, with rolling and spinning friction: with
// a rebuild at nearly every step, and with regions of several steps.
TEST(ParticleSystem, AdvanceGivesTheBitsOfIntegrateThenComputeForces) {
  std::vector<Body> bodies = random_cloud(1500, 13, true);
  for (Body& b : bodies) b.velocity *= 10.0;  // the crowded cloud flies apart: a rebuild every step
  Material spinning = glass();  // rolling and, on half the spheres, spinning: every pass of a step
  spinning.spinning_friction = 0.05;
  for (std::size_t k = 1; k < bodies.size(); k += 2) bodies[k].material = spinning;
  // a thin skin: a rebuild every step or so; a thick one: fewer than one step in 2, so that most
  // regions run several steps
  for (double skin : {2e-5, 2e-3}) {
    ParticleSystem separate(bodies, hertz_settings(), {1, skin});
    ParticleSystem advanced(bodies, hertz_settings(), {2, skin});
    separate.compute_forces();
    advanced.compute_forces();
    const std::size_t first_contacts = advanced.sphere_contacts();
    constexpr int kBatches = 40;
    for (int batch = 0; batch < kBatches; ++batch) {
      for (int n = 0; n < 5; ++n) {
        separate.integrate();
        separate.compute_forces();
      }
      advanced.advance(5);
      ASSERT_EQ(separate.time(), advanced.time());
      ASSERT_EQ(separate.rebuilds(), advanced.rebuilds()) << "skin " << skin << ", batch " << batch;
      ASSERT_EQ(separate.kinetic_energy(), advanced.kinetic_energy()) << "skin " << skin << ", batch " << batch;
    }
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const int b = static_cast<int>(k);
      ASSERT_EQ(separate.position(b), advanced.position(b)) << k;
      ASSERT_EQ(separate.velocity(b), advanced.velocity(b)) << k;
      ASSERT_EQ(separate.angular_velocity(b), advanced.angular_velocity(b)) << k;
      ASSERT_EQ(separate.body_load(b).force, advanced.body_load(b).force) << k;
      ASSERT_EQ(separate.body_load(b).torque, advanced.body_load(b).torque) << k;
    }
    if (skin < 1e-4) EXPECT_GT(advanced.rebuilds(), 20);
    else EXPECT_LT(advanced.rebuilds(), kBatches * 5 / 2);
    EXPECT_GT(first_contacts, 1000u);  // a crowded cloud: every pass has work for both threads
  }
}

// What ParticleSystem's equal_arms_ rests on: for two spheres of one radius the torque on j,
// (-r n) x F, is the torque on i, (r n) x (-F), to the bit (a negation is exact), so a pair slot of
// equal spheres stores only the one. 10,000 random contacts of equal spheres, Hertz with history;
// and a pair of unequal spheres, whose torques differ.
TEST(ParticleSystem, EqualSpheresHaveTheSameTorqueOnBothToTheBit) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Settings settings = hertz_settings();
  const PairLaw law = make_pair_law(sphere(Vec3::Zero(), 0.5e-3, glass()), sphere(Vec3::Zero(), 0.5e-3, glass()), settings);
  auto forces = [&](double radius_i, double radius_j) {
    const Vec3 axis = Vec3(unit(random), unit(random), unit(random)).normalized();
    const BodyKinematics i{Vec3::Zero(), Vec3(unit(random), unit(random), unit(random)) * 0.1,
                           Vec3(unit(random), unit(random), unit(random)) * 100.0};
    const BodyKinematics j{axis * (radius_i + radius_j) * (1.0 - 1e-3 * (1.0 + unit(random))),
                           Vec3(unit(random), unit(random), unit(random)) * 0.1,
                           Vec3(unit(random), unit(random), unit(random)) * 100.0};
    const ContactGeometry g = sphere_sphere(i, radius_i, j, radius_j);
    ContactState state{Vec3(unit(random), unit(random), unit(random)) * 1e-7, 0.1};
    return contact_forces(law, g, state, settings);
  };
  for (int n = 0; n < 10000; ++n) {
    const double r = 0.5e-3 * (1.0 + 0.2 * unit(random));
    const ContactForces f = forces(r, r);
    ASSERT_EQ(f.torque_i, f.torque_j) << n;
    ASSERT_NE(f.torque_i, Vec3::Zero()) << n;
  }
  const ContactForces unequal = forces(0.5e-3, 0.4e-3);
  EXPECT_NE(unequal.torque_i, unequal.torque_j);
}

TEST(ParticleSystem, ContactDetailsChangeNoBit) {
  const std::vector<Body> bodies = random_cloud(600, 31, true);
  ParticleSystem kept(bodies, hertz_settings()), bare(bodies, hertz_settings());
  bare.keep_contact_details(false);
  for (int n = 0; n < 100; ++n) {
    kept.step();
    bare.step();
  }
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    ASSERT_EQ(kept.position(static_cast<int>(k)), bare.position(static_cast<int>(k))) << k;
    ASSERT_EQ(kept.angular_velocity(static_cast<int>(k)), bare.angular_velocity(static_cast<int>(k))) << k;
  }
  EXPECT_GT(kept.sphere_contacts(), 100u);
  EXPECT_THROW(bare.contacts(), std::logic_error);
}

TEST(ParticleSystem, AWidthTheCpuCannotRunIsAnError) {
  EXPECT_THROW(ParticleSystem(random_cloud(10, 1, true), hertz_settings(), {1, 0.0, 3}), std::invalid_argument);
}

void expect_same(const Trajectory& a, const Trajectory& b, const std::string& label) {
  ASSERT_EQ(a.frames.size(), b.frames.size()) << label;
  for (std::size_t f = 0; f < a.frames.size(); ++f) {
    const Frame& x = a.frames[f];
    const Frame& y = b.frames[f];
    ASSERT_EQ(x.time, y.time) << label;
    for (std::size_t k = 0; k < x.bodies.size(); ++k) {
      ASSERT_EQ(x.bodies[k].position, y.bodies[k].position) << label << " frame " << f;
      ASSERT_EQ(x.bodies[k].velocity, y.bodies[k].velocity) << label << " frame " << f;
      ASSERT_EQ(x.bodies[k].angular_velocity, y.bodies[k].angular_velocity) << label << " frame " << f;
      ASSERT_EQ(x.bodies[k].force, y.bodies[k].force) << label << " frame " << f;
      ASSERT_EQ(x.bodies[k].torque, y.bodies[k].torque) << label << " frame " << f;
    }
    ASSERT_EQ(x.contacts.size(), y.contacts.size()) << label << " frame " << f;
    for (std::size_t c = 0; c < x.contacts.size(); ++c) {
      ASSERT_EQ(x.contacts[c].normal_force, y.contacts[c].normal_force) << label << " frame " << f;
      ASSERT_EQ(x.contacts[c].tangential_force, y.contacts[c].tangential_force) << label << " frame " << f;
      ASSERT_EQ(x.contacts[c].rolling_torque, y.contacts[c].rolling_torque) << label << " frame " << f;
      ASSERT_EQ(x.contacts[c].spinning_torque, y.contacts[c].spinning_torque) << label << " frame " << f;
      ASSERT_EQ(x.contacts[c].sliding, y.contacts[c].sliding) << label << " frame " << f;
    }
  }
}

// Every bundled two-body case but the box (test 5), shortened to 4000 steps after 2000 of settling:
// the many-body path gives System's trajectory bit for bit. (`demcheck verify --solver-only
// --many-body-solver` compares the full runs: the same results.json.)
TEST(ParticleSystem, TwoBodyCasesGiveTheTwoBodyPathsNumbers) {
  int compared = 0;
  for (const char* file : {"1_stack.toml", "2_cohesion.toml", "3_normal_impact.toml", "4_oblique_impact.toml",
                           "6_rolling.toml", "7_spinning.toml"}) {
    const Scenario s = test::load_bundled(file);
    for (std::size_t k = 0; k < s.cases.size(); k += 7) {  // every 7th case of a sweep
      Case c = s.cases[k];
      c.duration = std::min(c.duration, 4000 * c.dt);
      c.settle_time = std::min(c.settle_time, 2000 * c.dt);
      const RunOutput two = run_solver(c, SolverPath::two_body);
      const RunOutput many = run_solver(c, SolverPath::many_body);
      ASSERT_EQ(two.status, "ok");
      ASSERT_EQ(many.status, "ok") << many.log;
      EXPECT_EQ(many.warnings, two.warnings);
      expect_same(two.trajectory, many.trajectory, std::string(file) + " " + c.label + " " + to_string(c.model));
      ++compared;
    }
  }
  EXPECT_GT(compared, 20);
}

}  // namespace
