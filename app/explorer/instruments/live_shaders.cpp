#include "live_shaders.h"

#include "widgets.h"

#include <imgui_stdlib.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

namespace shadelab::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return "(cannot read " + path.string() + ")";
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

LiveShaders::LiveShaders(PaneSplit& split, WidgetRects& rects, fs::path folder_input)
    : Instrument("shaders", 4), split_(split), rects_(rects), folder_input_(folder_input.string()) {}

void LiveShaders::drawMenuItems(Scene&) { ImGui::MenuItem("Live shaders", nullptr, &window_open_); }

void LiveShaders::reload(Renderer& main, std::vector<std::string> changed) {
    const bool ok = main.reloadShadersFromDisk();
    for (std::optional<Renderer>& r : split_.ownRenderers())
        if (r) r->reloadShadersFromDisk();
    error_ = ok ? std::string() : main.lastShaderError();
    ++reloads_;
    last_changed_ = std::move(changed);
    if (!viewed_file_.empty() && watch_) viewed_text_ = readText(watch_->folder() / viewed_file_);
}

const std::vector<std::string>& LiveShaders::filesOf(const fs::path& folder) {
    const Clock::time_point now = Clock::now();
    if (listing_.folder == folder && now - listing_.when < kPollInterval) return listing_.files;
    listing_.folder = folder;
    listing_.when = now;
    listing_.files.clear();
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && isShaderFileName(it->path().filename()))
            listing_.files.push_back(it->path().filename().string());
    }
    std::sort(listing_.files.begin(), listing_.files.end());
    return listing_.files;
}

