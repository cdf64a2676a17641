// render_bench: how fast `sg render` and the renderer are, measured against a floor.
//
// Cases (all 1280x720, 4x MSAA sRGB target, OSMesa llvmpipe):
//   cli/simple_solar            the sg executable run as a user runs it, from process start to
//                               PNG written: `sg render simple_solar.json --time 1.5 --size
//                               1280x720 -o ...` (posix_spawn + wait4, wall clock; cpu_ms is
//                               the child's user + system time).
//   stress/frame/10000          one frame of the stress scene: 10,000 cubes, each orbiting a Sun
//                               (Orbit) and spinning (Spinner), so 20,000 behaviours. step()
//                               (behaviours and world matrices), flattenScene, render, glFinish.
//   stress/step/10000, stress/flatten/10000
//                               the CPU parts of a frame alone: step(), flattenScene.
//   stress/render/10000         render + glFinish of one flattened frame, again and again.
//   floor/single_draw/10000     the floor: the same 120,000 triangles, transformed on the CPU
//                               beforehand, in one glDrawElements with the same lighting, target
//                               and state; render() can at best tie it.
//   paired/render_vs_floor/10000
//                               stress/render and the floor in turns, timed each iteration,
//                               so that both see the same machine load; reports their ratio.
//   paired/render_vs_floor/10000/4_more_lights
//                               the same with four further lights (two point, a spot and a
//                               directional light) beside the key light: the shader's light loop.
//   paired/pbr_vs_floor/144/key_light, paired/pbr_vs_floor/144/4_more_lights
//                               a frame of 144 glTF (PBR) spheres in a 16x9 grid over the middle
//                               quarter of the picture, against the same floor in turns; the PBR
//                               shader's cost per pixel, under the key light alone and with four
//                               more lights.
// glFinish ends every GL case: llvmpipe draws in threads, and a frame is done when it is drawn,
// not when render() returns. No readback: that is the same for every case and the floor.
// After the runs a summary prints the ratios of the stress cases to the floor, from this run.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "render/gpu_mesh.hpp"
#include "render/offscreen_target.hpp"
#include "render/shader_program.hpp"
#include "sg/behaviours/orbit.hpp"
#include "sg/behaviours/spinner.hpp"
#include "sg/math/euler.hpp"
#include "sg/math/look_rotation.hpp"
#include "sg/platform/osmesa/osmesa_context.hpp"
#include "sg/render/camera.hpp"
#include "sg/render/gl_functions.hpp"
#include "sg/render/renderer.hpp"
#include "sg/render/scene_frame.hpp"

extern "C" char** environ;

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr int kStressCubes = 10000;

// --- cli -----------------------------------------------------------------------------------

void cliSimpleSolar(benchmark::State& state) {
    const std::string out =
        (std::filesystem::temp_directory_path() / "sg_render_bench_solar.png").string();
    const std::string scene = std::string(SG_SCENES_DIR) + "/simple_solar.json";
    std::vector<std::string> args = {SG_TOOL,  "render",   scene, "--time", "1.5",
                                     "--size", "1280x720", "-o",  out};
    std::vector<char*> argv;
    for (std::string& arg : args) {
        argv.push_back(arg.data());
    }
    argv.push_back(nullptr);
    double cpuSeconds = 0.0;
    for (auto _ : state) {
        pid_t pid = 0;
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);  // "wrote ..."
        const int spawned = posix_spawn(&pid, SG_TOOL, &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        int status = 0;
        rusage usage{};
        if (spawned != 0 || wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) ||
            WEXITSTATUS(status) != 0) {
            state.SkipWithError("sg render failed");
            break;
        }
        cpuSeconds += double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                      double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
    }
    // The child's CPU time (user + system, all its threads): what the run costs when no other
    // process competes for the cores, as the wall time shows only on an idle machine.
    state.counters["cpu_ms"] =
        cpuSeconds / double(std::max<std::int64_t>(state.iterations(), 1)) * 1e3;
}
BENCHMARK(cliSimpleSolar)->Name("cli/simple_solar")->Unit(benchmark::kMillisecond)->UseRealTime();

