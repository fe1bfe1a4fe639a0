// platform_files.h — what differs between the desktop and the browser in the explorer's files.
//
//   desktop: files are on disk; the explorer's Open and Save As dialogs name them, the one writer
//            (shadelab/file_writer.h) writes them, and nothing more is needed (platform_files_desktop.cpp).
//   browser: the page's files live in Emscripten's in-memory file system, which goes with the tab.
//            A file the explorer wrote is handed to the user as a download (a Blob); a file the user
//            picks with the page's Open button (<input type=file>) or drops on the canvas arrives in
//            the virtual file system and is opened as a dropped file (web_platform.cpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::app::platform_files {

// `path` was written for the user (a saved preset, a screenshot, an export): the browser offers it
// as a download named after its file name; the desktop has nothing to do.
void fileWritten(const std::filesystem::path& path);

// Files the user picked in the page since the last call, taken once (always empty on the desktop).
std::vector<std::filesystem::path> takeChosenFiles();

// Links the page was sent to while open (a link pasted into the address bar changes only its
// fragment, so the page is not loaded again), since the last call, taken once; each is the page's whole
// address. Always empty on the desktop. Any length arrives: the link reader refuses what is too long.
std::vector<std::string> takeOpenedLinks();

// File > Copy link put `url` in GLFW's clipboard, which in the browser stays inside the page: there the
// link also goes into the system clipboard (where the browser allows it) and into the address bar, so
// it can be copied or bookmarked from there. The desktop has nothing more to do.
void linkCopied(const std::string& url);

// A preset or link named at start-up that cannot be read: the desktop explorer exits with its error (a
// command line's convention); the page, whose reader sees no terminal, opens the default scene with the
// error shown over it.
extern const bool kBadStartSceneOpensDefault;

}  // namespace shadelab::app::platform_files
