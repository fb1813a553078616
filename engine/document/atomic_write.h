// Writing a file atomically: the bytes go to a new temporary file in the same directory, which then
// replaces the target by a rename. A reader of the target sees the old file or the new one, never
// a part; a failed write leaves the target as it was and removes the temporary.
//
// The temporary is named ".<file name>.tmp-<6 random characters>" and created exclusively
// (O_CREAT | O_EXCL, mode 0666 less the umask, like any new file), so it never is, replaces or
// removes a file of the user's (such as "<file name>.tmp").
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace spine::engine {

/// Why an atomic write failed; the target is unchanged and the temporary removed.
class AtomicWriteError : public std::runtime_error {
public:
    enum class Stage {
        Create,  ///< the temporary could not be created
        Write,   ///< writing or closing the temporary failed (disk full?)
        Replace, ///< renaming the temporary onto the target failed
    };
    AtomicWriteError(Stage stage, std::filesystem::path temporary, const std::string& reason);

    Stage stage() const { return m_stage; }
    /// The temporary file's path (already removed).
    const std::filesystem::path& temporary() const { return m_temporary; }
    /// The system's reason, e.g. "Permission denied".
    const std::string& reason() const { return m_reason; }

private:
    Stage m_stage;
    std::filesystem::path m_temporary;
    std::string m_reason;
};

/// Writes `bytes` to `file` atomically (see above). The directory must exist. Throws
/// AtomicWriteError.
void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes);

} // namespace spine::engine
