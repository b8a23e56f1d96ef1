// references/chrono: Chrono's recorded CSV files read against the bundled scenarios. Values and labels
// are checked by hand against the CSV text (file and line named beside each), then the whole mapping
// against a golden dump (tests/data/chrono/recorded.txt; DEMCHECK_REGENERATE_GOLDEN=1 rewrites it).
#include <gtest/gtest.h>

#include <limits>

#include <map>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "demcheck/chrono/chrono.h"
#include "harness/scenario/scenario.h"
#include "support/paths.h"

namespace demcheck::chrono {
namespace {

namespace fs = std::filesystem;

std::vector<Scenario> bundled_scenarios() {
  std::vector<std::string> paths;
  for (const auto& entry : fs::directory_iterator(test::bundled_scenario_dir()))
    if (entry.path().extension() == ".toml") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  std::vector<Scenario> scenarios;
  for (const std::string& p : paths) scenarios.push_back(load_scenario(p));
  return scenarios;
}

const std::vector<RecordedCase>& recorded() {
  static const std::vector<RecordedCase> cases = load_recorded(test::chrono_data_dir(), bundled_scenarios());
  return cases;
}

const RecordedCase& find(const std::string& test, const std::string& label, const std::string& model,
                         const std::string& variant) {
  for (const RecordedCase& rc : recorded())
    if (rc.test == test && rc.case_label == label && rc.model == model && rc.variant == variant) return rc;
  throw std::runtime_error("no recorded case " + test + " " + label + " " + model + " " + variant);
}

bool any_contains(const std::vector<std::string>& lines, const std::string& part) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(part) != std::string::npos; });
}

bool note_contains(const RecordedCase& rc, const std::string& metric, const std::string& part) {
  const auto it = rc.notes.find(metric);
  return it != rc.notes.end() && it->second.find(part) != std::string::npos;
}

TEST(ChronoRecorded, NormalImpactValuesAndLabels) {
  // t3_mc.csv: "t3,mc,Flores,MultiStep,0.5,0.470445,0.01892,8.6045e-03,0,..."
  const RecordedCase& flores = find("normal_impact", "e=0.500", "flores", "mc/MultiStep");
  EXPECT_EQ(flores.values.at("e_out"), 0.470445);
  EXPECT_EQ(flores.values.at("contact_time"), 0.01892);
  EXPECT_EQ(flores.values.at("max_overlap"), 8.6045e-03);
  EXPECT_TRUE(note_contains(flores, "e_out", "Flores 2011"));
  // t3_mc.csv: Hooke OneStep e = 0 never separates (contacts_at_end = 1): no contact time, as our own
  // observables do for an open contact.
  const RecordedCase& open = find("normal_impact", "e=0.000", "hooke", "mc/OneStep");
  EXPECT_TRUE(std::isnan(open.values.at("contact_time")));
  EXPECT_TRUE(note_contains(open, "contact_time", "still open"));
  // t3_seq.csv: "t3,seq,Hooke,OneStep,0,0.136100,..." the F_n >= 0 clip, as a note and a mismatch.
  const RecordedCase& seq = find("normal_impact", "e=0.000", "hooke", "seq/OneStep");
  EXPECT_EQ(seq.values.at("e_out"), 0.1361);
  EXPECT_TRUE(note_contains(seq, "e_out", "clips F_n >= 0"));
  EXPECT_TRUE(any_contains(seq.parameter_mismatches, "clips F_n >= 0"));
  // Our test 3 sets v_c = 2 m/s like the recorded runs: no characteristic-velocity mismatch, no plate.
  EXPECT_FALSE(any_contains(flores.parameter_mismatches, "characteristic velocity"));
  EXPECT_FALSE(any_contains(flores.parameter_mismatches, "plate"));
  EXPECT_FALSE(any_contains(flores.parameter_mismatches, "no matching case"));
}

TEST(ChronoRecorded, MulticoreHookeAndHertzHonourRestitution) {
  // physics.md sec. 7.3's pass criterion, |e' - e| < 1e-3, applied to the recorded multicore runs (printed
  // to 6 decimals, so the check is far coarser than the print). The largest recorded errors are
  // Hertz's 1.24e-4 at e = 0.1 and Hooke's 1.85e-4 at e = 0.25.
  for (const RecordedCase& rc : recorded()) {
    if (rc.test != "normal_impact" || rc.variant.rfind("mc/", 0) != 0 || rc.model == "flores") continue;
    const double e_in = std::stod(rc.case_label.substr(2));
    EXPECT_NEAR(rc.values.at("e_out"), e_in, 1e-3) << rc.source;
  }
}

