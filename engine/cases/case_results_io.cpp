#include "engine/cases/case_results_io.h"

#include "engine/cases/case_validation.h"
#include "engine/document/atomic_write.h"
#include "engine/document/units.h"
#include "engine/fe/so3.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace spine::engine {
namespace {

using Json = nlohmann::ordered_json;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Json vec(const Vector3d& v, double scale = 1.0) {
    return Json::array({scale * v.x(), scale * v.y(), scale * v.z()});
}

Json mat(const Matrix3d& m) {
    Json rows = Json::array();
    for (int i = 0; i < 3; ++i) {
        rows.push_back(Json::array({m(i, 0), m(i, 1), m(i, 2)}));
    }
    return rows;
}

Json endJson(const FeModel& model, const FeEnd& e) {
    const auto n = static_cast<std::size_t>(e.node);
    return Json{{"node", e.node},
                {"offset", vec(e.offset)},
                {"point", vec(model.X0[n] + model.R0[n] * e.offset)}};
}

} // namespace

bool writeCaseFile(const std::filesystem::path& p, const std::string& text, std::ostream& err) {
    std::error_code ec;
    if (p.has_parent_path()) {
        std::filesystem::create_directories(p.parent_path(), ec);
    }
    try {
        writeFileAtomically(p, text);
    } catch (const AtomicWriteError& e) {
        if (e.stage() == AtomicWriteError::Stage::Replace) {
            err << "cannot write " << p.string() << ": " << e.reason() << '\n';
        } else {
            err << "cannot write " << p.string() << '\n';
        }
        return false;
    }
    return true;
}

const char* caseAnalysisName(CaseAnalysis a) {
    switch (a) {
    case CaseAnalysis::Static:
        return "static";
    case CaseAnalysis::Implicit:
        return "dynamic implicit (HHT-alpha / Newmark)";
    case CaseAnalysis::Explicit:
        return "dynamic explicit (central-difference Newmark, lumped mass)";
    }
    return "";
}

const char* feStatusName(FeStatus s) {
    switch (s) {
    case FeStatus::Converged:
        return "converged";
    case FeStatus::NotConverged:
        return "not converged";
    case FeStatus::Diverged:
        return "diverged";
    case FeStatus::SingularTangent:
        return "singular tangent";
    case FeStatus::Cancelled:
        return "cancelled";
    }
    return "";
}

CaseOutputPaths caseOutputPaths(const SpineCase& c, const std::filesystem::path& output) {
    std::filesystem::path dir = output;
    std::string base = c.outputBasename.empty() ? std::string("case") : c.outputBasename;
    if (!output.empty() && (output.extension() == ".json" || output.extension() == ".csv")) {
        dir = output.parent_path();
        base = output.stem().string();
    }
    CaseOutputPaths p;
    p.csv = dir / (base + ".csv");
    p.json = dir / (base + ".json");
    p.discs = dir / (base + "_discs.csv");
    p.reactions = dir / (base + "_reactions.csv");
    p.sweep = dir / (base + "_sweep.csv");
    return p;
}