// --- the stress scene ------------------------------------------------------------------------

// A many-body solar system: a Sun (an empty) and `cubes` planets on a disc of radius 4..40 (even
// density), each an empty that orbits the Sun with a cube child that spins about a random axis.
// The camera looks down at the disc from above its rim; the light is the lecture scenes'.
sg::Scene makeStressScene(int cubes) {
    sg::Scene scene;
    std::mt19937 random(20241017u);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> normal;

    sg::Transform camera = scene.create("Main Camera");
    const glm::vec3 eye(0.0f, 38.0f, 52.0f);
    camera.setLocalPositionAndRotation(eye, sg::cameraLookRotation(-eye));
    scene.cameras().set(camera.handle(), {});
    sg::Transform light = scene.create("Directional Light");
    light.setLocalRotation(sg::toQuat(sg::unityEuler(glm::vec3(-50.0f, 30.0f, 0.0f))));
    scene.lights().set(light.handle(), {});

    sg::Transform sun = scene.create("Sun");
    scene.transforms().reserve(std::size_t(cubes) * 2 + 4);
    for (int i = 0; i < cubes; ++i) {
        const float radius = std::sqrt(16.0f + unit(random) * (1600.0f - 16.0f));
        const float angle = unit(random) * 6.2831853f;
        sg::Transform planet = scene.create("Planet", sun);
        planet.setLocalPosition(
            {radius * std::cos(angle), 0.5f * normal(random), radius * std::sin(angle)});
        auto& orbit = scene.addBehaviour<sg::Orbit>(planet);
        orbit.objectToOrbit.node = sun;
        orbit.speed = 400.0f / radius;  // inner planets faster, as Kepler would have it
        sg::Transform body = scene.create("Body", planet);
        body.setLocalScale(glm::vec3(0.4f + 0.4f * unit(random)));
        sg::MeshComponent cube;
        cube.color = glm::vec3(0.3f + 0.7f * unit(random), 0.3f + 0.7f * unit(random),
                               0.3f + 0.7f * unit(random));
        scene.meshes().set(body.handle(), cube);
        auto& spinner = scene.addBehaviour<sg::Spinner>(body);
        spinner.axis = glm::vec3(normal(random), normal(random), normal(random)) + 0.01f;
        spinner.speed = 30.0f + 120.0f * unit(random);
    }
    return scene;
}

// One context, renderer and stress scene for all the GL cases, made on first use.
struct Stress {
    sg::OsMesaContext context;  // declared first: it must outlive everything that uses GL
    sg::gl::Functions gl{&sg::OsMesaContext::getProcAddress};
    sg::render::Renderer renderer{&sg::OsMesaContext::getProcAddress, kWidth, kHeight};
    sg::Scene scene = makeStressScene(kStressCubes);
    sg::Input input;
    sg::render::SceneFrame frame;

    // Outside the timings: start() the behaviours, and draw once, because llvmpipe compiles
    // the shaders for the state it meets at the first draw (a few hundred milliseconds).
    Stress() {
        scene.step(1.0 / 60.0, input);
        sg::render::flattenScene(scene, {"", kWidth, kHeight}, frame);
        renderer.render(frame.frame);
        gl.Finish();
    }
    static Stress& get() {
        static Stress stress;
        return stress;
    }
};