TEST(ChronoRecorded, ObliqueImpact) {
  // t4_mc.csv: "t4,mc,Hertz,MultiStep,1,65,2.14451,1.54451,0.72022,3.00000,1.00000,..."
  const RecordedCase& multistep = find("oblique_impact", "phi=65.0", "hertz", "mc/MultiStep");
  EXPECT_EQ(multistep.values.at("e_t"), 0.72022);
  EXPECT_EQ(multistep.values.at("omega_out"), 3.0);
  EXPECT_EQ(multistep.values.at("e_n"), 1.0);
  EXPECT_TRUE(any_contains(multistep.parameter_mismatches, "plate: recorded a fixed 40 x 1 x 40 m box"));
  // OneStep: "t4,mc,Hertz,OneStep,1,65,...,0.99545,0.04878,..." almost no friction, with the reason.
  const RecordedCase& onestep = find("oblique_impact", "phi=65.0", "hertz", "mc/OneStep");
  EXPECT_EQ(onestep.values.at("omega_out"), 0.04878);
  EXPECT_TRUE(note_contains(onestep, "omega_out", "no tangential displacement between steps"));
  EXPECT_TRUE(any_contains(onestep.parameter_mismatches, "tangential mode: recorded OneStep, our case multistep"));
}

TEST(ChronoRecorded, ObliqueAtOtherRestitutionIsNotOurCase) {
  // t4_mc_e0.9.csv: e = 0.9, while our test 4 has e = 1. Labelled like ours, listed as no match.
  const RecordedCase& rc = find("oblique_impact", "phi=10.0", "hooke", "mc/OneStep/e0.9");
  EXPECT_EQ(rc.values.at("e_t"), 0.84965);
  ASSERT_FALSE(rc.parameter_mismatches.empty());
  EXPECT_NE(rc.parameter_mismatches.front().find("no matching case"), std::string::npos);
  EXPECT_TRUE(any_contains(rc.parameter_mismatches, "e: recorded 0.9, our case 1"));
}

TEST(ChronoRecorded, SequentialFloresRepeatsHooke) {
  // t3_seq.csv lines 30..43 (Flores) repeat lines 2..15 (Hooke) cell for cell but for the model.
  const RecordedCase& rc = find("normal_impact", "e=0.500", "flores", "seq/OneStep");
  ASSERT_FALSE(rc.parameter_mismatches.empty());
  EXPECT_NE(rc.parameter_mismatches.front().find("repeats the Hooke row of line 5"), std::string::npos);
  EXPECT_TRUE(note_contains(rc, "e_out", "not a flores result"));
  // t4_seq.csv: MultiStep repeats OneStep.
  const RecordedCase& modes = find("oblique_impact", "phi=65.0", "hertz", "seq/MultiStep");
  EXPECT_TRUE(note_contains(modes, "omega_out", "shows no tangential memory either"));
}

TEST(ChronoRecorded, SlidingBox) {
  // t5_mc.csv: "t5,mc,Hertz,MultiStep,box,0,4.521e-22,-1.00000,-1.00000,12.04557,...": never stops.
  const RecordedCase& hertz = find("sliding", "box v0=5", "hertz", "mc/MultiStep");
  EXPECT_TRUE(std::isnan(hertz.values.at("stop_time")));
  EXPECT_TRUE(note_contains(hertz, "stop_time", "did not stop"));
  EXPECT_TRUE(note_contains(hertz, "stop_time", "share one tangential history slot"));
  EXPECT_EQ(hertz.values.at("distance"), 12.04557);
  EXPECT_TRUE(note_contains(hertz, "distance", "dist_final_m"));
  // "t5,mc,Hooke,OneStep,box,0,2.952e-24,1.02021,2.54840,..."
  const RecordedCase& hooke = find("sliding", "box v0=5", "hooke", "mc/OneStep");
  EXPECT_EQ(hooke.values.at("distance"), 2.5484);
  EXPECT_EQ(hooke.values.at("stop_time"), 1.02021);
  // t5_mc_sphere_norot.csv: matched with our sphere whose rotation is locked (5e), not with the box.
  const RecordedCase& sphere =
      find("sliding_sphere_locked", "sphere v0=5", "hooke", "mc/MultiStep/sphere no rotation");
  EXPECT_EQ(sphere.values.at("distance"), 2.54866);
  EXPECT_FALSE(any_contains(sphere.parameter_mismatches, "shape:"));
  EXPECT_FALSE(any_contains(sphere.parameter_mismatches, "no matching case"));
}

