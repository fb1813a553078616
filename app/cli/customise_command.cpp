#include "app/cli/customise_command.h"

#include "engine/anatomy/anatomy_rules.h"
#include "engine/anatomy/measures.h"
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/subject_scaling.h"
#include "engine/anatomy/template_data.h"
#include "engine/document/units.h"

#include <cmath>
#include <exception>
#include <filesystem>
#include <numbers>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace spine::app::cli {

namespace {

constexpr double kDeg = engine::kRadPerDeg;

const char* const kUsage =
    "Usage: spinelab-cli customise --output FILE.json [options]\n\n"
    "Builds a patient spine file from the default template: scales it to a subject,\n"
    "sets the sagittal profile and adds coronal (scoliotic) curves, checks that the\n"
    "spine can be built and measures back what was asked, then writes the spine file\n"
    "(it never overwrites an existing file unless --force is given).\n\n"
    "Options:\n"
    "  --height M               stature in metres (default 1.78)\n"
    "  --mass KG                body mass in kg (default 70)\n"
    "  --sex male|female        (default male)\n"
    "  --cervical-lordosis DEG  C2-C7 Cobb angle\n"
    "  --kyphosis DEG           thoracic kyphosis T1-T12\n"
    "  --lordosis DEG           lumbar lordosis T12-S1\n"
    "  --pelvic-incidence DEG   --pelvic-tilt DEG\n"
    "  --curve UPPER:APEX:LOWER:COBB:right|left[:ROTATION[:WEDGE]]\n"
    "                           a coronal curve, e.g. T5:T8:T12:45:right:15:0.3 (apical\n"
    "                           rotation in degrees towards the convexity, share of the Cobb\n"
    "                           angle taken by vertebral body wedging); repeat for more curves\n"
    "  --base FILE.json         start from this spine file instead of the template\n"
    "  --force                  replace FILE.json if it exists\n";

std::optional<double> number(const std::string& s) {
    try {
        std::size_t used = 0;
        const double v = std::stod(s, &used);
        if (used != s.size() || !std::isfinite(v))
            return std::nullopt;
        return v;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::stringstream in(s);
    std::string part;
    while (std::getline(in, part, sep))
        parts.push_back(part);
    return parts;
}

/// Parses UPPER:APEX:LOWER:COBB:SIDE[:ROTATION[:WEDGE]]; returns an error message or empty.
std::string parseCurve(const std::string& text, engine::CoronalCurve& curve) {
    const auto p = split(text, ':');
    if (p.size() < 5 || p.size() > 7)
        return "expected UPPER:APEX:LOWER:COBB:right|left[:ROTATION[:WEDGE]]";
    curve.upperEnd = p[0];
    curve.apex = p[1];
    curve.lowerEnd = p[2];
    const auto cobb = number(p[3]);
    if (!cobb)
        return "Cobb angle '" + p[3] + "' is not a number";
    curve.cobb = *cobb * kDeg;
    if (p[4] == "right")
        curve.convexity = engine::CurveSide::Right;
    else if (p[4] == "left")
        curve.convexity = engine::CurveSide::Left;
    else
        return "convexity must be 'right' or 'left', not '" + p[4] + "'";
    if (p.size() > 5) {
        const auto r = number(p[5]);
        if (!r)
            return "apical rotation '" + p[5] + "' is not a number";
        curve.apicalRotation = *r * kDeg;
    }
    if (p.size() > 6) {
        const auto w = number(p[6]);
        if (!w)
            return "wedging share '" + p[6] + "' is not a number";
        curve.bodyWedgeShare = *w;
    }
    return "";
}

} // namespace

int runCustomise(std::span<const std::string> args, CliIo io) {
    std::string output;
    std::string base;
    bool force = false;
    engine::SubjectSpec subject;
    bool scale = false;
    std::optional<double> cervical, kyphosis, lordosis, incidence, tilt;
    std::vector<engine::CoronalCurve> curves;
    auto fail = [&](const std::string& message) {
        io.err << "spinelab-cli customise: " << message << '\n';
        return kExitUsage;
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            io.out << kUsage;
            return kExitOk;
        }
        if (a == "--force") {
            force = true;
            continue;
        }
        if (i + 1 >= args.size())
            return fail(a.rfind("--", 0) == 0 ? a + " needs a value"
                                              : "unexpected argument '" + a + "'");
        const std::string& v = args[++i];
        auto num = [&](std::optional<double>& target) -> bool {
            target = number(v);
            return target.has_value();
        };
        std::optional<double> value;
        if (a == "--output")
            output = v;
        else if (a == "--base")
            base = v;
        else if (a == "--height") {
            if (!num(value))
                return fail("--height '" + v + "' is not a number");
            subject.height = *value;
            scale = true;
        } else if (a == "--mass") {
            if (!num(value))
                return fail("--mass '" + v + "' is not a number");
            subject.mass = *value;
            scale = true;
        } else if (a == "--sex") {
            if (v != "male" && v != "female")
                return fail("--sex must be 'male' or 'female', not '" + v + "'");
            subject.sex = v == "male" ? engine::Sex::Male : engine::Sex::Female;
            scale = true;
        } else if (a == "--cervical-lordosis") {
            if (!num(cervical))
                return fail(a + " '" + v + "' is not a number");
        } else if (a == "--kyphosis") {
            if (!num(kyphosis))
                return fail(a + " '" + v + "' is not a number");
        } else if (a == "--lordosis") {
            if (!num(lordosis))
                return fail(a + " '" + v + "' is not a number");
        } else if (a == "--pelvic-incidence") {
            if (!num(incidence))
                return fail(a + " '" + v + "' is not a number");
        } else if (a == "--pelvic-tilt") {
            if (!num(tilt))
                return fail(a + " '" + v + "' is not a number");
        } else if (a == "--curve") {
            engine::CoronalCurve curve;
            const std::string error = parseCurve(v, curve);
            if (!error.empty())
                return fail("--curve '" + v + "': " + error);
            curves.push_back(curve);
        } else {
            return fail("unknown option '" + a + "'. Try 'spinelab-cli customise --help'.");
        }
    }
    if (output.empty())
        return fail("--output FILE.json is required. Try 'spinelab-cli customise --help'.");
    if (std::filesystem::exists(output) && !force)
        return fail(output + " exists; give --force to replace it");

