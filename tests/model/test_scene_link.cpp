// Links (scene_link.h): every example makes a link that reads back to the same scene, the shorter
// format is chosen, local files are named instead of travelling, the URL's parameters, and 50 damaged
// or forged links each refused with a message that names the fault.
#include "shadelab/scene_link.h"
#include "example_presets.h"

#include "shadelab/preset.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = SHADELAB_EXAMPLES_DIR;

std::string payloadOf(const std::string& url) { return url.substr(url.find("#scene=") + 7); }

// A LEB128 length, as the payload's header writes it.
std::string lengthBytes(std::size_t value) {
    std::string out;
    for (bool more = true; more;) {
        const unsigned char low = value & 0x7f;
        value >>= 7;
        more = value != 0;
        out += static_cast<char>(more ? low | 0x80 : low);
    }
    return out;
}

std::string rawLink(const std::string& json) { return "#scene=j" + encodeBase64url(lengthBytes(json.size()) + json); }
std::string deflatedLink(const std::string& stream, std::size_t json_length) {
    return "#scene=z" + encodeBase64url(lengthBytes(stream.size()) + lengthBytes(json_length) + stream);
}

std::string refusal(const std::string& link) {
    try {
        (void)loadScenePayload(parseLinkParameters(link).scene.value_or(""), kExamples);
    } catch (const LinkError& error) {
        return error.what();
    }
    return "(accepted)";
}

const char* kGold = R"({"shadelab":1,"name":"g","material":{"shininess":32},"lights":[{"type":"point","position":[3,3,4]}]})";

std::string withMaterial(const std::string& material) {
    return R"({"shadelab":1,"material":)" + material + "}";
}
std::string withObject(const std::string& object) { return R"({"shadelab":2,"objects":[)" + object + "]}"; }

TEST(SceneLink, EveryExampleReadsBackToTheSameScene) {
    const std::vector<fs::path> presets = testing::examplePresets(kExamples);
    ASSERT_GE(presets.size(), 40u);
    for (const fs::path& preset : presets) {
        SCOPED_TRACE(preset.string());
        const LoadedPreset loaded = loadPreset(preset);
        const SceneLink link = makeSceneLink(loaded.scene, loaded.resolved(), kExamples, kDefaultWebUrl);
        ASSERT_TRUE(link.local_files.empty());
        ASSERT_EQ(link.url.rfind(std::string(kDefaultWebUrl) + "index.html#scene=", 0), 0u) << link.url;
        const LoadedPreset back = loadScenePayload(payloadOf(link.url), kExamples);
        EXPECT_TRUE(back.warnings.empty());
        // Everything but the file names, which a link writes relative to the examples folder.
        Scene expected = loaded.scene, got = back.scene;
        ASSERT_EQ(expected.objects.size(), got.objects.size());
        for (std::size_t i = 0; i < got.objects.size(); ++i) {
            EXPECT_EQ(back.resolved().at(i), loaded.resolved().at(i).lexically_normal());
            expected.objects[i].mesh.obj_path = got.objects[i].mesh.obj_path;
            for (auto member : {&Material::diffuse_map, &Material::specular_map}) {
                if (!(expected.objects[i].material.*member)) continue;
                ASSERT_TRUE(got.objects[i].material.*member);
                EXPECT_EQ(back.resolved().texture((got.objects[i].material.*member)->path).lexically_normal(),
                          loaded.resolved().texture((expected.objects[i].material.*member)->path).lexically_normal());
                (expected.objects[i].material.*member)->path = (got.objects[i].material.*member)->path;
            }
        }
        EXPECT_EQ(got, expected);
        // And the link of the read-back scene is the same link.
        EXPECT_EQ(makeSceneLink(back.scene, back.resolved(), kExamples, kDefaultWebUrl).url, link.url);
    }
}

TEST(SceneLink, TheShorterFormatIsWrittenAndBothRead) {
    const std::string tiny = R"({"shadelab":1})";
    const std::string small = encodeScenePayload(tiny);
    EXPECT_EQ(small.front(), kRawJsonFormat);
    EXPECT_EQ(decodeScenePayload(small), tiny);
    const std::string chart = presetToCompactJson(loadPreset(kExamples / "material-chart.json").scene);
    const std::string deflated = encodeScenePayload(chart);
    EXPECT_EQ(deflated.front(), kDeflatedJsonFormat);
    EXPECT_LT(deflated.size(), chart.size() / 2);
    EXPECT_EQ(decodeScenePayload(deflated), chart);
    EXPECT_EQ(decodeScenePayload(payloadOf(rawLink(chart))), chart);
}

