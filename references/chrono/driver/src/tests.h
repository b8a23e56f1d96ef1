// The six tests of Sunday et al. (2020) that Chrono was run on (test 1, the stack, has no file).
// Each writes its CSV files into `dir`.
#pragma once

#include <string>

namespace smc_driver {

void run_test2_cohesion(const std::string& dir);        // t2_mc.csv
void run_test3_normal_impact(const std::string& dir);   // t3_mc.csv, t3_seq.csv
void run_test4_oblique_impact(const std::string& dir);  // t4_mc.csv, t4_mc_e0.9.csv, t4_seq.csv
void run_test5_sliding(const std::string& dir);         // t5_mc.csv, t5_mc_sphere_norot.csv, t5_seq.csv
void run_test6_rolling(const std::string& dir);         // t6_mc.csv, t6_mc_v2.csv, t6_seq.csv
void run_test7_spinning(const std::string& dir);        // t7_mc_T1.csv, t7_mc_T100.csv, t7_seq.csv

}  // namespace smc_driver
