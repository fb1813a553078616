// The per-level dimensions a scanned vertebra's landmarks determine, for the patient spec.
#pragma once

#include "engine/anatomy/spine_spec.h"
#include "engine/io/landmark_extraction.h"

#include <string>
#include <vector>

namespace spine::engine {

struct ScanDimensionChange {
    std::string key;   ///< dimension key (vertebra_dimensions.csv), e.g. "transverse_process_span"
    double before = 0; ///< SI
    double after = 0;  ///< SI
};

struct ScanDimensions {
    VertebraDimensions dims;                  ///< the level's dimensions with the scan's applied
    std::vector<ScanDimensionChange> changes; ///< what changed
};

/// Inverts the template's landmark construction (spine_builder) for the landmarks the scan gave
/// (extracted in the level's frame V): the mean body height from |A - B| along Y (both body
/// heights scaled, their wedge kept), the transverse process span and sweep angle from C and D,
/// the spinous process length and inclination from E. For the atlas (C1) only the body height and
/// span. Landmarks not found change nothing. The template's landmarks give its dimensions back.
ScanDimensions dimensionsFromScannedLandmarks(const LevelSpec& level,
                                              const ExtractedLandmarks& extracted);

} // namespace spine::engine
