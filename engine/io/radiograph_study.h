// A radiograph study as the user builds it: the AP and lateral images, their calibration and
// the marks, saved with the project; and how a biplanar fit becomes a patient spec.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/anatomy/spine_spec.h"
#include "engine/io/radiograph.h"
#include "engine/io/radiograph_calibration.h"
#include "engine/io/radiograph_marks.h"
#include "engine/io/radiograph_view.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace spine::engine {

/// Which way a coronal image is displayed / a lateral faces.
enum class ImageOrientation {
    CoronalAp,          ///< AP radiological: the patient's right on the image's left
    CoronalPa,          ///< PA seen from behind: the patient's right on the image's right
    LateralFacingRight, ///< anterior to the right of the image
    LateralFacingLeft,  ///< anterior to the left of the image
};

/// One image of the study: the file, how it is oriented, its calibration and the marks on it.
struct StudyImage {
    std::string path; ///< as chosen by the user (the project stores it as given)
    ImageOrientation orientation = ImageOrientation::CoronalAp;
    int width = 0, height = 0; ///< pixels, as loaded (0: not loaded)
    double pixelSpacingX = 0;  ///< m per pixel (0: not calibrated)
    double pixelSpacingY = 0;
    SpacingSource spacingSource = SpacingSource::None;
    std::optional<CalibrationMarker> marker; ///< the marker the user drew, when calibrated so
    ViewMarks marks;

    bool loaded() const { return width > 0 && height > 0; }
    bool operator==(const StudyImage&) const = default;
    bool calibrated() const { return pixelSpacingX > 0 && pixelSpacingY > 0; }
    ViewPlane plane() const;
};

/// The AP and lateral images of one patient, taken together (EOS-like or calibrated films):
/// their top rows lie at the same height and each image's central column on the patient's
/// vertical axis. That fixes the projection of each (parallel model).
struct RadiographStudy {
public:
    StudyImage coronal = imageOf(ImageOrientation::CoronalAp);
    StudyImage sagittal = imageOf(ImageOrientation::LateralFacingRight);
    /// World height (m) of the top row of both images: only shifts the fitted spine as a whole.
    double topRowHeight = 0.75;

    bool empty() const { return coronal.path.empty() && sagittal.path.empty(); }
    /// Every value equal (what radiographStudyToJson writes).
    bool operator==(const RadiographStudy&) const = default;

private:
    static StudyImage imageOf(ImageOrientation orientation) {
        StudyImage image;
        image.orientation = orientation;
        return image;
    }
};

/// The projection of a study image (parallel, the study's conventions). For an uncalibrated image
/// a 1 mm placeholder spacing is used: angles (tilts, Cobb) are right, lengths are not.
RadiographView studyView(const StudyImage& image, double topRowHeight);

/// A study file that cannot be read; the message names the origin and the field.
class StudyFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr int kRadiographStudyVersion = 1;

/// A study as a JSON document (an object: a project embeds it under "radiographs"), keys in
/// sorted order. Lengths in m, pixel positions in image pixels (column, row), exactly
/// round-tripped.
nlohmann::ordered_json radiographStudyJson(const RadiographStudy& study);

/// radiographStudyJson as text (indent 2, a final newline).
std::string radiographStudyToJson(const RadiographStudy& study);

/// Reads what radiographStudyToJson wrote. Throws StudyFileError naming `origin` and the field.
RadiographStudy radiographStudyFromJson(const std::string& text, const std::string& origin);

/// radiographStudyFromJson of a parsed document.
RadiographStudy radiographStudyFromDocument(const nlohmann::json& document,
                                            const std::string& origin);

/// What a biplanar fit says about the patient.
struct FittedSpec {
    SpineSpec spec;
    std::vector<std::string> notes; ///< what was taken and what was kept, for the user
};

/// The fit as a spec on top of `current`: the sagittal angles measured on the fitted spine where
/// the fit spans them (thoracic kyphosis: T1 and T12 fitted; lumbar lordosis: T12 and the sacrum's
/// S1 endplate; cervical lordosis: C2 and C7), the others kept with a note; its coronal curves of
/// at least `minimumCobb` (rad) with their end vertebrae, apex and Cobb angle (a curve ending on
/// the unfitted sacrum ends on L5 instead). Pelvic parameters, dimensions and the subject are
/// kept. Apical rotation is 0: a fit without pedicle marks cannot see it.
FittedSpec specFromFittedSpine(const SpineSpec& current, const SpineAnatomy& fitted,
                               const std::vector<std::string>& fittedLevels,
                               double minimumCobb = 0.17453292519943295);

} // namespace spine::engine
