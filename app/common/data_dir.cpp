#include "common/data_dir.h"

#include <algorithm>
#include <system_error>

namespace shadelab::app {

namespace fs = std::filesystem;

namespace {

// Absolute, with symlinks resolved as far as the path exists (the build directory of an installed
// binary usually no longer does).
fs::path normalised(const fs::path& p) {
    std::error_code ec;
    fs::path absolute = fs::absolute(p, ec);
    if (ec) absolute = p;
    const fs::path resolved = fs::weakly_canonical(absolute, ec);
    return (ec ? absolute.lexically_normal() : resolved);
}

// Whether `inner` is `outer` or lies below it, compared by whole path components.
bool isInside(const fs::path& inner, const fs::path& outer) {
    auto o = outer.begin();
    auto i = inner.begin();
    for (; o != outer.end(); ++o, ++i) {
        if (o->empty()) continue;  // a trailing separator
        if (i == inner.end() || *i != *o) return false;
    }
    return true;
}

}  // namespace

DataLayout resolveDataLayout(const fs::path& exe_dir, const fs::path& build_dir, const fs::path& source_dir) {
    DataLayout layout;
    const fs::path exe = normalised(exe_dir);
    if (!build_dir.empty() && !source_dir.empty() && isInside(exe, normalised(build_dir))) {
        const fs::path source = normalised(source_dir);
        layout.examples = source / "examples";
        layout.shaders = source / "shaders";
        layout.build_tree = true;
        return layout;
    }
    const fs::path share = (exe.parent_path() / "share" / "shadelab").lexically_normal();
    layout.examples = share / "examples";
    layout.shaders = share / "shaders";
    return layout;
}

const DataLayout& dataLayout() {
    static const DataLayout layout = [] {
        std::error_code ec;
        const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
        // No /proc: nothing says where the executable lies, so trust the prefix it was built for.
        const fs::path exe_dir = ec ? fs::path(SHADELAB_INSTALL_PREFIX) / "bin" : exe.parent_path();
        return resolveDataLayout(exe_dir, SHADELAB_BUILD_DIR, SHADELAB_SOURCE_DIR);
    }();
    return layout;
}

fs::path examplesDir() { return dataLayout().examples; }
fs::path shaderSourceDir() { return dataLayout().shaders; }

}  // namespace shadelab::app
