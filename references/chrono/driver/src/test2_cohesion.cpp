// Test 2, cohesion. A sphere starts 0.1 mm into the underside of the fixed plate, at rest and
// without gravity; the constant adhesion force (10 N) pulls it in until the elastic force
// balances it. Then gravity is switched on with m g = pull and the sphere either stays attached
// (adhesion > pull) or falls away (pull > adhesion). The multicore code only.
#include "common.h"
#include "tests.h"

namespace smc_driver {

namespace {

constexpr double kAdhesion = 10.0;       // constant adhesion force [N]
constexpr double kInitialOverlap = 1e-4;  // [m]
constexpr double kSettleTime = 0.5;       // no gravity [s]
constexpr double kPullTime = 1.0;         // gravity on [s]
const double kPulls[] = {8.0, 9.9, 10.0, 10.1, 12.0};  // m g [N]

}  // namespace

void run_test2_cohesion(const std::string& dir) {
    CsvWriter csv(dir, "t2_mc.csv",
                  "t2,backend,model,mode,e_in,adhesion_N,pull_N,overlap_after_settle_m,final_overlap_m,final_vy,"
                  "contacts_at_end,result");
    const double e = 0;

    for (Model model : all_models()) {
        for (Mode mode : all_modes()) {
            for (double pull : kPulls) {
                progress(csv.path(), std::string(model_name(model)) + " " + mode_name(mode) + " pull " + fmt("%g", pull));
                auto sys = make_system({Backend::Multicore, model, mode, 1.0});
                Surface s;
                s.restitution = float(e);
                s.friction = 0.3f;
                s.adhesion = float(kAdhesion);
                auto mat = make_material(s);

                // Plate above (lower face at y = 0), sphere below it.
                add_plate(*sys, mat, 1.0, 0.0, true);
                auto ball = add_sphere(*sys, mat, ChVector3d(0, -(kRadius - kInitialOverlap), 0));

                const long settle = steps_in(kSettleTime);
                for (long n = 0; n < settle; n++)
                    sys->DoStepDynamics(kStep);
                const double overlap_settled = kRadius + ball->GetPos().y();

                sys->SetGravitationalAcceleration(ChVector3d(0, -pull / kMass, 0));
                const long pulled = steps_in(kPullTime);
                for (long n = 0; n < pulled; n++)
                    sys->DoStepDynamics(kStep);

                const double overlap_final = kRadius + ball->GetPos().y();
                const unsigned contacts = sys->GetNumContacts();
                csv.row({"t2", backend_name(Backend::Multicore), model_name(model), mode_name(mode), fmt("%g", e),
                         fmt("%g", kAdhesion), fmt("%g", pull), fmt("%.4e", overlap_settled), fmt("%.4e", overlap_final),
                         fmt("%.4e", ball->GetPosDt().y()), std::to_string(contacts),
                         contacts > 0 ? "held" : "separated"});
            }
        }
    }
}

}  // namespace smc_driver
