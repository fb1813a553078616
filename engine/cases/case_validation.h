// Checks a load case before solving (docs/fe.md, "Validation"): what is wrong with its boundary
// conditions and loads, with the vertebra and the DOF named, without throwing and without solving.
#pragma once

#include "engine/cases/spine_case.h"

#include <string>
#include <vector>

namespace spine::engine {

struct CaseProblem {
    enum class Severity { Error, Warning };
    Severity severity = Severity::Error;
    std::string level; ///< the vertebra concerned (may be empty: the whole spine or the case)
    int dof = -1;      ///< 0..5 = x, y, z, rx, ry, rz; -1: none
    std::string field; ///< the case field, e.g. "boundary_conditions[1].values" or "loads[0]"
    std::string message;
};

/// Everything wrong with the case, errors first in field order, then warnings. Errors: an
/// unknown top level or level (constraints, loads, follower-load ends), the same DOF of a level
/// prescribed twice with different values, a prescribed rotation without all three rotations of
/// that level fixed, a follower load whose "from" is not cranial to "to", a force at a landmark
/// the vertebra does not have, non-finite values, and every rigid-body motion the constraints
/// leave free (the spine is one connected elastic body: its six rigid modes must be removed),
/// described in words with the DOFs to fix ("the spine can rotate freely about the vertical axis
/// (Y) through L3: fix ry of a vertebra, ..."). Warnings: a load on a vertebra fixed in all six
/// DOFs (it goes straight into the support), a DOF fixed twice to the same value, and a case with
/// nothing to solve (no load, no gravity, no prescribed value).
/// `anatomy`: the case's spine already built (buildSpine(c.spine)); nullptr: built here.
std::vector<CaseProblem> validateCase(const SpineCase& c, const SpineAnatomy* anatomy = nullptr);

/// True if any problem is an error.
bool hasErrors(const std::vector<CaseProblem>& problems);

/// One line per problem: "error: boundary_conditions[0].values [T1 rx]: ..." (for the CLI).
std::string formatProblems(const std::vector<CaseProblem>& problems);

} // namespace spine::engine
