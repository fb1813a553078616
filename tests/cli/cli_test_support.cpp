#include "cli_test_support.h"

#include "app/cli/cli_command.h"

#include <fstream>
#include <sstream>

namespace spine::tests {

CliRun cli(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    const int rc = app::cli::runCli(args, {out, err});
    return {rc, out.str(), err.str()};
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void CliTestDirectory::SetUp() {
    m_dir =
        std::filesystem::temp_directory_path() /
        (m_prefix + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(m_dir);
    std::filesystem::create_directories(m_dir);
}

void CliTestDirectory::TearDown() {
    std::filesystem::remove_all(m_dir);
}

} // namespace spine::tests
