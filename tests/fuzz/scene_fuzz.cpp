// libFuzzer harness for scene files and input scripts, as `sg dump --input` takes them: the bytes
// before the first line "---" are a scene file, those after it an input script (none without the
// line). The scene is parsed, played for a second with the script's keys, then dumped. The only
// acceptable outcome of bad bytes is an sg::Error; anything else (a crash, a sanitizer report,
// another exception, a hang) is a bug. Also built without libFuzzer as scene_fuzz_regressions.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/core/error.hpp"
#include "sg/io/input_script.hpp"
#include "sg/io/scene_dump.hpp"
#include "sg/io/scene_file.hpp"
#include "sg/scene/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    constexpr std::string_view kSeparator = "\n---\n";
    const std::size_t split = bytes.find(kSeparator);
    try {
        // No model folder: a "model" is an error, so the fuzzer never reads the disk.
        static const sg::BehaviourRegistry registry = sg::BehaviourRegistry::withBuiltins();
        sg::Scene scene = sg::parseSceneFile(bytes.substr(0, split), "fuzz.json", registry);
        std::optional<sg::InputScript> script;
        if (split != std::string_view::npos)
            script = sg::InputScript::parse(bytes.substr(split + kSeparator.size()), "fuzz.txt");
        sg::Input input;
        sg::simulate(scene, 1.0, 0.125, script ? &*script : nullptr, &input);
        static_cast<void>(sg::dumpSceneJson(scene));
    } catch (const sg::Error&) {
        // Refused with a message: what bad input must get.
    }
    return 0;
}
