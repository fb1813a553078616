#include "engine/io/radiograph_study.h"

#include "engine/anatomy/measures.h"
#include "engine/document/document_reader.h"
#include "engine/document/units.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace spine::engine {

namespace {

using nlohmann::json;

const char* orientationKey(ImageOrientation o) {
    switch (o) {
    case ImageOrientation::CoronalAp:
        return "coronal_ap";
    case ImageOrientation::CoronalPa:
        return "coronal_pa";
    case ImageOrientation::LateralFacingRight:
        return "lateral_facing_right";
    case ImageOrientation::LateralFacingLeft:
        return "lateral_facing_left";
    }
    return "coronal_ap";
}

const char* spacingKey(SpacingSource s) {
    switch (s) {
    case SpacingSource::None:
        return "none";
    case SpacingSource::DicomPixelSpacing:
        return "dicom_pixel_spacing";
    case SpacingSource::DicomImagerSpacing:
        return "dicom_imager_spacing";
    case SpacingSource::DicomImagerMagnified:
        return "dicom_imager_magnified";
    case SpacingSource::DicomNominalScanned:
        return "dicom_nominal_scanned";
    case SpacingSource::Marker:
        return "marker";
    }
    return "none";
}

json point(const Eigen::Vector2d& p) {
    return json::array({p.x(), p.y()});
}
json line(const EndplateLine& l) {
    return json::array({point(l.p0), point(l.p1)});
}

json imageToJson(const StudyImage& im) {
    json j = {{"path", im.path},
              {"orientation", orientationKey(im.orientation)},
              {"width_px", im.width},
              {"height_px", im.height},
              {"pixel_spacing_m", json::array({im.pixelSpacingX, im.pixelSpacingY})},
              {"spacing_source", spacingKey(im.spacingSource)}};
    if (im.marker)
        j["marker"] = {{"p0_px", point(im.marker->p0)},
                       {"p1_px", point(im.marker->p1)},
                       {"length_m", im.marker->length}};
    json marks = json::array();
    for (const auto& m : im.marks) {
        json v = {{"level", m.level}};
        if (m.upper)
            v["upper_px"] = line(*m.upper);
        if (m.lower)
            v["lower_px"] = line(*m.lower);
        marks.push_back(v);
    }
    j["marks"] = marks;
    return j;
}

[[noreturn]] void raiseStudyError(const std::string& message) {
    throw StudyFileError(message);
}

using Reader = DocumentReader;

Eigen::Vector2d readPoint(const Reader& r, const json& j, const std::string& path) {
    if (!j.is_array() || j.size() != 2)
        r.fail(path, "expected a pixel position [column, row]");
    return {r.number(j[0], path + "[0]"), r.number(j[1], path + "[1]")};
}

EndplateLine readLine(const Reader& r, const json& j, const std::string& path) {
    if (!j.is_array() || j.size() != 2)
        r.fail(path, "expected two corners [[column, row], [column, row]]");
    return {readPoint(r, j[0], path + "[0]"), readPoint(r, j[1], path + "[1]")};
}

StudyImage imageFromJson(const json& j, const Reader& r, const std::string& path, bool coronal) {
    if (!j.is_object())
        r.fail(path, "expected an object");
    StudyImage im;
    im.orientation = coronal ? ImageOrientation::CoronalAp : ImageOrientation::LateralFacingRight;
    if (j.contains("path"))
        im.path = r.string(j["path"], path + ".path");
    if (j.contains("orientation")) {
        const std::string o = r.string(j["orientation"], path + ".orientation");
        const ImageOrientation all[] = {ImageOrientation::CoronalAp, ImageOrientation::CoronalPa,
                                        ImageOrientation::LateralFacingRight,
                                        ImageOrientation::LateralFacingLeft};
        bool found = false;
        for (ImageOrientation c : all)
            if (o == orientationKey(c)) {
                im.orientation = c;
                found = true;
            }
        const bool isCoronal = im.orientation == ImageOrientation::CoronalAp ||
                               im.orientation == ImageOrientation::CoronalPa;
        if (!found || isCoronal != coronal)
            r.fail(path + ".orientation", "'" + o + "' is not an orientation of this view");
    }
    if (j.contains("width_px"))
        im.width = static_cast<int>(r.number(j["width_px"], path + ".width_px"));
    if (j.contains("height_px"))
        im.height = static_cast<int>(r.number(j["height_px"], path + ".height_px"));
    if (j.contains("pixel_spacing_m")) {
        const Eigen::Vector2d s = readPoint(r, j["pixel_spacing_m"], path + ".pixel_spacing_m");
        if (s.x() < 0 || s.y() < 0)
            r.fail(path + ".pixel_spacing_m", "negative spacing");
        im.pixelSpacingX = s.x();
        im.pixelSpacingY = s.y();
    }
    if (j.contains("spacing_source")) {
        const std::string s = r.string(j["spacing_source"], path + ".spacing_source");
        bool found = false;
        for (SpacingSource c :
             {SpacingSource::None, SpacingSource::DicomPixelSpacing,
              SpacingSource::DicomImagerSpacing, SpacingSource::DicomImagerMagnified,
              SpacingSource::DicomNominalScanned, SpacingSource::Marker})
            if (s == spacingKey(c)) {
                im.spacingSource = c;
                found = true;
            }
        if (!found)
            r.fail(path + ".spacing_source", "unknown spacing source '" + s + "'");
    }
    if (j.contains("marker")) {
        const json& m = j["marker"];
        if (!m.is_object())
            r.fail(path + ".marker", "expected an object");
        CalibrationMarker marker;
        marker.p0 = readPoint(r, m.value("p0_px", json()), path + ".marker.p0_px");
        marker.p1 = readPoint(r, m.value("p1_px", json()), path + ".marker.p1_px");
        marker.length = r.number(m.value("length_m", json()), path + ".marker.length_m");
        im.marker = marker;
    }
    if (j.contains("marks")) {
        const json& marks = j["marks"];
        if (!marks.is_array())
            r.fail(path + ".marks", "expected an array");
        for (std::size_t i = 0; i < marks.size(); ++i) {
            const std::string mp = path + ".marks[" + std::to_string(i) + "]";
            if (!marks[i].is_object())
                r.fail(mp, "expected an object");
            VertebraMarks vm;
            vm.level = r.string(marks[i].value("level", json()), mp + ".level");
            if (regionOfLevel(vm.level) == std::nullopt)
                r.fail(mp + ".level", "unknown level '" + vm.level + "'");
            if (marks[i].contains("upper_px"))
                vm.upper = readLine(r, marks[i]["upper_px"], mp + ".upper_px");
            if (marks[i].contains("lower_px"))
                vm.lower = readLine(r, marks[i]["lower_px"], mp + ".lower_px");
            im.marks.push_back(vm);
        }
    }
    return im;
}

} // namespace

