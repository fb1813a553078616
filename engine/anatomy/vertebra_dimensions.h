// Per-level dimensions of a vertebra, as the template uses them. SI units (m, rad).
#pragma once

#include <array>
#include <string_view>

namespace spine::engine {

/// Dimensions of one vertebra (or, for the sacrum, of its S1 body and alae). Metres and radians.
/// Definitions follow Panjabi et al. (1991, 1992) where they exist; see resources/data/README.md.
struct VertebraDimensions {
    double endplateWidthUpper = 0;     ///< EPWu: transverse width of the upper endplate
    double endplateDepthUpper = 0;     ///< EPDu: antero-posterior depth of the upper endplate
    double endplateWidthLower = 0;     ///< EPWl
    double endplateDepthLower = 0;     ///< EPDl
    double bodyHeightAnterior = 0;     ///< VBHa: anterior vertebral body height
    double bodyHeightPosterior = 0;    ///< VBHp: posterior vertebral body height
    double pedicleWidth = 0;           ///< PDW: transverse pedicle width (isthmus)
    double pedicleHeight = 0;          ///< PDH: sagittal pedicle height
    double pedicleLength = 0;          ///< posterior body wall to pedicle-lamina junction
    double canalWidth = 0;             ///< SCW: spinal canal width
    double canalDepth = 0;             ///< SCD: spinal canal antero-posterior depth
    double laminaThickness = 0;        ///< lamina thickness at the midline
    double transverseProcessSpan = 0;  ///< tip-to-tip width of the transverse processes
    double transverseProcessAngle = 0; ///< posterior sweep of the processes from the frontal plane
    double spinousProcessLength = 0;   ///< lamina junction to spinous process tip
    double spinousProcessAngle = 0; ///< caudal inclination of the spinous process (0 = horizontal)
    double facetWidth = 0;          ///< articular facet width
    double facetHeight = 0;         ///< articular facet height

    // Dimensions of single special levels, not in the per-level table (pelvis_sacrum.csv):
    double densHeight = 0;      ///< C2: height of the dens above the body's upper surface
    double sacrumLength = 0;    ///< Sacrum: S1 endplate centre to apex
    double sacrumWidth = 0;     ///< Sacrum: maximum width across the alae
    double sacrumThickness = 0; ///< Sacrum: antero-posterior thickness at S1
    double pelvicRadius = 0;    ///< Pelvis: hip-axis centre to S1 endplate centre
    double hipWidth = 0;        ///< Pelvis: distance between the femoral head centres
    double iliacCrestWidth = 0; ///< Pelvis: maximum width across the iliac crests
    double pelvisHeight = 0;    ///< Pelvis: ischial tuberosities to iliac crest
    double pelvisDepth = 0;     ///< Pelvis: ASIS to PSIS

    double meanBodyHeight() const { return 0.5 * (bodyHeightAnterior + bodyHeightPosterior); }
    double meanEndplateDepth() const { return 0.5 * (endplateDepthUpper + endplateDepthLower); }
    double meanEndplateWidth() const { return 0.5 * (endplateWidthUpper + endplateWidthLower); }

    bool operator==(const VertebraDimensions&) const = default;
};

enum class DimensionUnit { Length, Angle };

/// One named parameter of VertebraDimensions: its key in the data files, unit and member.
struct DimensionParameter {
    std::string_view key;   ///< key used in resources/data/vertebra_dimensions.csv
    std::string_view label; ///< human-readable name (English; the GUI translates)
    DimensionUnit unit;
    double VertebraDimensions::*member;
};

/// Every parameter of VertebraDimensions, in display order.
const std::array<DimensionParameter, 18>& dimensionParameters();

/// Looks a parameter up by its data-file key; nullptr if unknown.
const DimensionParameter* findDimensionParameter(std::string_view key);

} // namespace spine::engine