void setTriangleCounters(benchmark::State& state, std::size_t triangles) {
    state.counters["triangles"] = double(triangles);
    state.counters["fps"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}

void stressFrame(benchmark::State& state) {
    Stress& s = Stress::get();
    for (auto _ : state) {
        s.scene.step(1.0 / 60.0, s.input);
        sg::render::flattenScene(s.scene, {"", kWidth, kHeight}, s.frame);
        s.renderer.render(s.frame.frame);
        s.gl.Finish();
    }
    setTriangleCounters(state, s.frame.items.size() * 12);
}
BENCHMARK(stressFrame)->Name("stress/frame/10000")->Unit(benchmark::kMillisecond)->UseRealTime();

// The frame's CPU parts alone, to show where stress/frame's time goes.
void stressStep(benchmark::State& state) {
    Stress& s = Stress::get();
    for (auto _ : state) {
        s.scene.step(1.0 / 60.0, s.input);
    }
}
BENCHMARK(stressStep)->Name("stress/step/10000")->Unit(benchmark::kMillisecond)->UseRealTime();

void stressFlatten(benchmark::State& state) {
    Stress& s = Stress::get();
    for (auto _ : state) {
        sg::render::flattenScene(s.scene, {"", kWidth, kHeight}, s.frame);
    }
}
BENCHMARK(stressFlatten)
    ->Name("stress/flatten/10000")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void stressRender(benchmark::State& state) {
    Stress& s = Stress::get();
    for (auto _ : state) {
        s.renderer.render(s.frame.frame);
        s.gl.Finish();
    }
    setTriangleCounters(state, s.frame.items.size() * 12);
}
BENCHMARK(stressRender)->Name("stress/render/10000")->Unit(benchmark::kMillisecond)->UseRealTime();

// --- the floor -------------------------------------------------------------------------------

// The renderer's one-light lighting for vertices already in world space: what is left when every
// per-item cost is gone. It is shaders/blinn_phong.frag's key light, as that shader had it before
// the further lights came, without the loop over them (no iterations in this one-light frame)
// and without its guards for normals and camera distances past float's range.
constexpr const char* kFloorVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uViewProjection;
out vec3 vWorldPosition;
out vec3 vWorldNormal;
void main() {
    vWorldPosition = aPosition;
    vWorldNormal = aNormal;
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
)";
constexpr const char* kFloorFragment = R"(#version 330 core
in vec3 vWorldPosition;
in vec3 vWorldNormal;
uniform vec3 uAlbedo;
uniform vec3 uAmbient;
uniform vec3 uToLight;
uniform vec3 uLightRadiance;
uniform vec3 uCameraPosition;
layout(location = 0) out vec4 fragColor;
void main() {
    vec3 n = normalize(vWorldNormal);
    if (!gl_FrontFacing) n = -n;
    float diffuse = max(dot(n, uToLight), 0.0);
    float specular = 0.0;
    if (diffuse > 0.0) {
        vec3 toCamera = normalize(uCameraPosition - vWorldPosition);
        specular = 0.25 * pow(max(dot(n, normalize(uToLight + toCamera)), 0.0), 32.0);
    }
    fragColor = vec4(uAlbedo * (uAmbient + uLightRadiance * diffuse) + uLightRadiance * specular,
                     1.0);
}
)";

// Every item of the frame, transformed to world space, as one mesh.
sg::MeshData preTransformed(const sg::render::Frame& frame) {
    sg::MeshData out;
    std::vector<sg::MeshData> meshes;
    for (sg::BuiltinMesh kind : sg::kBuiltinMeshes) {
        meshes.push_back(sg::makeBuiltinMesh(kind));
    }
    for (const sg::render::DrawItem& item : frame.items) {
        const sg::MeshData& mesh = meshes[std::size_t(item.mesh)];
        const glm::mat3 normals = sg::render::normalMatrix(item.world);
        const auto base = std::uint32_t(out.positions.size());
        for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
            out.positions.push_back(glm::vec3(item.world * glm::vec4(mesh.positions[v], 1.0f)));
            out.normals.push_back(glm::normalize(normals * mesh.normals[v]));
        }
        for (std::uint32_t index : mesh.indices) {
            out.indices.push_back(base + index);
        }
    }
    return out;
}

