#include "engine/fe/beam_element.h"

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
double evaluateBeamKernel(const BeamStiffness& kRef, const Eigen::Vector3d& dRef,
                          const Eigen::Vector3d& t12Ref, const Eigen::Vector3d& t13Ref,
                          const Eigen::Vector3d& t22Ref, const Eigen::Vector3d& t23Ref,
                          BeamChordForce& f, BeamChordTangent* H, BeamStress* stress) {
    using Eigen::Matrix3d;
    using Eigen::Vector3d;
    // Local copies: the outputs cannot alias the inputs, so everything stays in registers.
    const BeamStiffness k = kRef;
    const Vector3d d = dRef;
    const Vector3d t12 = t12Ref;
    const Vector3d t13 = t13Ref;
    const Vector3d t22 = t22Ref;
    const Vector3d t23 = t23Ref;
    const double l = d.norm();
    const double il = 1.0 / l;
    const Vector3d e = d * il;
    const double e12 = e.dot(t12);
    const double e13 = e.dot(t13);
    const double e22 = e.dot(t22);
    const double e23 = e.dot(t23);
    const double a1322 = t13.dot(t22);
    const double a1223 = t12.dot(t23);
    // Measures m0..m5 and generalised stresses (see evaluateBeamChord).
    const double m0 = l - k.L0;
    const double m1 = 0.5 * (a1322 - a1223);
    const double m2 = e13;
    const double m3 = e23;
    const double m4 = -e12;
    const double m5 = -e22;
    const double s0 = k.axial * m0;
    const double s1 = k.torsion * m1;
    const double s2 = k.y11 * m2 + k.y12 * m3;
    const double s3 = k.y12 * m2 + k.y11 * m3;
    const double s4 = k.z11 * m4 + k.z12 * m5;
    const double s5 = k.z12 * m4 + k.z11 * m5;
    const double energy = 0.5 * (m0 * s0 + m1 * s1 + m2 * s2 + m3 * s3 + m4 * s4 + m5 * s5);
    if (stress != nullptr) {
        stress->axial = s0;
        stress->torsion = s1;
        stress->moment2a = s2;
        stress->moment2b = s3;
        stress->moment3a = s4;
        stress->moment3b = s5;
    }
    // Bending: the four chord-triad measures enter through the stress-weighted triad vectors
    // v1 (end 1) and v2 (end 2): gradients and geometric terms are linear in sigma_k t_k.
    const Vector3d v1 = s2 * t13 - s4 * t12;
    const Vector3d v2 = s3 * t23 - s5 * t22;
    const Vector3d v = v1 + v2;
    const double ev = e.dot(v);
    const Vector3d pv = v - ev * e; // P v
    const Vector3d c = 0.5 * (t13.cross(t22) - t12.cross(t23)); // torsion measure gradient (end 1)
    f.gd = s0 * e + il * pv;
    f.g1 = s1 * c + v1.cross(e);
    f.g2 = v2.cross(e) - s1 * c;
    if (H == nullptr) {
        return energy;
    }
    // The tangent, column by column, as padded 3-blocks (V4 with a zero last lane). Measure
    // gradients: chord rows a_k = +-P t / l, spin rows w_k = +-t x e.
    using simd::V4;
    // The last lane is a don't-care (never read back; {x, y, z, z} packs without a zeroing
    // move, which valgrind 3.19 cannot decode).
    auto pack = [](const Vector3d& x) { return V4{x(0), x(1), x(2), x(2)}; };
    const Vector3d a2 = il * (t13 - e13 * e);
    const Vector3d a3 = il * (t23 - e23 * e);
    const Vector3d a4 = il * (e12 * e - t12);
    const Vector3d a5 = il * (e22 * e - t22);
    const Vector3d w2 = t13.cross(e);
    const Vector3d w4 = e.cross(t12);
    const Vector3d w3 = t23.cross(e);
    const Vector3d w5 = e.cross(t22);
    // Chord rows of the G C columns: c2 = y11 a2 + y12 a3, c3 = y12 a2 + y11 a3 (bending about
    // axis 2), c4, c5 alike (axis 3).
    const Vector3d c2v = k.y11 * a2 + k.y12 * a3;
    const Vector3d c3v = k.y12 * a2 + k.y11 * a3;
    const Vector3d c4v = k.z11 * a4 + k.z12 * a5;
    const Vector3d c5v = k.z12 * a4 + k.z11 * a5;
    const V4 E = pack(e);
    const V4 Cv = pack(c);
    const V4 C2d = pack(c2v);
    const V4 C3d = pack(c3v);
    const V4 C4d = pack(c4v);
    const V4 C5d = pack(c5v);
    const V4 W2 = pack(w2);
    const V4 W3 = pack(w3);
    const V4 W4 = pack(w4);
    const V4 W5 = pack(w5);
    const V4 PV = pack(pv);
    const V4 V1 = pack(v1);
    const V4 V2v = pack(v2);
    const V4 T12 = pack(t12);
    const V4 T13 = pack(t13);
    const V4 T22 = pack(t22);
    const V4 T23 = pack(t23);
    const Vector3d u1 = e.cross(v1);
    const Vector3d u2 = e.cross(v2);
    const V4 U1 = pack(u1);
    const V4 U2 = pack(u2);
    const double gP = (s0 - il * ev) * il; // dd: gP P - (1/l^2) (e pv^T + pv e^T)
    const double il2 = il * il;
    const double h = 0.5 * s1;
    const double ev1 = e.dot(v1);
    const double ev2 = e.dot(v2);
    const double diagT = h * (a1223 - a1322);
    const double kt = k.torsion;
    const V4 unit[3] = {V4{1, 0, 0, 0}, V4{0, 1, 0, 0}, V4{0, 0, 1, 0}};
    // [v]x columns: v x e_j.
    const V4 S1[3] = {pack(v1.cross(Vector3d::UnitX())), pack(v1.cross(Vector3d::UnitY())),
                      pack(v1.cross(Vector3d::UnitZ()))};
    const V4 S2[3] = {pack(v2.cross(Vector3d::UnitX())), pack(v2.cross(Vector3d::UnitY())),
                      pack(v2.cross(Vector3d::UnitZ()))};
    double (*out)[3][4] = H->c;
#pragma GCC unroll 3
    for (int j = 0; j < 3; ++j) {
        const double ej = e(j);
        // Column d_j: dd(:, j) = sum_k a_k(j) c_k + ka e_j e + gP P(:, j) - (pv_j e + e_j pv)/l^2,
        // (d1^T)(:, j) = c2_j w2 + c4_j w4 + (1/l) ([v1]x(:, j)... transposed) ..., (d2^T)(:, j).
        const V4 cd = (k.axial * ej - gP * ej - il2 * pv(j)) * E + a2(j) * C2d + a3(j) * C3d +
                      a4(j) * C4d + a5(j) * C5d + gP * unit[j] - (il2 * ej) * PV;
        const V4 c1 = c2v(j) * W2 + c4v(j) * W4 + il * S1[j] + (il * ej) * U1;
        const V4 c2 = c3v(j) * W3 + c5v(j) * W5 + il * S2[j] + (il * ej) * U2;
        simd::store4(out[j][0], cd);
        simd::store4(out[j][1], c1);
        simd::store4(out[j][2], c2);
        // Torsion geometric pieces.
        const V4 X = t22(j) * T13 - t23(j) * T12;
        const V4 Y = t13(j) * T22 - t12(j) * T23;
        const V4 tsym = (0.5 * h) * (X + Y);
        const double ktc = kt * c(j);
        // Column th1_j: G entries c_j (torsion), w2_j, w4_j.
        const V4 e0 = w2(j) * C2d + w4(j) * C4d - il * S1[j] + (il * u1(j)) * E;
        const V4 e1 = ktc * Cv + (k.y11 * w2(j)) * W2 + (k.z11 * w4(j)) * W4 + (0.5 * v1(j)) * E +
                      (0.5 * ej) * V1 + (diagT - ev1) * unit[j] + tsym;
        const V4 e2 = (k.y12 * w2(j)) * W3 + (k.z12 * w4(j)) * W5 - ktc * Cv - diagT * unit[j] -
                      h * X;
        simd::store4(out[3 + j][0], e0);
        simd::store4(out[3 + j][1], e1);
        simd::store4(out[3 + j][2], e2);
        // Column th2_j: G entries -c_j, w3_j, w5_j.
        const V4 f0 = w3(j) * C3d + w5(j) * C5d - il * S2[j] + (il * u2(j)) * E;
        const V4 f1 = (k.y12 * w3(j)) * W2 + (k.z12 * w5(j)) * W4 - ktc * Cv - diagT * unit[j] -
                      h * Y;
        const V4 f2 = ktc * Cv + (k.y11 * w3(j)) * W3 + (k.z11 * w5(j)) * W5 + (0.5 * v2(j)) * E +
                      (0.5 * ej) * V2v + (diagT - ev2) * unit[j] + tsym;
        simd::store4(out[6 + j][0], f0);
        simd::store4(out[6 + j][1], f1);
        simd::store4(out[6 + j][2], f2);
    }
    (void)il2;
    return energy;
}

} // namespace spine::engine
