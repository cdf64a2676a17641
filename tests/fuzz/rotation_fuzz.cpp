// libFuzzer harness for `sg rotation`'s requests: each line of the input through
// answerRotationRequest(), which must never throw, and whose answer must be one line of JSON: an
// object with the request's "id", holding "error" exactly when it says it failed. Anything else
// (a crash, a sanitizer report, an exception, a malformed answer) is a bug. Also built without
// libFuzzer as rotation_fuzz_regressions.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include <nlohmann/json.hpp>

#include "rotation_request.hpp"

namespace {

void check(bool ok, std::string_view what, std::string_view answer) {
    if (ok)
        return;
    std::fprintf(stderr, "rotation_fuzz: %.*s: %.*s\n", int(what.size()), what.data(),
                 int(answer.size()), answer.data());
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view rest(reinterpret_cast<const char*>(data), size);
    while (!rest.empty()) {
        const std::size_t end = rest.find('\n');
        const std::string_view line = rest.substr(0, end);
        rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
        const sg::tool::RotationResponse response = sg::tool::answerRotationRequest(line);
        check(response.json.find('\n') == std::string::npos, "an answer of two lines",
              response.json);
        const nlohmann::json answer = nlohmann::json::parse(response.json, nullptr, false);
        check(answer.is_object(), "an answer that is no JSON object", response.json);
        check(answer.contains("id"), "an answer without its id", response.json);
        check(answer.contains("error") == response.failed,
              response.failed ? "a failure without an error" : "an error not counted as failed",
              response.json);
    }
    return 0;
}
