#include "engine/cases/case_validation.h"

#include "engine/anatomy/spine_builder.h"
#include "engine/cases/case_rules.h"
#include "engine/cases/spine_fe_parameters.h"
#include "engine/document/units.h"
#include "engine/fe/fe_model.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <sstream>

namespace spine::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Severity = CaseProblem::Severity;

constexpr double kToMm = kMmPerM;
constexpr double kToDeg = kDegPerRad;

const char* const kTranslationWords[3] = {"along X (anterior-posterior)",
                                          "along Y (vertical, superior-inferior)",
                                          "along Z (left-right)"};
const char* const kRotationWords[3] = {"the anterior-posterior axis (X; lateral bending)",
                                       "the vertical axis (Y; axial rotation)",
                                       "the left-right axis (Z; flexion-extension)"};

Matrix3d skew(const Vector3d& v) {
    Matrix3d s;
    s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return s;
}

std::string fmt(const char* f, double a, double b, double c) {
    char buf[96];
    std::snprintf(buf, sizeof buf, f, a, b, c);
    return buf;
}

class Collector {
public:
    void add(Severity s, std::string level, int dof, std::string field, std::string message) {
        m_problems.push_back({s, std::move(level), dof, std::move(field), std::move(message)});
    }
    std::vector<CaseProblem> take() {
        std::stable_partition(m_problems.begin(), m_problems.end(),
                              [](const CaseProblem& p) { return p.severity == Severity::Error; });
        return std::move(m_problems);
    }

private:
    std::vector<CaseProblem> m_problems;
};

/// Per level: which DOFs are fixed, to what, and by which entry.
struct LevelDofs {
    std::array<bool, 6> fixed{};
    std::array<double, 6> value{};
    std::array<std::string, 6> by{};
    bool all() const {
        return std::all_of(fixed.begin(), fixed.end(), [](bool f) { return f; });
    }
};