// The floor's GPU side: the frame's items as one pre-transformed mesh, the floor shaders and a
// target like the renderer's (same size, samples and format).
struct Floor {
    const sg::gl::Functions& gl;
    const sg::render::Frame& frame;
    sg::MeshData mesh = preTransformed(frame);
    sg::render::GpuMesh gpu{gl, mesh};
    sg::render::ShaderProgram program{gl, "floor.vert", kFloorVertex, "floor.frag", kFloorFragment};
    sg::render::OffscreenTarget target;

    Floor(const sg::gl::Functions& functions, const sg::render::Frame& f, int samples)
        : gl(functions), frame(f), target(gl, kWidth, kHeight, samples) {}

    // Everything render() does for a frame, with one draw call; then glFinish.
    void draw() const {
        const glm::mat4 viewProjection = frame.projection * frame.view;
        const glm::vec3 toLight = -glm::normalize(frame.light.direction);
        const glm::vec3 radiance = frame.light.color * frame.light.intensity;
        const glm::vec3 camera(glm::inverse(frame.view)[3]);
        const glm::vec3 albedo(0.7f);
        target.bindForDrawing();
        gl.Enable(GL_FRAMEBUFFER_SRGB);
        gl.Enable(GL_MULTISAMPLE);
        gl.Enable(GL_DEPTH_TEST);
        gl.Enable(GL_CULL_FACE);
        gl.ClearColor(frame.clearColor.r, frame.clearColor.g, frame.clearColor.b, 1.0f);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.UseProgram(program.id());
        gl.UniformMatrix4fv(program.uniform("uViewProjection"), 1, GL_FALSE,
                            glm::value_ptr(viewProjection));
        gl.Uniform3fv(program.uniform("uAlbedo"), 1, glm::value_ptr(albedo));
        gl.Uniform3fv(program.uniform("uAmbient"), 1, glm::value_ptr(frame.ambient));
        gl.Uniform3fv(program.uniform("uToLight"), 1, glm::value_ptr(toLight));
        gl.Uniform3fv(program.uniform("uLightRadiance"), 1, glm::value_ptr(radiance));
        gl.Uniform3fv(program.uniform("uCameraPosition"), 1, glm::value_ptr(camera));
        gpu.draw();
        target.resolve();
        gl.Disable(GL_FRAMEBUFFER_SRGB);
        gl.BindVertexArray(0);
        gl.UseProgram(0);
        gl.Finish();
    }
};

void floorSingleDraw(benchmark::State& state) {
    Stress& s = Stress::get();
    const Floor floor(s.gl, s.frame.frame, s.renderer.samples());
    floor.draw();  // llvmpipe compiles the floor's shaders at their first draw
    for (auto _ : state) {
        floor.draw();
    }
    if (s.gl.GetError() != GL_NO_ERROR)
        state.SkipWithError("OpenGL reported an error");
    setTriangleCounters(state, floor.mesh.indices.size() / 3);
}
BENCHMARK(floorSingleDraw)
    ->Name("floor/single_draw/10000")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// render() of `frame` and the floor in turns, each iteration timing both (in alternating order),
// so that both see the same load: on a shared machine the separate cases above can each catch a
// different neighbour's compile. The counters are mean milliseconds and their ratio.
void pairedWithFloor(benchmark::State& state, const sg::render::Frame& frame) {
    using Clock = std::chrono::steady_clock;
    Stress& s = Stress::get();
    const Floor floor(s.gl, s.frame.frame, s.renderer.samples());
    floor.draw();
    s.renderer.render(frame);  // llvmpipe compiles the variants this frame needs
    s.gl.Finish();
    double renderSeconds = 0.0, floorSeconds = 0.0;
    bool renderFirst = true;
    for (auto _ : state) {
        const auto timed = [](auto&& work) {
            const auto start = Clock::now();
            work();
            return std::chrono::duration<double>(Clock::now() - start).count();
        };
        const auto renderOnce = [&] {
            s.renderer.render(frame);
            s.gl.Finish();
        };
        double r = 0.0, f = 0.0;
        if (renderFirst) {
            r = timed(renderOnce);
            f = timed([&] { floor.draw(); });
        } else {
            f = timed([&] { floor.draw(); });
            r = timed(renderOnce);
        }
        renderFirst = !renderFirst;
        renderSeconds += r;
        floorSeconds += f;
        state.SetIterationTime(r + f);
    }
    const double n = double(state.iterations());
    state.counters["render_ms"] = renderSeconds / n * 1e3;
    state.counters["floor_ms"] = floorSeconds / n * 1e3;
    state.counters["ratio"] = renderSeconds / floorSeconds;
}

