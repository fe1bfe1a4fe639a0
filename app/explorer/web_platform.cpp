// web_platform.cpp — platform_files.h in the browser (the page's JavaScript is app/web/shell.html).
#include "platform_files.h"

#include <emscripten.h>

#include <string>
#include <utility>

namespace {

std::vector<std::filesystem::path> chosen_files;

}  // namespace

// Called by the page once a file picked with its Open button is in the virtual file system.
extern "C" EMSCRIPTEN_KEEPALIVE void shadelab_file_chosen(const char* path) { chosen_files.emplace_back(path); }

namespace shadelab::app::platform_files {

void fileWritten(const std::filesystem::path& path) {
    const std::string text = path.string();
    // The page's shadelabDownload(path): the file's bytes as a Blob, offered under its file name.
    EM_ASM({ if (typeof shadelabDownload === 'function') shadelabDownload(UTF8ToString($0)); }, text.c_str());
}

std::vector<std::filesystem::path> takeChosenFiles() { return std::exchange(chosen_files, {}); }

}  // namespace shadelab::app::platform_files