/// Rigid-body motions of the whole spine left free by the constraints (see validateCase).
void checkRigidModes(const SpineFeModel& m, const std::map<std::string, LevelDofs>& dofs,
                     Collector& out) {
    std::vector<Vector3d> centres;
    Vector3d c = Vector3d::Zero();
    for (const SpineFeBody& b : m.bodies) {
        centres.push_back(m.spec.nodes[static_cast<std::size_t>(b.node)].position);
        c += centres.back();
    }
    c /= static_cast<double>(std::max<std::size_t>(centres.size(), 1));
    double scale = 1.0;
    for (const Vector3d& x : centres) {
        scale = std::max(scale, (x - c).norm());
    }
    // Rows of the constrained DOFs acting on a rigid motion m = [t; w] (about c): a translation
    // DOF k at r gives (t + w x r)_k = ([I | -[r]x] m)_k, a rotation DOF k gives w_k.
    std::vector<Eigen::Matrix<double, 1, 6>> rows;
    for (std::size_t b = 0; b < m.bodies.size(); ++b) {
        const auto it = dofs.find(m.bodies[b].name);
        if (it == dofs.end()) {
            continue;
        }
        const Vector3d r = centres[b] - c;
        const Matrix3d S = -skew(r);
        for (int k = 0; k < 6; ++k) {
            if (!it->second.fixed[static_cast<std::size_t>(k)]) {
                continue;
            }
            Eigen::Matrix<double, 1, 6> row = Eigen::Matrix<double, 1, 6>::Zero();
            row(k) = 1.0;
            if (k < 3) {
                row.tail<3>() = S.row(k);
            }
            rows.push_back(row);
        }
    }
    Eigen::MatrixXd N; // orthonormal basis of the free rigid motions (6 x d)
    if (rows.empty()) {
        N = Eigen::MatrixXd::Identity(6, 6);
    } else {
        Eigen::MatrixXd C(static_cast<Eigen::Index>(rows.size()), 6);
        for (std::size_t i = 0; i < rows.size(); ++i) {
            C.row(static_cast<Eigen::Index>(i)) = rows[i];
        }
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(C, Eigen::ComputeFullV);
        const Eigen::VectorXd sv = svd.singularValues();
        std::vector<Eigen::Index> nullCols;
        for (Eigen::Index k = 0; k < 6; ++k) {
            const double s = k < sv.size() ? sv(k) : 0.0;
            if (s < 1e-9 * scale) {
                nullCols.push_back(k);
            }
        }
        N.resize(6, static_cast<Eigen::Index>(nullCols.size()));
        for (std::size_t i = 0; i < nullCols.size(); ++i) {
            N.col(static_cast<Eigen::Index>(i)) = svd.matrixV().col(nullCols[i]);
        }
    }
    if (N.cols() == 0) {
        return;
    }
    // Free translations: a pure translation t meets only the translation rows, so they are the
    // world axes along which no vertebra is held.
    std::array<bool, 3> freeTranslation{true, true, true};
    for (const auto& [level, d] : dofs) {
        for (int k = 0; k < 3; ++k) {
            if (d.fixed[static_cast<std::size_t>(k)]) {
                freeTranslation[static_cast<std::size_t>(k)] = false;
            }
        }
    }
    for (int k = 0; k < 3; ++k) {
        if (freeTranslation[static_cast<std::size_t>(k)]) {
            out.add(Severity::Error, "", k, "boundary_conditions",
                    std::string("under-constrained: the spine can translate freely ") +
                        kTranslationWords[k] + ": fix " + caseDofName(k) +
                        " of a vertebra (e.g. the preset \"pelvis fixed\")");
        }
    }
    // Free rotations: the rotational parts of the null space, world axes first.
    const Eigen::MatrixXd Nw = N.bottomRows(3);
    Eigen::JacobiSVD<Eigen::MatrixXd> wsvd(Nw, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::VectorXd wsv = wsvd.singularValues();
    int dr = 0;
    for (Eigen::Index k = 0; k < wsv.size(); ++k) {
        if (wsv(k) > 1e-6) {
            ++dr;
        }
    }
    if (dr == 0) {
        return;
    }
    const Eigen::MatrixXd U = wsvd.matrixU().leftCols(dr); // span of the free rotation axes
    std::vector<Vector3d> axes;
    for (int k = 0; k < 3 && static_cast<int>(axes.size()) < dr; ++k) {
        const Vector3d e = Vector3d::Unit(k);
        if ((U.transpose() * e).norm() > 1.0 - 1e-9) {
            axes.push_back(e);
        }
    }
    for (int k = 0; k < dr && static_cast<int>(axes.size()) < dr; ++k) {
        Vector3d v = U.col(k);
        for (const Vector3d& a : axes) {
            v -= v.dot(a) * a;
        }
        if (v.norm() > 1e-6) {
            axes.push_back(v.normalized());
        }
    }
    const Eigen::MatrixXd pinv = wsvd.solve(Eigen::MatrixXd::Identity(3, 3)); // d x 3
    for (const Vector3d& w : axes) {
        const Eigen::VectorXd a = pinv * w;
        const Eigen::Matrix<double, 6, 1> mode = N * a;
        Vector3d t = mode.head<3>();
        const Vector3d wm = mode.tail<3>();
        for (int k = 0; k < 3; ++k) {
            if (freeTranslation[static_cast<std::size_t>(k)]) {
                t(k) = 0; // free anyway
            }
        }
        const double w2 = wm.squaredNorm();
        const Vector3d p = c + wm.cross(t) / w2; // a point on the axis
        Vector3d dir = wm.normalized();
        for (int k = 0; k < 3; ++k) {
            if (std::abs(dir(k)) < 1e-9) {
                dir(k) = 0; // print clean directions
            }
        }
        dir.normalize();
        const double pitch = wm.dot(t) / w2; // m per rad along the axis
        // With a free translation across the axis the axis can be anywhere: no location.
        bool located = true;
        for (int k = 0; k < 3; ++k) {
            if (freeTranslation[static_cast<std::size_t>(k)] &&
                (Vector3d::Unit(k) - dir(k) * dir).norm() > 1e-9) {
                located = false;
            }
        }
        std::size_t nearest = 0;
        double best = 1e300;
        std::string onAxis;
        for (std::size_t b = 0; b < centres.size(); ++b) {
            const Vector3d q = centres[b] - p;
            const double dist = (q - q.dot(dir) * dir).norm();
            if (dist < best) {
                best = dist;
                nearest = b;
            }
        }
        for (std::size_t b = 0; b < centres.size(); ++b) {
            const Vector3d q = centres[b] - p;
            if (b != nearest && (q - q.dot(dir) * dir).norm() < 2e-3) {
                onAxis += (onAxis.empty() ? "" : ", ") + m.bodies[b].name;
            }
        }
        const std::string near = located ? m.bodies[nearest].name : std::string();
        int axis = -1;
        for (int k = 0; k < 3; ++k) {
            if (std::abs(dir(k)) > 1.0 - 1e-9) {
                axis = k;
            }
        }
        int rotDof = 3;
        dir.cwiseAbs().maxCoeff(&rotDof);
        rotDof += 3;
        std::string what = "under-constrained: the spine can rotate freely about ";
        what += axis >= 0 ? std::string(kRotationWords[axis])
                          : fmt("the axis along (%.3g, %.3g, %.3g)", dir.x(), dir.y(), dir.z());
        if (!located) {
            what += " (anywhere: it can also translate freely)";
        } else if (best < 2e-3) {
            what += " through " + near + (onAxis.empty() ? "" : " (and " + onAxis + ")");
        } else {
            const Vector3d pm = kToMm * p;
            what += fmt(" through (%.1f, %.1f, %.1f) mm", pm.x(), pm.y(), pm.z()) +
                    " (nearest vertebra " + near + ", " +
                    std::to_string(static_cast<int>(std::lround(best * kToMm))) + " mm away)";
        }
        if (located && std::abs(pitch) > 1e-9) {
            what += fmt(" combined with %.3g mm per degree along the axis", pitch * kToMm / kToDeg,
                        0, 0);
        }
        what += std::string(": fix ") + caseDofName(rotDof) + " of a vertebra";
        if (located) {
            // The translation DOF that stops this rotation best: the largest velocity component.
            std::size_t bestBody = 0;
            int bestDof = 0;
            double bestVel = -1;
            for (std::size_t b = 0; b < centres.size(); ++b) {
                const Vector3d v = t + wm.cross(centres[b] - c);
                for (int k = 0; k < 3; ++k) {
                    if (std::abs(v(k)) > bestVel + 1e-12) {
                        bestVel = std::abs(v(k));
                        bestBody = b;
                        bestDof = k;
                    }
                }
            }
            what += std::string(", or ") + caseDofName(bestDof) +
                    " of a vertebra away from that axis (e.g. " + m.bodies[bestBody].name + " " +
                    caseDofName(bestDof) + ")";
        }
        out.add(Severity::Error, near, rotDof, "boundary_conditions", what);
    }
}

bool finite(const Vector3d& v) {
    return v.allFinite();
}

} // namespace

