// The editable description of a patient's spine (the "spec"): what a clinician customises.
// It compiles into an immutable SpineAnatomy (spine_builder.h). SI units (m, kg, rad).
#pragma once

#include "engine/anatomy/level.h"
#include "engine/anatomy/vertebra_dimensions.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace spine::engine {

enum class Sex { Male, Female };

struct SubjectSpec {
    double height = 1.78; ///< m (the chapter's 1.78 m / 70 kg median subject)
    double mass = 70.0;   ///< kg
    Sex sex = Sex::Male;

    bool operator==(const SubjectSpec&) const = default;
};

/// Sagittal alignment targets, as Cobb angles between endplates (radians).
/// Positive lordosis = concave posteriorly; positive kyphosis = concave anteriorly.
struct SagittalProfile {
    double cervicalLordosis = 0; ///< C2 lower endplate to C7 lower endplate
    double thoracicKyphosis = 0; ///< T1 upper endplate to T12 lower endplate
    double lumbarLordosis = 0;   ///< T12 lower endplate to S1 upper endplate
    double pelvicIncidence = 0;  ///< PI
    double pelvicTilt = 0;       ///< PT; sacral slope SS = PI - PT
    double sacralSlope() const { return pelvicIncidence - pelvicTilt; }

    bool operator==(const SagittalProfile&) const = default;
};

/// One level of the template (a vertebra, the sacrum or the pelvis).
/// Side of a curve's convexity (the patient's right is +Z).
enum class CurveSide { Right, Left };

/// A coronal (scoliotic) curve between two end vertebrae, as a clinician specifies it.
struct CoronalCurve {
    std::string upperEnd; ///< upper end vertebra, e.g. "T5"
    std::string apex;     ///< apical vertebra, between the end vertebrae
    std::string lowerEnd; ///< lower end vertebra, e.g. "T12"
    double cobb = 0;      ///< rad, > 0: Cobb angle between the end vertebrae's outer endplates
    CurveSide convexity = CurveSide::Right;
    double apicalRotation = 0; ///< rad, >= 0: axial rotation of the apex towards the convexity
    double bodyWedgeShare = 0; ///< share of the Cobb angle taken by vertebral body wedging [0, 1)

    bool operator==(const CoronalCurve&) const = default;
};

/// For the Sacrum and Pelvis levels, `dims` holds the S1 endplate and the special sacrum/pelvis
/// dimensions; the per-vertebra fields that have no meaning there are zero.
struct LevelSpec {
    std::string name; ///< "C1".."L5", "Sacrum", "Pelvis"
    Region region = Region::Cervical;
    VertebraDimensions dims;
    double mass = 0; ///< kg, segment mass carried by this level
    Eigen::Vector3d inertia =
        Eigen::Vector3d::Zero(); ///< kg m^2, principal, about body axes X, Y, Z
    double discHeightBelow = 0;  ///< m, mid-height of the disc below (0: no disc)
    double discShareBelow = 0;   ///< share of its region's sagittal curve taken by that disc

    bool operator==(const LevelSpec&) const = default;
};

/// The editable whole-spine specification.
struct SpineSpec {
    SubjectSpec subject;
    SagittalProfile sagittal;
    std::vector<LevelSpec> levels; ///< cranial to caudal, as templateLevelNames()
    std::vector<CoronalCurve>
        coronalCurves; ///< scoliotic curves, cranial to caudal (none: straight)

    /// Index of a level by name, or -1.
    int indexOf(std::string_view name) const;
    const LevelSpec& level(std::string_view name) const; ///< throws std::out_of_range

    /// Every value equal (the whole document: what specToJson writes).
    bool operator==(const SpineSpec&) const = default;
};

} // namespace spine::engine
