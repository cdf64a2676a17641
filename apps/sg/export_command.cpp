// sg export: any scene the engine loads (a scene file, a glTF file) written as glTF 2.0, with
// behaviour motion optionally baked into animation channels.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "arguments.hpp"
#include "command_scene.hpp"
#include "commands.hpp"
#include "input_files.hpp"
#include "sg/behaviours/gltf_animation.hpp"
#include "sg/core/error.hpp"
#include "sg/io/gltf_export.hpp"
#include "sg/io/input_script.hpp"
#include "sg/io/scene_loader.hpp"
#include "sg/scene/simulation.hpp"
#include "tool_output.hpp"

namespace sg::tool {
namespace {

static_assert(kMaxBakeKeys == 1000000 && kMaxBakeSamples == 10000000 && kMaxSimulationSteps == 1e7,
              "kHelp states these caps");

constexpr std::string_view kHelp =
    R"(usage: sg export SCENE -o OUT.glb|OUT.gltf [--bake T0:T1 [--fps N] [--dt S] [--input FILE]]
                 [--scene S]

Loads a scene (a scene file .json, or glTF .gltf / .glb) and writes it as glTF 2.0: every node
with its name and local translation, rotation and scale, built-in shapes as meshes with a
material of their colour, imported meshes with their materials and textures (embedded PNG),
cameras, and lights (KHR_lights_punctual). A .glb is binary; a .gltf is JSON with its buffer
embedded as a base64 data URI, so either is one self-contained file. The same scene always gives
the same bytes.

Behaviours are not glTF. Without --bake the scene is written as loaded (time 0). With --bake
the behaviours run from time 0 and every node's local translation, rotation and scale is sampled
at T0, T0 + 1/N, ... T1 (and at T1 if it is not on that grid); the nodes and paths that change
become one animation of LINEAR channels, and the static pose is the one at T0.

