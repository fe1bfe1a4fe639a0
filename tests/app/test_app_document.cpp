// The open preset: modified tracking, OBJ paths across "Save as", recent files, settings folder, read-only
// examples and the user's presets folder.
#include "document.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <map>
#include <string>
#include <unistd.h>

namespace shadelab::app {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the system temp folder, removed at the end of the test.
class TempFolder {
public:
    TempFolder() {
        path_ = fs::temp_directory_path() /
                ("shadelab-app-test-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempFolder() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

void writeFile(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// ---- modified tracking ---------------------------------------------------------------------------

TEST(Document, AFreshDocumentIsNotModified) {
    const Document doc;
    EXPECT_FALSE(doc.isModified(defaultScene()));
    EXPECT_FALSE(doc.hasPath());
}

TEST(Document, AnyEditMarksItModified) {
    const Document doc(defaultScene());
    Scene scene = defaultScene();
    scene.objects[0].material.shininess += 1.0;
    EXPECT_TRUE(doc.isModified(scene));
    scene = defaultScene();
    scene.lights[1].enabled = false;
    EXPECT_TRUE(doc.isModified(scene));
    scene = defaultScene();
    scene.camera.eye.x += 1e-9;  // orbiting the camera changes the preset too
    EXPECT_TRUE(doc.isModified(scene));
    scene = defaultScene();
    scene.options.terms.specular = false;
    EXPECT_TRUE(doc.isModified(scene));
}

TEST(Document, UndoingAnEditByHandClearsTheMarker) {
    const Document doc(defaultScene());
    Scene scene = defaultScene();
    const double original = scene.objects[0].material.shininess;
    scene.objects[0].material.shininess = 200.0;
    ASSERT_TRUE(doc.isModified(scene));
    scene.objects[0].material.shininess = original;
    EXPECT_FALSE(doc.isModified(scene));
}

TEST(Document, SavingMakesTheSavedSceneTheNewReference) {
    Document doc(defaultScene());
    Scene scene = defaultScene();
    scene.name = "Edited";
    ASSERT_TRUE(doc.isModified(scene));
    doc.markSaved(scene, "/tmp/some/edited.json");
    EXPECT_FALSE(doc.isModified(scene));
    EXPECT_TRUE(doc.isModified(defaultScene())) << "the old state is now a change";
    EXPECT_EQ(doc.path(), fs::path("/tmp/some/edited.json"));
    EXPECT_EQ(doc.baseDirectory(), fs::path("/tmp/some"));
}

TEST(Document, RelativePathsAreMadeAbsolute) {
    Document doc;
    doc.reset(defaultScene(), "relative/dir/preset.json");
    EXPECT_TRUE(doc.path().is_absolute());
    EXPECT_EQ(doc.path().filename(), "preset.json");
}

TEST(Document, UntitledDocumentsResolveAgainstTheWorkingDirectory) {
    const Document doc;
    EXPECT_EQ(doc.baseDirectory(), fs::current_path());
}

TEST(Document, WindowTitleNamesTheSceneFileAndModifiedState) {
    Document doc;
    Scene scene = defaultScene();
    scene.name = "Gold sphere";
    doc.reset(scene, "/x/gold_sphere.json");
    const std::string clean = doc.windowTitle(scene);
    EXPECT_NE(clean.find("Gold sphere"), std::string::npos);
    EXPECT_NE(clean.find("gold_sphere.json"), std::string::npos);
    EXPECT_EQ(clean.find("modified"), std::string::npos);
    scene.objects[0].material.shininess = 3.0;
    EXPECT_NE(doc.windowTitle(scene).find("modified"), std::string::npos);
}

// ---- OBJ paths -----------------------------------------------------------------------------------

TEST(ObjPaths, RelativePathsResolveAgainstThePresetsFolder) {
    MeshDesc mesh;
    mesh.shape = MeshShape::Obj;
    mesh.obj_path = "models/bunny.obj";
    EXPECT_EQ(resolveObjPath(mesh, "/data/presets"), fs::path("/data/presets/models/bunny.obj"));
    mesh.obj_path = "../models/bunny.obj";
    EXPECT_EQ(resolveObjPath(mesh, "/data/presets"), fs::path("/data/models/bunny.obj"));
    mesh.obj_path = "/abs/teapot.obj";
    EXPECT_EQ(resolveObjPath(mesh, "/data/presets"), fs::path("/abs/teapot.obj"));
}

TEST(ObjPaths, BuiltInShapesHaveNoFile) {
    MeshDesc mesh;
    mesh.obj_path = "stale.obj";  // kept by the loader, but the mesh is a sphere
    EXPECT_TRUE(resolveObjPath(mesh, "/data").empty());
}

TEST(ObjPaths, SaveAsIntoAnotherFolderKeepsPointingAtTheSameFile) {
    MeshDesc mesh;
    mesh.shape = MeshShape::Obj;
    mesh.obj_path = "models/bunny.obj";
    const MeshDesc moved = rebaseObjPath(mesh, "/data/presets", "/data/copies/deep");
    EXPECT_EQ(moved.obj_path, "../../presets/models/bunny.obj");
    EXPECT_EQ(resolveObjPath(moved, "/data/copies/deep"), resolveObjPath(mesh, "/data/presets"));
    // Same folder: unchanged. Absolute: unchanged.
    EXPECT_EQ(rebaseObjPath(mesh, "/data/presets", "/data/presets").obj_path, "models/bunny.obj");
    mesh.obj_path = "/abs/teapot.obj";
    EXPECT_EQ(rebaseObjPath(mesh, "/data/presets", "/elsewhere").obj_path, "/abs/teapot.obj");
}

// ---- recent files --------------------------------------------------------------------------------

TEST(RecentFiles, NewestFirstWithoutDuplicates) {
    RecentFiles recent(5);
    recent.add("/p/a.json");
    recent.add("/p/b.json");
    recent.add("/p/c.json");
    recent.add("/p/a.json");  // opened again: moves to the front
    ASSERT_EQ(recent.items().size(), 3u);
    EXPECT_EQ(recent.items()[0], fs::path("/p/a.json"));
    EXPECT_EQ(recent.items()[1], fs::path("/p/c.json"));
    EXPECT_EQ(recent.items()[2], fs::path("/p/b.json"));
}

TEST(RecentFiles, SpellingsOfTheSamePathAreOneEntry) {
    RecentFiles recent;
    recent.add("/p/x/../a.json");
    recent.add("/p/./a.json");
    EXPECT_EQ(recent.items().size(), 1u);
    EXPECT_EQ(recent.items()[0], fs::path("/p/a.json"));
}

TEST(RecentFiles, DropsTheOldestBeyondCapacity) {
    RecentFiles recent(3);
    for (const char* name : {"/1.json", "/2.json", "/3.json", "/4.json"}) recent.add(name);
    ASSERT_EQ(recent.items().size(), 3u);
    EXPECT_EQ(recent.items().front(), fs::path("/4.json"));
    EXPECT_EQ(recent.items().back(), fs::path("/2.json"));
    EXPECT_THROW(RecentFiles(0), std::invalid_argument);
}

TEST(RecentFiles, RemoveForgetsAnEntry) {
    RecentFiles recent;
    recent.add("/a.json");
    recent.add("/b.json");
    recent.remove("/a.json");
    ASSERT_EQ(recent.items().size(), 1u);
    EXPECT_EQ(recent.items()[0], fs::path("/b.json"));
}

TEST(RecentFiles, PersistsAndReloadsInOrder) {
    TempFolder folder;
    const fs::path file = folder.path() / "nested" / "recent.json";
    RecentFiles recent;
    recent.add("/p/one.json");
    recent.add("/p/two.json");
    recent.save(file);  // creates the folder
    ASSERT_TRUE(fs::exists(file));
    RecentFiles loaded;
    EXPECT_EQ(loaded.load(file), "");
    EXPECT_EQ(loaded.items(), recent.items());
    // Nothing but the file itself is left in the folder (the temporary file was renamed over it).
    int entries = 0;
    for (const auto& entry : fs::directory_iterator(file.parent_path())) {
        (void)entry;
        ++entries;
    }
    EXPECT_EQ(entries, 1);
}

TEST(RecentFiles, AMissingFileIsAnEmptyListWithoutComplaint) {
    TempFolder folder;
    RecentFiles recent;
    recent.add("/stale.json");
    EXPECT_EQ(recent.load(folder.path() / "none.json"), "");
    EXPECT_TRUE(recent.items().empty());
}

TEST(RecentFiles, ACorruptFileIsReportedAndIgnored) {
    TempFolder folder;
    const std::map<std::string, std::string> cases{
        {"{not json", "not valid JSON"},
        {"[1, 2]", "expected a JSON object"},
        {R"({"files": []})", "\"shadelab_recent\": expected 1"},
        {R"({"shadelab_recent": 2, "files": []})", "\"shadelab_recent\": expected 1"},
        {R"({"shadelab_recent": 1})", "\"files\": expected an array"},
        {R"({"shadelab_recent": 1, "files": ["/a.json", 7]})", "\"files\"[1]: expected a non-empty path string"},
        {R"({"shadelab_recent": 1, "files": [""]})", "\"files\"[0]: expected a non-empty path string"},
    };
    for (const auto& [text, expected] : cases) {
        const fs::path file = folder.path() / "recent.json";
        writeFile(file, text);
        RecentFiles recent;
        const std::string message = recent.load(file);
        EXPECT_NE(message.find(expected), std::string::npos) << "for " << text << " got: " << message;
        EXPECT_NE(message.find(file.string()), std::string::npos) << "the message names the file";
        EXPECT_TRUE(recent.items().empty());
    }
}

TEST(DisplaySettings, RoundTripsAndDefaultsWithoutAFile) {
    TempFolder folder;
    std::string warning = "stale";
    const DisplaySettings none = DisplaySettings::load(folder.path() / "display.json", warning);
    EXPECT_EQ(warning, "");
    EXPECT_EQ(none.ui_scale, 1.0);
    EXPECT_FALSE(none.light_theme);

    DisplaySettings settings;
    settings.ui_scale = 1.5625;
    settings.light_theme = true;
    writeFile(folder.path() / "display.json", settings.toJson());
    const DisplaySettings back = DisplaySettings::load(folder.path() / "display.json", warning);
    EXPECT_EQ(warning, "");
    EXPECT_EQ(back.ui_scale, 1.5625);
    EXPECT_TRUE(back.light_theme);
}

TEST(DisplaySettings, ABadFileIsReportedByFieldAndIgnored) {
    TempFolder folder;
    const std::map<std::string, std::string> cases{
        {"{not json", "not valid JSON"},
        {R"({"ui_scale": 2})", "\"shadelab_display\": expected 1"},
        {R"({"shadelab_display": 1, "ui_scale": 9})", "\"ui_scale\": expected a number from 0.5 to 3, got 9"},
        {R"({"shadelab_display": 1, "ui_scale": "big"})", "\"ui_scale\": expected a number"},
        {R"({"shadelab_display": 1, "light_theme": 1})", "\"light_theme\": expected true or false, got 1"},
    };
    for (const auto& [text, expected] : cases) {
        const fs::path file = folder.path() / "display.json";
        writeFile(file, text);
        std::string warning;
        const DisplaySettings settings = DisplaySettings::load(file, warning);
        EXPECT_NE(warning.find(expected), std::string::npos) << "for " << text << " got: " << warning;
        EXPECT_NE(warning.find(file.string()), std::string::npos) << "the message names the file";
        EXPECT_EQ(settings.ui_scale, 1.0);
        EXPECT_FALSE(settings.light_theme);
    }
}

TEST(RecentFiles, JsonKeepsCapacityAndDropsDuplicates) {
    RecentFiles recent(2);
    recent.fromJson(R"({"shadelab_recent": 1, "files": ["/a.json", "/a.json", "/b.json", "/c.json"]})");
    ASSERT_EQ(recent.items().size(), 2u);
    EXPECT_EQ(recent.items()[0], fs::path("/a.json"));
    EXPECT_EQ(recent.items()[1], fs::path("/b.json"));
    RecentFiles again(2);
    again.fromJson(recent.toJson());
    EXPECT_EQ(again.items(), recent.items());
}

TEST(RecentFiles, SavingIntoAnUnwritablePlaceThrowsNamingTheFile) {
    TempFolder folder;
    const fs::path blocker = folder.path() / "file";
    writeFile(blocker, "x");
    RecentFiles recent;
    recent.add("/a.json");
    try {
        recent.save(blocker / "recent.json");  // a folder under a regular file cannot exist
        FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(blocker.string()), std::string::npos) << e.what();
    }
    EXPECT_EQ(readFile(blocker), "x");
}

// ---- settings folder -----------------------------------------------------------------------------

EnvLookup fakeEnv(std::map<std::string, std::string> values) {
    auto shared = std::make_shared<std::map<std::string, std::string>>(std::move(values));
    return [shared](const char* name) -> const char* {
        const auto it = shared->find(name);
        return it == shared->end() ? nullptr : it->second.c_str();
    };
}

TEST(ConfigDirectory, PrefersXdgConfigHome) {
    EXPECT_EQ(configDirectory(fakeEnv({{"XDG_CONFIG_HOME", "/cfg"}, {"HOME", "/home/u"}})), fs::path("/cfg/shadelab"));
}

TEST(ConfigDirectory, FallsBackToDotConfigUnderHome) {
    EXPECT_EQ(configDirectory(fakeEnv({{"HOME", "/home/u"}})), fs::path("/home/u/.config/shadelab"));
    EXPECT_EQ(configDirectory(fakeEnv({{"XDG_CONFIG_HOME", ""}, {"HOME", "/home/u"}})),
              fs::path("/home/u/.config/shadelab"));
}

TEST(ConfigDirectory, IgnoresARelativeXdgConfigHomeAsTheSpecRequires) {
    EXPECT_EQ(configDirectory(fakeEnv({{"XDG_CONFIG_HOME", "relative/cfg"}, {"HOME", "/home/u"}})),
              fs::path("/home/u/.config/shadelab"));
}

TEST(ConfigDirectory, NothingIsPersistedWithoutEitherVariable) {
    EXPECT_TRUE(configDirectory(fakeEnv({})).empty());
}

// ---- read-only examples and the user's presets folder -------------------------------------------

// examples/ (with lecture/) and mine/ in a temporary folder.
struct ReadOnlyTree {
    TempFolder folder;
    fs::path root = folder.path();
    ReadOnlyTree() {
        fs::create_directories(root / "examples" / "lecture");
        fs::create_directories(root / "mine");
    }
};

TEST(ReadOnly, FilesUnderAnExampleFolderAreReadOnly) {
    const ReadOnlyTree tree;
    const fs::path& root = tree.root;
    const std::vector<fs::path> folders{root / "examples"};
    EXPECT_TRUE(isReadOnlyPath(root / "examples" / "gold.json", folders));
    EXPECT_TRUE(isReadOnlyPath(root / "examples" / "lecture" / "01.json", folders)) << "sub-folders too";
    EXPECT_TRUE(isReadOnlyPath(root / "examples" / "not-yet-there.json", folders)) << "a file Save As would create";
    EXPECT_TRUE(isReadOnlyPath(root / "mine" / ".." / "examples" / "gold.json", folders)) << "any spelling";
    EXPECT_FALSE(isReadOnlyPath(root / "mine" / "gold.json", folders));
    EXPECT_FALSE(isReadOnlyPath(root / "examples-copy" / "gold.json", folders)) << "a prefix is not a parent";
    EXPECT_FALSE(isReadOnlyPath({}, folders));
    EXPECT_FALSE(isReadOnlyPath(root / "examples" / "gold.json", {}));
}

TEST(ReadOnly, ALinkIntoTheExamplesIsReadOnlyToo) {
    const ReadOnlyTree tree;
    const fs::path& root = tree.root;
    fs::create_directory_symlink(root / "examples", root / "mine" / "link");
    EXPECT_TRUE(isReadOnlyPath(root / "mine" / "link" / "gold.json", {root / "examples"}));
}

TEST(ReadOnly, SaveAsIntoAnExampleFolderIsRefusedNamingTheTargetAndTheAlternative) {
    const ReadOnlyTree tree;
    const fs::path& root = tree.root;
    const std::vector<fs::path> folders{root / "examples"};
    const std::string refusal = saveRefusal(root / "examples" / "gold.json", folders, "/home/u/presets");
    EXPECT_NE(refusal.find((root / "examples" / "gold.json").string()), std::string::npos) << refusal;
    EXPECT_NE(refusal.find("read-only"), std::string::npos) << refusal;
    EXPECT_NE(refusal.find("/home/u/presets"), std::string::npos) << refusal;
    EXPECT_EQ(saveRefusal(root / "mine" / "gold.json", folders, "/home/u/presets"), "");
}

TEST(ReadOnly, AReadOnlyDocumentSaysSoAndSavingACopyMakesItWritable) {
    const ReadOnlyTree tree;
    const fs::path& root = tree.root;
    Document doc;
    doc.reset(Scene{}, root / "examples" / "gold.json", /*read_only=*/true);
    EXPECT_TRUE(doc.isReadOnly());
    EXPECT_NE(doc.windowTitle(Scene{}).find("read-only"), std::string::npos) << doc.windowTitle(Scene{});
    EXPECT_EQ(doc.label(), "gold.json (read-only)");
    doc.markSaved(Scene{}, root / "mine" / "gold.json");
    EXPECT_FALSE(doc.isReadOnly());
    EXPECT_EQ(doc.windowTitle(Scene{}).find("read-only"), std::string::npos);
    EXPECT_EQ(doc.label(), "gold.json");
    Document untitled;
    untitled.reset(Scene{}, {}, /*read_only=*/true);
    EXPECT_FALSE(untitled.isReadOnly()) << "an untitled document has no file to protect";
}

TEST(ReadOnly, SaveAsProposesTheUsersPresetsFolderNeverTheExamples) {
    const ReadOnlyTree tree;
    const fs::path& root = tree.root;
    const fs::path presets = root / "data" / "shadelab" / "presets";
    Document example;
    example.reset(Scene{}, root / "examples" / "lecture" / "01.json", /*read_only=*/true);
    EXPECT_EQ(proposedSavePath(example, presets, root / "examples"), presets / "01.json");
    Document untitled;
    EXPECT_EQ(proposedSavePath(untitled, presets, root / "cwd"), presets / "untitled.json");
    EXPECT_EQ(proposedSavePath(untitled, {}, root / "cwd"), root / "cwd" / "untitled.json");
    Document mine;
    mine.reset(Scene{}, root / "mine" / "gold.json");
    EXPECT_EQ(proposedSavePath(mine, presets, root / "cwd"), root / "mine" / "gold.json") << "a writable file saves in place";
}

TEST(UserPresetsDirectory, FollowsXdgDataHomeThenHome) {
    EXPECT_EQ(userPresetsDirectory(fakeEnv({{"XDG_DATA_HOME", "/data"}, {"HOME", "/home/u"}})),
              fs::path("/data/shadelab/presets"));
    EXPECT_EQ(userPresetsDirectory(fakeEnv({{"HOME", "/home/u"}})), fs::path("/home/u/.local/share/shadelab/presets"));
    EXPECT_EQ(userPresetsDirectory(fakeEnv({{"XDG_DATA_HOME", "relative"}, {"HOME", "/home/u"}})),
              fs::path("/home/u/.local/share/shadelab/presets"))
        << "the XDG spec says to ignore a relative value";
    EXPECT_EQ(userPresetsDirectory(fakeEnv({{"XDG_DATA_HOME", ""}, {"HOME", "/home/u"}})),
              fs::path("/home/u/.local/share/shadelab/presets"));
    EXPECT_TRUE(userPresetsDirectory(fakeEnv({})).empty());
}

TEST(ObjReference, SavingIntoTheSameFolderKeepsTheReferenceByteForByte) {
    MeshDesc mesh;
    mesh.shape = MeshShape::Obj;
    for (const std::string ref : {"./models/knot.obj", "models//knot.obj", "../knot.obj", "knot.obj"}) {
        mesh.obj_path = ref;
        EXPECT_EQ(rebaseObjPath(mesh, "/p/presets", "/p/presets/").obj_path, ref);
    }
}

}  // namespace
}  // namespace shadelab::app
