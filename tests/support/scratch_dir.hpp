#pragma once
// Shared by the tests that write files: a scratch folder of their own.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace tsim::test {

// A fresh folder under the system's temporary folder, named after the test and the process (so
// that concurrent ctest runs do not share it), removed with everything in it at the end.
struct ScratchDir {
    std::filesystem::path dir;
    explicit ScratchDir(const std::string& name)
        : dir(std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    ~ScratchDir() { std::filesystem::remove_all(dir); }
    std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

}  // namespace tsim::test
