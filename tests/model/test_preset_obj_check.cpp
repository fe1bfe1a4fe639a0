// loadPreset with ObjFileCheck::Report: a preset whose OBJ file is missing (or not a file) loads with
// its mesh reference untouched and the message ObjFileCheck::Throw gives, word for word; every other
// problem is still refused.
#include "shadelab/preset.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

fs::path badPreset(const char* name) { return fs::path(SHADELAB_TEST_DATA_DIR) / "presets" / "bad" / name; }

std::string thrownBy(const fs::path& path) {
    try {
        loadPreset(path);
    } catch (const PresetError& e) {
        return e.what();
    }
    return "(nothing thrown)";
}

TEST(PresetObjCheck, AMissingOrNonFileObjIsReportedInTheSameWordsAndTheReferenceKept) {
    for (const char* name : {"mesh-obj-missing-file.json", "mesh-obj-is-directory.json"}) {
        const fs::path path = badPreset(name);
        const LoadedPreset loaded = loadPreset(path, ObjFileCheck::Report);
        EXPECT_EQ(loaded.obj_error, thrownBy(path)) << name;
        EXPECT_EQ(loaded.scene.objects[0].mesh.shape, MeshShape::Obj) << name;
        EXPECT_FALSE(loaded.scene.objects[0].mesh.obj_path.empty()) << name;
    }
}

// Of several objects, the first missing file is the one reported (as Throw would throw it), and an
// object with a good file after it does not clear it.
TEST(PresetObjCheck, TheFirstMissingFileOfSeveralObjectsIsReported) {
    const fs::path dir = fs::temp_directory_path() / ("shadelab-obj-check-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "good.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const fs::path path = dir / "three.json";
    std::ofstream(path) << R"({"shadelab": 2, "objects": [{"mesh": {"obj": "gone.obj"}}, {"mesh": {"obj": "lost.obj"}},
                                                       {"mesh": {"obj": "good.obj"}}]})";
    const LoadedPreset loaded = loadPreset(path, ObjFileCheck::Report);
    EXPECT_EQ(loaded.obj_error, thrownBy(path));
    EXPECT_NE(loaded.obj_error.find("objects[0].mesh.obj: file not found"), std::string::npos) << loaded.obj_error;
    fs::remove_all(dir);
}

TEST(PresetObjCheck, EverythingElseIsStillRefused) {
    for (const char* name : {"mesh-obj-empty-path.json", "mesh-shape-obj-without-path.json"}) {
        EXPECT_THROW(loadPreset(badPreset(name), ObjFileCheck::Report), PresetError) << name;
    }
}

TEST(PresetObjCheck, AGoodPresetHasNoObjError) {
    const LoadedPreset loaded = loadPreset(fs::path(SHADELAB_EXAMPLES_DIR) / "obj-nonuniform-scale.json", ObjFileCheck::Report);
    EXPECT_TRUE(loaded.obj_error.empty()) << loaded.obj_error;
    EXPECT_FALSE(loaded.resolved_obj.empty());
}

}  // namespace
}  // namespace shadelab
