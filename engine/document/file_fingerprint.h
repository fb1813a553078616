// The fingerprint of a file's bytes: its size and FNV-1a 64-bit hash, to notice that a file a
// document refers to (a scanned surface, a data table) changed since it was read. Not a security
// check.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace spine::engine {

struct FileFingerprint {
    std::uint64_t bytes = 0;
    std::uint64_t hash = 0;
    bool operator==(const FileFingerprint&) const = default;
};

/// The fingerprint of a file; nullopt if the file cannot be read.
std::optional<FileFingerprint> fileFingerprint(const std::filesystem::path& file);

/// The FNV-1a 64-bit hash of `bytes`.
std::uint64_t fnv1a64(std::string_view bytes);

/// A hash as 16 lower-case hexadecimal digits, and back (nullopt for anything else).
std::string hashToHex(std::uint64_t hash);
std::optional<std::uint64_t> hashFromHex(std::string_view hex);

} // namespace spine::engine
