// Test 4, oblique impact. A non-rotating sphere hits the plate with normal speed 1 m/s at an
// angle phi from the normal (tangential speed v_n tan phi), mu = 0.3, no gravity. Reported: the
// tangential and normal restitution of the centre's velocity, the spin after the impact and the
// contact duration, beside the rigid-body closed forms (sticking: omega' = 5 v_t / (7 r),
// e_t = 5/7; sliding throughout: omega' = 5/2 mu (1 + e) v_n / r, e_t = 1 - mu (1 + e) v_n / v_t).
#include <algorithm>
#include <cmath>

#include "common.h"
#include "tests.h"

namespace smc_driver {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNormalSpeed = 1.0;  // [m/s]
constexpr double kFriction = 0.3;
constexpr double kGap = 0.005;        // initial gap above the plate [m]
constexpr double kDuration = 0.05;    // [s]
const double kAngles[] = {10, 30, 50, 60, 62, 64, 65, 66, 70, 80, 88};  // [deg]

void run_file(const std::string& dir, const std::string& name, Backend backend, double e) {
    CsvWriter csv(dir, name, "t4,backend,model,mode,e_in,phi_deg,vt_in,vt_out,e_t,omega_out,e_n,t_contact_s,omega_an,e_t_an");

    for (Model model : all_models()) {
        for (Mode mode : all_modes()) {
            for (double phi : kAngles) {
                progress(csv.path(), std::string(model_name(model)) + " " + mode_name(mode) + " phi " + fmt("%g", phi));
                auto sys = make_system({backend, model, mode, 1.0});
                Surface s;
                s.restitution = float(e);
                s.friction = float(kFriction);
                auto mat = make_material(s);

                const double vt_in = kNormalSpeed * std::tan(phi * kPi / 180);
                add_plate(*sys, mat, 1.0, 0.0);
                auto ball = add_sphere(*sys, mat, ChVector3d(0, kRadius + kGap, 0), ChVector3d(vt_in, -kNormalSpeed, 0));

                const long total = steps_in(kDuration);
                long first = -1, last = -1;
                for (long n = 1; n <= total; n++) {
                    sys->DoStepDynamics(kStep);
                    const double overlap = kRadius - ball->GetPos().y();
                    if (overlap > 0 && first < 0)
                        first = n;
                    if (overlap <= 0 && first >= 0 && last < 0)
                        last = n;
                }
                const long end = last < 0 ? total : last;
                const double t_contact = first < 0 ? 0.0 : (end - first) * kStep;

                const double vt_out = ball->GetPosDt().x();
                const double vn_out = ball->GetPosDt().y();
                const double omega_out = ball->GetAngVelParent().Length();

                const double omega_an = std::min(5 * vt_in / (7 * kRadius), 2.5 * kFriction * (1 + e) * kNormalSpeed / kRadius);
                const double e_t_an = std::max(5.0 / 7.0, 1 - kFriction * (1 + e) * kNormalSpeed / vt_in);
                csv.row({"t4", backend_name(backend), model_name(model), mode_name(mode), fmt("%g", e), fmt("%g", phi),
                         fmt("%.5f", vt_in), fmt("%.5f", vt_out), fmt("%.5f", vt_out / vt_in), fmt("%.5f", omega_out),
                         fmt("%.5f", vn_out / kNormalSpeed), fmt("%.5f", t_contact), fmt("%.5f", omega_an),
                         fmt("%.5f", e_t_an)});
            }
        }
    }
}

}  // namespace

void run_test4_oblique_impact(const std::string& dir) {
    run_file(dir, "t4_mc.csv", Backend::Multicore, 1.0);
    run_file(dir, "t4_mc_e0.9.csv", Backend::Multicore, 0.9);
    run_file(dir, "t4_seq.csv", Backend::Sequential, 1.0);
}

}  // namespace smc_driver
