// The block tangent and its in-place block factorisation. One dense 6x6 block per node in the
// system and per coupled node pair (FeBlockStructure, computed once by FeModel::compile). The
// assembler adds element blocks straight into this storage (no triplets, no sparse matrix); the
// factorisation then works in place:
// - symmetric tangents: block LDL^T, each pivot block split as L_ii D_i L_ii^T (unit lower L_ii,
//   diagonal D_i; an indefinite but non-singular block factors too), off-diagonal blocks
//   V = A L_ii^-T, Schur updates A_ab -= V_a D^-1 V_b^T;
// - non-symmetric tangents (the load stiffness of moments and follower forces, which only touches
//   the loaded nodes' diagonal blocks): block LU with a partially pivoted inverse of each pivot
//   block and a separate upper-triangle copy of the off-diagonal blocks.
// The fixed DOFs of partially fixed nodes are masked (identity rows) at factorisation; fully fixed
// nodes are not in the system. The lane groups at the front of the elimination order (the disc
// chains) are factorised eight at a time in structure-of-arrays form (block_ldlt_lanes.cpp).
// Nothing allocates after allocate().
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace spine::engine {

struct FeBlockStructure;

class BlockLdlt {
public:
    using Matrix6d = Eigen::Matrix<double, 6, 6>;
    using Vector6d = Eigen::Matrix<double, 6, 1>;

    /// Allocates the storage for a structure (once per workspace).
    void allocate(const FeBlockStructure& s, bool nonSymmetric);

    /// Block b (column-major 6x6): diagonal blocks 0..positions-1 (elimination order), then the
    /// off-diagonal blocks (rows: the later-eliminated node).
    double* block(int b) { return m_blocks[static_cast<std::size_t>(b)].data(); }
    const double* block(int b) const { return m_blocks[static_cast<std::size_t>(b)].data(); }
    Matrix6d& matrix(int b) { return m_blocks[static_cast<std::size_t>(b)]; }
    const Matrix6d& matrix(int b) const { return m_blocks[static_cast<std::size_t>(b)]; }
    /// Block b of the assembled tangent (before factorize()): the node block plus, for the
    /// pivot and next blocks of an assembled lane group, its part in the lane input.
    Matrix6d assembled(int b) const;

    /// The assembled lane groups' input (FeBlockStructure::LaneGroup::assembled), per step of
    /// all groups: the pivot blocks (36 entries) and their blocks with the next pivots (36), each
    /// entry a vector of kLanes doubles (lane l: run l), 64-byte aligned.
    double* laneInput() { return laneInputData(); }
    /// Where lane input entry 0 of block b is (entry e at + 8 e), -1 if b has none.
    int laneInputIndex(int b) const {
        return b < static_cast<int>(m_laneInputOf.size())
                   ? m_laneInputOf[static_cast<std::size_t>(b)]
                   : -1;
    }
    static constexpr int kLaneInputStep = 2 * 36 * 8; ///< doubles per step of the lane input

    /// Zeroes every block (before an assembly).
    void setZero();
    /// Multiplies by `factor` every block (the effective tangent cK K of an implicit step).
    void scale(double factor);

    /// out(6N, node-major) = K v (before factorize(); K as assembled, fixed DOFs not masked; the
    /// rows of fully fixed nodes are left unchanged).
    void multiply(const FeBlockStructure& s, const Eigen::VectorXd& v, Eigen::VectorXd& out) const;

    /// Factorises in place. False if a pivot is zero or not finite.
    bool factorize(const FeBlockStructure& s);
    /// Solves K x = b in place (b: 6N node-major; the entries of fixed DOFs must be 0 and stay 0).
    void solveInPlace(const FeBlockStructure& s, Eigen::VectorXd& b) const;
    /// factorize() and solveInPlace() in one: the forward substitution runs inside the
    /// factorisation, node by node. False (b undefined) if a pivot is zero or not finite.
    bool factorizeAndSolve(const FeBlockStructure& s, Eigen::VectorXd& b);

    bool nonSymmetric() const { return m_nonSymmetric; }

private:
    bool factorizeSymmetric(const FeBlockStructure& s, double* forward);
    /// The same with AVX-512 block kernels (one masked 8-wide vector per 6-row block column),
    /// used when the CPU has AVX-512 (m_avx512; x86-64 GCC/Clang builds only).
    bool factorizeSymmetricAvx512(const FeBlockStructure& s, double* forward);
    void backward(const FeBlockStructure& s, double* x) const;
    bool factorizeGeneral(const FeBlockStructure& s);
    void mask(const FeBlockStructure& s);
    // The lane groups (block_ldlt_lanes.cpp): positions [0, s.lanePositions).
    void allocateLanes(const FeBlockStructure& s);
    bool factorizeLanes(const FeBlockStructure& s, double* forward);
    void forwardLanes(const FeBlockStructure& s, double* x) const;
    void backwardLanes(const FeBlockStructure& s, double* x) const;
    double* laneData();
    const double* laneData() const;
    double* laneInputData();
    const double* laneInputData() const;

    bool m_nonSymmetric = false;
    bool m_avx512 = false;
    /// AVX-512 path: per neighbour of the pivot, its V and V D^-1 blocks with 8-row columns
    /// (48 doubles each, 64-byte aligned inside the vector).
    std::vector<double> m_scratch;
    std::vector<Matrix6d, Eigen::aligned_allocator<Matrix6d>> m_blocks;
    std::vector<Matrix6d, Eigen::aligned_allocator<Matrix6d>> m_upper; ///< LU: upper blocks
    std::vector<Matrix6d, Eigen::aligned_allocator<Matrix6d>> m_tmp;   ///< scaled V blocks
    std::vector<Vector6d, Eigen::aligned_allocator<Vector6d>> m_dinv;  ///< per position: 1/D
    /// Lane groups: per step, the factor of its pivots and the forward substitution's u in
    /// 8-wide vectors (64-byte aligned inside the vector); an idle lane's pivot, blocks and x.
    std::vector<double> m_laneStorage;
    std::vector<double> m_laneInputStorage;
    std::vector<int> m_laneInputOf; ///< per block: index into the lane input, -1 if none
    std::array<double, 36> m_identity{};
    std::array<double, 36> m_zeroBlock{};
    std::array<double, 6> m_dummyX{};
};

} // namespace spine::engine
