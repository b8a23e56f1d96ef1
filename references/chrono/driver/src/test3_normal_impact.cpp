// Test 3, normal impact. Two spheres 2 mm apart approach head-on at +-1 m/s without gravity;
// the output restitution is the relative normal speed after the run over the one before.
// Characteristic velocity of the Hooke stiffness: the 2 m/s impact speed.
#include <algorithm>
#include <cmath>

#include "common.h"
#include "tests.h"

namespace smc_driver {

namespace {

constexpr double kSpeed = 1.0;      // each sphere [m/s]
constexpr double kGap = 0.002;      // initial surface gap [m]
constexpr double kDuration = 0.2;   // [s]
constexpr double kCharVel = 2.0;    // [m/s]
const double kRestitutions[] = {0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0};

void run_backend(const std::string& dir, Backend backend) {
    CsvWriter csv(dir, std::string("t3_") + backend_name(backend) + ".csv",
                  "t3,backend,model,mode,e_in,e_out,t_contact_s,max_overlap_m,contacts_at_end,gap_at_end_m");

    for (Model model : all_models()) {
        for (Mode mode : all_modes()) {
            for (double e : kRestitutions) {
                progress(csv.path(), std::string(model_name(model)) + " " + mode_name(mode) + " e " + fmt("%g", e));
                auto sys = make_system({backend, model, mode, kCharVel});
                Surface s;
                s.restitution = float(e);
                s.friction = 0.3f;
                auto mat = make_material(s);

                const double x0 = kRadius + kGap / 2;
                auto left = add_sphere(*sys, mat, ChVector3d(-x0, 0, 0), ChVector3d(kSpeed, 0, 0));
                auto right = add_sphere(*sys, mat, ChVector3d(x0, 0, 0), ChVector3d(-kSpeed, 0, 0));

                // Contact is the interval of steps with a positive overlap; t_contact runs to the
                // end of the run if the spheres are still touching then.
                const long total = steps_in(kDuration);
                long first = -1, last = -1;
                double max_overlap = 0;
                for (long n = 1; n <= total; n++) {
                    sys->DoStepDynamics(kStep);
                    const double overlap = 2 * kRadius - (right->GetPos() - left->GetPos()).Length();
                    max_overlap = std::max(max_overlap, overlap);
                    if (overlap > 0 && first < 0)
                        first = n;
                    if (overlap <= 0 && first >= 0 && last < 0)
                        last = n;
                }
                const long end = last < 0 ? total : last;
                const double t_contact = first < 0 ? 0.0 : (end - first) * kStep;

                const double v_sep = right->GetPosDt().x() - left->GetPosDt().x();
                const double e_out = v_sep / (2 * kSpeed);
                const double gap = (right->GetPos() - left->GetPos()).Length() - 2 * kRadius;
                csv.row({"t3", backend_name(backend), model_name(model), mode_name(mode), fmt("%g", e),
                         fmt("%.6f", e_out), fmt("%.5f", t_contact), fmt("%.4e", max_overlap),
                         std::to_string(sys->GetNumContacts()), fmt("%.4e", gap)});
            }
        }
    }
}

}  // namespace

void run_test3_normal_impact(const std::string& dir) {
    run_backend(dir, Backend::Multicore);
    run_backend(dir, Backend::Sequential);
}

}  // namespace smc_driver
