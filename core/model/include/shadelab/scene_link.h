// scene_link.h — a scene as a link: `index.html#scene=<payload>` on the site the web build serves, and
// the link's parts read back (docs/links.md).
//
// The payload: one format letter, then base64url (RFC 4648 §5: A-Z a-z 0-9 '-' '_', no '=' padding) of
// bytes that start with LEB128 lengths:
//   'j'  length n, then n bytes of compact preset JSON (presetToCompactJson);
//   'z'  length n, the JSON's length m, then n bytes of a zlib stream (RFC 1950: deflate and an Adler-32
//        checksum, stb's stbi_zlib_compress) that inflates to the m bytes of JSON.
// makeSceneLink writes whichever is shorter. The lengths make a cut or a doubled payload an error of its
// own, and let the JSON's size be refused before anything is inflated.
//
// Contract:
//  * Nothing but the preset format travels: a link's scene is read by the preset loader (parsePreset),
//    with its checks and messages, and a link names files only as the examples' own models and textures
//    (kLinkModelsFolder/NAME, kLinkTexturesFolder/NAME, resolved in the examples folder). A scene that uses
//    any other file makes no link: makeSceneLink lists those files instead.
//  * Every limit is checked before the work it bounds: the text's length before splitting or decoding,
//    the declared JSON length before inflating, and inflating never writes past that length.
//  * Every refusal is a LinkError whose message names the fault: the character and its position, the
//    lengths that disagree, the format letter, the stream's problem, or the preset loader's own message.
//  * Standard base64's '+' and '/' are refused (with a message saying so), as are '=' padding and
//    whitespace inside a link; whitespace around it is ignored.
//  * No file is read here except by the preset loader (an example's OBJ and texture files).
#pragma once

#include "shadelab/mesh_fit.h"
#include "shadelab/preset.h"
#include "shadelab/scene.h"

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shadelab {

// The site's address when SHADELAB_WEB_URL is not set: what `.ci/web.sh` serves.
inline constexpr std::string_view kDefaultWebUrl = "http://127.0.0.1:8080/";
inline constexpr const char* kWebUrlVariable = "SHADELAB_WEB_URL";
// The page a link opens, appended to the site's address.
inline constexpr std::string_view kLinkPage = "index.html";
// Parameter names: the scene itself, or an example preset to start from; any other name is a field.
inline constexpr std::string_view kSceneParameter = "scene";
inline constexpr std::string_view kPresetParameter = "preset";
// Parameters the web page reads for itself (how it shows the scene, the lecture step or challenge it
// starts), not scene fields: no preset has a top-level key of these names. A link's reader keeps them
// apart (LinkParameters::page); the page asks the explorer for this list (web_platform.cpp).
inline constexpr std::array<std::string_view, 4> kPageParameters = {"ui", "size", "lecture", "challenge"};
// Format letters (the payload's first character).
inline constexpr char kRawJsonFormat = 'j';
inline constexpr char kDeflatedJsonFormat = 'z';
// The base64url alphabet, in value order.
inline constexpr std::string_view kLinkAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
// A link (the whole text given) longer than this is refused before anything else is done with it.
inline constexpr std::size_t kMaxLinkChars = 512u * 1024u;
// The most JSON a payload may declare (and so inflate to).
inline constexpr std::size_t kMaxLinkJsonBytes = 1024u * 1024u;
// stbi_zlib_compress's quality: how many earlier matches it tries for each position.
inline constexpr int kLinkDeflateQuality = 9;
// The example folders a link may name files in ("models/trefoil-knot.obj", "textures/checker.png").
inline constexpr std::string_view kLinkModelsFolder = "models";
inline constexpr std::string_view kLinkTexturesFolder = "textures";

class LinkError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A file a link cannot carry: the field that names it ("objects[0].mesh.obj",
// "objects[1].material.diffuse_map") and the file as it resolves.
struct LinkLocalFile {
    std::string field;
    std::filesystem::path file;
};

struct SceneLink {
    std::string url;                          // empty when local_files is not
    std::vector<LinkLocalFile> local_files;   // files of the user's own: no link is made
    std::size_t json_bytes = 0;               // the compact JSON's length
    char format = kRawJsonFormat;             // the format written
};

// The site's address: $SHADELAB_WEB_URL when set and not empty, else kDefaultWebUrl.
std::string webSiteUrl();

// The link of `scene`, whose files resolve through `files` (LoadedPreset::resolved(): each object's OBJ,
// the texture folder). A file inside `examples_dir`/models or /textures travels by name; a built-in
// shape's unused OBJ path travels only then (else it is dropped: it does not change the picture). Any
// other file goes to local_files, and url stays empty. `site` is the site's address; "/" is added
// when it does not end in one, then kLinkPage. Throws LinkError when the link would be longer than
// kMaxLinkChars, PresetError when the scene cannot be written as JSON.
SceneLink makeSceneLink(const Scene& scene, const ResolvedObjs& files, const std::filesystem::path& examples_dir,
                        std::string_view site);

// `bytes` in base64url without padding.
std::string encodeBase64url(std::string_view bytes);
// The zlib stream of `bytes` (stb's stbi_zlib_compress at kLinkDeflateQuality), as a 'z' payload holds it.
std::string zlibStream(std::string_view bytes);
// The payload (format letter and base64url) of compact preset JSON, in the shorter format.
std::string encodeScenePayload(const std::string& json);
// The JSON a payload holds. Throws LinkError (see the contract).
std::string decodeScenePayload(std::string_view payload);

// The name=value parameters of a link, percent-decoded ("%5B" -> '['; '+' stays '+'), in order: those of
// the query (after '?') and then those of the fragment (after '#'). `link` is a whole URL, a fragment
// ("#scene=..."), a query ("?preset=..."), or bare parameters ("scene=..."). Empty parameters (a doubled
// '&') are skipped. Throws LinkError for a text over kMaxLinkChars, whitespace inside the link, a
// parameter without '=', a bad percent escape, a URL with neither parameters nor a fragment.
struct LinkParameters {
    std::optional<std::string> scene;                         // the payload of scene=
    std::optional<std::string> preset;                        // the name given by preset=
    std::vector<std::pair<std::string, std::string>> page;    // kPageParameters given, in order
    std::vector<std::pair<std::string, std::string>> fields;  // every other parameter, in order
};
LinkParameters parseLinkParameters(std::string_view link);

// Whether a preset argument is a link rather than a file name: it starts with http://, https://, '#',
// '?', "scene=" or "preset=" (after whitespace).
bool looksLikeLink(std::string_view text);

// The preset file preset=`name` names: examples_dir / name + ".json" (".json" may be given). A name is
// '/'-separated parts of A-Z a-z 0-9 '-' '_' '.', none of them empty, "." or "..". Throws LinkError
// naming the part that is not allowed.
std::filesystem::path linkPresetPath(const std::string& name, const std::filesystem::path& examples_dir);

// The scene a payload holds, read by the preset loader with `examples_dir` as its folder (messages
// start with "link: "). Throws LinkError: the payload's fault, the loader's message, or a file that is
// not one of the examples' own models and textures (named with its field).
LoadedPreset loadScenePayload(std::string_view payload, const std::filesystem::path& examples_dir);

}  // namespace shadelab
