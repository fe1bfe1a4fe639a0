#include "file_reader.h"

#include <cerrno>
#include <fstream>
#include <system_error>

namespace shadelab::detail {

FileBytes readWholeFile(const std::filesystem::path& path, const FileLimits& limits) {
    FileBytes out;
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) {
        out.problem = "file not found";
        return out;
    }
    if (!std::filesystem::is_regular_file(status)) {
        out.problem = "not a regular file";
        return out;
    }
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) {
        out.problem = "cannot read the file size (" + ec.message() + ")";
        return out;
    }
    if (size > limits.max_bytes) {
        out.problem = "file is " + std::to_string(size) + " bytes, over the limit of " +
                      std::to_string(limits.max_bytes) + " bytes" + (limits.kind.empty() ? "" : " for " + limits.kind);
        return out;
    }
    if (size == 0 && !limits.allow_empty) {
        out.problem = "file is empty";
        return out;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        // errno still holds the open's reason: nothing between the failed open and this line sets it.
        out.problem = "cannot open the file for reading (" + std::generic_category().message(errno) + ")";
        return out;
    }
    out.text.resize(static_cast<std::size_t>(size));
    in.read(out.text.data(), static_cast<std::streamsize>(size));
    if (static_cast<std::uintmax_t>(in.gcount()) != size) {
        out.text.clear();
        out.problem = "could not read the whole file";
    }
    return out;
}

}  // namespace shadelab::detail
