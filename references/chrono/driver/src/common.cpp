#include "common.h"

#include <cmath>
#include <stdexcept>

#include "chrono/collision/ChCollisionShapeBox.h"
#include "chrono/collision/ChCollisionShapeSphere.h"
#include "chrono/collision/ChCollisionSystem.h"
#include "chrono_multicore/physics/ChSystemMulticore.h"

namespace smc_driver {

using chrono::ChCollisionShapeBox;
using chrono::ChCollisionShapeSphere;
using chrono::ChCollisionSystem;
using chrono::ChSystemMulticoreSMC;

const char* backend_name(Backend b) {
    return b == Backend::Multicore ? "mc" : "seq";
}

const char* model_name(Model m) {
    switch (m) {
        case ChSystemSMC::Hooke:
            return "Hooke";
        case ChSystemSMC::Hertz:
            return "Hertz";
        case ChSystemSMC::Flores:
            return "Flores";
        case ChSystemSMC::PlainCoulomb:
            return "PlainCoulomb";
    }
    return "?";
}

const char* mode_name(Mode m) {
    switch (m) {
        case ChSystemSMC::OneStep:
            return "OneStep";
        case ChSystemSMC::MultiStep:
            return "MultiStep";
        case ChSystemSMC::None:
            return "None";
    }
    return "?";
}

const std::vector<Model>& all_models() {
    static const std::vector<Model> models = {ChSystemSMC::Hooke, ChSystemSMC::Hertz, ChSystemSMC::Flores};
    return models;
}

const std::vector<Mode>& all_modes() {
    static const std::vector<Mode> modes = {ChSystemSMC::OneStep, ChSystemSMC::MultiStep};
    return modes;
}

std::unique_ptr<ChSystem> make_system(const RunConfig& cfg) {
    if (cfg.backend == Backend::Multicore) {
        auto sys = std::make_unique<ChSystemMulticoreSMC>();
        sys->SetCollisionSystemType(ChCollisionSystem::Type::MULTICORE);
        auto& smc = sys->GetSettings()->solver;
        smc.contact_force_model = cfg.model;
        smc.tangential_displ_mode = cfg.mode;
        smc.adhesion_force_model = ChSystemSMC::AdhesionForceModel::Constant;
        smc.use_material_properties = true;
        smc.characteristic_vel = cfg.char_vel;
        sys->SetGravitationalAcceleration(ChVector3d(0, 0, 0));
        sys->SetNumThreads(1);
        return sys;
    }

    auto sys = std::make_unique<ChSystemSMC>();
    sys->SetCollisionSystemType(ChCollisionSystem::Type::BULLET);
    sys->SetContactForceModel(cfg.model);
    sys->SetTangentialDisplacementModel(cfg.mode);
    sys->SetAdhesionForceModel(ChSystemSMC::AdhesionForceModel::Constant);
    sys->UseMaterialProperties(true);
    sys->SetCharacteristicImpactVelocity(cfg.char_vel);
    sys->SetGravitationalAcceleration(ChVector3d(0, 0, 0));
    sys->SetNumThreads(1);
    return sys;
}

std::shared_ptr<ChContactMaterialSMC> make_material(const Surface& s) {
    auto mat = chrono_types::make_shared<ChContactMaterialSMC>();
    mat->SetYoungModulus(kYoung);
    mat->SetPoissonRatio(kPoisson);
    mat->SetRestitution(s.restitution);
    mat->SetStaticFriction(s.friction);
    mat->SetSlidingFriction(s.friction);
    mat->SetRollingFriction(s.rolling);
    mat->SetSpinningFriction(s.spinning);
    mat->SetAdhesion(s.adhesion);
    mat->SetAdhesionMultDMT(0);
    mat->SetAdhesionSPerko(0);
    return mat;
}

std::shared_ptr<ChBody> add_sphere(ChSystem& sys,
                                   std::shared_ptr<ChContactMaterialSMC> mat,
                                   const ChVector3d& pos,
                                   const ChVector3d& vel) {
    const double i = 0.4 * kMass * kRadius * kRadius;
    return add_sphere(sys, mat, pos, vel, ChVector3d(i, i, i));
}

std::shared_ptr<ChBody> add_sphere(ChSystem& sys,
                                   std::shared_ptr<ChContactMaterialSMC> mat,
                                   const ChVector3d& pos,
                                   const ChVector3d& vel,
                                   const ChVector3d& inertia) {
    auto body = chrono_types::make_shared<ChBody>();
    body->SetMass(kMass);
    body->SetInertiaXX(inertia);
    body->SetPos(pos);
    body->SetRot(chrono::QUNIT);
    body->SetPosDt(vel);
    body->SetAngVelParent(ChVector3d(0, 0, 0));
    body->SetFixed(false);
    body->AddCollisionShape(chrono_types::make_shared<ChCollisionShapeSphere>(mat, kRadius));
    body->EnableCollision(true);
    sys.AddBody(body);
    return body;
}

std::shared_ptr<ChBody> add_box(ChSystem& sys,
                                std::shared_ptr<ChContactMaterialSMC> mat,
                                const ChVector3d& size,
                                double mass,
                                const ChVector3d& pos,
                                bool fixed) {
    const double x2 = size.x() * size.x(), y2 = size.y() * size.y(), z2 = size.z() * size.z();
    auto body = chrono_types::make_shared<ChBody>();
    body->SetMass(mass);
    body->SetInertiaXX(ChVector3d(mass * (y2 + z2) / 12, mass * (x2 + z2) / 12, mass * (x2 + y2) / 12));
    body->SetPos(pos);
    body->SetRot(chrono::QUNIT);
    body->SetPosDt(ChVector3d(0, 0, 0));
    body->SetAngVelParent(ChVector3d(0, 0, 0));
    body->SetFixed(fixed);
    body->AddCollisionShape(chrono_types::make_shared<ChCollisionShapeBox>(mat, size));
    body->EnableCollision(true);
    sys.AddBody(body);
    return body;
}

std::shared_ptr<ChBody> add_plate(ChSystem& sys,
                                  std::shared_ptr<ChContactMaterialSMC> mat,
                                  double thickness,
                                  double face_y,
                                  bool below_face) {
    const double centre_y = below_face ? face_y + thickness / 2 : face_y - thickness / 2;
    return add_box(sys, mat, ChVector3d(kPlateWidth, thickness, kPlateWidth), kPlateMass,
                   ChVector3d(0, centre_y, 0), true);
}

double kinetic_energy(ChBody& body) {
    const ChVector3d v = body.GetPosDt();
    const ChVector3d w = body.GetAngVelLocal();
    const ChVector3d i = body.GetInertiaXX();
    return 0.5 * body.GetMass() * v.Dot(v) +
           0.5 * (i.x() * w.x() * w.x() + i.y() * w.y() * w.y() + i.z() * w.z() * w.z());
}

double rotation_angle(ChBody& body) {
    const auto& q = body.GetRot();
    const double s = std::sqrt(q.e1() * q.e1() + q.e2() * q.e2() + q.e3() * q.e3());
    return 2 * std::atan2(s, std::abs(q.e0()));
}

long steps_in(double seconds) {
    return std::lround(seconds / kStep);
}

std::string fmt(const char* format, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, value);
    std::string s(buf);
    // "-0.00000" and the like: a value that rounds to zero is written without its sign.
    if (!s.empty() && s[0] == '-' && s.find_first_of("123456789") == std::string::npos)
        s.erase(0, 1);
    return s;
}

CsvWriter::CsvWriter(const std::string& dir, const std::string& name, const std::string& header)
    : m_path(dir + "/" + name), m_file(std::fopen(m_path.c_str(), "w")) {
    if (!m_file)
        throw std::runtime_error("cannot write " + m_path);
    std::fprintf(m_file, "%s\n", header.c_str());
}

CsvWriter::~CsvWriter() {
    if (m_file)
        std::fclose(m_file);
}

void CsvWriter::row(const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size(); i++)
        std::fprintf(m_file, i ? ",%s" : "%s", cells[i].c_str());
    std::fprintf(m_file, "\n");
    std::fflush(m_file);
}

void progress(const std::string& file, const std::string& label) {
    std::fprintf(stderr, "%s: %s\n", file.c_str(), label.c_str());
}

}  // namespace smc_driver
