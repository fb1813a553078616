#include "engine/fe/beam_element.h"

#include "engine/fe/beam_kernel.h"
#include "engine/fe/fe_simd.h"
#include "engine/fe/so3.h"

namespace spine::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr int kP1 = 0;
constexpr int kT1 = 3;
constexpr int kP2 = 6;
constexpr int kT2 = 9;

// Measure s = sign * e1 . t, t a triad vector of the node whose spin block starts at th.
void chordTriadMeasure(const Vector3d& e1, double l, const Matrix3d& P, const Vector3d& t, int th,
                       double sign, Vector12d& g) {
    const Vector3d u = sign * (P * t) / l;
    g.setZero();
    g.segment<3>(kP2) = u;
    g.segment<3>(kP1) = -u;
    g.segment<3>(th) = sign * t.cross(e1);
}

void chordTriadHessian(const Vector3d& e1, double l, const Matrix3d& P, const Vector3d& t, int th,
                       double c, Matrix12d& H) {
    const double et = e1.dot(t);
    const Vector3d pt = P * t;
    const Matrix3d hd = (-c / (l * l)) * (et * P + e1 * pt.transpose() + pt * e1.transpose());
    H.block<3, 3>(kP1, kP1) += hd;
    H.block<3, 3>(kP2, kP2) += hd;
    H.block<3, 3>(kP1, kP2) -= hd;
    H.block<3, 3>(kP2, kP1) -= hd;
    const Matrix3d hdt = (-c / l) * P * skew(t);
    H.block<3, 3>(kP2, th) += hdt;
    H.block<3, 3>(kP1, th) -= hdt;
    H.block<3, 3>(th, kP2) += hdt.transpose();
    H.block<3, 3>(th, kP1) -= hdt.transpose();
    H.block<3, 3>(th, th) +=
        c * (0.5 * (e1 * t.transpose() + t * e1.transpose()) - et * Matrix3d::Identity());
}

// Measure s = sign * ta . tb, ta on node 1, tb on node 2.
void triadTriadGradient(const Vector3d& ta, const Vector3d& tb, double sign, Vector12d& g) {
    const Vector3d c = sign * ta.cross(tb);
    g.segment<3>(kT1) += c;
    g.segment<3>(kT2) -= c;
}

void triadTriadHessian(const Vector3d& ta, const Vector3d& tb, double c, Matrix12d& H) {
    const double ab = ta.dot(tb);
    const Matrix3d I = Matrix3d::Identity();
    const Matrix3d sym = c * (0.5 * (ta * tb.transpose() + tb * ta.transpose()) - ab * I);
    H.block<3, 3>(kT1, kT1) += sym;
    H.block<3, 3>(kT2, kT2) += sym;
    H.block<3, 3>(kT1, kT2) += c * (ab * I - tb * ta.transpose());
    H.block<3, 3>(kT2, kT1) += c * (ab * I - ta * tb.transpose());
}

} // namespace

double evaluateBeam(const BeamSection& s, const Vector3d& p1, const Matrix3d& T1,
                    const Vector3d& p2, const Matrix3d& T2, Vector12d& g, Matrix12d* H,
                    BeamStress* stress) {
    return evaluateBeamChord(s, Vector3d(p2 - p1), T1, T2, g, H, stress);
}