std::string modelToJson(const SpineFeModel& spine, const FeModel& model, const SpineCase* c) {
    const FeModelSpec& s = model.spec();
    Json j;
    j["format"] = "spinelab-fe-model";
    j["version"] = 1;
    if (c != nullptr) {
        j["case"] = c->name;
    }
    j["units"] = {{"length", "m"},    {"force", "N"},
                  {"moment", "N m"},  {"mass", "kg"},
                  {"time", "s"},      {"angle", "rad"},
                  {"modulus", "Pa"},  {"area", "m^2"},
                  {"inertia", "m^4"}, {"mass_inertia", "kg m^2"}};
    j["frame"] = "world W (ISB): X anterior, Y superior, Z right";
    j["conventions"] = {
        {"dofs", "6 per node: translations x, y, z then rotations about x, y, z (world axes); "
                 "rotations are spatial increments R <- exp([dtheta]x) R"},
        {"orientation", "3x3 rotation matrix R_WN (rows), columns = node axes in W"},
        {"offset", "attachment point in the node frame: point = position + orientation * offset "
                   "(rigid arm: the 'rigid beams' of the chapter's Fig. 8)"},
        {"beam", "2-node 3D shear-deformable (Timoshenko) beam between the attachment points, "
                 "geometrically exact corotational; local axis 1 = chord a->b, axis 2 = 'axis2', "
                 "axis 3 = 1 x 2; stiffness EA/L, GJ/L and per bending plane (E Iy about axis 2, "
                 "E Iz about axis 3) EI/(L(1+Phi)) [4+Phi, 2-Phi; 2-Phi, 4+Phi] on the end "
                 "rotations and 12EI/(L^3(1+Phi)) in shear, Phi = 12 E I/(kappa G A L^2); "
                 "kappa = 0: Euler-Bernoulli (Phi = 0)"},
        {"truss", "2-node bar between the attachment points, force = f(strain) + pretension; "
                  "tension_only: slack when shorter than rest_length; toe_strain > 0: quadratic "
                  "toe region N = EA e^2/(2 e_t) for e < e_t, then EA (e - e_t/2)"},
        {"mass", "lumped: nodes carry mass and a body-frame inertia tensor (element masses "
                 "already included)"}};
    Json nodes = Json::array();
    for (int n = 0; n < model.nodeCount(); ++n) {
        const auto i = static_cast<std::size_t>(n);
        nodes.push_back({{"id", n},
                         {"name", s.nodes[i].name},
                         {"position", vec(model.X0[i])},
                         {"orientation", mat(model.R0[i])},
                         {"mass", model.mass[i]},
                         {"inertia", mat(model.inertiaBody[i])},
                         {"rigid_body", s.nodes[i].rigidBody}});
    }
    j["nodes"] = nodes;
    Json beams = Json::array();
    for (std::size_t e = 0; e < model.beams.size(); ++e) {
        const FeBeam& b = model.beams[e];
        const FeBeamSpec& bs = s.beams[static_cast<std::size_t>(b.spec)];
        const Matrix3d T = model.R0[static_cast<std::size_t>(b.end[0].node)] * b.Q[0];
        beams.push_back({{"id", e},
                         {"name", bs.name},
                         {"a", endJson(model, b.end[0])},
                         {"b", endJson(model, b.end[1])},
                         {"length", b.section.L0},
                         {"E", bs.E},
                         {"G", bs.G},
                         {"A", bs.A},
                         {"Iy", bs.Iy},
                         {"Iz", bs.Iz},
                         {"J", bs.J},
                         {"kappa", bs.shearCoefficient},
                         {"axis1", vec(T.col(0))},
                         {"axis2", vec(T.col(1))},
                         {"axis3", vec(T.col(2))},
                         {"group", bs.group}});
    }
    j["beams"] = beams;
    Json trusses = Json::array();
    for (std::size_t e = 0; e < model.trusses.size(); ++e) {
        const FeTruss& t = model.trusses[e];
        trusses.push_back({{"id", e},
                           {"name", s.trusses[static_cast<std::size_t>(t.spec)].name},
                           {"a", endJson(model, t.end[0])},
                           {"b", endJson(model, t.end[1])},
                           {"EA", t.EA},
                           {"rest_length", t.L0},
                           {"tension_only", t.tensionOnly},
                           {"toe_strain", t.toeStrain},
                           {"pretension", t.pretension}});
    }
    j["trusses"] = trusses;
    Json groups = Json::array();
    for (std::size_t b = 0; b < spine.bodies.size(); ++b) {
        const SpineFeBody& body = spine.bodies[b];
        Json g{{"name", body.name}, {"node", body.node}};
        const Landmarks& lm = spine.landmarksWorld[b];
        Json pts = Json::object();
        static const char* const kNames[5] = {"A", "B", "C", "D", "E"};
        for (int k = 0; k < 5; ++k) {
            if (lm[k].allFinite() && lm[k].squaredNorm() > 0) {
                pts[kNames[k]] = vec(lm[k]);
            }
        }
        g["landmarks"] = pts;
        groups.push_back(g);
    }
    j["rigid_groups"] = groups;
    Json bcs = Json::array();
    for (int n = 0; n < model.nodeCount(); ++n) {
        const auto i = static_cast<std::size_t>(n);
        bool any = false;
        for (bool f : model.fixed[i]) {
            any = any || f;
        }
        if (!any) {
            continue;
        }
        Json fixed = Json::array();
        Json values = Json::array();
        for (int k = 0; k < 6; ++k) {
            fixed.push_back(model.fixed[i][static_cast<std::size_t>(k)]);
            values.push_back(model.prescribed[i][static_cast<std::size_t>(k)]);
        }
        bcs.push_back(
            {{"node", n}, {"name", s.nodes[i].name}, {"fixed", fixed}, {"values", values}});
    }
    j["boundary_conditions"] = bcs;
    Json forces = Json::array();
    for (const FeForceSpec& f : s.forces) {
        const FeEnd e{f.at.node,
                      f.at.point.allFinite()
                          ? Vector3d(model.R0[static_cast<std::size_t>(f.at.node)].transpose() *
                                     (f.at.point - model.X0[static_cast<std::size_t>(f.at.node)]))
                          : Vector3d::Zero()};
        Json fj = endJson(model, e);
        fj["force"] = vec(f.force);
        fj["follower"] = f.follower;
        forces.push_back(fj);
    }
    Json moments = Json::array();
    for (const FeMomentSpec& m : s.moments) {
        moments.push_back({{"node", m.node}, {"moment", vec(m.moment)}, {"follower", m.follower}});
    }
    j["loads"] = {{"forces", forces},
                  {"moments", moments},
                  {"gravity", vec(s.gravity)},
                  {"note", "forces/moments in W at the reference configuration; follower: fixed "
                           "in the node frame. Follower-load cables are trusses with pretension."}};
    j["damping"] = {{"rayleigh_alpha_per_s", s.rayleighAlpha}, {"rayleigh_beta_s", s.rayleighBeta}};
    j["counts"] = {{"nodes", model.nodeCount()},
                   {"free_dofs", model.freeDofCount()},
                   {"beams", model.beams.size()},
                   {"trusses", model.trusses.size()},
                   {"elements", model.beams.size() + model.trusses.size()}};
    return j.dump(1);
}