ViewPlane StudyImage::plane() const {
    return orientation == ImageOrientation::CoronalAp || orientation == ImageOrientation::CoronalPa
               ? ViewPlane::Coronal
               : ViewPlane::Sagittal;
}

RadiographView studyView(const StudyImage& image, double topRowHeight) {
    const double sx = image.calibrated() ? image.pixelSpacingX : 1e-3;
    const double sy = image.calibrated() ? image.pixelSpacingY : 1e-3;
    const Eigen::Vector2d centre(0.5 * image.width, 0.0);
    RadiographView v;
    switch (image.orientation) {
    case ImageOrientation::CoronalAp:
        v = RadiographView::coronalAp(centre, sx);
        break;
    case ImageOrientation::CoronalPa:
        v = RadiographView::coronalPa(centre, sx);
        break;
    case ImageOrientation::LateralFacingRight:
        v = RadiographView::lateral(centre, sx);
        break;
    case ImageOrientation::LateralFacingLeft:
        v = RadiographView::lateral(centre, sx);
        v.uAxis = -Eigen::Vector3d::UnitX();
        break;
    }
    v.pixelSpacingY = sy;
    v.isocentre = Eigen::Vector3d(0, topRowHeight, 0);
    return v;
}

nlohmann::ordered_json radiographStudyJson(const RadiographStudy& study) {
    // Built with sorted keys (the order the files have always had), returned in that order.
    const json j = {{"format", "spinelab-radiographs"},
                    {"version", kRadiographStudyVersion},
                    {"top_row_height_m", study.topRowHeight},
                    {"coronal", imageToJson(study.coronal)},
                    {"sagittal", imageToJson(study.sagittal)}};
    return nlohmann::ordered_json(j);
}

std::string radiographStudyToJson(const RadiographStudy& study) {
    return radiographStudyJson(study).dump(2) + "\n";
}

RadiographStudy radiographStudyFromJson(const std::string& text, const std::string& origin) {
    json j;
    try {
        j = parseJson(text);
    } catch (const JsonSyntaxError& e) {
        throw StudyFileError(origin + ": not valid JSON (" + e.what() + ")");
    }
    return radiographStudyFromDocument(j, origin);
}

