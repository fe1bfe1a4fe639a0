// Texture maps in presets: the fields read and written, paths relative to the preset, a bad file or a
// mesh without uvs refused with the field's path, version 1 refusing maps and still round-tripping.
#include "shadelab/preset.h"

#include "shadelab/mesh_fit.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = SHADELAB_EXAMPLES_DIR;

// A folder holding wood.png (a copy of the example floor texture) and the given files.
class MapDir {
public:
    MapDir() : path_(fs::temp_directory_path() / ("shadelab-preset-maps-" + std::to_string(::getpid()))) {
        fs::create_directories(path_ / "textures");
        fs::copy_file(kExamples / "textures" / "wood-floor.png", path_ / "textures" / "wood.png",
                      fs::copy_options::overwrite_existing);
    }
    ~MapDir() { fs::remove_all(path_); }
    fs::path write(const std::string& name, const std::string& text) const {
        std::ofstream(path_ / name, std::ios::binary) << text;
        return path_ / name;
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

std::string withObjects(const std::string& objects) { return R"({"shadelab": 2, "objects": )" + objects + "}"; }

std::string loadError(const fs::path& file) {
    try {
        (void)loadPreset(file);
    } catch (const PresetError& error) {
        return error.what();
    }
    return {};
}

TEST(PresetMaps, ReadsEveryFieldRelativeToThePreset) {
    const MapDir dir;
    const fs::path file = dir.write("lab.json", withObjects(R"([{"mesh": {"shape": "plane"}, "material": {
        "diffuse_map": {"file": "textures/wood.png", "uv_scale": [4, 2], "uv_offset": [0.25, -0.5],
                        "wrap": "mirror", "filter": "linear"},
        "specular_map": {"file": "textures/wood.png"}}}])"));
    const LoadedPreset loaded = loadPreset(file);
    EXPECT_TRUE(loaded.warnings.empty());
    const Material& m = loaded.scene.objects.front().material;
    ASSERT_TRUE(m.diffuse_map.has_value());
    EXPECT_EQ(m.diffuse_map->path, "textures/wood.png") << "kept as written";
    EXPECT_EQ(m.diffuse_map->uv_scale, glm::dvec2(4, 2));
    EXPECT_EQ(m.diffuse_map->uv_offset, glm::dvec2(0.25, -0.5));
    EXPECT_EQ(m.diffuse_map->wrap, Wrap::Mirror);
    EXPECT_EQ(m.diffuse_map->filter, Filter::Linear);
    ASSERT_TRUE(m.specular_map.has_value());
    EXPECT_EQ(*m.specular_map, TextureMap{"textures/wood.png"}) << "defaults: scale 1, offset 0, repeat, the renderer's filter";
    // The renderer finds the file through texture_dir.
    ResolvedObjs resolved = loaded.resolved_objs;
    resolved.texture_dir = loaded.texture_dir;
    EXPECT_TRUE(fs::exists(resolved.texture(m.diffuse_map->path)));
    EXPECT_EQ(resolved.texture("/abs/x.png"), fs::path("/abs/x.png"));
    // Round trip: written back and read again, the same scene; the writer's text is stable.
    const std::string text = presetToJson(loaded.scene);
    const LoadedPreset again = parsePreset(text, dir.path());
    EXPECT_EQ(again.scene, loaded.scene);
    EXPECT_EQ(presetToJson(again.scene), text);
    EXPECT_NE(text.find("\"diffuse_map\""), std::string::npos);
}

TEST(PresetMaps, AMissingOrBadFileNamesTheFieldTheFileAndTheReason) {
    const MapDir dir;
    const fs::path missing = dir.write("a.json", withObjects(
        R"([{}, {}, {"material": {"diffuse_map": {"file": "wood.png"}}}])"));
    EXPECT_EQ(loadError(missing), missing.string() + R"(: objects[2].material.diffuse_map: cannot read "wood.png": file not found)");
    dir.write("junk.png", "not an image at all");
    const fs::path junk = dir.write("b.json", withObjects(R"([{"material": {"specular_map": {"file": "junk.png"}}}])"));
    EXPECT_EQ(loadError(junk), junk.string() + R"(: objects[0].material.specular_map: cannot read "junk.png": not a PNG or JPEG file)");
}

TEST(PresetMaps, FieldsAreValidatedByName) {
    const MapDir dir;
    const auto error = [&](const std::string& map) {
        return loadError(dir.write("c.json", withObjects(R"([{"material": {"diffuse_map": )" + map + "}}]")));
    };
    EXPECT_NE(error(R"({"uv_scale": [1, 1]})").find("objects[0].material.diffuse_map.file: missing"), std::string::npos);
    EXPECT_NE(error(R"({"file": "textures/wood.png", "wrap": "tile"})")
                  .find(R"(objects[0].material.diffuse_map.wrap: expected "repeat", "clamp" or "mirror", got "tile")"),
              std::string::npos);
    EXPECT_NE(error(R"({"file": "textures/wood.png", "filter": "cubic"})").find("diffuse_map.filter: expected"), std::string::npos);
    EXPECT_NE(error(R"({"file": "textures/wood.png", "uv_scale": [1]})").find("diffuse_map.uv_scale: expected an array of 2 numbers"),
              std::string::npos);
    EXPECT_NE(error(R"({"file": "textures/wood.png", "uv_offset": [0, "a"]})").find("diffuse_map.uv_offset[1]"), std::string::npos);
}