void LiveShaders::drawWindow(InstrumentFrame& frame) {
    rects_.erase("shaders.error");
    if (!window_open_ || frame.windows_hidden) return;
    Renderer& main = frame.main;
    const float ui_scale = frame.ui_scale;
    const PaneRect& viewport_ = split_.viewport();
    ImGui::SetNextWindowPos(ImVec2(viewport_.x + 8.0f * ui_scale, viewport_.y + 8.0f * ui_scale), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(std::min(560.0f * ui_scale, std::max(320.0f, viewport_.w - 16.0f)), 0.0f),
                             ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Live shaders", &window_open_)) {
        ImGui::End();
        return;
    }
    ImGui::TextUnformatted("Active variant:");
    ImGui::SameLine();
    ImGui::TextColored(okTextColour(), "%s", main.stats().variant.empty() ? "(nothing drawn yet)" : main.stats().variant.c_str());
    for (std::size_t i = 1; i < split_.panes().size() && i < split_.ownRenderers().size(); ++i) {
        if (const std::optional<Renderer>& r = split_.ownRenderers()[i]) {
            ImGui::TextDisabled("pane %zu:", i + 1);
            ImGui::SameLine();
            ImGui::TextDisabled("%s", r->stats().variant.c_str());
        }
    }
    ImGui::TextDisabled("%llu program(s) compiled, the last in %.1f ms",
                        static_cast<unsigned long long>(main.stats().programs_compiled), main.stats().last_compile_ms);
    ImGui::TextUnformatted("Shaders from:");
    ImGui::SameLine();
    ImGui::TextUnformatted(folder_in_use_.empty() ? "the copies built into shadelab" : folder_in_use_.string().c_str());

    ImGui::BeginDisabled(watch_.has_value());
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::InputText("##shader_folder", &folder_input_);
    ImGui::EndDisabled();
    bool watching = watch_.has_value();
    if (ImGui::Checkbox("Watch this folder: reload when a file changes", &watching)) {
        frame.requests.use_shader_folder = watching ? fs::path(folder_input_) : fs::path();
    }
    if (watch_) {
        ImGui::SameLine();
        if (ImGui::SmallButton("Reload now")) {
            last_poll_ = Clock::time_point{};
            watch_.emplace(watch_->folder());  // forget the stamps; the next poll reloads
            reload(main, last_changed_);
        }
    }
    if (!error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, errorTextColour());
        ImGui::TextWrapped("%s", error_.c_str());
        ImGui::PopStyleColor();
        recordItem(rects_, "shaders.error");
        ImGui::TextDisabled("The last program that compiled keeps drawing until the error is fixed.");
    } else if (watch_) {
        ImGui::TextColored(okTextColour(), "Watching %zu file(s); %d reload(s)%s", watch_->fileCount(), reloads_,
                           reloads_ > 0 ? ", the last one compiled" : "");
        if (!watch_->problem().empty()) ImGui::TextColored(errorTextColour(), "%s", watch_->problem().c_str());
    }
    if (!last_changed_.empty()) {
        std::string changed;
        for (const std::string& name : last_changed_) changed += (changed.empty() ? "" : ", ") + name;
        ImGui::TextDisabled("Last change: %s", changed.c_str());
    }

    if (!ImGui::BeginTabBar("shader_views")) {
        ImGui::End();
        return;
    }
    if (ImGui::BeginTabItem("Active program, as compiled")) {
        // What the driver compiled for the variant above: the profile's "#version" prelude, the variant's #define
        // block and the files joined with #line directives (so an error's "file:line" is findable).
        const ShaderSources active = main.activeShaderSources();
        ImGui::RadioButton("vertex stage", &compiled_stage_, 0);
        ImGui::SameLine();
        ImGui::RadioButton("fragment stage", &compiled_stage_, 1);
        const std::string& text = compiled_stage_ == 0 ? active.vertex : active.fragment;
        if (active.variant + std::to_string(compiled_stage_) != compiled_variant_ || text.size() != compiled_text_.size()) {
            compiled_variant_ = active.variant + std::to_string(compiled_stage_);
            compiled_text_ = text.empty() ? std::string("(nothing drawn yet)") : text;
        }
        ImGui::InputTextMultiline("##compiled", &compiled_text_, ImVec2(-1.0f, ImGui::GetTextLineHeight() * 16.0f),
                                  ImGuiInputTextFlags_ReadOnly);
        recordItem(rects_, "shaders.compiled");
        ImGui::EndTabItem();
    }
    if (!ImGui::BeginTabItem("Files")) {
        ImGui::EndTabBar();
        ImGui::End();
        return;
    }
    // The sources: the files of the folder (the renderer prepends the profile's "#version" prelude and the
    // variant's #defines, which the key above names).
    const fs::path folder = folder_in_use_.empty() ? fs::path(folder_input_) : folder_in_use_;
    const std::vector<std::string>& files = filesOf(folder);
    if (files.empty()) {
        ImGui::TextDisabled("No shader files in %s", folder.string().c_str());
    } else {
        if (viewed_file_.empty() || std::find(files.begin(), files.end(), viewed_file_) == files.end()) {
            viewed_file_ = std::find(files.begin(), files.end(), "surface.frag") != files.end() ? "surface.frag" : files.front();
            viewed_text_ = readText(folder / viewed_file_);
        }
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
        if (ImGui::BeginCombo("Source file", viewed_file_.c_str())) {
            for (const std::string& f : files) {
                if (ImGui::Selectable(f.c_str(), f == viewed_file_)) {
                    viewed_file_ = f;
                    viewed_text_ = readText(folder / f);
                }
            }
            ImGui::EndCombo();
        }
        ImGui::InputTextMultiline("##source", &viewed_text_, ImVec2(-1.0f, ImGui::GetTextLineHeight() * 14.0f),
                                  ImGuiInputTextFlags_ReadOnly);
    }
    ImGui::EndTabItem();
    ImGui::EndTabBar();
    ImGui::End();
}

void LiveShaders::shaderFolderChanged(const fs::path& folder, const std::string& refusal) {
    if (!refusal.empty()) {
        error_ = "Not switched: " + refusal;
        window_open_ = true;
        return;
    }
    folder_in_use_ = folder;
    error_.clear();
    reloads_ = 0;
    last_changed_.clear();
    viewed_file_.clear();
    if (folder.empty()) {
        watch_.reset();
    } else {
        watch_.emplace(folder);
        folder_input_ = folder.string();
    }
    // The other panes' renderers are rebuilt on their next use, from the same source.
    split_.useShaderFolder(folder);
}

bool LiveShaders::poll(Renderer& main) {
    if (!watch_) return false;
    const Clock::time_point now = Clock::now();
    if (now - last_poll_ < kPollInterval) return false;
    last_poll_ = now;
    std::vector<std::string> changed = watch_->poll();
    if (changed.empty()) return false;
    reload(main, std::move(changed));
    listing_.when = {};  // a file may have come or gone: list the folder again
    return true;
}

}  // namespace shadelab::app
