#include "engine/anatomy/subject_scaling.h"

#include "engine/anatomy/anatomy_rules.h"
#include "engine/anatomy/csv_table.h"
#include "engine/anatomy/spine_builder.h"

namespace spine::engine {

SegmentMassFractions loadSegmentMassFractions(const std::filesystem::path& dataDir) {
    const std::filesystem::path file = dataDir / "segment_mass_fractions.csv";
    const CsvTable t = CsvTable::read(file);
    SegmentMassFractions f;
    for (const auto& row : t.rows()) {
        const std::string& group = t.field(row, "group");
        const double male = t.number(row, "male");
        const double female = t.number(row, "female");
        if (!(male > 0 && male < 1 && female > 0 && female < 1))
            throw DataError(file.string() + ":" + std::to_string(row.line) +
                            ": mass fractions must lie between 0 and 1");
        f.male[group] = male;
        f.female[group] = female;
    }
    for (const char* g : {"head_neck", "upper_trunk", "middle_trunk", "lower_trunk"})
        if (!f.male.count(g))
            throw DataError(file.string() + ": missing segment group '" + g + "'");
    return f;
}

std::string segmentGroupOf(const std::string& levelName) {
    const auto region = regionOfLevel(levelName);
    if (!region)
        return "";
    if (*region == Region::Cervical)
        return "head_neck";
    if (*region == Region::Thoracic) {
        const int n = std::stoi(levelName.substr(1));
        return n <= 6 ? "upper_trunk" : "middle_trunk";
    }
    if (levelName == "L1")
        return "middle_trunk";
    return "lower_trunk";
}

SpineSpec scaleToSubject(const SpineSpec& reference, const SubjectSpec& subject,
                         const SegmentMassFractions& fractions) {
    if (const auto problem = subjectProblem(subject))
        throw SpecError(*problem);
    const SubjectSpec& from = reference.subject;
    const double s = subject.height / from.height;
    const auto& fromFractions = from.sex == Sex::Male ? fractions.male : fractions.female;
    const auto& toFractions = subject.sex == Sex::Male ? fractions.male : fractions.female;

    SpineSpec out = reference;
    out.subject = subject;
    for (auto& level : out.levels) {
        for (const auto& p : dimensionParameters())
            if (p.unit == DimensionUnit::Length)
                level.dims.*(p.member) *= s;
        for (double VertebraDimensions::*m :
             {&VertebraDimensions::densHeight, &VertebraDimensions::sacrumLength,
              &VertebraDimensions::sacrumWidth, &VertebraDimensions::sacrumThickness,
              &VertebraDimensions::pelvicRadius, &VertebraDimensions::hipWidth,
              &VertebraDimensions::iliacCrestWidth, &VertebraDimensions::pelvisHeight,
              &VertebraDimensions::pelvisDepth})
            level.dims.*m *= s;
        level.discHeightBelow *= s;
        const std::string group = segmentGroupOf(level.name);
        const double sexRatio = toFractions.at(group) / fromFractions.at(group);
        const double massRatio = subject.mass / from.mass * sexRatio;
        level.mass *= massRatio;
        level.inertia *= massRatio * s * s;
    }
    return out;
}

} // namespace spine::engine