std::vector<CaseProblem> validateCase(const SpineCase& c, const SpineAnatomy* anatomy) {
    Collector out;
    SpineFeModel m;
    try {
        SpineFeOptions o = c.model;
        o.elementsPerDisc = 1; // bodies and landmarks do not depend on the disc subdivision
        const SpineFeParameters parameters = caseParameters(c);
        m = anatomy != nullptr ? buildSpineFeModel(*anatomy, parameters, o)
                               : buildSpineFeModel(buildSpine(c.spine), parameters, o);
    } catch (const FeModelError& e) {
        out.add(Severity::Error, c.model.topLevel, -1, "model.top_level",
                std::string("the beam model cannot be built: ") + e.what());
        return out.take();
    } catch (const std::exception& e) {
        out.add(Severity::Error, "", -1, "spine",
                std::string("the spine cannot be built: ") + e.what());
        return out.take();
    }
    std::string known;
    for (const SpineFeBody& b : m.bodies) {
        known += (known.empty() ? "" : " ") + b.name;
    }
    auto knownLevel = [&](const std::string& level, const std::string& field) {
        if (m.bodyIndex(level) >= 0) {
            return true;
        }
        out.add(Severity::Error, level, -1, field,
                "level \"" + level + "\" is not in the model from " + c.model.topLevel +
                    " to the pelvis (levels: " + known + ")");
        return false;
    };

    // Constraints, merged per level.
    std::map<std::string, LevelDofs> dofs;
    bool prescribedValue = false;
    for (const CaseConstraint& k : c.constraints) {
        if (!knownLevel(k.level, k.field + ".level")) {
            continue;
        }
        LevelDofs& d = dofs[k.level];
        const bool allRot = k.fixed[3] && k.fixed[4] && k.fixed[5];
        for (int q = 0; q < 6; ++q) {
            const auto i = static_cast<std::size_t>(q);
            if (!k.fixed[i]) {
                continue;
            }
            const double v = k.value[i];
            if (!std::isfinite(v)) {
                out.add(Severity::Error, k.level, q, k.field + ".values",
                        std::string("the prescribed ") + caseDofName(q) + " is not a number");
                continue;
            }
            if (const auto bad =
                    q < 3 ? checkPrescribedDisplacement(v) : checkPrescribedRotation(v)) {
                out.add(Severity::Error, k.level, q, k.field + ".values",
                        std::string(caseDofName(q)) + " of " + k.level + ": " + bad->message());
                continue;
            }
            prescribedValue = prescribedValue || v != 0;
            if (q >= 3 && v != 0 && !allRot) {
                int missing = 3;
                while (missing < 6 && k.fixed[static_cast<std::size_t>(missing)]) {
                    ++missing;
                }
                out.add(Severity::Error, k.level, missing, k.field + ".values",
                        std::string("a prescribed rotation (") + caseDofName(q) + " of " + k.level +
                            ") needs all three rotations rx, ry, rz fixed in the same entry: "
                            "fix " +
                            caseDofName(missing) + " too");
            }
            if (d.fixed[i]) {
                const std::string unit = q < 3 ? " mm" : " deg";
                const double f = q < 3 ? kToMm : kToDeg;
                if (d.value[i] != v) {
                    std::ostringstream s;
                    s << "contradictory: " << caseDofName(q) << " of " << k.level
                      << " is prescribed as " << d.value[i] * f << unit << " by " << d.by[i]
                      << " and as " << v * f << unit << " here";
                    out.add(Severity::Error, k.level, q, k.field + ".fixed", s.str());
                } else {
                    out.add(Severity::Warning, k.level, q, k.field + ".fixed",
                            std::string(caseDofName(q)) + " of " + k.level +
                                " is already fixed to the same value by " + d.by[i]);
                }
                continue;
            }
            d.fixed[i] = true;
            d.value[i] = v;
            d.by[i] = k.field;
        }
    }

    // Loads.
    bool loaded = prescribedValue;
    for (const CaseLoad& l : c.loads) {
        if (l.kind == CaseLoad::Kind::FollowerLoad) {
            const bool a = knownLevel(l.from, l.field + ".from");
            const bool b = knownLevel(l.to, l.field + ".to");
            if (!std::isfinite(l.magnitude)) {
                out.add(Severity::Error, l.from, -1, l.field + ".force_N",
                        "the follower-load force is not a number");
            } else if (const auto bad = checkFollowerForce(l.magnitude)) {
                out.add(Severity::Error, l.from, -1, l.field + ".force_N", bad->message());
            } else {
                loaded = true;
            }
            if (a && b && !(m.bodyIndex(l.from) < m.bodyIndex(l.to))) {
                out.add(Severity::Error, l.to, -1, l.field + ".to",
                        "the follower load runs from \"" + l.from + "\" to \"" + l.to +
                            "\": \"from\" must be cranial to \"to\" (e.g. from T1 to Sacrum)");
            }
            continue;
        }
        const char* what = l.kind == CaseLoad::Kind::Force ? "force" : "moment";
        if (!finite(l.vector) || !finite(l.offset)) {
            out.add(Severity::Error, l.level, -1, l.field,
                    std::string("the ") + what + " is not a number");
            continue;
        }
        bool beyond = false;
        for (int k = 0; k < 3; ++k) {
            if (const auto bad = checkLoadComponent(l.vector(k))) {
                out.add(Severity::Error, l.level, -1,
                        l.field + (l.kind == CaseLoad::Kind::Force ? ".force_N" : ".moment_Nm"),
                        std::string("the ") + what + ": " + "XYZ"[k] + " = " + bad->message());
                beyond = true;
            }
        }
        if (beyond) {
            continue;
        }
        loaded = loaded || l.vector != Vector3d::Zero();
        if (!knownLevel(l.level, l.field + ".level")) {
            continue;
        }
        if (l.kind == CaseLoad::Kind::Force && l.point != 0 &&
            !(l.point >= 'A' && l.point <= 'E')) {
            out.add(Severity::Error, l.level, -1, l.field + ".point",
                    std::string("'") + l.point +
                        "' is not a landmark: use the body centre or a landmark A to E");
        } else if (l.kind == CaseLoad::Kind::Force && l.point != 0) {
            const Vector3d p = m.landmark(l.level, l.point);
            if (!p.allFinite() || p.squaredNorm() == 0) {
                out.add(Severity::Error, l.level, -1, l.field + ".point",
                        std::string("landmark ") + l.point + " of " + l.level +
                            " is not defined (use \"centre\" or another landmark)");
            }
        }
        const auto it = dofs.find(l.level);
        if (it != dofs.end() && it->second.all() && l.vector != Vector3d::Zero()) {
            out.add(Severity::Warning, l.level, -1, l.field,
                    std::string("the ") + what + " acts on " + l.level +
                        ", which is fixed in all six DOFs: it goes straight into the support "
                        "and deforms nothing");
        }
    }
    if (!c.gravity.allFinite()) {
        out.add(Severity::Error, "", -1, "loads", "gravity is not a number");
    } else {
        loaded = loaded || c.gravity != Vector3d::Zero();
    }
    if (!loaded) {
        out.add(Severity::Warning, "", -1, "loads",
                "nothing to solve: no load, no gravity and no prescribed displacement");
    }
    checkRigidModes(m, dofs, out);
    return out.take();
}

bool hasErrors(const std::vector<CaseProblem>& problems) {
    return std::any_of(problems.begin(), problems.end(),
                       [](const CaseProblem& p) { return p.severity == Severity::Error; });
}

std::string formatProblems(const std::vector<CaseProblem>& problems) {
    std::string s;
    for (const CaseProblem& p : problems) {
        s += p.severity == Severity::Error ? "error: " : "warning: ";
        s += p.field;
        if (!p.level.empty() || p.dof >= 0) {
            s += " [" + p.level;
            if (p.dof >= 0) {
                s += (p.level.empty() ? "" : " ") + std::string(caseDofName(p.dof));
            }
            s += "]";
        }
        s += ": " + p.message + "\n";
    }
    return s;
}

} // namespace spine::engine
