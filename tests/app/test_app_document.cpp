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
    const fs::path file = folder.path() / "display.json";
    DisplaySettingsLoad none = loadDisplaySettings(file);
    EXPECT_TRUE(none.warnings.empty());
    EXPECT_FALSE(none.keep_file);
    EXPECT_EQ(none.settings.ui_scale, 1.0);
    EXPECT_FALSE(none.settings.light_theme);
    EXPECT_FALSE(none.settings.window.has_value());
    EXPECT_TRUE(none.settings.instruments.empty());

    DisplaySettings settings;
    settings.ui_scale = 1.5625;
    settings.light_theme = true;
    settings.window = WindowPlacement{-30, 45, 1024, 600};
    settings.instruments = {"probe", "wireframe"};
    saveDisplaySettings(file, settings, none);
    const DisplaySettingsLoad back = loadDisplaySettings(file);
    EXPECT_TRUE(back.warnings.empty()) << back.warnings.front();
    EXPECT_EQ(back.settings.ui_scale, 1.5625);
    EXPECT_TRUE(back.settings.light_theme);
    ASSERT_TRUE(back.settings.window.has_value());
    EXPECT_EQ(*back.settings.window, (WindowPlacement{-30, 45, 1024, 600}));
    EXPECT_EQ(back.settings.instruments, (std::vector<std::string>{"probe", "wireframe"}));
    EXPECT_FALSE(fs::exists(folder.path() / "display.json.bad")) << "a good file is not set aside";
}

TEST(DisplaySettings, AnOlderFileWithoutTheNewFieldsKeepsItsOwn) {
    const DisplaySettingsLoad load = parseDisplaySettings(R"({"shadelab_display": 1, "ui_scale": 2, "light_theme": true})", "d.json");
    EXPECT_TRUE(load.warnings.empty());
    EXPECT_EQ(load.settings.ui_scale, 2.0);
    EXPECT_TRUE(load.settings.light_theme);
    EXPECT_FALSE(load.settings.window.has_value());
    EXPECT_FALSE(load.set_aside.has_value());
}

TEST(DisplaySettings, ABadFieldIsNamedAndOnlyItFallsBack) {
    const std::map<std::string, std::string> cases{
        {R"({"shadelab_display": 1, "light_theme": true, "ui_scale": 9})", "\"ui_scale\": expected a number from 0.5 to 3, got 9"},
        {R"({"shadelab_display": 1, "light_theme": true, "ui_scale": "big"})", "\"ui_scale\": expected a number"},
        {R"({"shadelab_display": 1, "light_theme": true, "window": [1, 2]})", "\"window\": expected an object"},
        {R"({"shadelab_display": 1, "light_theme": true, "window": {"x": 0, "y": 0, "width": 10, "height": 500}})",
         "\"window.width\": expected a whole number from 200 to 16384, got 10"},
        {R"({"shadelab_display": 1, "light_theme": true, "window": {"x": 0, "y": 0, "width": 800}})",
         "\"window.height\": missing"},
        {R"({"shadelab_display": 1, "light_theme": true, "instruments": ["probe", 3]})",
         "\"instruments[1]\": expected an instrument name, got 3"},
    };
    for (const auto& [text, expected] : cases) {
        const DisplaySettingsLoad load = parseDisplaySettings(text, "/cfg/display.json");
        ASSERT_EQ(load.warnings.size(), 1u) << text;
        EXPECT_NE(load.warnings[0].find(expected), std::string::npos) << "for " << text << " got: " << load.warnings[0];
        EXPECT_EQ(load.warnings[0].rfind("/cfg/display.json: ", 0), 0u) << "the message names the file";
        EXPECT_TRUE(load.settings.light_theme) << "the good fields are still used: " << text;
        EXPECT_EQ(load.settings.ui_scale, 1.0);
        EXPECT_FALSE(load.settings.window.has_value());
        ASSERT_TRUE(load.set_aside.has_value()) << "the text is kept before a rewrite";
        EXPECT_EQ(*load.set_aside, text);
        EXPECT_FALSE(load.keep_file);
    }
    const DisplaySettingsLoad some = parseDisplaySettings(R"({"shadelab_display": 1, "instruments": ["probe", 3, "plots"]})", "d");
    EXPECT_EQ(some.settings.instruments, (std::vector<std::string>{"probe", "plots"}));
}