    try {
        const std::filesystem::path dataDir = engine::defaultDataDirectory();
        engine::SpineSpec spec =
            base.empty() ? engine::loadTemplateSpec(dataDir) : engine::loadSpecJson(base);
        if (scale) // the template's (or the base file's) subject is the reference
            spec = engine::scaleToSubject(spec, subject, engine::loadSegmentMassFractions(dataDir));
        if (cervical)
            spec.sagittal.cervicalLordosis = *cervical * kDeg;
        if (kyphosis)
            spec.sagittal.thoracicKyphosis = *kyphosis * kDeg;
        if (lordosis)
            spec.sagittal.lumbarLordosis = *lordosis * kDeg;
        if (incidence)
            spec.sagittal.pelvicIncidence = *incidence * kDeg;
        if (tilt)
            spec.sagittal.pelvicTilt = *tilt * kDeg;
        if (!curves.empty())
            spec.coronalCurves = curves;
        // The rules the workstation's dimension table applies (engine/anatomy/anatomy_rules.h).
        const std::vector<engine::DimensionViolation> abnormal = engine::checkDimensions(spec);
        if (!abnormal.empty()) {
            for (const engine::DimensionViolation& v : abnormal)
                io.err << "spinelab-cli customise: " << v.message() << '\n';
            io.err << "spinelab-cli customise: " << abnormal.size()
                   << " dimension(s) of the spine break the rules above; nothing was written.\n";
            return kExitFailure;
        }
        const engine::SpineAnatomy spine = engine::buildSpine(spec); // refuses impossible specs
        // What is written must read back: the spine file reader applies its own checks.
        engine::specFromJson(engine::specToJson(spec), engine::defaultSpineSpec(), output);
        engine::saveSpecJson(output, spec);
        const engine::SagittalMeasures m = engine::measureSagittal(spine);
        io.out << "Wrote " << output << ": " << spec.subject.height << " m, " << spec.subject.mass
               << " kg, " << (spec.subject.sex == engine::Sex::Male ? "male" : "female")
               << "; kyphosis " << std::round(m.thoracicKyphosis / kDeg * 10) / 10
               << " deg, lordosis " << std::round(m.lumbarLordosis / kDeg * 10) / 10 << " deg, "
               << spec.coronalCurves.size() << " coronal curve(s).\n";
    } catch (const std::exception& e) {
        io.err << "spinelab-cli customise: " << e.what() << '\n';
        return kExitFailure;
    }
    return kExitOk;
}

} // namespace spine::app::cli
