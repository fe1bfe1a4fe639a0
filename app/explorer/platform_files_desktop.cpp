// platform_files_desktop.cpp — platform_files.h on the desktop: files are on disk already.
#include "platform_files.h"

namespace shadelab::app::platform_files {

void fileWritten(const std::filesystem::path&) {}

std::vector<std::filesystem::path> takeChosenFiles() { return {}; }

std::vector<std::string> takeOpenedLinks() { return {}; }

void linkCopied(const std::string&) {}

const bool kBadStartSceneOpensDefault = false;

}  // namespace shadelab::app::platform_files