RadiographStudy radiographStudyFromDocument(const nlohmann::json& j, const std::string& origin) {
    const Reader r(origin, "", raiseStudyError, {true, false});
    if (!j.is_object() || j.value("format", std::string()) != "spinelab-radiographs")
        r.fail("format", "missing or not \"spinelab-radiographs\"");
    if (j.contains("version") && r.number(j["version"], "version") > kRadiographStudyVersion)
        r.fail("version", "newer than this SpineLab supports (" +
                              std::to_string(kRadiographStudyVersion) + ")");
    RadiographStudy s;
    if (j.contains("top_row_height_m"))
        s.topRowHeight = r.number(j["top_row_height_m"], "top_row_height_m");
    if (j.contains("coronal"))
        s.coronal = imageFromJson(j["coronal"], r, "coronal", true);
    if (j.contains("sagittal"))
        s.sagittal = imageFromJson(j["sagittal"], r, "sagittal", false);
    return s;
}

FittedSpec specFromFittedSpine(const SpineSpec& current, const SpineAnatomy& fitted,
                               const std::vector<std::string>& fittedLevels, double minimumCobb) {
    FittedSpec out{current, {}};
    auto isFitted = [&](const std::string& name) {
        return std::find(fittedLevels.begin(), fittedLevels.end(), name) != fittedLevels.end();
    };
    auto degrees = [](double rad) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.1f", rad / kRadPerDeg);
        return std::string(buf);
    };
    const SagittalMeasures m = measureSagittal(fitted);
    if (isFitted("T1") && isFitted("T12")) {
        out.spec.sagittal.thoracicKyphosis = m.thoracicKyphosis;
        out.notes.push_back("thoracic kyphosis T1-T12 " + degrees(m.thoracicKyphosis) +
                            " deg from the fit");
    } else {
        out.notes.push_back("thoracic kyphosis kept (" +
                            degrees(current.sagittal.thoracicKyphosis) +
                            " deg): mark T1 and T12 in both views to measure it");
    }
    if (isFitted("T12") && isFitted("Sacrum")) {
        out.spec.sagittal.lumbarLordosis = m.lumbarLordosis;
        out.notes.push_back("lumbar lordosis T12-S1 " + degrees(m.lumbarLordosis) +
                            " deg from the fit");
    } else {
        out.notes.push_back("lumbar lordosis kept (" + degrees(current.sagittal.lumbarLordosis) +
                            " deg): mark T12 and the S1 endplate (Sacrum) to measure it");
    }
    if (isFitted("C2") && isFitted("C7")) {
        out.spec.sagittal.cervicalLordosis = m.cervicalLordosis;
        out.notes.push_back("cervical lordosis C2-C7 " + degrees(m.cervicalLordosis) +
                            " deg from the fit");
    }
    out.spec.coronalCurves.clear();
    for (const CoronalCurveMeasure& c : measureCoronalCurves(fitted, minimumCobb)) {
        CoronalCurve curve;
        curve.upperEnd = c.upperEnd;
        curve.apex = c.apex;
        curve.lowerEnd = c.lowerEnd;
        curve.cobb = c.cobb;
        curve.convexity = c.convexity;
        if ((curve.lowerEnd == "Sacrum" || curve.lowerEnd == "Pelvis") && !isFitted("Sacrum")) {
            curve.lowerEnd = "L5";
            curve.cobb = std::abs(coronalCobb(fitted, curve.upperEnd, EndplateSide::Upper, "L5",
                                              EndplateSide::Lower));
            if (curve.apex == "L5" || curve.cobb < minimumCobb)
                continue;
        }
        if (!isFitted(curve.upperEnd) || !isFitted(curve.lowerEnd)) {
            out.notes.push_back("curve " + c.upperEnd + "-" + c.lowerEnd +
                                " left out: it ends on a level that was not marked");
            continue;
        }
        out.notes.push_back("coronal curve " + curve.upperEnd + "-" + curve.apex + "-" +
                            curve.lowerEnd + " " + degrees(curve.cobb) + " deg " +
                            (curve.convexity == CurveSide::Right ? "right" : "left"));
        out.spec.coronalCurves.push_back(curve);
    }
    if (out.spec.coronalCurves.empty())
        out.notes.push_back("no coronal curve of " + degrees(minimumCobb) + " deg or more");
    return out;
}

} // namespace spine::engine