std::string resultsToJson(const SpineCase& c, const CaseOutcome& o) {
    Json j;
    j["format"] = "spinelab-results";
    j["version"] = 1;
    j["case"] = c.name;
    j["analysis"] = caseAnalysisName(c.analysis);
    j["status"] = feStatusName(o.report.status);
    j["message"] = o.report.message;
    j["iterations"] = o.report.iterations;
    if (c.analysis != CaseAnalysis::Static) {
        j["dt_s"] = o.dtUsed;
    }
    j["units"] = {{"position", "mm"}, {"angle", "deg"}, {"force", "N"},
                  {"moment", "N m"},  {"energy", "J"},  {"time", "s"}};
    j["frame"] = "world W (ISB): X anterior, Y superior, Z right";
    Json frames = Json::array();
    for (const CaseFrame& f : o.frames) {
        const SpineResults& r = f.results;
        Json fj{{"step", f.step}, {"time_s", f.time}, {"load_scale", f.loadScale}};
        Json v = Json::array();
        for (const VertebraResult& x : r.vertebrae) {
            v.push_back({{"level", x.name},
                         {"position_mm", vec(x.position, kMmPerM)},
                         {"translation_mm", vec(x.translation, kMmPerM)},
                         {"rotation_deg", vec(x.rotation, kDegPerRad)},
                         {"orientation", mat(x.orientation)}});
        }
        fj["vertebrae"] = v;
        Json d = Json::array();
        for (const DiscResult& x : r.discs) {
            d.push_back({{"disc", x.name},
                         {"axial_N", x.axialForce},
                         {"shear_anterior_N", x.shearAnterior},
                         {"shear_lateral_N", x.shearLateral},
                         {"torsion_Nm", x.torsion},
                         {"lateral_moment_Nm", x.lateralMoment},
                         {"flexion_moment_Nm", x.flexionMoment}});
        }
        fj["discs"] = d;
        Json l = Json::array();
        for (const LigamentResult& x : r.ligaments) {
            l.push_back({{"ligament", x.name}, {"tension_N", x.tension}, {"strain", x.strain}});
        }
        fj["ligaments"] = l;
        Json re = Json::array();
        for (const ReactionResult& x : r.reactions) {
            re.push_back(
                {{"node", x.node}, {"force_N", vec(x.force)}, {"moment_Nm", vec(x.moment)}});
        }
        fj["reactions"] = re;
        fj["energies_J"] = {{"strain", r.energies.strain},
                            {"spring", r.energies.spring},
                            {"external", r.energies.external},
                            {"kinetic", r.energies.kinetic}};
        frames.push_back(fj);
    }
    j["frames"] = frames;
    return j.dump(1);
}