  -o, --output FILE  the file to write (.glb or .gltf, chosen by the extension); folders on the
                     way are created. Never SCENE itself, nor a file loading it reads (a
                     model, a buffer or image file) or the --input file, even through a link:
                     a usage error (those past SCENE found once it has loaded, before the bake)
  --bake T0:T1       sample behaviour motion from T0 to T1 seconds, 0 <= T0 <= T1; at most
                     1000000 keys ((T1 - T0) x N + 1) and 10000000 samples (keys x nodes)
  --fps N            keys per second for --bake, N > 0 (default 30)
  --dt S             simulation time step for --bake, S > 0 (default 1/60, as sg dump); T1 / S
                     may be at most 10000000 steps
  --input FILE       key presses to replay during --bake (a file, not a folder):
                     `<seconds> <down|up|tap> <KEY>` a line
  --scene S          glTF input only (a usage error for a .json scene file): which of its
                     scenes, by index or name (default: the file's default scene)

Exit status: 0 written, 1 the scene failed to load, to bake or to be written (or stdout could
not be written), 2 usage error.

Examples:
  sg export assets/scenes/simple_solar.json -o solar.glb
  sg export assets/scenes/simple_solar.json --bake 0:9 --fps 30 -o solar_animated.gltf
)";

struct TimeRange {
    double start = 0.0;
    double end = 0.0;
};

struct Options {
    std::string scene;
    std::string output;
    std::optional<TimeRange> bake;
    std::optional<double> fps;
    std::optional<double> dt;
    std::optional<std::string> input;
    std::string sceneChoice;
};

TimeRange parseRange(std::string_view option, std::string_view text) {
    const std::size_t colon = text.find(':');
    if (colon == std::string_view::npos) {
        throw Error(ErrorCode::InvalidArgument, std::string(option) +
                                                    " wants T0:T1 in seconds (e.g. 0:2), not '" +
                                                    std::string(text) + "'");
    }
    const TimeRange range{parseSeconds(option, text.substr(0, colon), true),
                          parseSeconds(option, text.substr(colon + 1), true)};
    if (range.end < range.start) {
        throw Error(ErrorCode::InvalidArgument,
                    std::string(option) + " " + std::string(text) + ": T1 is before T0");
    }
    return range;
}

Options parseArguments(Arguments args) {
    Options options;
    bool haveScene = false;
    ArgumentReader in(args);
    while (in.next()) {
        if (in.is("-o") || in.is("--output")) {
            options.output = std::string(in.nonEmptyValue("a file name"));
        } else if (in.is("--bake")) {
            options.bake = parseRange(in.name(), in.value());
        } else if (in.is("--fps")) {
            options.fps = parseAmount(in.name(), in.value(), false, "frames per second");
        } else if (in.is("--dt")) {
            options.dt = parseSeconds(in.name(), in.value(), false);
        } else if (in.is("--input")) {
            options.input = std::string(in.nonEmptyValue("a file name"));
        } else if (in.is("--scene")) {
            options.sceneChoice = std::string(in.nonEmptyValue("a scene index or name"));
        } else if (in.isOption()) {
            in.rejectOption();
        } else {
            in.takeOnly(options.scene, haveScene, "scene file");
        }
    }
    const auto usage = [](const std::string& message) {
        throw Error(ErrorCode::InvalidArgument, message);
    };
    if (!haveScene)
        usage("give a scene file");
    if (options.output.empty())
        usage("give the output file with -o");
    if (!isGltfPath(options.output))
        usage("-o '" + options.output + "' must end in .glb or .gltf");
    // ".glb" alone (or "dir/.gltf") is a hidden file's name, with no extension to choose by.
    if (std::filesystem::path(options.output).extension().empty())
        usage("-o '" + options.output +
              "' has a name but no extension; write NAME.glb or NAME.gltf");
    checkSceneChoice(options.sceneChoice, options.scene);
    checkOutputIsNotInput("-o", options.output, options.scene, "the scene file");
    if (options.bake) {
        checkStepCount(options.bake->end, options.dt.value_or(kDefaultTimeStep));
        // The key cap depends on the options alone, so it is a usage error, as render's
        // --frames cap is; the sample cap (keys x nodes) needs the scene, so bakeAnimation()
        // checks that one.
        const double fps = options.fps.value_or(GltfBakeOptions{}.fps);
        if (!((options.bake->end - options.bake->start) * fps + 1.0 <= double(kMaxBakeKeys))) {
            usage("--bake at that --fps gives more than the cap of " +
                  std::to_string(kMaxBakeKeys) + " keys ((T1 - T0) x fps + 1); lower --fps");
        }
    }
    if (!options.bake) {
        for (const auto& [given, name] : {std::pair{options.fps.has_value(), "--fps"},
                                          std::pair{options.dt.has_value(), "--dt"},
                                          std::pair{options.input.has_value(), "--input"}}) {
            if (given)
                usage(std::string(name) + " only applies to --bake");
        }
    }
    return options;
}

std::size_t channelCount(const BakedAnimation& animation) {
    std::size_t n = 0;
    for (const BakedTrack& track : animation.tracks) {
        n += !track.translations.empty();
        n += !track.rotations.empty();
        n += !track.scales.empty();
    }
    return n;
}

// Without --bake the motion is left out: said at the time, not only in the docs. "" when the
// scene has no behaviour.
std::string unbakedMotionWarning(Scene& scene) {
    if (scene.behaviourCount() == 0)
        return "";
    std::size_t clips = 0, others = 0;
    for (Transform node : scene.transforms().hierarchyOrder()) {
        for (const Behaviour* behaviour : scene.behavioursOf(node)) {
            if (const auto* animation = dynamic_cast<const GltfAnimation*>(behaviour))
                clips += animation->clips.size();
            else
                ++others;
        }
    }
    std::string what;
    if (clips > 0)
        what = counted(clips, "animation clip");
    if (others > 0)
        what += (what.empty() ? "" : " and ") + counted(others, "behaviour");
    if (what.empty())
        return "";
    return "warning: " + what + " left out (glTF holds no behaviours: the scene is written " +
           "as it loaded); use --bake T0:T1 to write the motion as an animation";
}

}  // namespace

int runExport(Arguments args) {
    return runSubcommand("export", args, kHelp, parseArguments, [](const Options& options) {
        // The scene file itself was checked before loading; the files it read (a model, which
        // could be a .gltf or .glb, and their buffers) are known only now, before anything is
        // baked or written. The export writes one file, buffers and images inside it, so -o is
        // the only name to check.
        std::vector<std::filesystem::path> files;
        Scene scene = loadCommandScene("export", options.scene, options.sceneChoice, &files);
        InputFiles inputs;
        inputs.add(files, "a file the scene reads");
        if (options.input)
            inputs.add(*options.input, "--input");
        inputs.check("-o", options.output);
        std::optional<BakedAnimation> animation;
        if (options.bake) {
            const std::optional<InputScript> script = loadInputScript(options.input);
            GltfBakeOptions bake;
            bake.start = options.bake->start;
            bake.end = options.bake->end;
            bake.fps = options.fps.value_or(bake.fps);
            bake.dt = options.dt.value_or(bake.dt);
            bake.input = script ? &*script : nullptr;
            std::vector<std::string> warnings;
            bake.warnings = &warnings;
            animation = bakeAnimation(scene, bake);
            for (const std::string& warning : warnings)
                reportError("export", "warning: " + warning);
        }
        if (!options.bake) {
            if (const std::string warning = unbakedMotionWarning(scene); !warning.empty())
                reportError("export", warning);
        }
        GltfExportOptions exportOptions;
        exportOptions.animation = animation ? &*animation : nullptr;
        exportGltf(scene, options.output, exportOptions);

        std::error_code ec;
        const auto bytes = std::filesystem::file_size(options.output, ec);
        std::printf("sg export: wrote %s (%s", printable(options.output).c_str(),
                    counted(scene.transforms().size(), "node").c_str());
        if (animation) {
            std::printf(", %s from %s s to %s s, %s",
                        counted(animation->times.size(), "key").c_str(),
                        numberText(animation->times.front()).c_str(),
                        numberText(animation->times.back()).c_str(),
                        counted(channelCount(*animation), "animated channel").c_str());
        }
        std::printf(", %llu bytes)\n", ec ? 0ull : static_cast<unsigned long long>(bytes));
        return kExitOk;
    });
}

}  // namespace sg::tool
