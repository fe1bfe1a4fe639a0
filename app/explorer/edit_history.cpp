// edit_history.cpp — see edit_history.h.
#include "edit_history.h"

#include "shadelab/preset.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <utility>

namespace shadelab::app {
namespace {

using Json = nlohmann::ordered_json;

struct Difference {
    std::string path;  // "material.shininess", "lights[0].position"
    const Json* before;
    const Json* after;
};

bool isNumberArray(const Json& j) {
    if (!j.is_array() || j.empty()) return false;
    for (const Json& e : j)
        if (!e.is_number()) return false;
    return true;
}

// Differing leaves; a short array of numbers (a colour, a position) counts as one leaf.
void collect(const Json& a, const Json& b, const std::string& path, std::vector<Difference>& out) {
    if (a == b) return;
    if (a.is_object() && b.is_object()) {
        for (auto it = a.begin(); it != a.end(); ++it) {
            const std::string child = path.empty() ? it.key() : path + "." + it.key();
            if (b.contains(it.key())) collect(it.value(), b.at(it.key()), child, out);
            else out.push_back({child, &it.value(), nullptr});
        }
        for (auto it = b.begin(); it != b.end(); ++it)
            if (!a.contains(it.key())) out.push_back({path.empty() ? it.key() : path + "." + it.key(), nullptr, &it.value()});
        return;
    }
    if (a.is_array() && b.is_array() && a.size() == b.size() && !(isNumberArray(a) && a.size() <= 4)) {
        for (std::size_t i = 0; i < a.size(); ++i) collect(a[i], b[i], path + "[" + std::to_string(i) + "]", out);
        return;
    }
    out.push_back({path, &a, &b});
}

std::string shortValue(const Json* j) {
    if (j == nullptr) return "none";
    if (j->is_number_float()) {
        char text[32];
        std::snprintf(text, sizeof text, "%.4g", j->get<double>());
        return text;
    }
    if (isNumberArray(*j)) {
        std::string out = "[";
        for (std::size_t i = 0; i < j->size(); ++i) out += (i ? ", " : "") + shortValue(&(*j)[i]);
        return out + "]";
    }
    if (j->is_string()) return j->get<std::string>();
    const std::string dumped = j->dump();
    return dumped.size() > 24 ? dumped.substr(0, 21) + "..." : dumped;
}

// The first path component: "camera" of "camera.eye", "lights[0]" of "lights[0].color".
std::string head(const std::string& path) {
    const std::size_t dot = path.find('.');
    return dot == std::string::npos ? path : path.substr(0, dot);
}

}  // namespace

std::string describeChange(const Scene& before, const Scene& after) {
    if (before == after) return "no change";
    // The differences point into these two trees, which must outlive them.
    const Json a = Json::parse(presetToJson(before)), b = Json::parse(presetToJson(after));
    std::vector<Difference> differences;
    collect(a, b, "", differences);
    if (differences.empty()) return "edit";  // differs only in what a preset does not hold
    if (differences.size() == 1) {
        const Difference& d = differences.front();
        return d.path + " " + shortValue(d.before) + " → " + shortValue(d.after);
    }
    const std::string common = head(differences.front().path);
    for (const Difference& d : differences)
        if (head(d.path) != common) return std::to_string(differences.size()) + " changes";
    return common + " (" + std::to_string(differences.size()) + " values)";
}

EditHistory::EditHistory(const Scene& initial, std::size_t max_steps) : max_steps_(max_steps < 2 ? 2 : max_steps) {
    reset(initial);
}

void EditHistory::reset(const Scene& scene, std::string label) {
    steps_.clear();
    steps_.push_back({scene, std::move(label)});
    current_ = 0;
}

bool EditHistory::record(const Scene& scene, std::string label) {
    if (scene == steps_[current_].scene) return false;
    if (label.empty()) label = describeChange(steps_[current_].scene, scene);
    steps_.resize(current_ + 1);  // what redo would have reached is gone
    steps_.push_back({scene, std::move(label)});
    if (steps_.size() > max_steps_) steps_.erase(steps_.begin());
    current_ = steps_.size() - 1;
    return true;
}

const Scene& EditHistory::undo() { return jumpTo(current_ > 0 ? current_ - 1 : 0); }
const Scene& EditHistory::redo() { return jumpTo(canRedo() ? current_ + 1 : current_); }

const Scene& EditHistory::jumpTo(std::size_t index) {
    if (index < steps_.size()) current_ = index;
    return steps_[current_].scene;
}

std::string EditHistory::undoLabel() const { return canUndo() ? "Undo " + steps_[current_].label : "Undo"; }
std::string EditHistory::redoLabel() const { return canRedo() ? "Redo " + steps_[current_ + 1].label : "Redo"; }

}  // namespace shadelab::app
