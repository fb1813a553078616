#include "engine/document/file_fingerprint.h"

#include <array>
#include <cstdio>
#include <fstream>

namespace spine::engine {
namespace {

constexpr std::uint64_t kOffsetBasis = 14695981039346656037ULL; // FNV-1a 64-bit offset basis
constexpr std::uint64_t kPrime = 1099511628211ULL;              // FNV prime

} // namespace

std::optional<FileFingerprint> fileFingerprint(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        return std::nullopt;
    }
    FileFingerprint f;
    f.hash = kOffsetBasis;
    std::array<char, 1 << 16> buffer{};
    while (in) {
        in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        const std::streamsize n = in.gcount();
        for (std::streamsize i = 0; i < n; ++i) {
            f.hash ^= static_cast<unsigned char>(buffer[static_cast<std::size_t>(i)]);
            f.hash *= kPrime;
        }
        f.bytes += static_cast<std::uint64_t>(n);
    }
    if (in.bad()) {
        return std::nullopt;
    }
    return f;
}

std::uint64_t fnv1a64(std::string_view bytes) {
    std::uint64_t h = kOffsetBasis;
    for (const char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= kPrime;
    }
    return h;
}

std::string hashToHex(std::uint64_t hash) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
    return buf;
}

std::optional<std::uint64_t> hashFromHex(std::string_view hex) {
    if (hex.size() != 16 || hex.find_first_not_of("0123456789abcdef") != std::string_view::npos) {
        return std::nullopt;
    }
    std::uint64_t v = 0;
    for (const char c : hex) {
        v = v * 16 + static_cast<std::uint64_t>(c <= '9' ? c - '0' : c - 'a' + 10);
    }
    return v;
}

} // namespace spine::engine