TEST(SceneLink, Base64urlHasNoPaddingAndKeepsEveryByte) {
    EXPECT_EQ(encodeBase64url(""), "");
    EXPECT_EQ(encodeBase64url("f"), "Zg");
    EXPECT_EQ(encodeBase64url("fo"), "Zm8");
    EXPECT_EQ(encodeBase64url("foo"), "Zm9v");
    EXPECT_EQ(encodeBase64url("\xfb\xff"), "-_8");
    std::string every;
    for (int i = 0; i < 256; ++i) every += static_cast<char>(i);
    EXPECT_EQ(decodeScenePayload(payloadOf(rawLink(every))), every);
}

TEST(SceneLink, LocalFilesAreNamedAndMakeNoLink) {
    LoadedPreset loaded = loadPreset(kExamples / "crate.json");
    const fs::path own = fs::temp_directory_path() / "my-own.obj";
    loaded.scene.objects[0].mesh = MeshDesc{};
    loaded.scene.objects[0].mesh.shape = MeshShape::Obj;
    loaded.scene.objects[0].mesh.obj_path = own.string();
    ResolvedObjs files = loaded.resolved();
    files.per_object.assign(loaded.scene.objects.size(), {});
    files.per_object[0] = own;
    loaded.scene.objects[0].material.diffuse_map->path = "/home/someone/wood.png";
    const SceneLink link = makeSceneLink(loaded.scene, files, kExamples, kDefaultWebUrl);
    EXPECT_TRUE(link.url.empty());
    ASSERT_EQ(link.local_files.size(), 2u);
    EXPECT_EQ(link.local_files[0].field, "objects[0].mesh.obj");
    EXPECT_EQ(link.local_files[0].file, own);
    EXPECT_EQ(link.local_files[1].field, "objects[0].material.diffuse_map");
    EXPECT_EQ(link.local_files[1].file, fs::path("/home/someone/wood.png"));
}

TEST(SceneLink, TheSiteComesFromTheVariableOrTheDefault) {
    ::unsetenv(kWebUrlVariable);
    EXPECT_EQ(webSiteUrl(), kDefaultWebUrl);
    ::setenv(kWebUrlVariable, "https://example.org/shadelab", 1);
    EXPECT_EQ(webSiteUrl(), "https://example.org/shadelab");
    const LoadedPreset loaded = loadPreset(kExamples / "gold-sphere.json");
    EXPECT_EQ(makeSceneLink(loaded.scene, loaded.resolved(), kExamples, webSiteUrl()).url.rfind(
                  "https://example.org/shadelab/index.html#scene=", 0),
              0u);
    ::unsetenv(kWebUrlVariable);
}

