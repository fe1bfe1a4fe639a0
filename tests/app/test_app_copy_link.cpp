// File > Copy link's logic (copy_link.h): the link of an example goes to the clipboard and reads back
// to the scene; a scene with files of the user's own gets no link, but the dialog's words naming each
// file and offering Download.
#include "copy_link.h"

#include "scene_objects.h"

#include "shadelab/link_loader.h"
#include "shadelab/preset.h"
#include "shadelab/scene_link.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace shadelab::app {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = SHADELAB_EXAMPLES_DIR;

TEST(CopyLink, AnExampleGivesALinkThatReadsBackToItsScene) {
    const fs::path preset = kExamples / "spot-floor-objects.json";
    const LoadedPreset loaded = loadPreset(preset);
    // The explorer resolves files the way the panel does: against the document's folder.
    const LinkOffer offer = offerLink(loaded.scene, resolvedObjs(loaded.scene, preset.parent_path()), kExamples,
                                      "https://example.org/course");
    ASSERT_FALSE(offer.url.empty()) << offer.status;
    EXPECT_TRUE(offer.local_files.empty());
    EXPECT_EQ(offer.url.rfind("https://example.org/course/index.html#scene=z", 0), 0u) << offer.url;
    EXPECT_EQ(offer.status.rfind("Link copied: " + std::to_string(offer.url.size()) + " characters (deflated JSON of ", 0), 0u)
        << offer.status;
    const LoadedPreset back = loadScenePayload(offer.url.substr(offer.url.find("#scene=") + 7), kExamples);
    // Its model lies in examples/models, so even the file name reads back unchanged.
    EXPECT_EQ(back.scene, loaded.scene);
}

TEST(CopyLink, FilesOfTheUsersOwnAreNamedAndDownloadIsOffered) {
    const fs::path dir = fs::temp_directory_path() / "shadelab-copy-link";
    Scene scene = loadPreset(kExamples / "crate.json").scene;
    scene.objects[0].mesh.shape = MeshShape::Obj;
    scene.objects[0].mesh.obj_path = "bunny.obj";
    const LinkOffer offer = offerLink(scene, resolvedObjs(scene, dir), kExamples, kDefaultWebUrl);
    EXPECT_TRUE(offer.url.empty());
    EXPECT_EQ(offer.status, "No link: the scene uses 3 file(s) of your own");
    EXPECT_NE(offer.local_files.find("objects[0].mesh.obj: " + (dir / "bunny.obj").string()), std::string::npos)
        << offer.local_files;
    // The crate's maps are written relative to the examples folder, so from another folder they are not the examples'.
    EXPECT_NE(offer.local_files.find("objects[0].material.diffuse_map: " + (dir / "textures" / "crate-diffuse.png").string()),
              std::string::npos)
        << offer.local_files;
    EXPECT_NE(offer.local_files.find("Download the scene as a preset file instead"), std::string::npos);
}

TEST(CopyLink, AnUntitledSceneOfBuiltInShapesTravels) {
    const LinkOffer offer = offerLink(defaultScene(), resolvedObjs(defaultScene(), fs::current_path()), kExamples,
                                      kDefaultWebUrl);
    ASSERT_FALSE(offer.url.empty()) << offer.status;
    EXPECT_EQ(loadScenePayload(offer.url.substr(offer.url.find("#scene=") + 7), kExamples).scene, defaultScene());
}

TEST(CopyLink, ALinkOpensWithFullPathsAndCopiesBackToTheSameLink) {
    const LoadedPreset preset = loadPreset(kExamples / "spot-floor-objects.json");
    const std::string url = offerLink(preset.scene, preset.resolved(), kExamples, kDefaultWebUrl).url;
    const LoadedLink link = loadLink(url, kExamples);
    const Scene opened = withFullFilePaths(link.scene, link.files);
    bool has_obj = false;
    for (const Object& object : opened.objects) {
        if (object.mesh.shape != MeshShape::Obj) continue;
        has_obj = true;
        EXPECT_EQ(fs::path(object.mesh.obj_path), kExamples / "models" / "trefoil-knot.obj");
    }
    EXPECT_TRUE(has_obj);
    const Scene crate = withFullFilePaths(loadLink("?preset=crate", kExamples).scene, loadLink("?preset=crate", kExamples).files);
    EXPECT_EQ(fs::path(crate.objects[0].material.specular_map->path), kExamples / "textures" / "crate-specular.png");
    // An untitled document resolves against the working directory; full paths need none.
    EXPECT_EQ(offerLink(opened, resolvedObjs(opened, fs::temp_directory_path()), kExamples, kDefaultWebUrl).url, url);
}

}  // namespace
}  // namespace shadelab::app
