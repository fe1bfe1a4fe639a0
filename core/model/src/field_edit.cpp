// field_edit.cpp — field paths, values, and fields written into a preset's JSON (field_edit.h).
#include "shadelab/field_edit.h"

#include "preset_fields.h"

#include <algorithm>
#include <cctype>

namespace shadelab {
namespace {

using preset_detail::Json;

bool isNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// One step of a field path: a name ("material") or an array index ("[0]").
struct PathStep {
    bool is_index = false;
    std::string name;
    std::size_t index = 0;
};

std::vector<PathStep> parseFieldPath(const std::string& path) {
    const auto fail = [&](const std::string& why) -> void {
        throw FieldEditError("field path \"" + path + "\": " + why +
                             " (expected names joined by '.', with [index] for list elements, e.g. lights[0].color)");
    };
    if (path.empty()) fail("empty");
    std::vector<PathStep> steps;
    std::size_t i = 0;
    while (i < path.size()) {
        const char c = path[i];
        if (c == '[') {
            if (steps.empty()) fail("starts with an index; it must start with a field name");
            const std::size_t close = path.find(']', i);
            if (close == std::string::npos) fail("'[' at offset " + std::to_string(i) + " is not closed");
            const std::string digits = path.substr(i + 1, close - i - 1);
            if (digits.empty() || !std::all_of(digits.begin(), digits.end(), isDigit)) {
                fail("the index \"" + digits + "\" is not a non-negative whole number");
            }
            if (digits.size() > 1 && digits.front() == '0') fail("the index \"" + digits + "\" has a leading zero");
            if (digits.size() > 9) fail("the index \"" + digits + "\" is too large");
            steps.push_back(PathStep{true, {}, static_cast<std::size_t>(std::stoul(digits))});
            i = close + 1;
            if (i < path.size() && path[i] != '.' && path[i] != '[') {
                fail("expected '.' or '[' after \"" + path.substr(0, i) + "\"");
            }
        } else {
            if (c == '.') {
                if (steps.empty()) fail("starts with '.'");
                ++i;
                if (i == path.size()) fail("ends with '.'");
            }
            if (!isNameStart(path[i])) {
                fail("expected a field name at offset " + std::to_string(i) + ", got '" + std::string(1, path[i]) + "'");
            }
            const std::size_t start = i;
            while (i < path.size() && isNameChar(path[i])) ++i;
            steps.push_back(PathStep{false, path.substr(start, i - start), 0});
            if (i < path.size() && path[i] != '.' && path[i] != '[') {
                fail("unexpected '" + std::string(1, path[i]) + "' at offset " + std::to_string(i));
            }
        }
    }
    return steps;
}

// The field path of the first `count` steps, as preset messages write it ("lights[1].color").
std::string fieldPathOf(const std::vector<PathStep>& steps, std::size_t count) {
    std::string out;
    for (std::size_t i = 0; i < count; ++i) {
        if (steps[i].is_index) {
            out += "[" + std::to_string(steps[i].index) + "]";
        } else {
            if (!out.empty()) out += '.';
            out += steps[i].name;
        }
    }
    return out;
}

const char* kindOf(const Json& value) {
    if (value.is_object()) return "an object";
    if (value.is_array()) return "a list";
    if (value.is_string()) return "a string";
    if (value.is_boolean()) return "a boolean";
    if (value.is_number()) return "a number";
    return "null";
}

}  // namespace

struct FieldEditor::Base {
    Json root;
};

std::string fieldPathToJsonPointer(const std::string& field_path) {
    std::string pointer;
    for (const PathStep& step : parseFieldPath(field_path)) {
        pointer += '/';
        pointer += step.is_index ? std::to_string(step.index) : step.name;
    }
    return pointer;
}

std::string fieldValueJson(const std::string& text) {
    Json value;
    try {
        value = Json::parse(text);
    } catch (const nlohmann::json::exception& error) {
        // A bare word (phong, blinn-phong, flat) is the string it spells. Anything else that is not
        // JSON (5x, [1,0, "a) is a mistake, not a string.
        if (text.empty() || !isNameStart(text.front())) {
            throw FieldEditError("value \"" + text + "\" is not a JSON value (number, string, true/false, [list]): " +
                                 withoutExceptionTag(error.what()));
        }
        value = text;
    }
    try {
        return value.dump();
    } catch (const nlohmann::json::exception& error) {
        throw FieldEditError("value \"" + text + "\": " + withoutExceptionTag(error.what()));
    }
}

bool fieldPointersOverlap(const std::string& a, const std::string& b) {
    const auto inside = [](const std::string& outer, const std::string& inner) {
        return inner.size() > outer.size() && inner.compare(0, outer.size(), outer) == 0 && inner[outer.size()] == '/';
    };
    return a == b || inside(a, b) || inside(b, a);
}

FieldEditor::FieldEditor(const Scene& base) : base_(std::make_unique<Base>()) {
    try {
        base_->root = Json::parse(presetToJson(base));
    } catch (const nlohmann::json::exception& error) {
        throw FieldEditError("cannot write the base scene as JSON: " + withoutExceptionTag(error.what()));
    } catch (const PresetError& error) {
        throw FieldEditError(std::string("cannot write the base scene as JSON: ") + error.what());
    }
}

FieldEditor::~FieldEditor() = default;

void FieldEditor::checkField(const std::string& field_path) const {
    const std::vector<PathStep> steps = parseFieldPath(field_path);
    const Json* node = &base_->root;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const std::string here = fieldPathOf(steps, i + 1);
        const std::string parent = i == 0 ? std::string("the preset") : fieldPathOf(steps, i);
        if (steps[i].is_index) {
            if (!node->is_array()) {
                throw FieldEditError(here + ": " + parent + " is " + kindOf(*node) + ", not a list, so it has no elements");
            }
            if (steps[i].index >= node->size()) {
                throw FieldEditError(here + ": no such element; " + parent + " has " + std::to_string(node->size()) +
                                     " element(s)");
            }
            node = &(*node)[steps[i].index];
        } else {
            if (!node->is_object()) {
                throw FieldEditError(here + ": " + parent + " is " + kindOf(*node) + ", so it has no field \"" +
                                     steps[i].name + "\"");
            }
            const auto member = node->find(steps[i].name);
            if (member == node->end()) {
                if (i + 1 == steps.size()) return;  // a new key: apply() decides whether it is a field
                throw FieldEditError(here + ": not in the preset");
            }
            node = &*member;
        }
    }
}

LoadedPreset FieldEditor::apply(const std::vector<FieldValue>& values, const std::filesystem::path& base_dir,
                                const std::string& source_name) const {
    Json root = base_->root;
    for (const FieldValue& value : values) root[Json::json_pointer(value.json_pointer)] = Json::parse(value.value);
    LoadedPreset loaded = parsePreset(root.dump(), base_dir, source_name);
    // The base is canonical and has no warnings, so every warning comes from a value: an unknown key
    // means a misspelt or unsupported field, which must not silently leave the scene unchanged.
    if (!loaded.warnings.empty()) {
        std::string warning = loaded.warnings.front();
        const std::string ignored = " (ignored)";
        if (const std::size_t at = warning.find(ignored); at != std::string::npos) {
            warning.replace(at, ignored.size(), " (not a preset field)");
        }
        throw FieldEditError(warning);
    }
    return loaded;
}

}  // namespace shadelab