TEST(SceneLink, ParametersComeFromAWholeUrlAFragmentOrAQuery) {
    const LinkParameters whole = parseLinkParameters("  http://h:1/p/index.html?preset=lecture/03-plus-specular&"
                                                     "material.shininess=64#model=blinn-phong&&name=%22a%20b%22\n");
    EXPECT_EQ(whole.preset, "lecture/03-plus-specular");
    EXPECT_FALSE(whole.scene);
    ASSERT_EQ(whole.fields.size(), 3u);
    EXPECT_EQ(whole.fields[0], (std::pair<std::string, std::string>{"material.shininess", "64"}));
    EXPECT_EQ(whole.fields[1], (std::pair<std::string, std::string>{"model", "blinn-phong"}));
    EXPECT_EQ(whole.fields[2], (std::pair<std::string, std::string>{"name", "\"a b\""}));
    const LinkParameters embedded =
        parseLinkParameters("?preset=gold-sphere&ui=0&size=320x240&model=phong#lecture=3&challenge=gold");
    ASSERT_EQ(embedded.page.size(), 4u);
    EXPECT_EQ(embedded.page[0], (std::pair<std::string, std::string>{"ui", "0"}));
    EXPECT_EQ(embedded.page[1], (std::pair<std::string, std::string>{"size", "320x240"}));
    EXPECT_EQ(embedded.page[2], (std::pair<std::string, std::string>{"lecture", "3"}));
    EXPECT_EQ(embedded.page[3], (std::pair<std::string, std::string>{"challenge", "gold"}));
    ASSERT_EQ(embedded.fields.size(), 1u);
    EXPECT_EQ(parseLinkParameters("#scene=jAA").scene, "jAA");
    EXPECT_EQ(parseLinkParameters("scene=jAA").scene, "jAA");
    EXPECT_EQ(parseLinkParameters("?preset=gold-sphere").preset, "gold-sphere");
    EXPECT_TRUE(looksLikeLink("https://x/index.html#scene=j"));
    EXPECT_TRUE(looksLikeLink("#scene=j"));
    EXPECT_TRUE(looksLikeLink("preset=gold-sphere"));
    EXPECT_FALSE(looksLikeLink("examples/gold-sphere.json"));
    EXPECT_FALSE(looksLikeLink(""));
    EXPECT_EQ(linkPresetPath("lecture/03-plus-specular", "/e"), fs::path("/e/lecture/03-plus-specular.json"));
    EXPECT_EQ(linkPresetPath("gold-sphere.json", "/e"), fs::path("/e/gold-sphere.json"));
}

TEST(SceneLink, APresetNameStaysInsideTheExamples) {
    const struct {
        const char* name;
        const char* fault;
    } cases[] = {{"../secret", "\"..\" is not a folder or preset name"},
                 {"/etc/passwd", "\"\" is not a folder or preset name"},
                 {"lecture//03", "\"\" is not a folder or preset name"},
                 {"a\\b", "'\\' is not allowed in a preset name"},
                 {"", "no preset name"}};
    for (const auto& c : cases) {
        try {
            (void)linkPresetPath(c.name, "/e");
            ADD_FAILURE() << c.name << " was accepted";
        } catch (const LinkError& error) {
            EXPECT_NE(std::string(error.what()).find(c.fault), std::string::npos) << c.name << ": " << error.what();
        }
    }
}

// Each case: how the link is damaged, the link, and the words its message must hold.
struct Damage {
    std::string what;
    std::string link;
    std::string fault;
};