double evaluateBeamChord(const BeamSection& s, const Vector3d& d, const Matrix3d& T1,
                         const Matrix3d& T2, Vector12d& g, Matrix12d* H, BeamStress* stress) {
    const double l = d.norm();
    const Vector3d e1 = d / l;
    const Matrix3d P = Matrix3d::Identity() - e1 * e1.transpose();

    const Vector3d t12 = T1.col(1);
    const Vector3d t13 = T1.col(2);
    const Vector3d t22 = T2.col(1);
    const Vector3d t23 = T2.col(2);

    // Measures.
    Eigen::Matrix<double, 6, 1> m;
    m(0) = l - s.L0;
    m(1) = 0.5 * (t13.dot(t22) - t12.dot(t23));
    m(2) = e1.dot(t13);
    m(3) = e1.dot(t23);
    m(4) = -e1.dot(t12);
    m(5) = -e1.dot(t22);

    // Generalised stresses sigma = C m.
    const double ka = s.EA / s.L0;
    const double kt = s.GJ / s.L0;
    const double ky = s.EIy / s.L0;
    const double kz = s.EIz / s.L0;
    // Timoshenko bending coefficients: diagonal (4 + Phi)/(1 + Phi), off-diagonal (2 - Phi)/(1 +
    // Phi).
    const double dy = (4 + s.phi2) / (1 + s.phi2);
    const double oy = (2 - s.phi2) / (1 + s.phi2);
    const double dz = (4 + s.phi3) / (1 + s.phi3);
    const double oz = (2 - s.phi3) / (1 + s.phi3);
    Eigen::Matrix<double, 6, 1> sig;
    sig(0) = ka * m(0);
    sig(1) = kt * m(1);
    sig(2) = ky * (dy * m(2) + oy * m(3));
    sig(3) = ky * (oy * m(2) + dy * m(3));
    sig(4) = kz * (dz * m(4) + oz * m(5));
    sig(5) = kz * (oz * m(4) + dz * m(5));
    const double energy = 0.5 * m.dot(sig);

    // Gradients of the measures (columns of G).
    Eigen::Matrix<double, 12, 6> G;
    Vector12d col;
    col.setZero();
    col.segment<3>(kP1) = -e1;
    col.segment<3>(kP2) = e1;
    G.col(0) = col;
    col.setZero();
    triadTriadGradient(t13, t22, 0.5, col);
    triadTriadGradient(t12, t23, -0.5, col);
    G.col(1) = col;
    chordTriadMeasure(e1, l, P, t13, kT1, 1.0, col);
    G.col(2) = col;
    chordTriadMeasure(e1, l, P, t23, kT2, 1.0, col);
    G.col(3) = col;
    chordTriadMeasure(e1, l, P, t12, kT1, -1.0, col);
    G.col(4) = col;
    chordTriadMeasure(e1, l, P, t22, kT2, -1.0, col);
    G.col(5) = col;

    g.noalias() = G * sig;

    if (stress != nullptr) {
        stress->axial = sig(0);
        stress->torsion = sig(1);
        stress->moment2a = sig(2);
        stress->moment2b = sig(3);
        stress->moment3a = sig(4);
        stress->moment3b = sig(5);
    }

    if (H != nullptr) {
        // Material part G C G^T.
        Eigen::Matrix<double, 12, 6> GC;
        GC.col(0) = ka * G.col(0);
        GC.col(1) = kt * G.col(1);
        GC.col(2) = ky * (dy * G.col(2) + oy * G.col(3));
        GC.col(3) = ky * (oy * G.col(2) + dy * G.col(3));
        GC.col(4) = kz * (dz * G.col(4) + oz * G.col(5));
        GC.col(5) = kz * (oz * G.col(4) + dz * G.col(5));
        // Coefficient-based product: Eigen's blocked GEMM path is several times slower at 12x6x12.
        H->noalias() = GC.lazyProduct(G.transpose());
        // Geometric part sum sigma_k H_k.
        const Matrix3d pl = (sig(0) / l) * P;
        H->block<3, 3>(kP1, kP1) += pl;
        H->block<3, 3>(kP2, kP2) += pl;
        H->block<3, 3>(kP1, kP2) -= pl;
        H->block<3, 3>(kP2, kP1) -= pl;
        triadTriadHessian(t13, t22, 0.5 * sig(1), *H);
        triadTriadHessian(t12, t23, -0.5 * sig(1), *H);
        chordTriadHessian(e1, l, P, t13, kT1, sig(2), *H);
        chordTriadHessian(e1, l, P, t23, kT2, sig(3), *H);
        chordTriadHessian(e1, l, P, t12, kT1, -sig(4), *H);
        chordTriadHessian(e1, l, P, t22, kT2, -sig(5), *H);
    }
    return energy;
}

} // namespace spine::engine

namespace spine::engine {

BeamStiffness beamStiffness(const BeamSection& s) {
    BeamStiffness k;
    k.L0 = s.L0;
    k.axial = s.EA / s.L0;
    k.torsion = s.GJ / s.L0;
    const double ky = s.EIy / s.L0;
    const double kz = s.EIz / s.L0;
    k.y11 = ky * (4 + s.phi2) / (1 + s.phi2);
    k.y12 = ky * (2 - s.phi2) / (1 + s.phi2);
    k.z11 = kz * (4 + s.phi3) / (1 + s.phi3);
    k.z12 = kz * (2 - s.phi3) / (1 + s.phi3);
    return k;
}

SPINE_FE_HOT
double evaluateBeamKernel(const BeamStiffness& k, const Eigen::Vector3d& d,
                          const Eigen::Vector3d& t12, const Eigen::Vector3d& t13,
                          const Eigen::Vector3d& t22, const Eigen::Vector3d& t23, BeamChordForce& f,
                          BeamChordTangent* H, BeamStress* stress) {
    kernel::BeamIn<double> in;
    in.L0 = k.L0;
    in.axial = k.axial;
    in.torsion = k.torsion;
    in.y11 = k.y11;
    in.y12 = k.y12;
    in.z11 = k.z11;
    in.z12 = k.z12;
    auto v3 = [](const Eigen::Vector3d& x) { return kernel::Vec3<double>{x(0), x(1), x(2)}; };
    in.d = v3(d);
    in.t12 = v3(t12);
    in.t13 = v3(t13);
    in.t22 = v3(t22);
    in.t23 = v3(t23);
    kernel::BeamOut<double> out;
    if (H != nullptr) {
        kernel::beam<double, true>(in, out);
        for (int q = 0; q < 9; ++q) {
            for (int b = 0; b < 3; ++b) {
                for (int r = 0; r < 3; ++r) {
                    H->c[q][b][r] = out.H[q][3 * b + r];
                }
                H->c[q][b][3] = out.H[q][3 * b + 2];
            }
        }
    } else {
        kernel::beam<double, false>(in, out);
    }
    f.gd = Eigen::Vector3d(out.gd.x, out.gd.y, out.gd.z);
    f.g1 = Eigen::Vector3d(out.g1.x, out.g1.y, out.g1.z);
    f.g2 = Eigen::Vector3d(out.g2.x, out.g2.y, out.g2.z);
    if (stress != nullptr) {
        stress->axial = out.s[0];
        stress->torsion = out.s[1];
        stress->moment2a = out.s[2];
        stress->moment2b = out.s[3];
        stress->moment3a = out.s[4];
        stress->moment3b = out.s[5];
    }
    return out.energy;
}

} // namespace spine::engine
