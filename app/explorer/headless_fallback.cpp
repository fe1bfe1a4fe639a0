#include "headless_fallback.h"

#include "shadelab/preset.h"
#include "shadelab/scene.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <system_error>
#include <vector>

extern char** environ;

namespace shadelab::app {

namespace fs = std::filesystem;

fs::path siblingRenderer() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return "shadelab-render";  // no /proc: let posix_spawnp search PATH
    return self.parent_path() / "shadelab-render";
}

namespace {
// Removes the temporary default-scene preset however renderHeadless returns.
struct TemporaryFile {
    fs::path path;
    ~TemporaryFile() {
        if (path.empty()) return;
        std::error_code ignored;
        fs::remove(path, ignored);
    }
};

int runAndWait(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    // posix_spawnp so that the PATH fallback of siblingRenderer() also works.
    const int spawn_error = ::posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
    if (spawn_error != 0) {
        std::cerr << "shadelab: cannot run " << args[0] << ": " << std::strerror(spawn_error) << "\n";
        return 127;
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            std::cerr << "shadelab: waiting for " << args[0] << " failed: " << std::strerror(errno) << "\n";
            return 1;
        }
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    std::cerr << "shadelab: " << args[0] << " was killed by signal " << WTERMSIG(status) << "\n";
    return 1;
}
}  // namespace

int renderHeadless(const HeadlessRequest& request) {
    TemporaryFile temporary;
    fs::path preset = request.preset;
    if (preset.empty()) {
        temporary.path = fs::temp_directory_path() / ("shadelab-default-scene-" + std::to_string(::getpid()) + ".json");
        try {
            savePreset(defaultScene(), temporary.path);
        } catch (const std::exception& e) {
            std::cerr << "shadelab: cannot write the default scene for the headless render: " << e.what() << "\n";
            return 1;
        }
        preset = temporary.path;
    }
    std::vector<std::string> args{siblingRenderer().string(), preset.string(), "-o", request.output.string()};
    if (request.size) {
        args.push_back("--size");
        args.push_back(*request.size);
    }
    if (request.backend) {
        args.push_back("--backend");
        args.push_back(*request.backend);
    }
    // shadelab-render itself prints where the PNG went (or why it could not write it).
    return runAndWait(args);
}

}  // namespace shadelab::app
