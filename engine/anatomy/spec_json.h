// Reading and writing a spine spec as JSON (the spine part of a SpineLab project file).
//
// Format (all keys optional except "format"; values override the base spec, so a file only needs
// what differs from the default template):
//   { "format": "spinelab-spine", "version": 1,
//     "subject": { "height_m": 1.78, "mass_kg": 70, "sex": "male" },
//     "sagittal_deg": { "cervical_lordosis": 15, "thoracic_kyphosis": 40, "lumbar_lordosis": 60,
//                       "pelvic_incidence": 52, "pelvic_tilt": 12 },
//     "coronal_curves": [ { "upper_end": "T5", "apex": "T8", "lower_end": "T12", "cobb_deg": 45,
//                           "convexity": "right", "apical_rotation_deg": 15,
//                           "body_wedge_share": 0.3 } ],
//     "levels": { "L4": { "dimensions": { "endplate_width_upper": 46.6, ... },   // mm and deg
//                         "disc_height_below_mm": 11.3, "disc_share_below": 0.21,
//                         "mass_kg": 1.9, "inertia_kg_m2": [0.002, 0.003, 0.002] },
//                 "C2": { "dimensions": { ..., "dens_height": 17.8 } },
//                 "Sacrum": { "dimensions": { "sacrum_length": 103.3, ... } }, "Pelvis": ... } }
//
// Exact round trip. specFromDocument(specJson(s), b, origin) reproduces every double of s bit for
// bit. Values kept in SI (height, masses, inertias, shares) are written as the shortest decimal
// that reads back to the same double; values shown in mm or degrees follow the exact-decimal rule
// of engine/document/exact_decimal.h (the shortest shown value whose conversion v * 1e-3 or
// v * pi / 180 gives the SI value exactly, else the SI value beside it under key + "_si", e.g.
// "pedicle_width": 11.1, "pedicle_width_si": 0.0111; a "_si" key wins, must agree with its shown
// key and needs it). Files without "_si" keys (all files of earlier versions) read as before.
// Keys are written in sorted order.
//
// Levels: C1..L5 carry the 18 per-level dimensions; the Sacrum and Pelvis entries and C2's dens
// carry the special dimensions of pelvis_sacrum.csv (mm). Masses and inertias default to the base
// spec's when absent.
#pragma once

#include "engine/anatomy/spine_spec.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace spine::engine {

/// A spec file that cannot be read; the message names the file and the offending field.
class SpecFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr int kSpecJsonVersion = 1;

/// The whole spec (every level, every dimension) as a JSON document.
nlohmann::ordered_json specJson(const SpineSpec& spec);

/// specJson as text (indent 2, a final newline): the bytes saveSpecJson writes.
std::string specToJson(const SpineSpec& spec);

/// Applies a JSON document (text) on top of `base`. Throws SpecFileError naming `origin` and the
/// field.
SpineSpec specFromJson(const std::string& text, const SpineSpec& base, const std::string& origin);

/// Applies a parsed JSON document on top of `base`. Throws SpecFileError naming `origin` and the
/// field.
SpineSpec specFromDocument(const nlohmann::json& document, const SpineSpec& base,
                           const std::string& origin);

/// Reads a spec file on top of `base`. Throws SpecFileError.
SpineSpec loadSpecJson(const std::filesystem::path& file, const SpineSpec& base);

/// Reads a spec file on top of the default template. Throws SpecFileError or DataError.
SpineSpec loadSpecJson(const std::filesystem::path& file);

/// Writes atomically (engine/document/atomic_write.h: a unique temporary in the same directory,
/// then rename): an existing file is replaced only once the new one is complete. Throws
/// SpecFileError.
void saveSpecJson(const std::filesystem::path& file, const SpineSpec& spec);

} // namespace spine::engine
