// lecture.cpp — reading a lecture index and walking its steps.
#include "shadelab/lecture.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace shadelab {

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

// A value as the message quotes it (JSON text, cut short so a huge value cannot flood the message).
std::string quoted(const Json& value) {
    std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
    return text.size() > 80 ? text.substr(0, 77) + "..." : text;
}

std::string readFile(const fs::path& path, const std::string& what) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw LectureError(what + ": cannot open " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string requiredString(const Json& object, const char* key, const std::string& where) {
    const auto it = object.find(key);
    if (it == object.end()) throw LectureError(where + "." + key + ": missing");
    if (!it->is_string()) throw LectureError(where + "." + key + ": must be a string, got " + quoted(*it));
    std::string value = it->get<std::string>();
    if (value.empty()) throw LectureError(where + "." + key + ": must not be empty");
    return value;
}

}  // namespace

LectureSequence LectureSequence::load(const fs::path& index_path) {
    const std::string name = index_path.filename().string();
    const std::string text = readFile(index_path, name);
    std::error_code ec;
    fs::path base = fs::absolute(index_path, ec).parent_path();
    if (ec) base = index_path.parent_path();
    return parse(text, base, name);
}

LectureSequence LectureSequence::parse(const std::string& json_text, const fs::path& base_dir,
                                       const std::string& source_name) {
    const std::string& src = source_name;
    Json root;
    try {
        root = Json::parse(json_text);
    } catch (const Json::parse_error& e) {
        throw LectureError(src + ": not valid JSON: " + e.what());
    }
    if (!root.is_object()) throw LectureError(src + ": the index must be a JSON object, got " + quoted(root));

    LectureSequence sequence;
    for (const auto& [key, value] : root.items()) {
        if (key != "shadelab_lecture" && key != "title" && key != "steps")
            sequence.warnings_.push_back(key + ": unknown key (ignored)");
    }
    const auto version = root.find("shadelab_lecture");
    if (version == root.end())
        throw LectureError(src + ": shadelab_lecture: missing (a lecture index starts with \"shadelab_lecture\": 1)");
    if (!version->is_number_integer() || version->get<long long>() != kLectureSchemaVersion)
        throw LectureError(src + ": shadelab_lecture: this build reads version 1, got " + quoted(*version));
    if (const auto title = root.find("title"); title != root.end()) {
        if (!title->is_string()) throw LectureError(src + ": title: must be a string, got " + quoted(*title));
        sequence.title_ = title->get<std::string>();
    }
    const auto steps = root.find("steps");
    if (steps == root.end()) throw LectureError(src + ": steps: missing");
    if (!steps->is_array()) throw LectureError(src + ": steps: must be an array of {file, caption}, got " + quoted(*steps));
    if (steps->empty()) throw LectureError(src + ": steps: a lecture needs at least one step");

    for (std::size_t i = 0; i < steps->size(); ++i) {
        const Json& entry = (*steps)[i];
        const std::string where = "steps[" + std::to_string(i) + "]";
        if (!entry.is_object())
            throw LectureError(src + ": " + where + ": must be an object {file, caption}, got " + quoted(entry));
        for (const auto& [key, value] : entry.items()) {
            if (key != "file" && key != "caption") sequence.warnings_.push_back(where + "." + key + ": unknown key (ignored)");
        }
        LectureStep step;
        try {
            step.file = requiredString(entry, "file", where);
            step.caption = requiredString(entry, "caption", where);
        } catch (const LectureError& e) {
            throw LectureError(src + ": " + e.what());
        }
        const fs::path file = fs::path(step.file);
        step.preset = file.is_absolute() ? file : base_dir / file;
        std::error_code ec;
        if (!fs::is_regular_file(step.preset, ec))
            throw LectureError(src + ": " + where + ".file: file not found: " + step.preset.string());
        try {
            LoadedPreset loaded = loadPreset(step.preset);
            for (const std::string& warning : loaded.warnings)
                sequence.warnings_.push_back(where + ".file: " + step.file + ": " + warning);
            step.scene = std::move(loaded.scene);
            step.resolved = loaded.resolved();
        } catch (const PresetError& e) {
            throw LectureError(src + ": " + where + ".file: " + e.what());
        }
        step.title = step.scene.name;
        sequence.steps_.push_back(std::move(step));
    }
    return sequence;
}

bool LectureSequence::next() {
    if (atLast()) return false;
    ++index_;
    return true;
}

bool LectureSequence::previous() {
    if (atFirst()) return false;
    --index_;
    return true;
}

void LectureSequence::goTo(std::size_t i) {
    if (i >= steps_.size())
        throw std::out_of_range("lecture step " + std::to_string(i) + " does not exist: the lecture has " +
                                std::to_string(steps_.size()) + " steps (0 to " + std::to_string(steps_.size() - 1) + ")");
    index_ = i;
}

}  // namespace shadelab
