// Corotational 3D shear-deformable (Timoshenko; Euler-Bernoulli for Phi = 0) beam with exact large
// rigid rotations (2 nodes, 6 DOF each).
//
// The strain measures are objective scalar products of the chord e1 = (p2 - p1)/l and the current
// nodal triads t_ik (columns of R_i Q_i): axial s0 = l - L0; torsion s1 = (t13.t22 - t12.t23)/2;
// bending about local axis 2: s2 = e1.t13, s3 = e1.t23; about local axis 3: s4 = -e1.t12, s5 =
// -e1.t22. They equal the chord-relative rotations of the classical corotational element up to
// O(theta^3) per element, so rigid motions of any size are exact and the mesh converges to the
// geometrically exact (elastica) solution. Energy: 1/2 s^T C s with the exact local stiffness of a
// straight shear-deformable (Timoshenko) beam: EA/L, GJ/L and, per bending plane,
// EI/(L (1 + Phi)) [4 + Phi, 2 - Phi; 2 - Phi, 4 + Phi] on the chord-relative end rotations
// (Phi = 12 E I / (kappa G A L^2); Phi = 0 is Euler-Bernoulli). The symmetric mode (both ends
// rotated alike against the chord) is the shear angle gamma, of energy 1/2 kappa G A L gamma^2 /
// (1 + 1/Phi): short thick segments (disc subdivisions) are governed by kappa G A / L, not by
// 12 E I / L^3. The tangent is the exact Hessian of the energy in the exponential chart x_i + dx_i,
// exp([dth_i]) R_i (spatial spins), i.e. symmetric and consistent for Newton on SO(3).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace spine::engine {

using Vector12d = Eigen::Matrix<double, 12, 1>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;

struct BeamSection {
    double L0 = 0;  ///< reference length (m)
    double EA = 0;  ///< axial rigidity (N)
    double GJ = 0;  ///< torsional rigidity (N m^2)
    double EIy = 0; ///< bending rigidity about local axis 2 (N m^2)
    double EIz = 0; ///< bending rigidity about local axis 3 (N m^2)
    /// Timoshenko shear-deformation parameters Phi = 12 E I / (kappa G A L0^2) of bending about
    /// local axes 2 and 3 (0: Euler-Bernoulli, no shear deformation).
    double phi2 = 0;
    double phi3 = 0;
};

/// Local generalised stresses of a beam (for output).
struct BeamStress {
    double axial = 0;    ///< N, tension positive
    double torsion = 0;  ///< N m
    double moment2a = 0; ///< N m, about local axis 2 at end a
    double moment2b = 0; ///< N m, about local axis 2 at end b
    double moment3a = 0; ///< N m, about local axis 3 at end a
    double moment3b = 0; ///< N m, about local axis 3 at end b
};

/// The local stiffness of a section in the form the chord kernel uses (precomputed once per element
/// in the compiled model): EA/L0, GJ/L0 and, per bending plane, the diagonal and off-diagonal
/// coefficients EI/L0 (4 + Phi)/(1 + Phi) and EI/L0 (2 - Phi)/(1 + Phi).
struct BeamStiffness {
    double L0 = 0;
    double axial = 0;        ///< EA/L0
    double torsion = 0;      ///< GJ/L0
    double y11 = 0, y12 = 0; ///< bending about local axis 2
    double z11 = 0, z12 = 0; ///< bending about local axis 3
};
BeamStiffness beamStiffness(const BeamSection& s);

/// Gradient of a beam's energy with respect to its chord d = p2 - p1 and the spins of its end
/// triads (the element's internal forces: -gd on end 1, +gd on end 2, g1 and g2 the end moments).
struct BeamChordForce {
    Eigen::Vector3d gd, g1, g2;
};

/// The consistent tangent in the same variables q = (d, th1, th2): a symmetric 9x9 matrix stored
/// by columns, each column as its three row blocks (d, th1, th2) of 3 entries padded to 4 (the
/// layout of the assembler's vector scatter; the pad lane is not meaningful).
struct BeamChordTangent {
    alignas(32) double c[9][3][4];
    /// The 3x3 block of rows in block r, columns in block q (0: d, 1: th1, 2: th2).
    Eigen::Matrix3d block(int r, int q) const {
        Eigen::Matrix3d m;
        for (int j = 0; j < 3; ++j) {
            for (int i = 0; i < 3; ++i) {
                m(i, j) = c[3 * q + j][r][i];
            }
        }
        return m;
    }
    /// Sets the 3x3 block (r, q) (and nothing else).
    void setBlock(int r, int q, const Eigen::Matrix3d& m) {
        for (int j = 0; j < 3; ++j) {
            for (int i = 0; i < 3; ++i) {
                c[3 * q + j][r][i] = m(i, j);
            }
            c[3 * q + j][r][3] = 0.0;
        }
    }
};

/// The chord kernel: the same element as evaluateBeamChord (identical energy, forces and tangent
/// to round-off) in the 9 chord variables, from the second and third columns of the end triads
/// (t12, t13 of end 1, t22, t23 of end 2). No 12x12 matrix is formed: the four bending measures'
/// geometric terms collapse to two weighted triad vectors and the material part is a sum of 3x3
/// outer products. Returns the strain energy.
double evaluateBeamKernel(const BeamStiffness& k, const Eigen::Vector3d& d,
                          const Eigen::Vector3d& t12, const Eigen::Vector3d& t13,
                          const Eigen::Vector3d& t22, const Eigen::Vector3d& t23, BeamChordForce& f,
                          BeamChordTangent* H, BeamStress* stress = nullptr);

/// Evaluates a beam whose end points are p1, p2 and end triads T1, T2 (columns: local axes 1, 2,
/// 3). Returns the strain energy; g receives the gradient w.r.t. (dp1, dth1, dp2, dth2) (the
/// element's internal force vector) and, if H is non-null, the consistent tangent.
double evaluateBeam(const BeamSection& s, const Eigen::Vector3d& p1, const Eigen::Matrix3d& T1,
                    const Eigen::Vector3d& p2, const Eigen::Matrix3d& T2, Vector12d& g,
                    Matrix12d* H, BeamStress* stress = nullptr);

/// The same with the chord d = p2 - p1 given directly (computed from displacements, accurately).
double evaluateBeamChord(const BeamSection& s, const Eigen::Vector3d& d, const Eigen::Matrix3d& T1,
                         const Eigen::Matrix3d& T2, Vector12d& g, Matrix12d* H,
                         BeamStress* stress = nullptr);

} // namespace spine::engine
