// The sub-model registries: what each entry declares (parameters, mixing, needs) and that a pair law
// is built from them.
#include <gtest/gtest.h>

#include <string_view>
#include <vector>

#include "demcheck/solver/cohesion_models.h"
#include "demcheck/solver/damping_models.h"
#include "demcheck/solver/normal_models.h"
#include "demcheck/solver/pair_law.h"
#include "demcheck/solver/rolling_models.h"
#include "demcheck/solver/spinning_models.h"
#include "demcheck/solver/tangential_models.h"

namespace demcheck::solver {
namespace {

// Every field a different value, so that a parameter that reads the wrong field shows.
Material material_a() {
  Material m;
  m.young = 1e6;
  m.poisson = 0.25;
  m.restitution = 0.9;
  m.friction = 0.1;
  m.rolling_friction = 0.2;
  m.spinning_friction = 0.05;
  return m;
}

Material material_b() {
  Material m;
  m.young = 0.5e6;
  m.poisson = 0.3;
  m.restitution = 0.5;
  m.friction = 0.3;
  m.rolling_friction = 0.02;
  m.spinning_friction = 0.08;
  return m;
}

// What a material keeps under the scenario key `key`.
double value_of(const Material& m, std::string_view key) {
  if (key == "young") return m.young;
  if (key == "poisson") return m.poisson;
  if (key == "restitution") return m.restitution;
  if (key == "friction") return m.friction;
  if (key == "rolling_friction") return m.rolling_friction;
  if (key == "spinning_friction") return m.spinning_friction;
  ADD_FAILURE() << "no material key " << key;
  return 0.0;
}

void expect_parameters_read_their_keys(std::span<const MaterialParameter> parameters) {
  const Material a = material_a();
  for (const MaterialParameter& p : parameters) EXPECT_EQ(a.*p.field, value_of(a, p.key)) << p.key;
}

std::vector<std::string_view> keys_of(std::span<const CohesionParameter> parameters) {
  std::vector<std::string_view> keys;
  for (const CohesionParameter& p : parameters) keys.push_back(p.key);
  return keys;
}

TEST(SubModelRegistry, EntriesAreNamedByTheVocabulary) {
  for (const Keyword<NormalModel>& word : kNormalModelNames) {
    EXPECT_EQ(normal_model(word.value).name, word.name);
    EXPECT_EQ(damping_model(word.value).name, word.name);
    EXPECT_EQ(tangential_model(word.value).name, word.name);
  }
  for (const Keyword<CohesionModel>& word : kCohesionModelNames) EXPECT_EQ(cohesion_model(word.value).name, word.name);
}

TEST(SubModelRegistry, MaterialParametersReadTheirFields) {
  for (const NormalModelEntry& e : kNormalModels) expect_parameters_read_their_keys(e.parameters);
  for (const DampingModelEntry& e : kDampingModels) expect_parameters_read_their_keys(e.parameters);
  for (const TangentialModelEntry& e : kTangentialModels) expect_parameters_read_their_keys(e.parameters);
  expect_parameters_read_their_keys(kRollingModel.parameters);
  expect_parameters_read_their_keys(kSpinningModel.parameters);
}

TEST(SubModelRegistry, CohesionParametersAreTheScenarioKeys) {
  using Keys = std::vector<std::string_view>;
  EXPECT_EQ(keys_of(cohesion_model(CohesionModel::none).parameters), Keys{});
  EXPECT_EQ(keys_of(cohesion_model(CohesionModel::constant).parameters), Keys{"force"});
  EXPECT_EQ(keys_of(cohesion_model(CohesionModel::dmt).parameters), Keys{"coefficient"});
  EXPECT_EQ(keys_of(cohesion_model(CohesionModel::perko).parameters), (Keys{"hamaker", "cleanliness", "separation"}));
  Cohesion c;
  for (const CohesionModelEntry& law : kCohesionModels)
    for (const CohesionParameter& p : law.parameters) c.*p.field = 1.0;
  EXPECT_EQ(c.constant_force + c.dmt_coefficient + c.hamaker + c.cleanliness + c.separation, 5.0);
  EXPECT_EQ(cohesion_model(CohesionModel::dmt).parameters[0].unit, "N m^-1/2");
}

// E and nu enter as E* (normal) and G* (Mindlin); e, mu_s, mu_r, mu_t as the smaller value.
TEST(SubModelRegistry, MixingOfEachParameter) {
  const Material a = material_a(), b = material_b();
  for (const MaterialParameter& p : normal_model(NormalModel::hertz).parameters)
    EXPECT_EQ(p.mixing(a, b), effective_young(a, b)) << p.key;
  for (const MaterialParameter& p : tangential_model(NormalModel::hertz).parameters) {
    const bool elastic = p.key == "young" || p.key == "poisson";
    EXPECT_EQ(p.mixing(a, b), elastic ? effective_shear(a, b) : std::min(a.*p.field, b.*p.field)) << p.key;
  }
  const PairCoefficients mixed = mix(a, b, 0.25);
  EXPECT_EQ(mixed.restitution, 0.5);
  EXPECT_EQ(mixed.friction, 0.1);
  EXPECT_EQ(mixed.rolling_friction, 0.02);
  EXPECT_EQ(mixed.spinning_friction, 0.05);
  EXPECT_EQ(mixed.cohesion_force, 0.0);
}

TEST(SubModelRegistry, NeedsOfEachSubModel) {
  for (const NormalModelEntry& e : kNormalModels) {
    EXPECT_FALSE(e.needs.acts_beyond_contact);
    EXPECT_EQ(e.needs.history, ContactHistory::none);
  }
  for (const DampingModelEntry& e : kDampingModels) {
    EXPECT_FALSE(e.needs.acts_beyond_contact);
    // only Flores' dashpot keeps the impact speed, and divides by it
    const bool flores = e.model == NormalModel::flores;
    EXPECT_EQ(e.needs.history, flores ? ContactHistory::impact_speed : ContactHistory::none);
    EXPECT_EQ(build_contact_law(e.model, PairProperties{1.0, 1.0, 1.0, 1.0, 0.5, 1.0}).normal
                  .damping_divided_by_impact_speed,
              flores);
  }
  for (const TangentialModelEntry& e : kTangentialModels) {
    EXPECT_FALSE(e.needs.acts_beyond_contact);
    EXPECT_EQ(e.needs.history, ContactHistory::tangential_displacement);
  }
  for (const CohesionModelEntry& e : kCohesionModels) {
    EXPECT_FALSE(e.needs.acts_beyond_contact);
    EXPECT_EQ(e.needs.history, ContactHistory::none);
  }
  EXPECT_EQ(kRollingModel.needs.history, ContactHistory::none);
  EXPECT_EQ(kSpinningModel.needs.history, ContactHistory::none);
}

// The exponents of each law, as physics.md sec. 2.1 and 3.1 tabulate them.
TEST(SubModelRegistry, ExponentsOfEachNormalModel) {
  const PairProperties pair{1.0, 1.0, 1.0, 1.0, 0.5, 1.0};
  const ContactLaw hooke = build_contact_law(NormalModel::hooke, pair);
  EXPECT_EQ(hooke.normal.elastic_exponent, 1.0);
  EXPECT_EQ(hooke.normal.damping_exponent, 0.0);
  EXPECT_EQ(hooke.tangential.stiffness_exponent, 0.0);
  EXPECT_EQ(hooke.tangential.damping_exponent, 0.0);
  for (NormalModel model : {NormalModel::hertz, NormalModel::flores}) {
    const ContactLaw law = build_contact_law(model, pair);
    EXPECT_EQ(law.normal.elastic_exponent, 1.5);
    EXPECT_EQ(law.normal.damping_exponent, model == NormalModel::hertz ? 0.25 : 1.5);
    EXPECT_EQ(law.tangential.stiffness_exponent, 0.5);
    EXPECT_EQ(law.tangential.damping_exponent, 0.25);
  }
}

}  // namespace
}  // namespace demcheck::solver
