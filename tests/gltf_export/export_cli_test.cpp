// `sg export` end to end, as a user runs it: export a lecture scene (baked or not), then compare
// `sg dump` of the exported file with `sg dump` of the original at several times. The
// tolerances are gltf_roundtrip_test.cpp's, for the reasons given there.
#include <gtest/gtest.h>

#include "support/run_command.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace {

using nlohmann::json;

using Outcome = sg::test::CommandOutcome;

// Runs `sg ARGS`; stderr is folded into the output only when asked (dump's JSON is on stdout).
Outcome run(const std::string& args, bool withStderr = true) {
    const std::string command =
        std::string("\"") + SG_TOOL + "\" " + args + (withStderr ? " 2>&1" : " 2>/dev/null");
    return sg::test::runCommand(command);
}

std::string quoted(const std::string& path) {
    return "\"" + path + "\"";
}
std::string scene(const char* name) {
    return quoted(std::string(SG_SCENES_DIR) + "/" + name);
}
std::string output(const std::string& name) {
    std::filesystem::create_directories(SG_OUT_DIR);
    return std::string(SG_OUT_DIR) + "/" + name;
}

// path -> world matrix, from `sg dump ARGS`.
std::map<std::string, json> worlds(const std::string& args) {
    const Outcome dumped = run("dump " + args, false);
    EXPECT_EQ(dumped.status, 0) << "sg dump " << args << "\n" << run("dump " + args).out;
    std::map<std::string, json> out;
    if (dumped.status != 0)
        return out;
    const json document =
        json::parse(dumped.out);  // kept: a range-for over a temporary's member dangles
    for (const json& node : document.at("nodes"))
        out[node.at("path").get<std::string>()] = node.at("world");
    return out;
}

// Every node of the original's dump against the exported file's, whose nodes sit under one root
// named after the file.
void expectSameDumps(const std::string& originalArgs, const std::string& exportedArgs,
                     const std::string& root, double tolerance) {
    const auto original = worlds(originalArgs);
    const auto exported = worlds(exportedArgs);
    ASSERT_FALSE(original.empty());
    EXPECT_EQ(exported.size(), original.size() + 1) << "the import root and every node";
    for (const auto& [path, a] : original) {
        const auto it = exported.find(root + "/" + path);
        ASSERT_NE(it, exported.end()) << "no " << root << "/" << path << " in " << exportedArgs;
        double scale = 1.0;
        for (const json& v : a)
            scale = std::max(scale, std::abs(v.get<double>()));
        for (std::size_t i = 0; i < 16; ++i) {
            EXPECT_NEAR(it->second.at(i).get<double>(), a.at(i).get<double>(), tolerance * scale)
                << path << " world[" << i << "], " << exportedArgs;
        }
    }
}

TEST(SgExport, StaticExportDumpsLikeTheOriginal) {
    for (const char* file :
         {"simple_solar.json", "simple_car.json", "simple_cube3d.json", "simple_transform.json"}) {
        const std::string stem = std::filesystem::path(file).stem().string();
        const std::string out = output(stem + ".gltf");
        const Outcome exported = run("export " + scene(file) + " -o " + quoted(out));
        ASSERT_EQ(exported.status, 0) << exported.out;
        expectSameDumps(scene(file), quoted(out), stem, 1e-6);
    }
}

// orbit_lag.json lists Orbits before the Bouncer they follow: the bake samples the scene as it
// steps, so it must run the behaviours in the order `sg dump` does (both go through
// Scene::step), or the baked Orbits would trail.
TEST(SgExport, BakedExportDumpsLikeTheOriginalAtTheKeys) {
    struct Case {
        std::string scene;  // quoted path
        std::string input;  // extra arguments for both sg export and sg dump
    };
    const std::string data = std::string(SG_EXPORT_TEST_DATA);
    const std::string scenes = std::string(SG_TEST_DATA);
    for (const Case& c :
         {Case{scene("simple_solar.json"), ""},
          Case{scene("simple_car.json"), " --input " + quoted(data + "/drive.txt")},
          Case{scene("simple_cube3d.json"), " --input " + quoted(scenes + "/space_tap.txt")},
          Case{scene("simple_transform.json"), ""}, Case{quoted(scenes + "/orbit_lag.json"), ""}}) {
        const std::string file = c.scene.substr(1, c.scene.size() - 2);
        const std::string stem = std::filesystem::path(file).stem().string() + "_baked";
        const std::string out = output(stem + ".glb");
        const Outcome exported =
            run("export " + c.scene + " --bake 0:4 --fps 30" + c.input + " -o " + quoted(out));
        ASSERT_EQ(exported.status, 0) << exported.out;
        for (const char* t : {"0", "0.5", "1", "2.5", "3.9"}) {
            SCOPED_TRACE(file + " at " + t + " s");
            expectSameDumps(c.scene + " --time " + t + c.input, quoted(out) + " --time " + t, stem,
                            1e-5);
        }
    }
}

}  // namespace