// Four lights beside the key light, over the stress scene's disc (radius 4..40, the camera at
// (0, 38, 52)) and reaching all of it, so that every pixel runs the loop over them in full.
std::vector<sg::render::PunctualLight> fourMoreLights() {
    using Light = sg::render::PunctualLight;
    Light pointA, pointB, spot, directional;
    pointA.position = glm::vec3(-20.0f, 10.0f, 10.0f);
    pointA.color = glm::vec3(1.0f, 0.6f, 0.3f);
    pointA.intensity = 200.0f;
    pointB.position = glm::vec3(20.0f, 10.0f, -10.0f);
    pointB.color = glm::vec3(0.3f, 0.6f, 1.0f);
    pointB.intensity = 200.0f;
    pointB.range = 60.0f;
    spot.type = Light::Type::Spot;
    spot.position = glm::vec3(0.0f, 40.0f, 0.0f);
    spot.direction = glm::vec3(0.0f, -1.0f, 0.0f);
    spot.intensity = 800.0f;
    spot.innerConeAngle = 0.5f;
    spot.outerConeAngle = 0.9f;
    directional.type = Light::Type::Directional;
    directional.direction = glm::vec3(1.0f, -1.0f, -1.0f);
    directional.color = glm::vec3(0.2f, 0.2f, 0.3f);
    return {pointA, pointB, spot, directional};
}

void pairedRenderVsFloor(benchmark::State& state) {
    pairedWithFloor(state, Stress::get().frame.frame);
}
BENCHMARK(pairedRenderVsFloor)
    ->Name("paired/render_vs_floor/10000")
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();

void pairedRenderMoreLightsVsFloor(benchmark::State& state) {
    const std::vector<sg::render::PunctualLight> lights = fourMoreLights();
    sg::render::Frame frame = Stress::get().frame.frame;
    frame.lights = lights;
    pairedWithFloor(state, frame);
}
BENCHMARK(pairedRenderMoreLightsVsFloor)
    ->Name("paired/render_vs_floor/10000/4_more_lights")
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();

// --- PBR -------------------------------------------------------------------------------------

// 144 glTF items: a sphere mesh with a plain metallic-roughness material (no textures), in a
// 16x9 grid of touching spheres over the middle quarter of the 16:9 picture, seen head-on from
// z = 10 under the stress scene's key light and ambient: the PBR shader runs for a quarter of
// the pixels (the whole picture took llvmpipe over a second a frame, too few turns to time).
struct PbrGrid {
    std::shared_ptr<const sg::Mesh> mesh = makeMesh();
    std::vector<sg::render::MeshDrawItem> items;
    sg::render::Frame frame;

    static std::shared_ptr<const sg::Mesh> makeMesh() {
        auto material = std::make_shared<sg::Material>();
        material->baseColorFactor = glm::vec4(0.8f, 0.7f, 0.6f, 1.0f);
        material->metallicFactor = 0.3f;
        material->roughnessFactor = 0.5f;
        auto mesh = std::make_shared<sg::Mesh>();
        mesh->name = "sphere";
        mesh->primitives.push_back({sg::makeBuiltinMesh(sg::BuiltinMesh::Sphere), material});
        return mesh;
    }

