// version.h — what `--version` prints, fixed at build time.
#pragma once

namespace shadelab::cli {

const char* projectVersion();  // the CMake project VERSION, e.g. "0.1.0"
const char* gitDescribe();     // `git describe --always --dirty --tags` of the source at build time, or "unknown"

}  // namespace shadelab::cli
