// Rotation helpers on SO(3): skew matrices, exponential and logarithm maps (spatial rotation
// vectors).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace spine::engine {

/// [v]x, the matrix with [v]x w = v x w.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d s;
    s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return s;
}

/// exp([theta]x): the rotation by |theta| about theta/|theta| (Rodrigues), exact for any angle.
/// R = I + s [theta]x + c [theta]x^2 = (1 - c a^2) I + s [theta]x + c theta theta^T, with
/// s = sin(a)/a and c = (1 - cos a)/a^2; below a = 0.01 (the rotation increments of a time step)
/// s and c are their Taylor series to a^8, exact to round-off (truncation < 1e-22).
/// s = sin(a)/a and c = (1 - cos a)/a^2 from a^2 (the series below a = 0.01, multiplied by the
/// reciprocals of its denominators: no divisions on the real-time path).
inline void rodriguesCoefficients(double a2, double& s, double& c) {
    if (a2 < 1e-4) {
        constexpr double k6 = 1.0 / 6.0, k20 = 1.0 / 20.0, k42 = 1.0 / 42.0, k72 = 1.0 / 72.0;
        constexpr double k12 = 1.0 / 12.0, k30 = 1.0 / 30.0, k56 = 1.0 / 56.0, k90 = 1.0 / 90.0;
        s = 1.0 - a2 * k6 * (1.0 - a2 * k20 * (1.0 - a2 * k42 * (1.0 - a2 * k72)));
        c = 0.5 * (1.0 - a2 * k12 * (1.0 - a2 * k30 * (1.0 - a2 * k56 * (1.0 - a2 * k90))));
    } else {
        const double a = std::sqrt(a2);
        s = std::sin(a) / a;
        c = (1.0 - std::cos(a)) / a2;
    }
}

inline Eigen::Matrix3d expSo3(const Eigen::Vector3d& theta) {
    const double a2 = theta.squaredNorm();
    double s = 0;
    double c = 0;
    rodriguesCoefficients(a2, s, c);
    const double x = theta.x();
    const double y = theta.y();
    const double z = theta.z();
    const double d = 1.0 - c * a2;
    Eigen::Matrix3d r;
    r << d + c * x * x, c * x * y - s * z, c * x * z + s * y, //
        c * x * y + s * z, d + c * y * y, c * y * z - s * x,  //
        c * x * z - s * y, c * y * z + s * x, d + c * z * z;
    return r;
}

/// The rotation vector theta with expSo3(theta) == r, |theta| <= pi.
inline Eigen::Vector3d logSo3(const Eigen::Matrix3d& r) {
    const double cosA = std::clamp((r.trace() - 1.0) * 0.5, -1.0, 1.0);
    const double a = std::acos(cosA);
    const Eigen::Vector3d w(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
    if (a < 1e-6) {
        return 0.5 * (1.0 + a * a / 6.0) * w;
    }
    if (a > 3.14159 - 1e-3) {
        // Near pi: take the axis from the symmetric part.
        const Eigen::Matrix3d b = 0.5 * (r + Eigen::Matrix3d::Identity());
        int k = 0;
        b.diagonal().maxCoeff(&k);
        Eigen::Vector3d axis = b.col(k) / std::sqrt(std::max(b(k, k), 1e-300));
        if (axis.dot(w) < 0) {
            axis = -axis;
        }
        return a * axis.normalized();
    }
    return a / (2.0 * std::sin(a)) * w;
}

/// Re-orthonormalises a rotation matrix that has drifted by round-off.
inline void orthonormalize(Eigen::Matrix3d& r) {
    Eigen::Vector3d x = r.col(0).normalized();
    Eigen::Vector3d y = r.col(1) - x.dot(r.col(1)) * x;
    y.normalize();
    r.col(0) = x;
    r.col(1) = y;
    r.col(2) = x.cross(y);
}

} // namespace spine::engine
