// The texture slots' edits (texture_slot_edits.h): a map set from a file, refused with the loader's
// message (field, file, reason) and nothing changed, refused on a mesh without texture coordinates,
// cleared, and its options checked.
#include "texture_slot_edits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

namespace shadelab::app {
namespace {

const std::filesystem::path kExamples = std::filesystem::path(SHADELAB_EXAMPLES_DIR);

ResolvedObjs inExamples(const Scene& scene) {
    std::vector<std::filesystem::path> objs;
    for (const Object& object : scene.objects)
        objs.push_back(object.mesh.shape == MeshShape::Obj ? kExamples / object.mesh.obj_path : std::filesystem::path{});
    ResolvedObjs resolved(std::move(objs));
    resolved.texture_dir = kExamples;
    return resolved;
}

TEST(TextureSlots, SetsAFileKeepingTheSlotsOptions) {
    Scene scene;
    scene.objects[0].mesh.shape = MeshShape::Plane;
    scene.objects[0].material.diffuse_map = TextureMap{"textures/checker.png", {3.0, 2.0}, {0.5, 0.0}, Wrap::Mirror, Filter::Nearest};
    const std::string error = setMapFile(scene, 0, MapSlot::Diffuse, "textures/wood-floor.png", inExamples(scene));
    EXPECT_EQ(error, "");
    const TextureMap expected{"textures/wood-floor.png", {3.0, 2.0}, {0.5, 0.0}, Wrap::Mirror, Filter::Nearest};
    EXPECT_EQ(scene.objects[0].material.diffuse_map, expected);
    EXPECT_EQ(setMapFile(scene, 0, MapSlot::Specular, "textures/crate-specular.png", inExamples(scene)), "");
    EXPECT_EQ(scene.objects[0].material.specular_map, TextureMap{"textures/crate-specular.png"}) << "a new map: the defaults";
}

TEST(TextureSlots, AFileThatCannotBeReadIsRefusedWithTheLoadersMessage) {
    Scene scene;
    scene.objects.resize(3);
    const Scene before = scene;
    EXPECT_EQ(setMapFile(scene, 2, MapSlot::Diffuse, "wood.png", inExamples(scene)),
              "objects[2].material.diffuse_map: cannot read \"wood.png\": file not found");
    EXPECT_EQ(scene, before);
    // A file that is no image.
    const std::string not_image = setMapFile(scene, 1, MapSlot::Specular, "crate.json", inExamples(scene));
    EXPECT_EQ(not_image, "objects[1].material.specular_map: cannot read \"crate.json\": not a PNG or JPEG file");
    EXPECT_EQ(scene, before);
}

TEST(TextureSlots, AMapOnAMeshWithoutUvsIsRefused) {
    Scene scene;
    scene.objects[0].mesh.shape = MeshShape::Obj;
    scene.objects[0].mesh.obj_path = "models/trefoil-knot.obj";  // no vt lines
    const Scene before = scene;
    const std::string error = setMapFile(scene, 0, MapSlot::Diffuse, "textures/checker.png", inExamples(scene));
    EXPECT_EQ(error, "objects[0].material.diffuse_map: a texture map needs texture coordinates, and the mesh has no "
                     "texture coordinates (no face has vt)");
    EXPECT_EQ(scene, before);
}

TEST(TextureSlots, ClearRemovesOnlyThatSlot) {
    Scene scene;
    scene.objects[0].material.diffuse_map = TextureMap{"a.png"};
    scene.objects[0].material.specular_map = TextureMap{"b.png"};
    EXPECT_TRUE(clearMap(scene, 0, MapSlot::Diffuse));
    EXPECT_FALSE(scene.objects[0].material.diffuse_map.has_value());
    EXPECT_TRUE(scene.objects[0].material.specular_map.has_value());
    EXPECT_FALSE(clearMap(scene, 0, MapSlot::Diffuse)) << "nothing left to clear";
    EXPECT_FALSE(clearMap(scene, 5, MapSlot::Specular)) << "no such object";
}

TEST(TextureSlots, OptionsMustBeFinite) {
    TextureMap map;
    EXPECT_EQ(checkMapOptions(map), "");
    map.uv_offset.y = std::numeric_limits<double>::infinity();
    EXPECT_EQ(checkMapOptions(map), "uv_offset[1]: must be a finite number");
    map.uv_offset.y = 0.0;
    map.uv_scale.x = std::nan("");
    EXPECT_EQ(checkMapOptions(map), "uv_scale[0]: must be a finite number");
}

TEST(TextureSlots, ListsTheImagesOfTheFolderAndItsTexturesFolder) {
    const std::vector<std::string> files = listTextureFiles(kExamples);
    EXPECT_NE(std::find(files.begin(), files.end(), "textures/crate-diffuse.png"), files.end());
    EXPECT_NE(std::find(files.begin(), files.end(), "textures/checker.png"), files.end());
    EXPECT_EQ(std::find(files.begin(), files.end(), "textures/make_textures.py"), files.end());
    EXPECT_TRUE(std::is_sorted(files.begin(), files.end()));
    EXPECT_TRUE(listTextureFiles({}).empty());
}

}  // namespace
}  // namespace shadelab::app