std::vector<Damage> damagedLinks() {
    const std::string good_raw = rawLink(kGold);
    const std::string chart = presetToCompactJson(loadPreset(kExamples / "material-chart.json").scene);
    const std::string good_z = "#scene=" + encodeScenePayload(chart);
    const std::string url = std::string(kDefaultWebUrl) + "index.html" + good_z;
    std::string stream = zlibStream(chart);
    std::string bad_checksum = stream;
    bad_checksum.back() = static_cast<char>(bad_checksum.back() ^ 1);
    std::string flipped = stream;
    flipped[stream.size() / 2] = static_cast<char>(flipped[stream.size() / 2] ^ 0x55);
    const std::string spaces(2'000'000, ' ');
    const std::string bomb = zlibStream(spaces);
    const std::string huge(10'000'000, 'A');
    std::string many = R"({"shadelab":2,"objects":[{})";
    for (int i = 0; i < 299; ++i) many += ",{}";
    many += "]}";
    // A base64url body whose length is 1 modulo 4 (no whole byte in its last character).
    std::string body = good_raw.substr(8);
    while (body.size() % 4 != 1) body.pop_back();
    std::vector<Damage> cases = {
        {"empty", "", "the link is empty"},
        {"only whitespace", " \n ", "the link is empty"},
        {"no payload", "#scene=", "no scene data after \"scene=\""},
        {"prefix only (raw)", "#scene=j", "ends after its format letter 'j'"},
        {"prefix only (deflated)", "#scene=z", "ends after its format letter 'z'"},
        {"unknown format letter", "#scene=x" + good_raw.substr(8), "unknown format 'x'"},
        {"format letter in upper case", "#scene=J" + good_raw.substr(8), "unknown format 'J'"},
        {"format letter as a digit", "#scene=7" + good_raw.substr(8), "unknown format '7'"},
        {"cut (raw)", good_raw.substr(0, good_raw.size() / 2), "the link is cut"},
        {"cut (deflated)", good_z.substr(0, good_z.size() - 40), "the link is cut"},
        {"cut inside a character group", "#scene=j" + body, "not a possible base64url length"},
        {"cut inside the header", "#scene=j" + encodeBase64url("\x80"), "ends inside the JSON's length"},
        {"payload doubled (raw)", good_raw + good_raw.substr(8), "pasted twice"},
        {"payload doubled (deflated)", good_z + good_z.substr(8), "pasted twice"},
        {"whole URL pasted twice", url + url, "a second '#'"},
        {"text after the link", good_raw + "AAAA", "pasted twice, or text follows it"},
        {"standard base64 '+'", "#scene=j+" + good_raw.substr(9), "'+' at position 2 of the scene data belongs to standard base64"},
        {"standard base64 '/'", good_raw.substr(0, 12) + "/" + good_raw.substr(13), "'/' at position 6 of the scene data belongs to standard base64"},
        {"base64 padding", good_raw + "==", "is base64 padding"},
        {"space inside", good_raw.substr(0, 20) + " " + good_raw.substr(20), "whitespace at position 21"},
        {"line break inside", good_raw.substr(0, 20) + "\n" + good_raw.substr(20), "whitespace at position 21"},
        {"non-ASCII character", good_raw.substr(0, 10) + "\xc3\xa9" + good_raw.substr(10), "byte 0xC3 at position 4 of the scene data is not base64url"},
        {"punctuation", good_raw.substr(0, 10) + "." + good_raw.substr(10), "'.' at position 4 of the scene data is not base64url"},
        {"bad percent escape", "#scene=j%zz", "is not followed by two hexadecimal digits"},
        {"10 MB link", "#scene=j" + huge, "over the limit of 524288"},
        {"10 MB preset parameter", "?preset=" + huge, "over the limit of 524288"},
        {"forged JSON length of 50 MB (raw)", "#scene=j" + encodeBase64url(lengthBytes(50'000'000) + "{}"),
         "the JSON's length is 50000000 bytes, over the limit of 1048576"},
        {"forged JSON length of 50 MB (deflated)", deflatedLink(stream, 50'000'000),
         "the JSON's length is 50000000 bytes, over the limit of 1048576"},
        {"zip bomb declaring 1000 bytes", deflatedLink(bomb, 1000), "inflates to more than the 1000 bytes"},
        {"zip bomb declaring its 2 MB", deflatedLink(bomb, spaces.size()), "over the limit of 1048576"},
        {"length header of 6 bytes", "#scene=j" + encodeBase64url("\xff\xff\xff\xff\xff\xff"), "not a length (more than 5 bytes long)"},
        {"JSON length that disagrees", deflatedLink(zlibStream("{}"), 5), "inflates to 2 bytes of JSON, but its header declares 5"},
        {"damaged deflate stream", deflatedLink(flipped, chart.size()), "deflated data"},
        {"wrong checksum", deflatedLink(bad_checksum, chart.size()), "Adler-32 checksum does not match"},
        {"stream too short", deflatedLink("\x78\x01", 10), "too short for a zlib stream"},
        {"not a zlib stream", deflatedLink(std::string(40, '\x07'), 100), "the deflated data is damaged: stb_image cannot inflate it"},
        {"bad JSON", rawLink(R"({"shadelab":1,)"), "link: invalid JSON"},
        {"JSON that is not an object", rawLink("[1,2]"), "link: (top level): expected a JSON object"},
        {"no schema version", rawLink("{}"), "link: shadelab: missing"},
        {"unknown schema version", rawLink(R"({"shadelab":9})"), "link: shadelab: unsupported schema version 9"},
        {"empty JSON", rawLink(""), "link: invalid JSON: the file is empty"},
        {"key given twice", rawLink(R"({"shadelab":1,"name":"a","name":"b"})"), "link: name: given twice"},
        {"invalid UTF-8", rawLink("{\"shadelab\":1,\"name\":\"\xff\"}"), "link: invalid JSON"},
        {"negative shininess", rawLink(withMaterial(R"({"shininess":-1})")), "link: material.shininess: must be"},
        {"shininess of 1e300", rawLink(withMaterial(R"({"shininess":1e300})")), "link: material.shininess:"},
        {"negative colour", rawLink(withMaterial(R"({"diffuse":[-1,0,0]})")), "link: material.diffuse:"},
        {"zero field of view", rawLink(R"({"shadelab":1,"camera":{"fov_deg":0}})"), "link: camera.fov_deg:"},
        {"light that never falls off to a finite value",
         rawLink(R"({"shadelab":1,"lights":[{"type":"point","position":[0,1,0],"attenuation":[0,0,0]}]})"),
         "link: lights[0].attenuation: a + b·d + c·d² must stay > 0"},
        {"300 objects", rawLink(many), "link: objects: must hold 1..256 objects, got 300"},
        {"absolute OBJ path", rawLink(withObject(R"({"mesh":{"obj":"/etc/passwd"}})")),
         "objects[0].mesh.obj: a link names only the examples' own files (models/NAME), got \"/etc/passwd\""},
        {"OBJ path climbing out", rawLink(withObject(R"({"mesh":{"obj":"models/../../secret.obj"}})")),
         "objects[0].mesh.obj: a link names only the examples' own files"},
        {"texture outside the examples",
         rawLink(withObject(R"({"mesh":{"shape":"plane"},"material":{"diffuse_map":"../../x.png"}})")),
         "objects[0].material.diffuse_map: a link names only the examples' own files (textures/NAME)"},
        {"example model that does not exist", rawLink(withObject(R"({"mesh":{"obj":"models/no-such.obj"}})")),
         "link: objects[0].mesh.obj: file not found"},
        {"example texture that does not exist",
         rawLink(withObject(R"({"mesh":{"shape":"plane"},"material":{"diffuse_map":"textures/no-such.png"}})")),
         "link: objects[0].material.diffuse_map:"},
        {"scene given twice", "#scene=jAA&scene=jAA", "scene= is given twice"},
        {"parameter without a value", "#scene", "expected NAME=VALUE"},
        {"a site without a scene", "http://127.0.0.1:8080/", "has no '#scene=...' nor '?preset=...'"},
    };
    return cases;
}

