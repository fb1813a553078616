// The corotational beam's chord kernel written once for a scalar type T: T = double evaluates one
// element, T = simd::D4 evaluates four elements at once, one per vector lane (the assembler's fast
// path: no shuffles or broadcasts inside the kernel, the element data are transposed in and out).
// Internal to engine/fe; the element itself is described in beam_element.h.
#pragma once

#include "engine/fe/fe_simd.h"

#include <cmath>

namespace spine::engine::kernel {

template <class T>
struct Vec3 {
    T x, y, z;
};

template <class T>
SPINE_FE_INLINE Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
SPINE_FE_INLINE Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class S, class T>
SPINE_FE_INLINE Vec3<T> operator*(const S& s, const Vec3<T>& a) { // S: T or double
    return {s * a.x, s * a.y, s * a.z};
}
template <class T>
SPINE_FE_INLINE T dot(const Vec3<T>& a, const Vec3<T>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
SPINE_FE_INLINE Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
SPINE_FE_INLINE T at(const Vec3<T>& a, int i) {
    return i == 0 ? a.x : (i == 1 ? a.y : a.z);
}

SPINE_FE_INLINE double squareRoot(double x) {
    return std::sqrt(x);
}
#if defined(__GNUC__)
SPINE_FE_INLINE simd::D4 squareRoot(simd::D4 x) {
    return simd::D4{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
}
#endif

/// One element's (or one lane's) inputs: the local stiffness (BeamStiffness), the chord and the
/// second and third columns of the two end triads.
template <class T>
struct BeamIn {
    T L0, axial, torsion, y11, y12, z11, z12;
    Vec3<T> d, t12, t13, t22, t23;
};

/// Outputs: energy, generalised stresses s0..s5 (BeamStress order), chord forces and, if asked,
/// the 9x9 chord tangent by columns: H[q][r] = row r of column q (rows/columns d, th1, th2).
template <class T>
struct BeamOut {
    T energy;
    T s[6];
    Vec3<T> gd, g1, g2;
    T H[9][9];
};

/// The element (see beam_element.h): measures, stresses, forces and, if Tangent, the consistent
/// tangent, as scalar expressions in T.
template <class T, bool Tangent>
SPINE_FE_INLINE void beam(const BeamIn<T>& in, BeamOut<T>& out) {
    const Vec3<T>& t12 = in.t12;
    const Vec3<T>& t13 = in.t13;
    const Vec3<T>& t22 = in.t22;
    const Vec3<T>& t23 = in.t23;
    const T l = squareRoot(dot(in.d, in.d));
    const T il = 1.0 / l;
    const Vec3<T> e = il * in.d;
    const T e12 = dot(e, t12);
    const T e13 = dot(e, t13);
    const T e22 = dot(e, t22);
    const T e23 = dot(e, t23);
    const T a1322 = dot(t13, t22);
    const T a1223 = dot(t12, t23);
    // Measures m0..m5 and generalised stresses.
    const T m0 = l - in.L0;
    const T m1 = 0.5 * (a1322 - a1223);
    const T m2 = e13;
    const T m3 = e23;
    const T m4 = -e12;
    const T m5 = -e22;
    const T s0 = in.axial * m0;
    const T s1 = in.torsion * m1;
    const T s2 = in.y11 * m2 + in.y12 * m3;
    const T s3 = in.y12 * m2 + in.y11 * m3;
    const T s4 = in.z11 * m4 + in.z12 * m5;
    const T s5 = in.z12 * m4 + in.z11 * m5;
    out.energy = 0.5 * (m0 * s0 + m1 * s1 + m2 * s2 + m3 * s3 + m4 * s4 + m5 * s5);
    out.s[0] = s0;
    out.s[1] = s1;
    out.s[2] = s2;
    out.s[3] = s3;
    out.s[4] = s4;
    out.s[5] = s5;
    // Bending enters through the stress-weighted triad vectors v1 (end 1), v2 (end 2).
    const Vec3<T> v1 = s2 * t13 - s4 * t12;
    const Vec3<T> v2 = s3 * t23 - s5 * t22;
    const Vec3<T> v = v1 + v2;
    const T ev = dot(e, v);
    const Vec3<T> pv = v - ev * e;                               // P v
    const Vec3<T> c = 0.5 * (cross(t13, t22) - cross(t12, t23)); // torsion gradient, end 1
    out.gd = s0 * e + il * pv;
    out.g1 = s1 * c + cross(v1, e);
    out.g2 = cross(v2, e) - s1 * c;
    if constexpr (Tangent) {
        // Measure gradients: chord rows a_k = +-P t / l, spin rows w_k = +-t x e.
        const Vec3<T> a2 = il * (t13 - e13 * e);
        const Vec3<T> a3 = il * (t23 - e23 * e);
        const Vec3<T> a4 = il * (e12 * e - t12);
        const Vec3<T> a5 = il * (e22 * e - t22);
        const Vec3<T> w2 = cross(t13, e);
        const Vec3<T> w4 = cross(e, t12);
        const Vec3<T> w3 = cross(t23, e);
        const Vec3<T> w5 = cross(e, t22);
        // Chord rows of G C.
        const Vec3<T> c2 = in.y11 * a2 + in.y12 * a3;
        const Vec3<T> c3 = in.y12 * a2 + in.y11 * a3;
        const Vec3<T> c4 = in.z11 * a4 + in.z12 * a5;
        const Vec3<T> c5 = in.z12 * a4 + in.z11 * a5;
        const Vec3<T> u1 = cross(e, v1);
        const Vec3<T> u2 = cross(e, v2);
        const T gP = (s0 - il * ev) * il; // dd: gP P - (e pv^T + pv e^T) / l^2
        const T il2 = il * il;
        const T h = 0.5 * s1;
        const T hh = 0.5 * h;
        const T ev1 = dot(e, v1);
        const T ev2 = dot(e, v2);
        const T diagT = h * (a1223 - a1322);
        const T kt = in.torsion;
        const T ka = in.axial;
        auto& H = out.H;
#pragma GCC unroll 3
        for (int j = 0; j < 3; ++j) {
            const T ej = at(e, j), pvj = at(pv, j), cj = at(c, j);
            const T a2j = at(a2, j), a3j = at(a3, j), a4j = at(a4, j), a5j = at(a5, j);
            const T w2j = at(w2, j), w3j = at(w3, j), w4j = at(w4, j), w5j = at(w5, j);
            const T u1j = at(u1, j), u2j = at(u2, j);
            const T v1j = at(v1, j), v2j = at(v2, j);
            const T t12j = at(t12, j), t13j = at(t13, j), t22j = at(t22, j), t23j = at(t23, j);
#pragma GCC unroll 3
            for (int i = 0; i < 3; ++i) {
                const T ei = at(e, i), pvi = at(pv, i), ci = at(c, i);
                const T w2i = at(w2, i), w3i = at(w3, i), w4i = at(w4, i), w5i = at(w5, i);
                const T t12i = at(t12, i), t13i = at(t13, i), t22i = at(t22, i), t23i = at(t23, i);
                const double delta = i == j ? 1.0 : 0.0;
                // [v]x (i, j) = (v x e_j)_i.
                const int k3 = 3 - i - j; // the third index when i != j
                const double sgn = i == j ? 0.0 : ((i + 1) % 3 == j ? -1.0 : 1.0);
                const int kk = i == j ? 0 : k3;
                const T s1ij = sgn * at(v1, kk);
                const T s2ij = sgn * at(v2, kk);
                if (i <= j) {
                    // dd (symmetric).
                    const T dd = ka * ei * ej + at(c2, i) * a2j + at(c3, i) * a3j +
                                 at(c4, i) * a4j + at(c5, i) * a5j + gP * (delta - ei * ej) -
                                 il2 * (ei * pvj + pvi * ej);
                    H[j][i] = dd;
                    H[i][j] = dd;
                    // Torsion-symmetric part and the two spin-spin diagonal blocks.
                    const T tsym = hh * (t13i * t22j + t22i * t13j - t12i * t23j - t23i * t12j);
                    const T cc = kt * ci * cj;
                    const T u11 = cc + in.y11 * w2i * w2j + in.z11 * w4i * w4j + tsym +
                                  (diagT - ev1) * delta + 0.5 * (ei * v1j + at(v1, i) * ej);
                    const T u22 = cc + in.y11 * w3i * w3j + in.z11 * w5i * w5j + tsym +
                                  (diagT - ev2) * delta + 0.5 * (ei * v2j + at(v2, i) * ej);
                    H[3 + j][3 + i] = u11;
                    H[3 + i][3 + j] = u11;
                    H[6 + j][6 + i] = u22;
                    H[6 + i][6 + j] = u22;
                }
                // d1 (rows d, columns th1), d2, and t12 (rows th1, columns th2); their transposes.
                const T d1 = at(c2, i) * w2j + at(c4, i) * w4j - il * (s1ij - ei * u1j);
                const T d2 = at(c3, i) * w3j + at(c5, i) * w5j - il * (s2ij - ei * u2j);
                const T t12m = -kt * ci * cj + in.y12 * w2i * w3j + in.z12 * w4i * w5j -
                               diagT * delta - h * (t22i * t13j - t23i * t12j);
                H[3 + j][i] = d1;
                H[i][3 + j] = d1;
                H[6 + j][i] = d2;
                H[i][6 + j] = d2;
                H[6 + j][3 + i] = t12m;
                H[3 + i][6 + j] = t12m;
                (void)w3i;
                (void)w5i;
            }
            (void)a2j;
            (void)u2j;
        }
    }
}

} // namespace spine::engine::kernel
