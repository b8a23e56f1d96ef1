// Test 7, spinning. A sphere released 0.1 mm above the plate settles under gravity, then is spun
// at 1 rad/s about the plate normal, spinning friction mu_t = 0.2, e = 0: a constant torque
// mu_t r_c m g stops it at I w0 / torque. The overlap and the torque are taken 0.1 s after the
// spin-up (Flores is still creeping into its static overlap then).
// Two contact radii are reported at the static overlap d: the flat-plate one,
// r_c = sqrt(2 r d - d^2), and the one Chrono's multicore spinning torque uses, the radius of the
// circle where the sphere meets a sphere around the plate box's centre through the contact point
// (radius T/2 for a sphere above the centre of a plate of thickness T).
#include <cmath>

#include "common.h"
#include "tests.h"

namespace smc_driver {

namespace {

constexpr double kFriction = 0.3;
constexpr double kSpinningFriction = 0.2;
constexpr double kSpin = 1.0;            // [rad/s] about y
constexpr double kDropGap = 1e-4;        // initial gap above the plate [m]
constexpr double kSettleTime = 0.5;      // under gravity before the spin-up [s]
constexpr double kDuration = 4.0;        // after the spin-up [s]
constexpr double kSampleTime = 0.1;      // overlap and torque taken this long after the spin-up [s]
constexpr double kTorqueWindow = 0.02;   // torque = I dw/dt over this window centred on kSampleTime [s]
constexpr double kStopSpin = 1e-4;       // "stopped" below this spin [rad/s]

const char* kHeader =
    "t7,backend,model,mode,e_in,plateT,overlap_m,rc_flat_m,rc_chrono_m,torque_meas_Nm,torque_flat_Nm,"
    "torque_chronoRc_Nm,t_stop_s,t_stop_from_torque_s,w_at_end";

// Radius of the circle in which spheres of radii r1 and r2 whose surfaces overlap by d intersect
// (Chrono's multicore spinning contact radius).
double intersection_radius(double r1, double r2, double d) {
    const double xc = (r1 * r1 - r2 * r2) / (2 * (r1 + r2 - d)) + 0.5 * (r1 + r2 - d);
    const double rc2 = r1 * r1 - xc * xc;
    return rc2 > 0 ? std::sqrt(rc2) : 0.0;
}

void run_file(const std::string& dir, const std::string& name, Backend backend, double thickness,
              const std::vector<Model>& models, const std::vector<Mode>& modes) {
    CsvWriter csv(dir, name, kHeader);
    const double e = 0;
    const double inertia = 0.4 * kMass * kRadius * kRadius;

    for (Model model : models) {
        for (Mode mode : modes) {
            progress(csv.path(), std::string(model_name(model)) + " " + mode_name(mode) + " plate " + fmt("%g", thickness));
            auto sys = make_system({backend, model, mode, 1.0});
            sys->SetGravitationalAcceleration(ChVector3d(0, -kGravity, 0));
            Surface s;
            s.restitution = float(e);
            s.friction = float(kFriction);
            s.spinning = float(kSpinningFriction);
            auto mat = make_material(s);

            add_plate(*sys, mat, thickness, 0.0);
            auto ball = add_sphere(*sys, mat, ChVector3d(0, kRadius + kDropGap, 0));

            const long settle = steps_in(kSettleTime);
            for (long n = 0; n < settle; n++)
                sys->DoStepDynamics(kStep);
            ball->SetAngVelParent(ChVector3d(0, kSpin, 0));

            const long total = steps_in(kDuration);
            const long sample = steps_in(kSampleTime);
            const long w_from = steps_in(kSampleTime - kTorqueWindow / 2);
            const long w_to = steps_in(kSampleTime + kTorqueWindow / 2);
            double overlap = 0, w_a = kSpin, w_b = kSpin, t_stop = -1;
            for (long n = 1; n <= total; n++) {
                sys->DoStepDynamics(kStep);
                const double w = ball->GetAngVelParent().y();
                if (n == sample)
                    overlap = kRadius - ball->GetPos().y();
                if (n == w_from)
                    w_a = w;
                if (n == w_to)
                    w_b = w;
                if (t_stop < 0 && std::abs(w) < kStopSpin)
                    t_stop = n * kStep;
            }

            const double torque = inertia * (w_b - w_a) / ((w_to - w_from) * kStep);
            const double weight = kMass * kGravity;
            const double rc_flat = std::sqrt(2 * kRadius * overlap - overlap * overlap);
            const double rc_chrono = intersection_radius(kRadius, thickness / 2, overlap);
            const double t_from_torque = torque != 0 ? inertia * kSpin / std::abs(torque) : -1.0;
            csv.row({"t7", backend_name(backend), model_name(model), mode_name(mode), fmt("%g", e), fmt("%g", thickness),
                     fmt("%.5e", overlap), fmt("%.5f", rc_flat), fmt("%.5f", rc_chrono), fmt("%.5f", torque),
                     fmt("%.5f", kSpinningFriction * rc_flat * weight), fmt("%.5f", kSpinningFriction * rc_chrono * weight),
                     fmt("%.4f", t_stop), fmt("%.4f", t_from_torque), fmt("%.3e", ball->GetAngVelParent().Length())});
        }
    }
}

}  // namespace

void run_test7_spinning(const std::string& dir) {
    run_file(dir, "t7_mc_T1.csv", Backend::Multicore, 1.0, all_models(), all_modes());
    run_file(dir, "t7_mc_T100.csv", Backend::Multicore, 100.0, all_models(), all_modes());
    run_file(dir, "t7_seq.csv", Backend::Sequential, 1.0, {ChSystemSMC::Hooke, ChSystemSMC::Hertz}, {ChSystemSMC::OneStep});
}

}  // namespace smc_driver
