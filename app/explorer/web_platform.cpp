// web_platform.cpp — platform_files.h in the browser (the page's JavaScript is app/web/shell.html).
#include "platform_files.h"

#include "shadelab/scene_link.h"

#include <emscripten.h>

#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

namespace {

std::vector<std::filesystem::path> chosen_files;
std::vector<std::string> opened_links;

}  // namespace

// Called by the page once a file picked with its Open button is in the virtual file system.
extern "C" EMSCRIPTEN_KEEPALIVE void shadelab_file_chosen(const char* path) { chosen_files.emplace_back(path); }

// Called by the page when its address changed to another link while open: the address is in the file
// `path` of the virtual file system (a file, not an argument, since a forged one may be megabytes
// long, more than the stack that carries arguments).
extern "C" EMSCRIPTEN_KEEPALIVE void shadelab_link_opened(const char* path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    opened_links.push_back(text.str());
}

// The page's own parameters (kPageParameters), comma-separated: the page tells them from a link's
// fields with this list rather than a copy of it.
extern "C" EMSCRIPTEN_KEEPALIVE const char* shadelab_page_parameters() {
    static const std::string names = [] {
        std::string joined;
        for (const std::string_view name : shadelab::kPageParameters)
            joined += (joined.empty() ? "" : ",") + std::string(name);
        return joined;
    }();
    return names.c_str();
}

namespace shadelab::app::platform_files {

void fileWritten(const std::filesystem::path& path) {
    const std::string text = path.string();
    // The page's shadelabDownload(path): the file's bytes as a Blob, offered under its file name.
    EM_ASM({ if (typeof shadelabDownload === 'function') shadelabDownload(UTF8ToString($0)); }, text.c_str());
}

std::vector<std::filesystem::path> takeChosenFiles() { return std::exchange(chosen_files, {}); }

std::vector<std::string> takeOpenedLinks() { return std::exchange(opened_links, {}); }

void linkCopied(const std::string& url) {
    // The menu click that asked for it is the user's gesture, which the Clipboard API wants; where the
    // browser still refuses, the address bar holds the link.
    EM_ASM(
        {
            const link = UTF8ToString($0);
            history.replaceState(null, document.title, link);
            shadelabPage.copiedLink = link;
            if (navigator.clipboard) navigator.clipboard.writeText(link).catch(() => {});
        },
        url.c_str());
}

const bool kBadStartSceneOpensDefault = true;

}  // namespace shadelab::app::platform_files