TEST(SceneLink, DamagedOrForgedLinksNameTheirFault) {
    const std::vector<Damage> cases = damagedLinks();
    EXPECT_GE(cases.size(), 50u);
    for (const Damage& c : cases) {
        const std::string message = refusal(c.link);
        EXPECT_NE(message.find(c.fault), std::string::npos) << c.what << ":\n  got:      " << message
                                                              << "\n  expected: ..." << c.fault << "...";
        std::cout << "FAULT\t" << c.what << "\t" << message << "\n";
        EXPECT_LT(message.size(), 400u) << c.what << ": " << message.substr(0, 400);
    }
}

TEST(SceneLink, AnUnknownKeyIsOnlyAWarningAndNothingElseHappens) {
    const LoadedPreset loaded = loadScenePayload(
        payloadOf(rawLink(R"J({"shadelab":1,"name":"x","run":"rm -rf ~","material":{"script":"alert(1)"}})J")), kExamples);
    ASSERT_EQ(loaded.warnings.size(), 2u);
    EXPECT_EQ(loaded.warnings[0], "material.script: unknown key (ignored)");
    EXPECT_EQ(loaded.warnings[1], "run: unknown key (ignored)");
    EXPECT_EQ(loaded.scene.name, "x");
}

// The same damaged links for the page's test (tests/web/web_test.mjs), which sends each to the open
// page and expects the same fault in its message: written as JSON lines {what, link, fault} to the
// file SHADELAB_WRITE_DAMAGED_LINKS names (tests/web/run.sh sets it).
TEST(SceneLink, DamagedLinksAreWrittenForThePage) {
    const char* path = std::getenv("SHADELAB_WRITE_DAMAGED_LINKS");
    if (path == nullptr || *path == '\0') GTEST_SKIP() << "SHADELAB_WRITE_DAMAGED_LINKS is not set";
    std::ofstream out(path, std::ios::binary);
    const std::vector<Damage> cases = damagedLinks();
    std::size_t written = 0;
    for (const Damage& c : cases) {
        out << nlohmann::json{{"what", c.what}, {"link", c.link}, {"fault", c.fault}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
        ++written;
    }
    out.close();
    EXPECT_TRUE(out.good()) << "cannot write " << path;
    EXPECT_EQ(written, cases.size());
}

}  // namespace
}  // namespace shadelab

