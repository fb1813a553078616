#include "app/cli/measure_command.h"

#include "engine/anatomy/measures.h"
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/document/units.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <ostream>
#include <string>

namespace spine::app::cli {

namespace {

double deg(double rad) {
    return std::round(rad / engine::kRadPerDeg * 10.0) / 10.0;
}

std::string side(engine::CurveSide s) {
    return s == engine::CurveSide::Right ? "right" : "left";
}

std::string line(const char* label, double value, const char* unit) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "  %-34s %7.1f %s\n", label, value, unit);
    return buf;
}

std::optional<double> parseDegrees(const std::string& s) {
    try {
        std::size_t used = 0;
        const double v = std::stod(s, &used);
        if (used != s.size() || !std::isfinite(v) || v < 0 || v > 180)
            return std::nullopt;
        return v * engine::kRadPerDeg;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

} // namespace

int runMeasure(std::span<const std::string> args, CliIo io) {
    std::string project;
    bool json = false;
    engine::BendingCobbs bending;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            io.out << "Usage: spinelab-cli measure [PROJECT] [--json]\n"
                      "                            [--bending-pt DEG] [--bending-mt DEG]"
                      " [--bending-tl DEG]\n\n"
                      "Prints the clinical measures of the spine of PROJECT (a spine JSON file;\n"
                      "the default template without one): sagittal Cobb angles (cervical\n"
                      "lordosis C2-C7, thoracic kyphosis T1-T12 and T5-T12, lumbar lordosis\n"
                      "T12-S1), pelvic incidence, tilt and sacral slope, sagittal vertical axis,\n"
                      "every coronal curve of 5 degrees or more with its end vertebrae, apex and\n"
                      "apical rotation, and the Lenke classification. Side-bending Cobb angles of\n"
                      "the proximal thoracic, main thoracic and thoracolumbar/lumbar curves\n"
                      "decide Lenke's structural criteria when a standing curve is 25 degrees or\n"
                      "more. --json writes the same as JSON (angles in degrees, lengths in mm).\n";
            return kExitOk;
        }
        if (a == "--json") {
            json = true;
            continue;
        }
        if (a == "--bending-pt" || a == "--bending-mt" || a == "--bending-tl") {
            if (i + 1 >= args.size()) {
                io.err << "spinelab-cli measure: " << a << " needs an angle in degrees.\n";
                return kExitUsage;
            }
            const auto v = parseDegrees(args[++i]);
            if (!v) {
                io.err << "spinelab-cli measure: " << a << " '" << args[i]
                       << "' is not an angle between 0 and 180 degrees.\n";
                return kExitUsage;
            }
            (a == "--bending-pt"   ? bending.proximalThoracic
             : a == "--bending-mt" ? bending.mainThoracic
                                   : bending.thoracolumbarLumbar) = *v;
            continue;
        }
        if (!a.empty() && a[0] == '-') {
            io.err << "spinelab-cli measure: unknown option '" << a
                   << "'. Try 'spinelab-cli measure --help'.\n";
            return kExitUsage;
        }
        if (!project.empty()) {
            io.err << "spinelab-cli measure: only one PROJECT can be given.\n";
            return kExitUsage;
        }
        project = a;
    }

    engine::ClinicalMeasures m;
    try {
        const engine::SpineSpec spec =
            project.empty() ? engine::defaultSpineSpec() : engine::loadSpecJson(project);
        m = engine::measureClinical(engine::buildSpine(spec), bending);
    } catch (const std::exception& e) {
        io.err << "spinelab-cli measure: " << e.what() << '\n';
        return kExitFailure;
    }

    const auto& s = m.sagittal;
    if (json) {
        nlohmann::json j;
        j["spine"] = project.empty() ? "default template" : project;
        j["sagittal_deg"] = {{"cervical_lordosis_C2_C7", deg(s.cervicalLordosis)},
                             {"thoracic_kyphosis_T1_T12", deg(s.thoracicKyphosis)},
                             {"thoracic_kyphosis_T5_T12", deg(m.kyphosisT5T12)},
                             {"kyphosis_T2_T5", deg(m.kyphosisT2T5)},
                             {"kyphosis_T10_L2", deg(m.kyphosisT10L2)},
                             {"lumbar_lordosis_T12_S1", deg(s.lumbarLordosis)},
                             {"pelvic_incidence", deg(s.pelvicIncidence)},
                             {"pelvic_tilt", deg(s.pelvicTilt)},
                             {"sacral_slope", deg(s.sacralSlope)}};
        j["sagittal_vertical_axis_mm"] = std::round(s.sagittalVerticalAxis * 1e4) / 10.0;
        j["coronal_curves"] = nlohmann::json::array();
        for (const auto& c : m.coronalCurves)
            j["coronal_curves"].push_back({{"upper_end", c.upperEnd},
                                           {"apex", c.apex},
                                           {"lower_end", c.lowerEnd},
                                           {"cobb_deg", deg(c.cobb)},
                                           {"convexity", side(c.convexity)},
                                           {"apical_rotation_deg", deg(c.apicalRotation)},
                                           {"most_rotated", c.mostRotated},
                                           {"max_rotation_deg", deg(c.maxRotation)}});
        j["lenke"] = {{"defined", m.lenke.defined}, {"reason", m.lenke.reason}};
        if (m.lenke.defined) {
            j["lenke"]["type"] = m.lenke.label();
            j["lenke"]["curve_type"] = m.lenke.curveType;
            j["lenke"]["lumbar_modifier"] = std::string(1, m.lenke.lumbarModifier);
            j["lenke"]["sagittal_modifier"] = std::string(1, m.lenke.sagittalModifier);
        }
        io.out << j.dump(2) << '\n';
        return kExitOk;
    }

    io.out << "Clinical measures of " << (project.empty() ? "the default template" : project)
           << "\n\nSagittal (Cobb angles between endplates)\n"
           << line("cervical lordosis C2-C7", deg(s.cervicalLordosis), "deg")
           << line("thoracic kyphosis T1-T12", deg(s.thoracicKyphosis), "deg")
           << line("thoracic kyphosis T5-T12", deg(m.kyphosisT5T12), "deg")
           << line("lumbar lordosis T12-S1", deg(s.lumbarLordosis), "deg")
           << line("pelvic incidence", deg(s.pelvicIncidence), "deg")
           << line("pelvic tilt", deg(s.pelvicTilt), "deg")
           << line("sacral slope", deg(s.sacralSlope), "deg")
           << line("sagittal vertical axis (C7 to S1)", s.sagittalVerticalAxis * engine::kMmPerM,
                   "mm")
           << "\nCoronal curves (5 degrees or more)\n";
    if (m.coronalCurves.empty())
        io.out << "  none: the spine is straight in the coronal plane\n";
    for (const auto& c : m.coronalCurves) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "  %-4s to %-4s apex %-4s  Cobb %5.1f deg, convex %-5s, apical rotation "
                      "%4.1f deg (most rotated %s, %4.1f deg)\n",
                      c.upperEnd.c_str(), c.lowerEnd.c_str(), c.apex.c_str(), deg(c.cobb),
                      side(c.convexity).c_str(), deg(c.apicalRotation), c.mostRotated.c_str(),
                      deg(c.maxRotation));
        io.out << buf;
    }
    io.out << "\nLenke classification\n";
    if (m.lenke.defined)
        io.out << "  " << m.lenke.label() << "  (curve type " << m.lenke.curveType
               << ", lumbar modifier " << m.lenke.lumbarModifier << ", sagittal modifier "
               << m.lenke.sagittalModifier << ")\n";
    else
        io.out << "  undefined: " << m.lenke.reason << '\n';
    return kExitOk;
}

} // namespace spine::app::cli
