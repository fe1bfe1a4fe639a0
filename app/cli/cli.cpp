// cli.cpp — see cli.h.
#include "cli/cli.h"

#include "cli/version.h"

namespace shadelab::cli {

std::string versionText(std::string_view program) {
    return std::string(program) + " " + projectVersion() + " (" + gitDescribe() + ")";
}

void addConventions(CLI::App& app, std::string_view program) {
    const std::string text = versionText(program);
    app.set_version_flag("--version", text, "Print the version and exit");
    app.footer("Exit status: 0 on success, 1 on a runtime failure (an unreadable preset, a failed write),\n"
               "2 on a usage error (an unknown option, a missing or malformed value).");
}

std::optional<int> parse(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
        return std::nullopt;
    } catch (const CLI::ParseError& e) {
        // app.exit prints --help, --version or the error with a hint to run --help. CLI11's own codes
        // (105, 106, 109, ...) would mean nothing to a script, so every error is a usage error.
        return app.exit(e) == 0 ? kExitSuccess : kExitUsage;
    }
}

}  // namespace shadelab::cli
