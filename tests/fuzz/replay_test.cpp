// Replays one harness's seed and regression corpus (tests/fuzz/corpus/<name>/) outside libFuzzer:
// every file must be read or rejected with an InputError (run_reader swallows those), nothing
// else may escape, and the sanitizer pass turns any memory error or UB on the way into a failure.
#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

TEST_CASE("every input of the " TSIM_FUZZ_NAME " fuzz corpus is read or rejected with an InputError",
          "[fuzz-corpus]") {
    std::size_t inputs = 0;
    for (const auto& entry : std::filesystem::directory_iterator(TSIM_FUZZ_CORPUS)) {
        if (!entry.is_regular_file()) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        INFO("corpus file: " << entry.path().string());
        CHECK_NOTHROW(LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
        ++inputs;
    }
    // An empty or misnamed corpus folder would make this test pass vacuously.
    CHECK(inputs >= 2);
}