TEST(ChronoRecorded, RollingAndSpinning) {
  // t6_mc.csv: "t6,mc,Hooke,OneStep,0,0.2,0.09858,0.71457,-1.00000,-1.00000,0.71429,..."
  const RecordedCase& roll = find("rolling", "v0=1", "hooke", "mc/OneStep");
  EXPECT_EQ(roll.values.at("slip_end_time"), 0.09858);
  EXPECT_TRUE(std::isnan(roll.values.at("stop_time")));
  EXPECT_TRUE(note_contains(roll, "stop_time", "gate t_col never opens"));
  EXPECT_EQ(find("rolling", "v0=1", "hertz", "mc/MultiStep").values.at("stop_time"), 0.50964);
  // t7_mc_T100.csv: "t7,mc,Hertz,MultiStep,0,100,1.12780e-03,...,-0.06553,...,1.5260,..."
  const RecordedCase& spin = find("spinning", "w0=1", "hertz", "mc/MultiStep/plate 100 m");
  EXPECT_EQ(spin.values.at("spin_stop_time"), 1.526);
  EXPECT_EQ(spin.values.at("spin_torque_mean"), 0.06553);
  EXPECT_EQ(spin.values.at("static_overlap"), 1.1278e-03);
  EXPECT_TRUE(note_contains(spin, "spin_torque_mean", "100 m thick plate"));
  EXPECT_TRUE(any_contains(spin.parameter_mismatches, "40 x 100 x 40 m box"));
  EXPECT_EQ(find("spinning", "w0=1", "hertz", "mc/MultiStep/plate 1 m").values.at("spin_stop_time"), 2.1468);
}

TEST(ChronoRecorded, WhatTheRecordedRunWasGiven) {
  // t6_mc.csv: e_in 0, mu_r 0.2; the README's mu = 0.3 of test 6. e = 0 counts as eps (physics.md eq. (23)).
  const RecordedCase& roll = find("rolling", "v0=1", "hooke", "mc/OneStep");
  std::map<std::string, GivenParameter> given;
  for (const GivenParameter& p : roll.given) {
    EXPECT_EQ(p.contact, "ball-plate");
    given[p.name] = p;
  }
  ASSERT_EQ(given.size(), 3u) << "e_n, mu_s, mu_r: no stiffness or dashpot is recorded";
  EXPECT_EQ(given.at("e_n").value, 0.0);
  EXPECT_EQ(given.at("e_n").normalised, std::numeric_limits<double>::epsilon());
  EXPECT_EQ(given.at("mu_s").normalised, 0.3);
  EXPECT_EQ(given.at("mu_r").normalised, 0.2);
}

TEST(ChronoRecorded, CohesionLabelsFromBothScenarioFiles) {
  // t2_mc.csv: pull 9.9 N (2b_cohesion_knife_edge.toml) and 12 N (2_cohesion.toml) on 1 kg.
  const RecordedCase& knife = find("cohesion", "g=10.0", "hertz", "mc/OneStep");
  EXPECT_EQ(knife.values.at("held"), 1.0);
  EXPECT_TRUE(note_contains(knife, "held", "knife edge"));
  EXPECT_EQ(find("cohesion", "g=9.9", "flores", "mc/MultiStep").values.at("held"), 0.0);
  const RecordedCase& pulled = find("cohesion", "g=12.0", "hooke", "mc/MultiStep");  // our mode
  EXPECT_EQ(pulled.values.at("held"), 0.0);
  EXPECT_TRUE(pulled.parameter_mismatches.empty()) << pulled.parameter_mismatches.front();
}