TEST(PresetMaps, AMapOnAMeshWithoutUvsIsRefused) {
    const MapDir dir;
    dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const fs::path file = dir.write("d.json", withObjects(
        R"([{"mesh": {"obj": "tri.obj"}, "material": {"diffuse_map": {"file": "textures/wood.png"}}}])"));
    const std::string message = loadError(file);
    EXPECT_NE(message.find("objects[0].material.diffuse_map: a texture map needs texture coordinates, and the mesh has no "
                           "texture coordinates (no face has vt)"),
              std::string::npos)
        << message;
    // The same OBJ with vt lines loads.
    dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n");
    EXPECT_EQ(loadError(file), "");
}

TEST(PresetMaps, VersionOneHasNoMapsAndStillRoundTrips) {
    const MapDir dir;
    const fs::path v1 = dir.write("e.json", R"({"shadelab": 1, "material": {"diffuse_map": {"file": "textures/wood.png"}}})");
    EXPECT_NE(loadError(v1).find("material.diffuse_map: texture maps need version 2"), std::string::npos);
    // A v1 file without maps saves back as v1, byte for byte; a map added makes it version 2.
    const std::string text = presetToJson(parsePreset(R"({"shadelab": 1})").scene);
    LoadedPreset loaded = parsePreset(text);
    EXPECT_EQ(presetToJson(loaded.scene), text);
    EXPECT_NE(text.find("\"shadelab\": 1"), std::string::npos);
    loaded.scene.objects.front().material.diffuse_map = TextureMap{"textures/wood.png"};
    EXPECT_NE(presetToJson(loaded.scene).find("\"shadelab\": 2"), std::string::npos);
}

// "diffuse_map": "wood.png" is {"file": "wood.png"} with every default, and the writer keeps the form
// the file used while the map still fits it.
TEST(PresetMaps, AFileNameAloneIsAMapWithEveryDefault) {
    const MapDir dir;
    const std::string objects = R"([{"mesh": {"shape": "plane"}, "material": {"diffuse_map": "textures/wood.png",
        "specular_map": {"file": "textures/wood.png"}}}])";
    const fs::path file = dir.write("short.json", withObjects(objects));
    const LoadedPreset loaded = loadPreset(file);
    EXPECT_TRUE(loaded.warnings.empty());
    const Material& m = loaded.scene.objects.front().material;
    ASSERT_TRUE(m.diffuse_map.has_value());
    EXPECT_EQ(*m.diffuse_map, *m.specular_map) << "the same map as the object form with only a file";
    EXPECT_EQ(m.diffuse_map->path, "textures/wood.png");
    const std::string text = presetToJson(loaded.scene);
    EXPECT_NE(text.find("\"diffuse_map\": \"textures/wood.png\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"specular_map\": {"), std::string::npos) << "the object form stays an object: " << text;
    const LoadedPreset again = parsePreset(text, dir.path());
    EXPECT_EQ(again.scene, loaded.scene);
    EXPECT_EQ(presetToJson(again.scene), text);
    // A map that no longer fits the short form is written as an object.
    Scene edited = loaded.scene;
    edited.objects.front().material.diffuse_map->wrap = Wrap::Clamp;
    const std::string edited_text = presetToJson(edited);
    EXPECT_EQ(edited_text.find("\"diffuse_map\": \""), std::string::npos) << edited_text;
    EXPECT_EQ(parsePreset(edited_text, dir.path()).scene, edited);
    // The string is checked as the object's "file" is.
    const auto error = [&](const std::string& map) {
        return loadError(dir.write("bad.json", withObjects(R"([{"material": {"diffuse_map": )" + map + "}}]")));
    };
    EXPECT_NE(error(R"("")").find("objects[0].material.diffuse_map: must name an image file, got \"\""), std::string::npos)
        << error(R"("")");
    EXPECT_NE(error(R"("nowhere.png")").find(R"(objects[0].material.diffuse_map: cannot read "nowhere.png": file not found)"),
              std::string::npos);
    EXPECT_NE(error("3").find("objects[0].material.diffuse_map: expected a file name or an object, got 3"), std::string::npos)
        << error("3");
}

// A map whose preset names no filter leaves it to the renderer and is saved without one; a filter the
// file gives is kept, trilinear included.
TEST(PresetMaps, AFilterIsWrittenOnlyWhereTheFileGivesOne) {
    const MapDir dir;
    const fs::path file = dir.write("filters.json", withObjects(R"([{"mesh": {"shape": "plane"}, "material": {
        "diffuse_map": {"file": "textures/wood.png"},
        "specular_map": {"file": "textures/wood.png", "filter": "trilinear"}}}])"));
    const LoadedPreset loaded = loadPreset(file);
    const std::string text = presetToJson(loaded.scene);
    const std::size_t specular = text.find("\"specular_map\"");
    ASSERT_NE(specular, std::string::npos);
    EXPECT_EQ(text.substr(0, specular).find("\"filter\""), std::string::npos) << "the diffuse map names no filter: " << text;
    EXPECT_NE(text.find("\"filter\": \"trilinear\"", specular), std::string::npos) << text;
    EXPECT_EQ(parsePreset(text, dir.path()).scene, loaded.scene);
    EXPECT_FALSE(loaded.scene.objects.front().material.diffuse_map == loaded.scene.objects.front().material.specular_map)
        << "a given trilinear is not the renderer's default";
}

}  // namespace
}  // namespace shadelab
