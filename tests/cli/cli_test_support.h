// What the spinelab-cli tests share: the CLI run in-process (spine::cli) with its exit code and
// output, and a fixture that gives each test an empty directory of its own.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace spine::tests {

/// What one spinelab-cli command gave: its exit code and what it wrote to stdout and stderr.
struct CliRun {
    int rc;
    std::string out, err;
};

/// Runs spinelab-cli with `args` (the command first, without the program name) in-process.
CliRun cli(const std::vector<std::string>& args);

/// The whole content of a file; empty if it cannot be read.
std::string readFile(const std::filesystem::path& path);

/// A fixture whose every test has an empty directory m_dir of its own (under the system's
/// temporary directory, named `prefix` + the test's name), removed after the test.
class CliTestDirectory : public ::testing::Test {
protected:
    explicit CliTestDirectory(std::string prefix) : m_prefix(std::move(prefix)) {}
    void SetUp() override;
    void TearDown() override;

    std::filesystem::path m_dir;

private:
    std::string m_prefix;
};

} // namespace spine::tests