TEST(ChronoRecorded, VariantsAndEveryRowMatched) {
  std::set<std::string> variants;
  for (const RecordedCase& rc : recorded()) variants.insert(rc.variant);
  const std::set<std::string> expected = {
      "mc/OneStep", "mc/MultiStep", "seq/OneStep", "seq/MultiStep", "mc/OneStep/e0.9", "mc/MultiStep/e0.9",
      "mc/OneStep/v2", "mc/MultiStep/v2", "mc/OneStep/sphere no rotation", "mc/MultiStep/sphere no rotation",
      "mc/OneStep/plate 1 m", "mc/MultiStep/plate 1 m", "mc/OneStep/plate 100 m", "mc/MultiStep/plate 100 m",
      "seq/OneStep/plate 1 m"};
  EXPECT_EQ(variants, expected);
  // 30 + 42 + 42 + 66 * 3 + 6 + 6 + 2 + 6 * 2 + 2 + 6 * 2 + 2 data rows in the 15 files.
  EXPECT_EQ(recorded().size(), 30u + 42 + 42 + 198 + 14 + 14 + 14);
  // Only the e = 0.9 runs lack a case of ours.
  for (const RecordedCase& rc : recorded()) {
    const bool other_run = rc.variant.find("e0.9") != std::string::npos;
    EXPECT_EQ(any_contains(rc.parameter_mismatches, "no matching case"), other_run) << rc.source;
  }
}

TEST(ChronoRecorded, MalformedFileNamesFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / "demcheck_chrono_malformed";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto write = [&](const std::string& text) { std::ofstream(dir / "t3_bad.csv") << text; };
  auto error_of = [&]() -> std::string {
    try {
      load_recorded(dir.string(), {});
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string header = "t3,backend,model,mode,e_in,e_out,t_contact_s,max_overlap_m,contacts_at_end,gap_at_end_m\n";
  write(header + "t3,mc,Hooke,OneStep,0,0.0,0.19899,4.1781e-03,1,0\nt3,mc,Hooke,OneStep,0.1,0.0998x,0.022,5.7e-03,0,0\n");
  EXPECT_NE(error_of().find("t3_bad.csv:3: column e_out: expected a finite number, got \"0.0998x\""), std::string::npos)
      << error_of();
  write(header + "t3,mc,Hooke,OneStep,0,0.0,0.19899\n");
  EXPECT_NE(error_of().find("t3_bad.csv:2: expected 10 cells"), std::string::npos) << error_of();
  write(header + "t3,mc,Hoke,OneStep,0,0.0,0.19899,4.1781e-03,1,0\n");
  EXPECT_NE(error_of().find("t3_bad.csv:2: column model"), std::string::npos) << error_of();
  write("t3,backend,model,mode,e_in\n");
  EXPECT_NE(error_of().find("t3_bad.csv:1: missing column \"e_out\""), std::string::npos) << error_of();
  fs::remove_all(dir);
}

// The whole mapping, one block per recorded row: reviewable, and any change to it shows in a diff.
std::string dump(const std::vector<RecordedCase>& cases) {
  std::ostringstream out;
  for (const RecordedCase& rc : cases) {
    out << rc.source << " | " << rc.test << " | " << rc.case_label << " | " << rc.model << " | " << rc.variant << "\n";
    for (const auto& [metric, value] : rc.values) {
      out << "  " << metric << " = " << fmt::format("{}", value);
      if (rc.notes.count(metric)) out << "  # " << rc.notes.at(metric);
      out << "\n";
    }
    for (const std::string& m : rc.parameter_mismatches) out << "  mismatch: " << m << "\n";
  }
  return out.str();
}

TEST(ChronoRecorded, GoldenDump) {
  const std::string path = test::test_data_dir() + "/chrono/recorded.txt";
  const std::string text = dump(recorded());
  const char* regenerate = std::getenv("DEMCHECK_REGENERATE_GOLDEN");
  if (regenerate != nullptr && std::string(regenerate) == "1") {
    fs::create_directories(fs::path(path).parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return;
  }
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path << " missing: run with DEMCHECK_REGENERATE_GOLDEN=1";
  std::ostringstream golden;
  golden << in.rdbuf();
  EXPECT_EQ(text, golden.str()) << "regenerate with DEMCHECK_REGENERATE_GOLDEN=1 if the change is intended";
}

}  // namespace
}  // namespace demcheck::chrono
