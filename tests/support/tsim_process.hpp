#pragma once
// Shared by the tests that run the real tsim program (TSIM_BINARY, a compile definition of the
// test target): one run as a child process with stdin from /dev/null and stdout and stderr
// captured in files of a scratch folder (tests/support/scratch_dir.hpp), and a file's bytes.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

extern char** environ;

namespace tsim::test {

inline std::string read_file(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

struct TsimOutcome {
    bool exited = false;  // false: killed by a signal
    int code = -1;        // the exit code, or minus the signal's number
    std::string stdout_text;
    std::string stderr_text;
};

// Runs `tsim ARGS...`; its stdout and stderr go through stdout.txt and stderr.txt in `scratch`.
inline TsimOutcome run_tsim(const std::vector<std::string>& args, const std::filesystem::path& scratch) {
    std::vector<std::string> argv_storage{TSIM_BINARY};
    argv_storage.insert(argv_storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_storage) argv.push_back(a.data());
    argv.push_back(nullptr);

    const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, TSIM_BINARY, &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    REQUIRE(rc == 0);
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    TsimOutcome o;
    o.exited = WIFEXITED(status);
    o.code = o.exited ? WEXITSTATUS(status) : -WTERMSIG(status);
    o.stdout_text = read_file(out);
    o.stderr_text = read_file(err);
    return o;
}

// The standard output of a tsim run that must succeed (its stderr shown if it does not).
inline std::string run_tsim_ok(const std::vector<std::string>& args, const std::filesystem::path& scratch) {
    const auto o = run_tsim(args, scratch);
    INFO("stderr: " << o.stderr_text);
    REQUIRE(o.code == 0);
    return o.stdout_text;
}

}  // namespace tsim::test
