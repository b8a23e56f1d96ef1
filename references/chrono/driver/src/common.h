// Shared set-up of the two-body tests: the contact system (sequential ChSystemSMC or
// ChSystemMulticoreSMC), the material, the bodies, and the CSV output.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "chrono/physics/ChBody.h"
#include "chrono/physics/ChContactMaterialSMC.h"
#include "chrono/physics/ChSystemSMC.h"

namespace smc_driver {

using chrono::ChBody;
using chrono::ChContactMaterialSMC;
using chrono::ChSystem;
using chrono::ChSystemSMC;
using chrono::ChVector3d;
using Model = ChSystemSMC::ContactForceModel;
using Mode = ChSystemSMC::TangentialDisplacementModel;

// Common parameters of the seven tests (Sunday et al. 2020, two-body parameter table).
constexpr double kRadius = 0.5;       // sphere radius [m] (diameter 1 m)
constexpr double kMass = 1.0;         // sphere and box mass [kg]
constexpr float kYoung = 0.5e6f;      // Young's modulus [Pa]
constexpr float kPoisson = 0.3f;      // Poisson ratio
constexpr double kStep = 1e-5;        // time step [s]
constexpr double kGravity = 9.81;     // [m/s^2], tests 5-7
constexpr double kPlateWidth = 40.0;  // plate: a fixed 40 x T x 40 m box
constexpr double kPlateMass = 1e9;    // Chrono's effective mass uses the fixed body's mass

enum class Backend { Multicore, Sequential };

const char* backend_name(Backend b);  // "mc" or "seq"
const char* model_name(Model m);      // "Hooke", "Hertz", "Flores"
const char* mode_name(Mode m);        // "OneStep", "MultiStep"

// Normal force models and tangential displacement modes, in the order of the rows.
const std::vector<Model>& all_models();
const std::vector<Mode>& all_modes();

struct RunConfig {
    Backend backend;
    Model model;
    Mode mode;
    double char_vel = 1.0;  // characteristic impact velocity of the Hooke stiffness [m/s]
};

// A contact system with the force model, tangential mode and characteristic velocity of `cfg`,
// stiffness and damping derived from the material properties, constant adhesion, no gravity,
// one thread. Bodies must be added after this call (the multicore MultiStep history is sized
// when a body is added).
std::unique_ptr<ChSystem> make_system(const RunConfig& cfg);

struct Surface {
    float restitution = 0;
    float friction = 0;  // static = sliding
    float rolling = 0;
    float spinning = 0;
    float adhesion = 0;  // constant adhesion force [N]
};

// E = 0.5 MPa, nu = 0.3, and the coefficients of `s`.
std::shared_ptr<ChContactMaterialSMC> make_material(const Surface& s);

// A free sphere of radius kRadius and mass kMass (inertia 2/5 m r^2 unless given).
std::shared_ptr<ChBody> add_sphere(ChSystem& sys,
                                   std::shared_ptr<ChContactMaterialSMC> mat,
                                   const ChVector3d& pos,
                                   const ChVector3d& vel = ChVector3d(0, 0, 0));
std::shared_ptr<ChBody> add_sphere(ChSystem& sys,
                                   std::shared_ptr<ChContactMaterialSMC> mat,
                                   const ChVector3d& pos,
                                   const ChVector3d& vel,
                                   const ChVector3d& inertia);

// A box of full edge lengths `size` (inertia of a uniform box).
std::shared_ptr<ChBody> add_box(ChSystem& sys,
                                std::shared_ptr<ChContactMaterialSMC> mat,
                                const ChVector3d& size,
                                double mass,
                                const ChVector3d& pos,
                                bool fixed);

// The plate: a fixed 40 x thickness x 40 m box of mass kPlateMass, normal along y. With
// `below_face = false` its upper face lies at y = face_y (bodies rest on it); with
// `below_face = true` its lower face lies at y = face_y (a body hangs under it).
std::shared_ptr<ChBody> add_plate(ChSystem& sys,
                                  std::shared_ptr<ChContactMaterialSMC> mat,
                                  double thickness,
                                  double face_y,
                                  bool below_face = false);

// Translational plus rotational kinetic energy.
double kinetic_energy(ChBody& body);

// Magnitude of the body's rotation from its initial (identity) orientation [rad].
double rotation_angle(ChBody& body);

// Number of steps of kStep in `seconds`.
long steps_in(double seconds);

// printf-style formatting of one number; a negative zero is written as zero.
std::string fmt(const char* format, double value);

// One CSV file: the header line, then one line per row.
class CsvWriter {
  public:
    CsvWriter(const std::string& dir, const std::string& name, const std::string& header);
    ~CsvWriter();
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;
    void row(const std::vector<std::string>& cells);
    const std::string& path() const { return m_path; }

  private:
    std::string m_path;
    std::FILE* m_file;
};

// Prints "<file>: <label>" on stderr so that long runs show progress.
void progress(const std::string& file, const std::string& label);

}  // namespace smc_driver
