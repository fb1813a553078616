// The compiled, immutable FE model: nodes, elements in solver form, constraints, the DOF numbering
// and the fill-reducing ordered sparsity pattern of the tangent. Shared (const) by all threads;
// each thread owns its FeState and FeWorkspace.
#pragma once

#include "engine/fe/beam_element.h"
#include "engine/fe/fe_model_spec.h"

#include <Eigen/SparseCore>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace spine::engine {

/// Thrown by FeModel::compile for an invalid or under-constrained spec; what() names the problem.
class FeModelError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A point on a node, offset given in the node frame.
struct FeEnd {
    int node = -1;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

struct FeBeam {
    std::array<FeEnd, 2> end;
    Eigen::Vector3d nodeChord0 = Eigen::Vector3d::Zero(); ///< X0[end 1 node] - X0[end 0 node]
    std::array<Eigen::Matrix3d, 2> Q; ///< element reference triad in each end node's frame
    BeamSection section;
    int spec = -1;                   ///< index into FeModelSpec::beams
    BeamStiffness stiffness;         ///< the section's local stiffness, precomputed
    std::array<bool, 2> identityQ{}; ///< Q[k] is the identity (the triad is the node frame)
    std::array<bool, 2> offset{};    ///< end k is offset from its node
};

/// Four beams evaluated together by the assembler (one per vector lane; batches of beams without
/// end offsets first, then batches of beams with offsets), with
/// their local stiffness in lane order (BeamStiffness fields L0, axial, torsion, y11, y12, z11,
/// z12).
struct FeBeamBatch {
    std::array<int, 4> beam{}; ///< beam indices (lanes >= count repeat the last one)
    int count = 0;
    std::array<std::array<double, 4>, 7> stiffness{};
};

/// Where an element's 6x6 node blocks are in the block tangent (see FeBlockStructure).
struct FeElementBlocks {
    int diag0 = -1;          ///< diagonal block of end 0's node, -1 if that node is fully fixed
    int diag1 = -1;          ///< diagonal block of end 1's node
    int off = -1;            ///< off-diagonal block of the two nodes, -1 if none
    bool offRowsEnd1 = true; ///< the off block's rows are end 1's node (else end 0's)
    /// The assembler's first write to diag0 / diag1 / off (beams only, not trusses): it
    /// stores instead of adding, and the block is not zeroed first (FeModel::zeroBlocks).
    bool first0 = false, first1 = false, firstOff = false;
};

/// The node-block structure of the tangent (one dense 6x6 block per node and per coupled node
/// pair) and the symbolic analysis of its block LDL^T, done once at compile time: a minimum-degree
/// elimination order of the node graph (a chain or tree of beams is eliminated leaves-first with
/// no fill; the ligament trusses only couple vertebra blocks), the off-diagonal blocks including
/// fill, and the Schur-complement update lists. Fully fixed nodes are not in the system; the fixed
/// DOFs of partially fixed nodes are masked (identity rows) by the factorisation.
struct FeBlockStructure {
    int nodes = 0;      ///< N
    int positions = 0;  ///< nodes in the system (with a free DOF); diagonal blocks 0..positions-1
    int blockCount = 0; ///< diagonal + off-diagonal blocks
    std::vector<int> order;    ///< elimination position -> node; block p is its diagonal block
    std::vector<int> position; ///< node -> position (= diagonal block), -1 if fully fixed
    std::vector<int> nbrStart; ///< per position: range in nbrNode / nbrBlock
    std::vector<int> nbrPos;   ///< positions of the later-eliminated neighbours
    std::vector<int> nbrBlock; ///< off-diagonal block (rows: the neighbour, columns: the node)
    std::vector<int> updStart; ///< per position: range in upd
    std::vector<int> upd;      ///< triples (ka, kb, target block): target -= L_ka V_kb^T
    int maxNeighbours = 0;
    std::vector<int> partialNodes; ///< positions of nodes with some, not all, DOFs fixed
    std::vector<std::array<bool, 6>> partialFixed; ///< their fixed DOFs
    std::vector<int> partialIndex; ///< per position: index into partialNodes, -1 if none
    /// Per partial node: the off-diagonal blocks touching it, with 1 if the node is the row node.
    std::vector<int> maskStart, maskBlock, maskRow;

