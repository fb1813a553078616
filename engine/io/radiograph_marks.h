// What the user marks on a radiograph: per vertebra, its two endplate lines (four body corners).
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace spine::engine {

/// An endplate seen edge-on as a line between two body corners, in pixels (column, row; row 0 at
/// the top). The order of the two corners does not matter.
struct EndplateLine {
    Eigen::Vector2d p0 = Eigen::Vector2d::Zero();
    Eigen::Vector2d p1 = Eigen::Vector2d::Zero();

    Eigen::Vector2d midpoint() const { return 0.5 * (p0 + p1); }
    double length() const { return (p1 - p0).norm(); }

    bool operator==(const EndplateLine&) const = default;
};

/// The marks of one vertebra in one view. Either endplate may be missing.
struct VertebraMarks {
    std::string level;                 ///< template level name, e.g. "T7"
    std::optional<EndplateLine> upper; ///< upper (cranial) endplate
    std::optional<EndplateLine> lower; ///< lower (caudal) endplate

    bool operator==(const VertebraMarks&) const = default;
};

/// All marks of one radiograph, any order (sorted cranial to caudal where needed).
using ViewMarks = std::vector<VertebraMarks>;

} // namespace spine::engine
