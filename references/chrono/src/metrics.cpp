#include "metrics.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "recorded_tests.h"

namespace demcheck::chrono {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDidNotStop = -1.0;  // the files' marker (README: "-1 means did not stop")

// Appends to a metric's note, so that several explanations can stand side by side.
void note(RecordedMetrics& m, const std::string& metric, const std::string& text) {
  std::string& n = m.notes[metric];
  n += (n.empty() ? "" : "; ") + text;
}

// A stop time or distance: -1 becomes NaN with the reason.
void stop_value(RecordedMetrics& m, const std::string& metric, double recorded, const std::string& why) {
  if (recorded == kDidNotStop) {
    m.values[metric] = kNaN;
    note(m, metric, "did not stop within the recorded run (-1 in the file)" + (why.empty() ? "" : ": " + why));
  } else {
    m.values[metric] = recorded;
  }
}

const char* kOneStepNoMemory =
    "OneStep (Chrono's default) keeps no tangential displacement between steps (delta_t = v_t dt)";
const char* kOneStepNoGate =
    "OneStep gives Hooke no rolling or spinning resistance: the contact-duration gate t_col never opens";

}  // namespace

void cohesion_metrics(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m) {
  const std::string& result = cell(t, row, "result");
  if (result != "held" && result != "separated")
    fail_at(t, row.line, "column result: expected held or separated, got \"" + result + "\"");
  m.values["held"] = result == "held" ? 1.0 : 0.0;
  const double pull = number(t, row, "pull_N");
  note(m, "held", fmt::format("recorded as a pull of {} N on the 1 kg sphere, our g = {} m/s^2", pull,
                              run.settings.gravity));
  if (result == "held" && pull == number(t, row, "adhesion_N"))
    note(m, "held", fmt::format("the knife edge m g = F_c: held at a final overlap of {} m", cell(t, row, "final_overlap_m")));
}

void normal_impact_metrics(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m) {
  const double e_in = run.settings.restitution;
  m.values["e_out"] = number(t, row, "e_out");
  m.values["max_overlap"] = number(t, row, "max_overlap_m");
  if (number(t, row, "contacts_at_end") > 0) {
    // As our own observables do: an open contact has no contact time, and e_out is the residual speed.
    m.values["contact_time"] = kNaN;
    note(m, "contact_time", fmt::format("the contact was still open at the end of the recorded run "
                                        "(t_contact_s = {} s is the time to the end of the run)", cell(t, row, "t_contact_s")));
    note(m, "e_out", "contact still open at the end of the recorded run: residual separation speed");
  } else {
    m.values["contact_time"] = number(t, row, "t_contact_s");
  }
  if (run.settings.clips_tension)
    note(m, "e_out", fmt::format("the sequential ChSystemSMC clips F_n >= 0, so the damped contact cannot pull "
                                 "at its end and e' drifts above e ({} at e = {})", cell(t, row, "e_out"), e_in));
  if (run.model == NormalModel::flores && !run.settings.clips_tension && e_in < 0.8)
    note(m, "e_out", "Flores's hysteresis damping returns less than e below e = 0.8 (Flores 2011): the model, not a defect");
}

void oblique_impact_metrics(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m) {
  m.values["e_t"] = number(t, row, "e_t");
  m.values["omega_out"] = number(t, row, "omega_out");
  m.values["e_n"] = number(t, row, "e_n");
  // With e = 1 the tangential dashpot is zero too, so OneStep leaves only the one-step spring.
  const std::string consequence = run.settings.restitution == 1.0
                                      ? ": with e = 1 almost no friction acts (omega' below 0.6 rad/s at every angle)"
                                      : ": the friction here comes from the tangential dashpot alone (e < 1)";
  if (run.settings.onestep)
    for (const char* metric : {"e_t", "omega_out"}) note(m, metric, kOneStepNoMemory + consequence);
}

