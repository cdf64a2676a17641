// gltf_import_bench: our glTF import (parse, validate, build the Scene; no GPU) against
// tinygltf's bare parse of the same 1,000,000-triangle .glb, in the same run, from memory and
// from the file (docs/performance.md, "glTF import"). Target: ours <= 1.5x tinygltf.
//
// The file is generated once per run into a temporary folder with the engine's own writer
// (sg/io/gltf_export.hpp): four nodes under a root, each with its own 250,000-triangle grid
// (positions, normals, TEXCOORD_0, 32-bit indices), about 28 MB. After the benchmarks the run
// prints each pair's ratio, ours / tinygltf, from the measured real times, and, from memory, a
// reference: tinygltf's parse plus one copy of the data into MeshData, the least an importer
// spends that reads the meshes from tinygltf's copy of the BIN chunk (ours reads the chunk in
// place, so it can beat this).
#include <benchmark/benchmark.h>

#include <malloc.h>

#include <tiny_gltf.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/geometric.hpp>

#include "render/gpu_primitive.hpp"
#include "sg/io/gltf_export.hpp"
#include "sg/io/gltf_import.hpp"
#include "sg/platform/osmesa/osmesa_context.hpp"
#include "sg/render/gl_functions.hpp"
#include "sg/scene/scene.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kNodes = 4;
constexpr int kQuadsX = 500;  // per node: 500 x 250 quads = 250,000 triangles
constexpr int kQuadsY = 250;

std::shared_ptr<const sg::Mesh> gridMesh(int which) {
    sg::MeshData data;
    const int vx = kQuadsX + 1, vy = kQuadsY + 1;
    data.positions.reserve(std::size_t(vx) * vy);
    for (int y = 0; y < vy; ++y) {
        for (int x = 0; x < vx; ++x) {
            const float u = float(x) / kQuadsX, v = float(y) / kQuadsY;
            // A gentle wave, so normals and bounds are not trivial.
            const float h = 0.05f * float(which + 1) * std::sin(6.0f * u) * std::cos(4.0f * v);
            data.positions.push_back({u * 10.0f, h, v * 5.0f});
            data.normals.push_back(glm::normalize(
                glm::vec3(-0.1f * std::cos(6.0f * u), 1.0f, 0.1f * std::sin(4.0f * v))));
            data.texcoords0.push_back({u, v});
        }
    }
    data.indices.reserve(std::size_t(kQuadsX) * kQuadsY * 6);
    for (int y = 0; y < kQuadsY; ++y) {
        for (int x = 0; x < kQuadsX; ++x) {
            const std::uint32_t i = std::uint32_t(y * vx + x);
            data.indices.insert(data.indices.end(),
                                {i, i + std::uint32_t(vx), i + 1, i + 1, i + std::uint32_t(vx),
                                 i + std::uint32_t(vx) + 1});
        }
    }
    auto mesh = std::make_shared<sg::Mesh>();
    mesh->name = "grid" + std::to_string(which);
    mesh->primitives.push_back({std::move(data), std::make_shared<sg::Material>()});
    return mesh;
}

struct BenchFile {
    fs::path path;
    std::vector<std::uint8_t> bytes;
};

const BenchFile& benchFile() {
    static const BenchFile file = [] {
        BenchFile f;
        const fs::path dir = fs::temp_directory_path() / "sg_gltf_import_bench";
        fs::create_directories(dir);
        f.path = dir / "grid_1m_triangles.glb";
        sg::Scene scene;
        sg::Transform root = scene.create("Grids");
        for (int i = 0; i < kNodes; ++i) {
            sg::Transform node = scene.create("Grid" + std::to_string(i), root);
            node.setLocalPosition({0.0f, 0.0f, 6.0f * float(i)});
            sg::MeshComponent mesh;
            mesh.asset = gridMesh(i);
            scene.meshes().set(node.handle(), mesh);
        }
        sg::exportGltf(scene, f.path);
        f.bytes.resize(std::size_t(fs::file_size(f.path)));
        std::ifstream in(f.path, std::ios::binary);
        in.read(reinterpret_cast<char*>(f.bytes.data()), std::streamsize(f.bytes.size()));
        std::fprintf(stderr, "gltf_import_bench: %s, %zu bytes, %d triangles\n", f.path.c_str(),
                     f.bytes.size(), kNodes * kQuadsX * kQuadsY * 2);
        return f;
    }();
    return file;
}

