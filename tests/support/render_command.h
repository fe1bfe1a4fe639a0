// render_command.h — runs the built shadelab-render (SHADELAB_RENDER_EXE, defined by the test binary)
// as a user would, through the shell, on the backend this test process was given (SHADELAB_GL_BACKEND).
#pragma once

#include "gl_test_context.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace shadelab::testing {

struct CommandResult {
    int exit_code = -1;  // -1 when the child did not exit normally
    std::string output;  // stdout and stderr together
};

// `text` in single quotes for the shell, with any single quote in it escaped.
inline std::string shellQuote(const std::string& text) {
    std::string quoted = "'";
    for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

// shadelab-render --backend B ARGUMENTS..., each argument quoted; its output is kept in `log`.
inline CommandResult runRenderer(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
    std::string command = shellQuote(SHADELAB_RENDER_EXE) + " --backend " + std::string(toString(testGlBackend()));
    for (const std::string& argument : arguments) command += " " + shellQuote(argument);
    command += " > " + shellQuote(log.string()) + " 2>&1";
    const int status = std::system(command.c_str());
    CommandResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    result.output = text.str();
    return result;
}

}  // namespace shadelab::testing