    /// Lane groups: independent runs of pivots eliminated side by side, one run per lane of an
    /// 8-wide vector (BlockLdlt works on them in structure-of-arrays form). A run is a path of
    /// pivots p_1 .. p_m, each with exactly two later neighbours: the next pivot of the run (for
    /// p_m: a node outside the runs) and one anchor node common to the whole run (outside the
    /// runs), whose only earlier neighbour is the previous pivot of the run (p_1 has none): the
    /// half of a disc's chain of beam nodes from one vertebra to the middle, the vertebra being
    /// the anchor. The groups' positions come first in the elimination order: group g's pivot k
    /// of lane l is position first + k lanes + l.
    struct LaneGroup {
        int first = 0;
        int lanes = 0;     ///< runs in the group (<= kLanes; the other vector lanes idle)
        int steps = 0;     ///< pivots per run
        int firstStep = 0; ///< index of its first step among all groups' steps
        /// The beams joining consecutive pivots of its runs (FeModel::laneBeamBatches) and the
        /// pivots' masses are assembled straight into the group's structure-of-arrays input
        /// (BlockLdlt::laneInput), not into the node blocks: a symmetric tangent, no partially
        /// fixed pivot, one beam without offsets from each pivot (its end 0) to the next.
        bool assembled = false;
    };
    static constexpr int kLanes = 8;
    std::vector<LaneGroup> laneGroups;
    int lanePositions = 0; ///< positions [0, lanePositions) belong to the lane groups
    /// Per lane position: which of its two neighbours (0: the lower position) is the anchor.
    std::vector<int> laneAnchorSlot;
    /// Per lane position: 1 if its block with the anchor has element terms (else it is fill:
    /// its value comes from the previous pivot of the run alone).
    std::vector<char> laneAnchorEdge;
    /// Per lane position: the block of its next neighbour, of its anchor (-1 if fill only).
    std::vector<int> laneNextBlock, laneAnchorBlock;
    /// Per lane position of an assembled group: 1 if its diagonal node block also has terms
    /// (an element other than the group's beams, or the initial attachment of a load slot);
    /// else that block is unused: a load the state attaches there adds its terms to the
    /// group's input (BlockLdlt::laneInput) instead.
    std::vector<char> laneDiagTerms;
};

/// Four beams joining the pivots of step k of a lane group to those of step k + 1, lanes
/// 4 half .. 4 half + 3 (FeBlockStructure::LaneGroup::assembled).
struct FeLaneBeamBatch {
    FeBeamBatch batch;
    int step = 0; ///< global step index of the pivots at the beams' end 0
    int half = 0;
    bool firstOfRun = false;          ///< step 0: the beams store into the pivots' input, else add
    std::array<double, 4> laneMask{}; ///< 1 for a beam of the batch, 0 for a padding lane
};

struct FeTruss {
    std::array<FeEnd, 2> end;
    Eigen::Vector3d nodeChord0 = Eigen::Vector3d::Zero(); ///< X0[end 1 node] - X0[end 0 node]
    double L0 = 0;
    double EA = 0;
    bool tensionOnly = true;
    double toeStrain = 0;
    double pretension = 0;
    int spec = -1;
};

/// A force slot: whether it is a follower force (the model's: it decides the tangent's
/// symmetry) and its initial attachment and value (the spec's; FeState::forceAt / force hold the
/// ones in use).
struct FeForce {
    FeEnd at;
    Eigen::Vector3d force = Eigen::Vector3d::Zero(); ///< in W, or in the node frame if follower
    bool follower = false;
};

/// A moment slot: follower or not, initial node and value (FeState::momentNode / moment).
struct FeMoment {
    int node = -1;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero(); ///< in W, or in the node frame if follower
    bool follower = false;
};

/// A virtual spring slot: its initial attachment (FeState::springAt).
struct FeSpring {
    FeEnd at;
};

class FeModel {
public:
    using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

    /// Validates and compiles. Throws FeModelError naming the field, or, when the model is
    /// under-constrained, naming the free motions.
    static std::shared_ptr<const FeModel> compile(const FeModelSpec& spec);

    int nodeCount() const { return static_cast<int>(m_spec.nodes.size()); }
    int dofCount() const { return 6 * nodeCount(); }
    int freeDofCount() const { return m_freeCount; }
    const FeModelSpec& spec() const { return m_spec; }