void setCounters(benchmark::State& state) {
    state.SetBytesProcessed(std::int64_t(state.iterations()) *
                            std::int64_t(benchFile().bytes.size()));
    state.counters["triangles"] = double(kNodes * kQuadsX * kQuadsY * 2);
}

void tinygltfFromMemory(benchmark::State& state) {
    const BenchFile& file = benchFile();
    for (auto _ : state) {
        tinygltf::TinyGLTF loader;
        tinygltf::Model model;
        std::string error, warning;
        const bool ok = loader.LoadBinaryFromMemory(&model, &error, &warning, file.bytes.data(),
                                                    unsigned(file.bytes.size()));
        if (!ok)
            state.SkipWithError(error.c_str());
        benchmark::DoNotOptimize(model);
    }
    setCounters(state);
}

void tinygltfFromFile(benchmark::State& state) {
    const BenchFile& file = benchFile();
    for (auto _ : state) {
        tinygltf::TinyGLTF loader;
        tinygltf::Model model;
        std::string error, warning;
        if (!loader.LoadBinaryFromFile(&model, &error, &warning, file.path.string()))
            state.SkipWithError(error.c_str());
        benchmark::DoNotOptimize(model);
    }
    setCounters(state);
}

// The least an importer spends that takes its meshes from tinygltf's Model: its parse (which
// copies the BIN chunk), then one memcpy of each attribute and index accessor into MeshData (the
// file is known to hold packed floats and u32 indices, so nothing is converted or checked).
template <typename T>
void copyAccessor(const tinygltf::Model& model, int index, std::vector<T>& out) {
    const tinygltf::Accessor& accessor = model.accessors[std::size_t(index)];
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(accessor.bufferView)];
    out.resize(accessor.count);
    std::memcpy(
        out.data(),
        model.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset + accessor.byteOffset,
        accessor.count * sizeof(T));
}

void copyAfterTinygltf(benchmark::State& state) {
    const BenchFile& file = benchFile();
    for (auto _ : state) {
        tinygltf::TinyGLTF loader;
        tinygltf::Model model;
        std::string error, warning;
        if (!loader.LoadBinaryFromMemory(&model, &error, &warning, file.bytes.data(),
                                         unsigned(file.bytes.size())))
            state.SkipWithError(error.c_str());
        std::vector<sg::MeshData> meshes;
        for (const tinygltf::Mesh& mesh : model.meshes) {
            for (const tinygltf::Primitive& p : mesh.primitives) {
                sg::MeshData& data = meshes.emplace_back();
                copyAccessor(model, p.attributes.at("POSITION"), data.positions);
                copyAccessor(model, p.attributes.at("NORMAL"), data.normals);
                copyAccessor(model, p.attributes.at("TEXCOORD_0"), data.texcoords0);
                copyAccessor(model, p.indices, data.indices);
            }
        }
        benchmark::DoNotOptimize(meshes);
    }
    setCounters(state);
}

void sgFromMemory(benchmark::State& state) {
    const BenchFile& file = benchFile();
    for (auto _ : state) {
        sg::Scene scene = sg::importGltfFromMemory(file.bytes, "grid_1m_triangles.glb");
        benchmark::DoNotOptimize(scene);
    }
    setCounters(state);
}

void sgFromFile(benchmark::State& state) {
    const BenchFile& file = benchFile();
    for (auto _ : state) {
        sg::Scene scene = sg::importGltf(file.path);
        benchmark::DoNotOptimize(scene);
    }
    setCounters(state);
}

// GPU upload, reported apart from the import: every primitive of a freshly imported scene into
// the renderer's GPU buffers (render/gpu_primitive.hpp, what the first frame does), up to
// glFinish. On OSMesa's llvmpipe "GPU" memory is system memory, so this is the driver's copy and
// buffer set-up, not a bus transfer; a real GPU's figure would differ.
struct Gpu {
    sg::OsMesaContext context;  // first: it must outlive everything that uses GL
    sg::gl::Functions gl{&sg::OsMesaContext::getProcAddress};
    static Gpu& get() {
        static Gpu gpu;
        return gpu;
    }
};