void sliding_metrics(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m) {
  const double stop = number(t, row, "t_stop_s");
  if (stop == kDidNotStop) {
    m.values["distance"] = number(t, row, "dist_final_m");
    note(m, "distance", fmt::format("did not stop: distance at the end of the recorded run (dist_final_m), still "
                                    "moving at {} m/s", cell(t, row, "final_vx")));
  } else {
    m.values["distance"] = number(t, row, "dist_at_stop_m");
  }
  stop_value(m, "stop_time", stop, "");
  if (run.settings.shape == "box" && !run.settings.onestep)
    for (const char* metric : {"distance", "stop_time"})
      note(m, metric, "MultiStep: the box's four corner contacts appear to share one tangential history slot, "
                      "so the box overshoots 2.548 m or never stops (physics.md sec. 9)");
  if (run.settings.shape == "sphere_norot")
    note(m, "distance", "a sphere with its rotation locked: one contact point, no corner history");
}

void rolling_metrics(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m) {
  m.values["slip_end_time"] = number(t, row, "t_slip_end_s");
  m.values["slip_end_speed"] = number(t, row, "v_slip_end");
  std::string why;
  if (run.backend == "seq")
    why = "the sequential ChSystemSMC applied no rolling resistance in this run (Hooke and Hertz alike)";
  else if (run.settings.onestep && run.model == NormalModel::hooke)
    why = kOneStepNoGate;
  if (!why.empty()) why += fmt::format("; at 2 s it still rolls at {} m/s", cell(t, row, "vx_at_2s"));
  const double stop = number(t, row, "t_stop_s");
  stop_value(m, "stop_time", stop, why);
  stop_value(m, "stop_distance", number(t, row, "dist_stop_m"), why);
  if (run.settings.onestep && run.backend == "mc" && run.model != NormalModel::hooke)
    for (const char* metric : {"slip_end_time", "slip_end_speed"})
      note(m, metric, std::string(kOneStepNoMemory) + ": the contact slips until nearly the stop");
  if (!why.empty()) note(m, "slip_end_speed", "no rolling torque acted: 5/7 v0 is the free-rolling speed");
  if (t.file_name == "t6_mc_v2.csv")
    for (const char* metric : {"slip_end_time", "slip_end_speed"})
      note(m, metric, "t6_mc_v2.csv is not described in data/README.md; it differs from t6_mc.csv only in the "
                      "slip-end columns (t_slip_end_s, v_slip_end), which suggests another slip-end criterion");
}

void spinning_metrics(const CsvTable& t, const CsvRow& row, const RecordedRun& run, RecordedMetrics& m) {
  const double torque = number(t, row, "torque_meas_Nm");
  m.values["spin_torque_mean"] = std::abs(torque);
  m.values["static_overlap"] = number(t, row, "overlap_m");
  note(m, "spin_torque_mean", fmt::format("|torque_meas_Nm| (recorded {} N m, signed about the axis)", cell(t, row, "torque_meas_Nm")));
  std::string why;
  if (torque == 0.0) {
    why = run.backend == "seq" ? "the sequential ChSystemSMC applied no spinning torque in this run (Hertz too)"
                               : kOneStepNoGate;
    note(m, "spin_torque_mean", why);
  } else {
    const std::string radius = fmt::format(
        "Chrono's contact radius treats the plate as a sphere whose radius is the distance from the plate box's "
        "centre to the contact: r_c = {} m on this {} m thick plate, against the flat-plate {} m "
        "(flat-plate torque {} N m)", cell(t, row, "rc_chrono_m"), run.settings.plate_thickness,
        cell(t, row, "rc_flat_m"), cell(t, row, "torque_flat_Nm"));
    note(m, "spin_torque_mean", radius);
    note(m, "spin_stop_time", radius);
  }
  stop_value(m, "spin_stop_time", number(t, row, "t_stop_s"), why);
}

std::vector<std::string> required_columns(const RecordedTest& test) {
  std::vector<std::string> columns = {"backend", "model", "mode", "e_in"};
  columns.insert(columns.end(), test.columns.begin(), test.columns.end());
  return columns;
}

RecordedMetrics map_metrics(const CsvTable& table, const CsvRow& row, const RecordedRun& run) {
  RecordedMetrics m;
  if (run.test->metrics != nullptr) run.test->metrics(table, row, run, m);
  return m;
}

}  // namespace demcheck::chrono
