// libFuzzer harness for the glTF importer: any bytes, as .glb or .gltf text, through parsing,
// validation and scene building, and a few frames of animation. The only acceptable outcomes are
// a scene or an sg::Error; anything else (a crash, a sanitizer report, another exception, a hang)
// is a bug. Also built without libFuzzer as gltf_fuzz_regressions, whose main() feeds it files.
#include <cstddef>
#include <cstdint>
#include <span>

#include "sg/core/error.hpp"
#include "sg/io/gltf_import.hpp"
#include "sg/scene/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        std::vector<std::string> warnings;
        sg::GltfImportOptions options;
        options.warnings = &warnings;
        // No folder: external files are refused, so the fuzzer never reads the disk.
        sg::Scene scene = sg::importGltfFromMemory({data, size}, "fuzz.gltf", {}, options);
        sg::simulate(scene, 0.25, 0.125);
    } catch (const sg::Error&) {
    }
    return 0;
}
