// Test 5, sliding. A 1 m cube of 1 kg released 0.1 mm above the plate (or a sphere whose
// rotation is locked by a huge inertia) settles under gravity, is launched at 5 m/s along x with
// mu = 0.5, e = 0, and slides to rest: d = v0^2 / (2 mu g), t = v0 / (mu g). The run goes on
// for 0.5 s after the stop (the box rocks back from its forward pitch) or ends 2.5 s after the
// launch if the body does not stop.
#include <algorithm>
#include <cmath>

#include "common.h"
#include "tests.h"

namespace smc_driver {

namespace {

constexpr double kFriction = 0.5;
constexpr double kLaunchSpeed = 5.0;       // [m/s]
constexpr double kDropGap = 1e-4;          // initial gap above the plate [m]
constexpr double kSettleTime = 0.5;        // under gravity before the launch [s]
constexpr double kMaxDuration = 2.5;       // after the launch, if the body does not stop [s]
constexpr double kAfterStop = 0.5;         // run on after the stop [s]
constexpr double kStopSpeed = 1e-4;        // "stopped" below this speed [m/s]
constexpr double kContactCountTime = 0.5;  // contacts counted this long after the launch [s]
constexpr double kLockedInertia = 1e12;    // [kg m^2]: a sphere that does not rotate

enum class Shape { Box, SphereNoRotation };

void run_file(const std::string& dir, const std::string& name, Backend backend, Shape shape,
              const std::vector<Model>& models, const std::vector<Mode>& modes) {
    CsvWriter csv(dir, name,
                  "t5,backend,model,mode,shape,e_in,settle_KE,t_stop_s,dist_at_stop_m,dist_final_m,dist_an_m,t_an_s,"
                  "ncontacts_sliding,max_pitch_rad,final_vx");
    const double e = 0;
    const char* shape_name = shape == Shape::Box ? "box" : "sphere_norot";

    for (Model model : models) {
        for (Mode mode : modes) {
            progress(csv.path(), std::string(model_name(model)) + " " + mode_name(mode) + " " + shape_name);
            auto sys = make_system({backend, model, mode, 1.0});
            sys->SetGravitationalAcceleration(ChVector3d(0, -kGravity, 0));
            Surface s;
            s.restitution = float(e);
            s.friction = float(kFriction);
            auto mat = make_material(s);

            add_plate(*sys, mat, 1.0, 0.0);
            std::shared_ptr<ChBody> body;
            if (shape == Shape::Box) {
                body = add_box(*sys, mat, ChVector3d(1, 1, 1), kMass, ChVector3d(0, 0.5 + kDropGap, 0), false);
            } else {
                body = add_sphere(*sys, mat, ChVector3d(0, kRadius + kDropGap, 0), ChVector3d(0, 0, 0),
                                  ChVector3d(kLockedInertia, kLockedInertia, kLockedInertia));
            }

            const long settle = steps_in(kSettleTime);
            for (long n = 0; n < settle; n++)
                sys->DoStepDynamics(kStep);
            const double settle_ke = kinetic_energy(*body);

            const double x0 = body->GetPos().x();
            body->SetPosDt(ChVector3d(kLaunchSpeed, 0, 0));

            long total = steps_in(kMaxDuration);
            const long count_at = steps_in(kContactCountTime);
            double t_stop = -1, dist_stop = -1, max_pitch = 0;
            unsigned contacts = 0;
            for (long n = 1; n <= total; n++) {
                sys->DoStepDynamics(kStep);
                max_pitch = std::max(max_pitch, rotation_angle(*body));
                if (n == count_at)
                    contacts = sys->GetNumContacts();
                if (t_stop < 0 && std::abs(body->GetPosDt().x()) < kStopSpeed) {
                    t_stop = n * kStep;
                    dist_stop = body->GetPos().x() - x0;
                    total = n + steps_in(kAfterStop);
                }
            }

            const double mu_g = kFriction * kGravity;
            csv.row({"t5", backend_name(backend), model_name(model), mode_name(mode), shape_name, fmt("%g", e),
                     fmt("%.3e", settle_ke), fmt("%.5f", t_stop), fmt("%.5f", dist_stop),
                     fmt("%.5f", body->GetPos().x() - x0), fmt("%.5f", kLaunchSpeed * kLaunchSpeed / (2 * mu_g)),
                     fmt("%.5f", kLaunchSpeed / mu_g), std::to_string(contacts), fmt("%.3e", max_pitch),
                     fmt("%.3e", body->GetPosDt().x())});
        }
    }
}

}  // namespace

void run_test5_sliding(const std::string& dir) {
    run_file(dir, "t5_mc.csv", Backend::Multicore, Shape::Box, all_models(), all_modes());
    run_file(dir, "t5_mc_sphere_norot.csv", Backend::Multicore, Shape::SphereNoRotation, all_models(), all_modes());
    run_file(dir, "t5_seq.csv", Backend::Sequential, Shape::Box, {ChSystemSMC::Hooke, ChSystemSMC::Hertz},
             {ChSystemSMC::OneStep});
}

}  // namespace smc_driver
