// display_settings.cpp — see display_settings.h.
#include "display_settings.h"

#include "shadelab/file_writer.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <system_error>

namespace shadelab::app {

namespace fs = std::filesystem;

namespace {

long overlap(const WindowPlacement& w, const WorkArea& a) {
    const long dx = std::max(0, std::min(w.x + w.width, a.x + a.width) - std::max(w.x, a.x));
    const long dy = std::max(0, std::min(w.y + w.height, a.y + a.height) - std::max(w.y, a.y));
    return dx * dy;
}

bool inside(const WindowPlacement& w, const WorkArea& a) {
    return w.x >= a.x && w.y >= a.y && w.x + w.width <= a.x + a.width && w.y + w.height <= a.y + a.height;
}

// One side of the window fitted into [start, start + length): shrunk to the length, then moved inside.
// A remembered side is at least kMinSide, so it is shrunk below that only on a smaller area.
void fit(int& position, int& side, int start, int length) {
    if (length <= 0) return;
    side = std::min(side, length);
    position = std::clamp(position, start, start + length - side);
}

bool isInt(const nlohmann::json& value) { return value.is_number_integer() || value.is_number_unsigned(); }

}  // namespace

WindowPlacement placeOnWorkArea(const WindowPlacement& window, const std::vector<WorkArea>& areas) {
    if (areas.empty()) return window;
    for (const WorkArea& a : areas) {
        if (inside(window, a)) return window;
    }
    const WorkArea* best = &areas.front();
    long best_overlap = overlap(window, *best);
    for (const WorkArea& a : areas) {
        if (const long o = overlap(window, a); o > best_overlap) {
            best = &a;
            best_overlap = o;
        }
    }
    WindowPlacement placed = window;
    fit(placed.x, placed.width, best->x, best->width);
    fit(placed.y, placed.height, best->y, best->height);
    return placed;
}

std::string DisplaySettings::toJson() const {
    nlohmann::json doc = unknown.is_object() ? unknown : nlohmann::json::object();
    doc["shadelab_display"] = kVersion;
    doc["ui_scale"] = ui_scale;
    doc["light_theme"] = light_theme;
    if (window) doc["window"] = {{"x", window->x}, {"y", window->y}, {"width", window->width}, {"height", window->height}};
    else doc.erase("window");
    doc["instruments"] = instruments;
    return doc.dump(2) + "\n";
}

DisplaySettingsLoad parseDisplaySettings(const std::string& text, const std::string& source) {
    DisplaySettingsLoad load;
    const auto warn = [&](const std::string& what) { load.warnings.push_back(source + ": " + what); };
    const nlohmann::json doc = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    const std::string aside = " (display settings ignored; the file is kept as " + fs::path(source).filename().string() + ".bad)";
    if (doc.is_discarded() || !doc.is_object()) {
        warn((doc.is_discarded() ? "not valid JSON" : "expected a JSON object") + aside);
        load.set_aside = text;
        return load;
    }
    const auto version = doc.find("shadelab_display");
    if (version == doc.end() || !isInt(*version) || version->get<long long>() < 1) {
        warn("\"shadelab_display\": expected 1" + aside);
        load.set_aside = text;
        return load;
    }
    if (version->get<long long>() > DisplaySettings::kVersion) {
        warn("\"shadelab_display\": version " + version->dump() + " is newer than this shadelab's (1); the fields it knows "
             "are used and the file is left as it is (this session's display settings are not saved)");
        load.keep_file = true;
    }
    DisplaySettings& s = load.settings;
    // A bad field keeps its default; the text is set aside so the rewrite loses nothing.
    const auto bad = [&](const std::string& field, const std::string& expected, const nlohmann::json& got) {
        warn("\"" + field + "\": expected " + expected + ", got " + got.dump() + " (the default is used)");
        if (!load.keep_file) load.set_aside = text;
    };
    for (const auto& item : doc.items()) {
        // Plain references, not a structured binding: clang 15 cannot capture one in the lambdas below.
        const std::string& key = item.key();
        const nlohmann::json& value = item.value();
        if (key == "shadelab_display") continue;
        if (key == "ui_scale") {
            if (value.is_number() && value.get<double>() >= DisplaySettings::kMinUiScale &&
                value.get<double>() <= DisplaySettings::kMaxUiScale) {
                s.ui_scale = value.get<double>();
            } else {
                bad(key, "a number from 0.5 to 3", value);
            }
        } else if (key == "light_theme") {
            if (value.is_boolean()) s.light_theme = value.get<bool>();
            else bad(key, "true or false", value);
        } else if (key == "window") {
            if (!value.is_object()) {
                bad(key, "an object {\"x\", \"y\", \"width\", \"height\"}", value);
                continue;
            }
            WindowPlacement w;
            bool ok = true;
            const auto field = [&](const char* name, int& out, int lo, int hi) {
                const auto it = value.find(name);
                const std::string path = std::string("window.") + name;
                if (it == value.end()) {
                    warn("\"" + path + "\": missing (the window's remembered place is not used)");
                    if (!load.keep_file) load.set_aside = text;
                    ok = false;
                } else if (!isInt(*it) || it->get<long long>() < lo || it->get<long long>() > hi) {
                    bad(path, "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi), *it);
                    ok = false;
                } else {
                    out = it->get<int>();
                }
            };
            field("x", w.x, -WindowPlacement::kMaxCoordinate, WindowPlacement::kMaxCoordinate);
            field("y", w.y, -WindowPlacement::kMaxCoordinate, WindowPlacement::kMaxCoordinate);
            field("width", w.width, WindowPlacement::kMinSide, WindowPlacement::kMaxSide);
            field("height", w.height, WindowPlacement::kMinSide, WindowPlacement::kMaxSide);
            if (ok) s.window = w;
        } else if (key == "instruments") {
            if (!value.is_array()) {
                bad(key, "an array of instrument names", value);
                continue;
            }
            for (std::size_t i = 0; i < value.size(); ++i) {
                if (value[i].is_string() && !value[i].get<std::string>().empty()) {
                    if (std::find(s.instruments.begin(), s.instruments.end(), value[i].get<std::string>()) == s.instruments.end())
                        s.instruments.push_back(value[i].get<std::string>());
                } else {
                    bad("instruments[" + std::to_string(i) + "]", "an instrument name", value[i]);
                }
            }
        } else {
            s.unknown[key] = value;  // a newer field: kept for the version that knows it
        }
    }
    return load;
}

DisplaySettingsLoad loadDisplaySettings(const fs::path& file) {
    std::error_code ec;
    if (!fs::exists(file, ec)) return {};
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        DisplaySettingsLoad load;
        load.warnings.push_back(file.string() + ": cannot be read (display settings ignored and not saved)");
        load.keep_file = true;
        return load;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseDisplaySettings(text.str(), file.string());
}

void saveDisplaySettings(const fs::path& file, const DisplaySettings& settings, DisplaySettingsLoad& load) {
    if (load.keep_file) return;
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);  // writeFile names the folder if this failed
    if (load.set_aside) {
        writeFile(fs::path(file.string() + ".bad"), *load.set_aside);
        load.set_aside.reset();
    }
    writeFile(file, settings.toJson());
}

}  // namespace shadelab::app
