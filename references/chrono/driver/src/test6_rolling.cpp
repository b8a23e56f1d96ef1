// Test 6, rolling. A sphere released 0.1 mm above the plate settles under gravity, then is
// pushed at 1 m/s without spin, mu = 0.3,
// rolling friction mu_r = 0.2, e = 0: it slides until the contact point is at rest, then rolls
// against the rolling-friction torque mu_r r m g and stops. Rigid-body closed form with
// I = 2/5 m r^2: while sliding dv/dt = -mu g and r dw/dt = (mu - mu_r) m g r^2 / I; while
// rolling the deceleration is mu_r g / (1 + I / (m r^2)).
// The end of slip is reported with two tolerances on the contact point's speed: 1e-3 m/s
// (t6_mc.csv, t6_seq.csv) and 1e-4 m/s (t6_mc_v2.csv, from the same runs).
#include <cmath>

#include "common.h"
#include "tests.h"

namespace smc_driver {

namespace {

constexpr double kFriction = 0.3;
constexpr double kRollingFriction = 0.2;
constexpr double kLaunchSpeed = 1.0;  // [m/s]
constexpr double kDropGap = 1e-4;     // initial gap above the plate [m]
constexpr double kSettleTime = 0.5;   // under gravity before the launch [s]
constexpr double kDuration = 2.0;     // after the launch [s]
constexpr double kStopSpeed = 1e-4;   // "stopped" below this speed [m/s]
const double kSlipTolerance[2] = {1e-3, 1e-4};  // contact point speed [m/s]: file, _v2 file

const char* kHeader =
    "t6,backend,model,mode,e_in,mu_r,t_slip_end_s,v_slip_end,t_stop_s,dist_stop_m,vx_at_2s,dist_at_2s,t_slip_an,"
    "v_slip_an,t_stop_an,dist_an";

struct ClosedForm {
    double t_slip, v_slip, t_stop, dist;
};

ClosedForm closed_form() {
    const double inertia = 0.4 * kMass * kRadius * kRadius;
    const double slide_decel = kFriction * kGravity;
    const double spin_up = (kFriction - kRollingFriction) * kMass * kGravity * kRadius * kRadius / inertia;
    const double roll_decel = kRollingFriction * kGravity / (1 + inertia / (kMass * kRadius * kRadius));
    ClosedForm c;
    c.t_slip = kLaunchSpeed / (slide_decel + spin_up);
    c.v_slip = kLaunchSpeed - slide_decel * c.t_slip;
    c.t_stop = c.t_slip + c.v_slip / roll_decel;
    c.dist = kLaunchSpeed * c.t_slip - 0.5 * slide_decel * c.t_slip * c.t_slip + c.v_slip * c.v_slip / (2 * roll_decel);
    return c;
}

void run_backend(const std::string& dir, Backend backend, const std::vector<Model>& models,
                 const std::vector<Mode>& modes) {
    const bool with_v2 = backend == Backend::Multicore;
    CsvWriter csv(dir, std::string("t6_") + backend_name(backend) + ".csv", kHeader);
    std::unique_ptr<CsvWriter> csv_v2;
    if (with_v2)
        csv_v2 = std::make_unique<CsvWriter>(dir, std::string("t6_") + backend_name(backend) + "_v2.csv", kHeader);
    const double e = 0;
    const ClosedForm an = closed_form();

    for (Model model : models) {
        for (Mode mode : modes) {
            progress(csv.path(), std::string(model_name(model)) + " " + mode_name(mode));
            auto sys = make_system({backend, model, mode, 1.0});
            sys->SetGravitationalAcceleration(ChVector3d(0, -kGravity, 0));
            Surface s;
            s.restitution = float(e);
            s.friction = float(kFriction);
            s.rolling = float(kRollingFriction);
            auto mat = make_material(s);

            add_plate(*sys, mat, 1.0, 0.0);
            auto ball = add_sphere(*sys, mat, ChVector3d(0, kRadius + kDropGap, 0));

            const long settle = steps_in(kSettleTime);
            for (long n = 0; n < settle; n++)
                sys->DoStepDynamics(kStep);

            const double x0 = ball->GetPos().x();
            ball->SetPosDt(ChVector3d(kLaunchSpeed, 0, 0));
            ball->SetAngVelParent(ChVector3d(0, 0, 0));

            const long total = steps_in(kDuration);
            double t_slip[2] = {-1, -1}, v_slip[2] = {-1, -1};
            double t_stop = -1, dist_stop = -1;
            for (long n = 1; n <= total; n++) {
                sys->DoStepDynamics(kStep);
                // Velocity of the material point at the bottom of the sphere.
                const ChVector3d v = ball->GetPosDt();
                const ChVector3d vc = v + ball->GetAngVelParent().Cross(ChVector3d(0, -kRadius, 0));
                const double slip = std::sqrt(vc.x() * vc.x() + vc.z() * vc.z());
                for (int k = 0; k < 2; k++) {
                    if (t_slip[k] < 0 && slip < kSlipTolerance[k]) {
                        t_slip[k] = n * kStep;
                        v_slip[k] = v.x();
                    }
                }
                if (t_stop < 0 && std::abs(v.x()) < kStopSpeed) {
                    t_stop = n * kStep;
                    dist_stop = ball->GetPos().x() - x0;
                }
            }

            for (int k = 0; k < (with_v2 ? 2 : 1); k++) {
                CsvWriter& out = k == 0 ? csv : *csv_v2;
                out.row({"t6", backend_name(backend), model_name(model), mode_name(mode), fmt("%g", e),
                         fmt("%g", kRollingFriction), fmt("%.5f", t_slip[k]), fmt("%.5f", v_slip[k]),
                         fmt("%.5f", t_stop), fmt("%.5f", dist_stop), fmt("%.5f", ball->GetPosDt().x()),
                         fmt("%.5f", ball->GetPos().x() - x0), fmt("%.5f", an.t_slip), fmt("%.5f", an.v_slip),
                         fmt("%.5f", an.t_stop), fmt("%.5f", an.dist)});
            }
        }
    }
}

}  // namespace

void run_test6_rolling(const std::string& dir) {
    run_backend(dir, Backend::Multicore, all_models(), all_modes());
    run_backend(dir, Backend::Sequential, {ChSystemSMC::Hooke, ChSystemSMC::Hertz}, {ChSystemSMC::OneStep});
}

}  // namespace smc_driver
