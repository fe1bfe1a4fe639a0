// live_shaders.h — the Live shaders instrument: the renderers read their shader files from a folder
// the user edits, and reload when a file changes (shader_watch.h polls the files' stamps). A shader
// that does not compile keeps the last good program drawing, and the window shows the driver's
// message; the window also shows the active program exactly as compiled and the folder's sources.
#pragma once

#include "instrument.h"
#include "pane_split.h"
#include "shader_watch.h"

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::app {

class LiveShaders final : public Instrument {
public:
    // `folder_input`: the folder the window proposes (the command line's, or the source tree's shaders/).
    LiveShaders(PaneSplit& split, WidgetRects& rects, std::filesystem::path folder_input);

    void drawMenuItems(Scene& scene) override;
    void drawWindow(InstrumentFrame& frame) override;

    // "shaders" in InstrumentOptions::open: the window open.
    void start(const InstrumentOptions& options) override {
        if (options.opens(name())) window_open_ = true;
    }
    void appendOpenNames(std::vector<std::string>& names) const override {
        if (window_open_) names.emplace_back(name());
    }
    // Called by the explorer once it switched its renderer (folder empty: embedded), or failed to.
    void shaderFolderChanged(const std::filesystem::path& folder, const std::string& refusal) override;
    // While a folder is watched: every kPollInterval.
    std::optional<std::chrono::milliseconds> pollInterval() const override {
        return watch_ ? std::optional<std::chrono::milliseconds>(kPollInterval) : std::nullopt;
    }
    // Polls the watched folder (at most every kPollInterval) and reloads every renderer when a file
    // changed. Returns true when it reloaded (the explorer then draws a frame).
    bool poll(Renderer& main) override;
    static constexpr std::chrono::milliseconds kPollInterval{300};

private:
    // Reloads the shaders of `main` and of every pane's own renderer; `changed` names the files.
    void reload(Renderer& main, std::vector<std::string> changed);
    // The shader files of `folder`, listed again at most every kPollInterval or when the folder changes.
    const std::vector<std::string>& filesOf(const std::filesystem::path& folder);
    void filesTab();

    PaneSplit& split_;
    WidgetRects& rects_;
    bool window_open_ = false;
    std::string folder_input_;
    std::filesystem::path folder_in_use_;  // empty: embedded
    std::optional<ShaderFolderWatch> watch_;
    std::chrono::steady_clock::time_point last_poll_{};
    std::string error_;  // the last reload's (or the folder switch's) message
    int reloads_ = 0;
    std::vector<std::string> last_changed_;
    struct Listing {
        std::filesystem::path folder;
        std::vector<std::string> files;
        std::chrono::steady_clock::time_point when{};
    } listing_;
    std::string viewed_file_;
    std::string viewed_text_;
    // The active program exactly as compiled (Renderer::activeShaderSources), refreshed when the
    // variant changes: 0 vertex, 1 fragment stage.
    int compiled_stage_ = 1;
    std::string compiled_variant_;
    std::string compiled_text_;
};

}  // namespace shadelab::app