TEST(DisplaySettings, AFileThatIsNotSettingsGivesDefaultsAndIsSetAsideBeforeTheRewrite) {
    TempFolder folder;
    const std::map<std::string, std::string> cases{
        {"{not json", "not valid JSON"},
        {"[1, 2]", "expected a JSON object"},
        {R"({"ui_scale": 2})", "\"shadelab_display\": expected 1"},
        {R"({"shadelab_display": "one", "ui_scale": 2})", "\"shadelab_display\": expected 1"},
    };
    for (const auto& [text, expected] : cases) {
        const fs::path file = folder.path() / "display.json";
        writeFile(file, text);
        DisplaySettingsLoad load = loadDisplaySettings(file);
        ASSERT_EQ(load.warnings.size(), 1u) << text;
        EXPECT_NE(load.warnings[0].find(expected), std::string::npos) << "for " << text << " got: " << load.warnings[0];
        EXPECT_NE(load.warnings[0].find(file.string()), std::string::npos) << "the message names the file";
        EXPECT_NE(load.warnings[0].find("display.json.bad"), std::string::npos) << "and where the text goes";
        EXPECT_EQ(load.settings.ui_scale, 1.0);
        EXPECT_FALSE(load.settings.light_theme);
        saveDisplaySettings(file, load.settings, load);
        std::ifstream bad(folder.path() / "display.json.bad", std::ios::binary);
        const std::string kept((std::istreambuf_iterator<char>(bad)), std::istreambuf_iterator<char>());
        EXPECT_EQ(kept, text) << "the user's text survives the rewrite";
        EXPECT_TRUE(loadDisplaySettings(file).warnings.empty()) << "the rewritten file reads back cleanly";
    }
}

TEST(DisplaySettings, ANewerVersionIsReadButNeverWrittenOver) {
    TempFolder folder;
    const fs::path file = folder.path() / "display.json";
    const std::string text = R"({"shadelab_display": 2, "ui_scale": 2, "monitor_profile": "hall-a"})";
    writeFile(file, text);
    DisplaySettingsLoad load = loadDisplaySettings(file);
    ASSERT_EQ(load.warnings.size(), 1u);
    EXPECT_NE(load.warnings[0].find("newer"), std::string::npos) << load.warnings[0];
    EXPECT_TRUE(load.keep_file);
    EXPECT_EQ(load.settings.ui_scale, 2.0) << "the fields this version knows are used";
    DisplaySettings changed = load.settings;
    changed.ui_scale = 1.0;
    saveDisplaySettings(file, changed, load);
    std::ifstream in(file, std::ios::binary);
    const std::string after((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(after, text) << "the newer file is untouched";
}

TEST(DisplaySettings, UnknownFieldsAreWrittenBack) {
    DisplaySettingsLoad load = parseDisplaySettings(R"({"shadelab_display": 1, "ui_scale": 1.25, "future": {"a": [1]}})", "d");
    EXPECT_TRUE(load.warnings.empty());
    load.settings.ui_scale = 2.0;
    const DisplaySettingsLoad again = parseDisplaySettings(load.settings.toJson(), "d");
    EXPECT_EQ(again.settings.ui_scale, 2.0);
    EXPECT_EQ(again.settings.unknown, nlohmann::json::parse(R"({"future": {"a": [1]}})"));
}

TEST(WindowPlacement, AWindowOnAMonitorStaysAndOneOffEveryMonitorIsBroughtBack) {
    const std::vector<WorkArea> two{{0, 0, 1920, 1050}, {1920, 0, 1280, 1024}};
    const WindowPlacement on_second{2000, 100, 800, 600};
    EXPECT_EQ(placeOnWorkArea(on_second, two), on_second);
    // The second monitor was unplugged: the window comes onto the first, whole.
    const std::vector<WorkArea> one{{0, 0, 1920, 1050}};
    EXPECT_EQ(placeOnWorkArea(on_second, one), (WindowPlacement{1120, 100, 800, 600}));
    // Far off to the top left: onto the first monitor's corner.
    EXPECT_EQ(placeOnWorkArea(WindowPlacement{-5000, -4000, 800, 600}, one), (WindowPlacement{0, 0, 800, 600}));
    // Hanging half off the bottom: moved up into the work area (above the panel).
    EXPECT_EQ(placeOnWorkArea(WindowPlacement{100, 800, 800, 600}, one), (WindowPlacement{100, 450, 800, 600}));
    // Larger than the monitor: shrunk to its work area.
    EXPECT_EQ(placeOnWorkArea(WindowPlacement{50, 50, 2560, 1440}, one), (WindowPlacement{0, 0, 1920, 1050}));
    // Straddling two monitors: into the one it overlaps most.
    EXPECT_EQ(placeOnWorkArea(WindowPlacement{1800, 100, 800, 600}, two), (WindowPlacement{1920, 100, 800, 600}));
    // No monitor known: left as it is.
    EXPECT_EQ(placeOnWorkArea(on_second, {}), on_second);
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
