// libFuzzer harness for the glTF importer: any bytes, as .glb or .gltf text, through parsing,
// validation and scene building, and a few frames of animation, then validateGltf() on the same
// bytes. The only acceptable outcomes are a scene or an sg::Error, and a report that agrees with
// it; anything else (a crash, a sanitizer report, another exception, a hang) is a bug. Also built
// without libFuzzer as gltf_fuzz_regressions, whose main() feeds it files.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>

#include "sg/core/error.hpp"
#include "sg/io/gltf_import.hpp"
#include "sg/scene/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string error;  // the import's, "" when it loads
    try {
        std::vector<std::string> warnings;
        sg::GltfImportOptions options;
        options.warnings = &warnings;
        // No folder: external files are refused, so the fuzzer never reads the disk.
        sg::Scene scene = sg::importGltfFromMemory({data, size}, "fuzz.gltf", {}, options);
        sg::simulate(scene, 0.25, 0.125);
    } catch (const sg::Error& e) {
        error = e.what();
    }
    // validateGltf() goes on past errors, through objects the import never reached: it must not
    // crash either, and must agree with the import (it loads exactly when the import does, and
    // its first error is the import's).
    const sg::GltfReport report = sg::validateGltfFromMemory({data, size}, "fuzz.gltf");
    if (report.loads() != error.empty() || (!error.empty() && report.errors.front() != error)) {
        std::fprintf(stderr, "validateGltf disagrees with the import: '%s' vs '%s'\n",
                     error.c_str(), report.errors.empty() ? "" : report.errors.front().c_str());
        std::abort();
    }
    return 0;
}