    PbrGrid() {
        constexpr int kColumns = 16, kRows = 9;
        for (int row = 0; row < kRows; ++row) {
            for (int column = 0; column < kColumns; ++column) {
                sg::render::MeshDrawItem item;
                item.mesh = mesh;
                const glm::vec3 centre(float(column) - 7.5f, float(row) - 4.0f, 0.0f);
                item.world = glm::translate(glm::mat4(1.0f), centre);
                items.push_back(item);
            }
        }
        const sg::render::Frame& stress = Stress::get().frame.frame;
        // 9 rows of 1 m over half the height from 10 m away: a field of view of 2 atan(0.92).
        frame.view = sg::render::viewFromCameraWorld(
            glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 10.0f)));
        frame.projection = sg::render::perspective(2.0f * std::atan(0.92f),
                                                   float(kWidth) / float(kHeight), 0.1f, 100.0f);
        frame.light = stress.light;
        frame.ambient = stress.ambient;
        frame.clearColor = stress.clearColor;
        frame.meshItems = items;
    }
    static PbrGrid& get() {
        static PbrGrid grid;
        return grid;
    }
};

void pairedPbrKeyLightVsFloor(benchmark::State& state) {
    pairedWithFloor(state, PbrGrid::get().frame);
}
BENCHMARK(pairedPbrKeyLightVsFloor)
    ->Name("paired/pbr_vs_floor/144/key_light")
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();

void pairedPbrMoreLightsVsFloor(benchmark::State& state) {
    std::vector<sg::render::PunctualLight> lights = fourMoreLights();
    // In front of the grid (16 m wide, at z = 0), the spot aimed at its centre.
    for (sg::render::PunctualLight& light : lights)
        light.position = light.position * glm::vec3(0.5f, 0.2f, 0.0f) + glm::vec3(0, 0, 8);
    lights[2].direction = -lights[2].position;
    sg::render::Frame frame = PbrGrid::get().frame;
    frame.lights = lights;
    pairedWithFloor(state, frame);
}
BENCHMARK(pairedPbrMoreLightsVsFloor)
    ->Name("paired/pbr_vs_floor/144/4_more_lights")
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();

// --- the summary -----------------------------------------------------------------------------

// The console output, plus each case's mean wall time per iteration, for the ratios at the end.
class SummaryReporter : public benchmark::ConsoleReporter {
  public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& run : runs) {
            if (run.run_type != Run::RT_Iteration || run.error_occurred || run.iterations == 0)
                continue;
            seconds_[run.benchmark_name()] = run.real_accumulated_time / double(run.iterations);
            if (run.counters.count("ratio") != 0) {
                paired_.push_back({run.benchmark_name(), run.counters.at("render_ms"),
                                   run.counters.at("floor_ms"), run.counters.at("ratio")});
            }
        }
    }
    void printRatios() const {
        const auto floor = seconds_.find("floor/single_draw/10000/real_time");
        if (floor != seconds_.end()) {
            std::printf("\nto the single-draw floor (%.2f ms), separate cases of this run:\n",
                        floor->second * 1e3);
            for (const char* name :
                 {"stress/render/10000/real_time", "stress/frame/10000/real_time"}) {
                if (const auto it = seconds_.find(name); it != seconds_.end())
                    std::printf("  %-30s %8.2f ms  %.2fx\n", name, it->second * 1e3,
                                it->second / floor->second);
            }
        }
        for (const Paired& paired : paired_)
            std::printf("paired, in turns: %s: render %.2f ms, floor %.2f ms: %.2fx\n",
                        paired.name.c_str(), paired.render, paired.floor, paired.ratio);
    }

  private:
    struct Paired {
        std::string name;
        double render, floor, ratio;
    };
    std::map<std::string, double> seconds_;
    std::vector<Paired> paired_;
};

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    SummaryReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.printRatios();
    benchmark::Shutdown();
    return 0;
}
