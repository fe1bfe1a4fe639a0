// The explorer's object list edits (scene_objects.h): each one a change of the Scene value, the
// selection kept valid, at least one object and at most kMaxObjects, and framing.
#include "scene_objects.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace shadelab::app {
namespace {

TEST(SceneObjects, AddDuplicateDeleteAndReorderKeepTheSelectionValid) {
    Scene scene;
    std::size_t selected = 0;
    selected = addShape(scene, MeshShape::Cube, selected);
    EXPECT_EQ(selected, 1u);
    EXPECT_EQ(scene.objects[1].name, "cube");
    EXPECT_EQ(scene.objects[1].mesh.shape, MeshShape::Cube);
    selected = addShape(scene, MeshShape::Cube, selected);
    EXPECT_EQ(scene.objects[2].name, "cube 2") << "names stay apart";
    scene.objects[2].material.shininess = 7.0;
    selected = duplicateObject(scene, 2);
    ASSERT_EQ(scene.objects.size(), 4u);
    EXPECT_EQ(selected, 3u);
    EXPECT_EQ(scene.objects[3].material.shininess, 7.0) << "a duplicate copies the material";
    EXPECT_EQ(scene.objects[3].name, "cube 3");
    selected = moveObject(scene, 3, -1);
    EXPECT_EQ(selected, 2u);
    EXPECT_EQ(scene.objects[2].name, "cube 3");
    EXPECT_EQ(moveObject(scene, 0, -1), 0u) << "the first stays first";
    selected = deleteObject(scene, 3);
    EXPECT_EQ(scene.objects.size(), 3u);
    EXPECT_EQ(selected, 2u) << "the selection moves to the new last object";
    while (scene.objects.size() > 1) deleteObject(scene, 0);
    EXPECT_EQ(deleteObject(scene, 0), 0u);
    EXPECT_EQ(scene.objects.size(), 1u) << "the last object stays";
    EXPECT_EQ(clampSelection(scene, 9), 0u);
}

TEST(SceneObjects, AnObjIsAddedFittedAndNamedAfterItsFile) {
    Scene scene;
    const std::size_t selected = addObj(scene, "/models/bunny.obj", 0);
    EXPECT_EQ(scene.objects[selected].name, "bunny");
    EXPECT_TRUE(scene.objects[selected].mesh.fit);
    EXPECT_EQ(scene.objects[selected].mesh.shape, MeshShape::Obj);
}

TEST(SceneObjects, NoMoreThanTheLimit) {
    Scene scene;
    std::size_t selected = 0;
    while (scene.objects.size() < kMaxObjects) selected = addShape(scene, MeshShape::Sphere, selected);
    EXPECT_EQ(addShape(scene, MeshShape::Sphere, selected), selected);
    EXPECT_EQ(duplicateObject(scene, 3), 3u);
    EXPECT_EQ(scene.objects.size(), kMaxObjects);
}

TEST(SceneObjects, SameMaterialForAll) {
    Scene scene;
    addShape(scene, MeshShape::Torus, 0);
    scene.objects[1].material.diffuse = {0.1, 0.2, 0.3};
    EXPECT_TRUE(shareMaterial(scene, 1));
    EXPECT_EQ(scene.objects[0].material, scene.objects[1].material);
    EXPECT_FALSE(shareMaterial(scene, 1)) << "nothing left to change";
}

TEST(SceneObjects, FramingTargetsTheSelectionOrTheScene) {
    Scene scene;
    addShape(scene, MeshShape::Sphere, 0);
    scene.objects[1].transform.translate = {10.0, 0.0, 0.0};
    const Camera on_second = framedCamera(scene, {}, 1, 1.0);
    EXPECT_NEAR(glm::length(on_second.target - Vec3(10.0, 0.0, 0.0)), 0.0, 1e-9);
    const Camera on_all = framedCamera(scene, {}, std::nullopt, 1.0);
    EXPECT_NEAR(on_all.target.x, 5.0, 1e-9) << "the scene's sphere holds both";
    EXPECT_GT(glm::length(on_all.eye - on_all.target), glm::length(on_second.eye - on_second.target));
    scene.objects[1].mesh = {MeshShape::Obj, 32, "/no/such/file.obj"};
    std::string error;
    const Camera kept = framedCamera(scene, {}, 1, 1.0, &error);
    EXPECT_EQ(kept, scene.camera) << "a mesh that cannot be built keeps the camera";
    EXPECT_FALSE(error.empty());
}

TEST(SceneObjects, TheFirstMeshThatFailsIsNamedByItsObject) {
    Scene scene;
    addShape(scene, MeshShape::Sphere, 0);
    addShape(scene, MeshShape::Cube, 1);
    EXPECT_EQ(firstMeshFailure(scene, resolvedObjs(scene, {})), std::nullopt) << "built-in shapes all build";
    scene.objects[2].mesh = {MeshShape::Obj, 32, "/no/such/model.obj"};
    scene.objects[2].name = "statue";
    const auto failure = firstMeshFailure(scene, resolvedObjs(scene, {}));
    ASSERT_TRUE(failure.has_value());
    EXPECT_EQ(failure->object, 2u);
    EXPECT_NE(failure->message.find("model.obj"), std::string::npos) << failure->message;
    // The first of two: the earlier object.
    scene.objects[1].mesh = {MeshShape::Obj, 32, "/no/such/other.obj"};
    EXPECT_EQ(firstMeshFailure(scene, resolvedObjs(scene, {}))->object, 1u);
}

TEST(SceneObjects, MeshesOfListsEachObjectsMesh) {
    Scene scene;
    addShape(scene, MeshShape::Torus, 0);
    const std::vector<MeshDesc> meshes = meshesOf(scene);
    ASSERT_EQ(meshes.size(), scene.objects.size());
    EXPECT_EQ(meshes[1], scene.objects[1].mesh);
    EXPECT_EQ(meshes[1].shape, MeshShape::Torus);
}

TEST(SceneObjects, AMessageNamesTheObjectByNumberAndByNameWhenItHasOne) {
    Scene scene = defaultScene();
    scene.objects[0].name = "";
    addShape(scene, MeshShape::Cube, 0);
    scene.objects[1].name = "statue";
    EXPECT_EQ(objectLabel(0, scene.objects[0].name), "object 1");
    EXPECT_EQ(objectLabel(1, scene.objects[1].name), "object 2, \"statue\"");
}

}  // namespace
}  // namespace shadelab::app