    // Reference configuration and lumped inertia.
    std::vector<Eigen::Vector3d> X0;
    std::vector<Eigen::Matrix3d> R0;
    std::vector<double> mass;                 ///< kg per node (incl. lumped element mass)
    std::vector<Eigen::Matrix3d> inertiaBody; ///< kg m^2 per node, node frame
    std::vector<Eigen::Matrix3d> inertiaBodyInv;

    std::vector<FeBeam> beams;
    std::vector<FeTruss> trusses;
    /// The load slots (spec forces, moments, springs): where loads can act and of what kind;
    /// their attachments and values are state inputs (FeLoadInputs), initially these.
    std::vector<FeForce> forces;
    std::vector<FeMoment> moments;
    std::vector<FeSpring> springs;

    std::vector<std::array<bool, 6>> fixed; ///< per node (defines the DOF numbering)
    /// Per node: the spec's prescribed values of its fixed DOFs, the initial FeState::prescribed.
    std::vector<std::array<double, 6>> prescribed;
    std::vector<int> dofToFree; ///< 6N -> permuted free index or -1
    std::vector<int> freeToDof; ///< permuted free index -> DOF

    /// Upper triangle of the tangent in permuted free-DOF numbering (values zero: the pattern).
    SparseMatrix pattern;
    /// Positions in pattern.valuePtr() of each element's 12x12 (row-major) entries, -1 if skipped.
    std::vector<int> beamMap, trussMap, nodeMap; ///< nodeMap: 36 per node (6x6 diagonal block)

    /// Position of entry (i, j) (DOF numbers) in pattern values, -1 if not stored (fixed or lower).
    int valueIndex(int dofI, int dofJ) const;

    /// The block tangent's structure (the solvers' fast path; `pattern` is the scalar view used
    /// by the compile-time mechanism check and by tests).
    FeBlockStructure blocks;
    std::vector<FeElementBlocks> beamBlocks, trussBlocks;
    std::vector<FeBeamBatch> beamBatches; ///< the beams (but the lane beams), four at a time
    std::vector<FeLaneBeamBatch> laneBeamBatches; ///< by group, step, half
    /// With lane beam batches: all beams in beamBatches' order, for the forces alone (the
    /// explicit step: a chain's consecutive beams side by side read neighbouring node states).
    std::vector<FeBeamBatch> forceBatches;
    /// Per step of the assembled lane groups: its pivots' masses and isotropic rotational
    /// inertias by lane (0 for an idle lane), if every one is isotropic (else not listed: the
    /// step's pivots get theirs one by one).
    struct LaneMass {
        int step = 0;
        std::array<double, 8> mass{}, inertia{};
    };
    std::vector<LaneMass> laneMasses;
    /// Per position: 1 if its mass is in laneMasses.
    std::vector<char> massInLanes;
    /// Blocks the assembler zeroes before the elements are added: those not first written by a
    /// beam (FeElementBlocks::first0..), e.g. the fill blocks and those first touched by a truss.
    std::vector<int> zeroBlocks;
    std::vector<int> fixedDofs;           ///< DOF numbers (6 n + k) of the fixed DOFs
    std::vector<double> freeMask;         ///< 6N: 1 for a free DOF, 0 for a fixed one
    std::vector<double> isotropicInertia; ///< per node: j if inertiaBody = j I, else -1
    /// 6N: the lumped mass per DOF (m, m, m, j, j, j; 0 for the rotations of a node whose
    /// inertia is not isotropic, which anisotropicNodes lists).
    std::vector<double> massDiagonal;
    std::vector<int> anisotropicNodes;
    std::vector<int> constrainedNodes; ///< nodes with a fixed DOF
    /// True if the tangent has non-symmetric terms (the load stiffness of moments and of follower
    /// forces): the block solver then uses a block LU instead of the block LDL^T.
    bool nonSymmetricTangent = false;

private:
    FeModelSpec m_spec;
    int m_freeCount = 0;

    void build();
    void buildBlockStructure(bool laneGroups = true);
    void buildLaneAssembly(std::vector<char>& laneBeam);
    void checkConstrained() const;
};

} // namespace spine::engine