std::string resultsToCsv(const CaseOutcome& o) {
    std::ostringstream s;
    s.precision(17);
    s << "step,time_s,load_scale,level,x_mm,y_mm,z_mm,ux_mm,uy_mm,uz_mm,rx_deg,ry_deg,rz_deg\n";
    for (const CaseFrame& f : o.frames) {
        for (const VertebraResult& v : f.results.vertebrae) {
            s << f.step << ',' << f.time << ',' << f.loadScale << ',' << v.name;
            for (const Vector3d& q :
                 {Vector3d(kMmPerM * v.position), Vector3d(kMmPerM * v.translation),
                  Vector3d(kDegPerRad * v.rotation)}) {
                s << ',' << q.x() << ',' << q.y() << ',' << q.z();
            }
            s << '\n';
        }
    }
    return s.str();
}

std::string discsToCsv(const CaseOutcome& o) {
    std::ostringstream s;
    s.precision(17);
    s << "step,time_s,load_scale,disc,axial_N,shear_anterior_N,shear_lateral_N,torsion_Nm,"
         "lateral_moment_Nm,flexion_moment_Nm\n";
    for (const CaseFrame& f : o.frames) {
        for (const DiscResult& d : f.results.discs) {
            s << f.step << ',' << f.time << ',' << f.loadScale << ',' << d.name << ','
              << d.axialForce << ',' << d.shearAnterior << ',' << d.shearLateral << ',' << d.torsion
              << ',' << d.lateralMoment << ',' << d.flexionMoment << '\n';
        }
    }
    return s.str();
}

std::string reactionsToCsv(const CaseOutcome& o) {
    std::ostringstream s;
    s.precision(17);
    s << "step,time_s,load_scale,node,fx_N,fy_N,fz_N,mx_Nm,my_Nm,mz_Nm\n";
    for (const CaseFrame& f : o.frames) {
        for (const ReactionResult& r : f.results.reactions) {
            s << f.step << ',' << f.time << ',' << f.loadScale << ',' << r.node << ','
              << r.force.x() << ',' << r.force.y() << ',' << r.force.z() << ',' << r.moment.x()
              << ',' << r.moment.y() << ',' << r.moment.z() << '\n';
        }
    }
    return s.str();
}

CaseSweep caseSweep(const SpineCase& c, const CaseOutcome& o,
                    const std::vector<std::string>& levels) {
    CaseSweep w;
    w.levels = levels;
    if (w.levels.empty() && !o.frames.empty()) {
        for (const VertebraResult& v : o.frames.front().results.vertebrae) {
            w.levels.push_back(v.name);
        }
    }
    const double magnitude = caseForceResultant(c).norm();
    for (const CaseFrame& f : o.frames) {
        std::vector<Vector3d> t;
        for (const std::string& name : w.levels) {
            const auto it = std::find_if(f.results.vertebrae.begin(), f.results.vertebrae.end(),
                                         [&](const VertebraResult& v) { return v.name == name; });
            if (it == f.results.vertebrae.end()) {
                throw std::invalid_argument("sweep: level \"" + name + "\" is not in the results");
            }
            t.push_back(it->translation);
        }
        w.step.push_back(f.step);
        w.time.push_back(f.time);
        w.loadScale.push_back(f.loadScale);
        w.force.push_back(f.loadScale * magnitude);
        w.translation.push_back(std::move(t));
    }
    return w;
}

std::string sweepToCsv(const SpineCase& c, const CaseOutcome& o,
                       const std::vector<std::string>& levels) {
    const CaseSweep w = caseSweep(c, o, levels);
    std::ostringstream s;
    s.precision(17);
    s << "step,time_s,load_scale,force_N";
    for (const std::string& l : w.levels) {
        s << ',' << l << "_ux_mm," << l << "_uy_mm," << l << "_uz_mm";
    }
    s << '\n';
    for (std::size_t f = 0; f < w.step.size(); ++f) {
        s << w.step[f] << ',' << w.time[f] << ',' << w.loadScale[f] << ',' << w.force[f];
        for (const Vector3d& t : w.translation[f]) {
            s << ',' << kMmPerM * t.x() << ',' << kMmPerM * t.y() << ',' << kMmPerM * t.z();
        }
        s << '\n';
    }
    return s.str();
}

bool writeCaseResults(const SpineCase& c, const CaseOutcome& o, const CaseOutputPaths& p,
                      std::ostream& err) {
    return writeCaseFile(p.csv, resultsToCsv(o), err) &&
           writeCaseFile(p.json, resultsToJson(c, o), err) &&
           writeCaseFile(p.discs, discsToCsv(o), err) &&
           writeCaseFile(p.reactions, reactionsToCsv(o), err) &&
           writeCaseFile(p.sweep, sweepToCsv(c, o), err);
}

} // namespace spine::engine