void gpuUpload(benchmark::State& state) {
    const BenchFile& file = benchFile();
    Gpu& gpu = Gpu::get();
    for (auto _ : state) {
        sg::Scene scene = sg::importGltfFromMemory(file.bytes, "grid_1m_triangles.glb");
        std::vector<std::unique_ptr<sg::render::GpuPrimitive>> uploaded;
        const auto start = std::chrono::steady_clock::now();
        for (const sg::MeshComponent& mesh : scene.meshes().values()) {
            for (const sg::MeshPrimitive& primitive : mesh.asset->primitives) {
                uploaded.push_back(std::make_unique<sg::render::GpuPrimitive>(
                    gpu.gl, *primitive.geometry, "gltf_import_bench"));
            }
        }
        gpu.gl.Finish();
        state.SetIterationTime(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    setCounters(state);
}

// Each pair runs side by side, so that a change in the machine's load hits both alike.
BENCHMARK(tinygltfFromMemory)
    ->Name("gltf_import/memory/tinygltf")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(copyAfterTinygltf)
    ->Name("gltf_import/memory/tinygltf+copy")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(sgFromMemory)
    ->Name("gltf_import/memory/sg")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(tinygltfFromFile)
    ->Name("gltf_import/file/tinygltf")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(sgFromFile)->Name("gltf_import/file/sg")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(gpuUpload)->Name("gltf_upload/osmesa")->Unit(benchmark::kMillisecond)->UseManualTime();

// The console report, plus the real time of every run by name, for the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
  public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& run : runs) {
            // With repetitions, the median is the one to compare; without, the single run.
            if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median")
                continue;
            std::string name = run.run_name.function_name;
            times_[name] = run.GetAdjustedRealTime();
        }
    }

    void printRatios() const {
        for (const char* source : {"memory", "file"}) {
            const std::string prefix = std::string("gltf_import/") + source + "/";
            const auto ours = times_.find(prefix + "sg");
            const auto theirs = times_.find(prefix + "tinygltf");
            if (ours == times_.end() || theirs == times_.end() || theirs->second <= 0.0)
                continue;
            std::printf("%-7s sg %.1f ms, tinygltf %.1f ms: ratio %.2fx (target <= 1.5x)\n", source,
                        ours->second, theirs->second, ours->second / theirs->second);
            if (const auto copy = times_.find(prefix + "tinygltf+copy"); copy != times_.end()) {
                std::printf(
                    "%-7s tinygltf + one copy into MeshData %.1f ms: %.2fx tinygltf; sg is "
                    "%.2fx that\n",
                    source, copy->second, copy->second / theirs->second,
                    ours->second / copy->second);
            }
        }
        if (const auto upload = times_.find("gltf_upload/osmesa"); upload != times_.end()) {
            std::printf(
                "upload  GPU upload of the imported meshes (OSMesa) %.1f ms, apart from "
                "the import\n",
                upload->second);
        }
    }

  private:
    std::map<std::string, double> times_;
};

// By default freed memory stays in the process (glibc neither trims its heap nor maps large
// blocks afresh), so every iteration measures the import's work. On the VMs this is measured on,
// first-touch page faults cost about 7 ms per MB (docs/performance.md), and whether glibc hands
// a freed block back to the kernel depends on the sizes freed together: without this, one
// importer's iterations fault on every buffer while another's reuse theirs, and the ratios
// measure the allocator. `--cold` leaves glibc's defaults, for the one-shot cost a program that
// loads one file pays.
bool keepMemoryUnlessCold(int& argc, char** argv) {
    bool cold = false;
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
        if (std::string_view(argv[i]) == "--cold")
            cold = true;
        else
            argv[kept++] = argv[i];
    }
    argc = kept;
    if (!cold) {
        mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest; every buffer here is smaller
        mallopt(M_TRIM_THRESHOLD, 1 << 30);
    }
    return !cold;
}

}  // namespace

int main(int argc, char** argv) {
    const bool warm = keepMemoryUnlessCold(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchFile();  // generated before any timing
    std::printf("memory: %s\n", warm ? "kept between iterations (default)"
                                     : "glibc defaults (--cold): first-touch page faults included");
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.printRatios();
    benchmark::Shutdown();
    return 0;
}
