#include "engine/document/atomic_write.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <random>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace spine::engine {

AtomicWriteError::AtomicWriteError(Stage stage, std::filesystem::path temporary,
                                   const std::string& reason)
    : std::runtime_error(temporary.string() + ": " + reason), m_stage(stage),
      m_temporary(std::move(temporary)), m_reason(reason) {}

namespace {

/// Six characters of [0-9a-z], different on every call.
std::string randomTag() {
    static thread_local std::mt19937_64 rng(
        std::random_device{}() ^
        static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
        (static_cast<std::uint64_t>(::getpid()) << 32));
    constexpr char kAlphabet[] = "0123456789abcdefghijklmnopqrstuvwxyz";
    std::string tag(6, '0');
    for (char& c : tag) {
        c = kAlphabet[rng() % (sizeof kAlphabet - 1)];
    }
    return tag;
}

std::string systemReason(int error) {
    return std::generic_category().message(error);
}

} // namespace

void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes) {
    const std::filesystem::path dir = file.parent_path();
    std::filesystem::path tmp;
    int fd = -1;
    int error = 0;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        tmp = dir / ("." + file.filename().string() + ".tmp-" + randomTag());
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        error = fd < 0 ? errno : 0;
        if (fd < 0 && error != EEXIST) {
            break;
        }
    }
    if (fd < 0) {
        throw AtomicWriteError(AtomicWriteError::Stage::Create, tmp, systemReason(error));
    }
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            error = n < 0 ? errno : EIO;
            break;
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0 && error == 0) {
        error = errno;
    }
    std::error_code ignore;
    if (error != 0) {
        std::filesystem::remove(tmp, ignore);
        throw AtomicWriteError(AtomicWriteError::Stage::Write, tmp, systemReason(error));
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
        std::filesystem::remove(tmp, ignore);
        throw AtomicWriteError(AtomicWriteError::Stage::Replace, tmp, ec.message());
    }
}

} // namespace spine::engine
