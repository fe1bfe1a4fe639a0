// file_reader.h — the one reader of a whole file into memory, for the decoders that take bytes (images,
// textures). Private to shadelab_model.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <string>

namespace shadelab::detail {

// What readWholeFile gives back: the bytes, or an empty `problem` on success. A problem is a short
// lower-case reason without the file name ("file not found", "not a regular file", "file is empty",
// "cannot open the file for reading (Permission denied)"), so each caller names the file and field in
// its own error type.
// The bytes are held in a std::string because tinyobjloader parses a std::string; decoders that take
// unsigned char read bytes() instead.
struct FileBytes {
    std::string text;
    std::string problem;
    std::span<const unsigned char> bytes() const {
        return {reinterpret_cast<const unsigned char*>(text.data()), text.size()};
    }
};

// What a reader accepts. `kind` names the files in the over-the-limit reason ("... over the limit of
// 268435456 bytes for textures"); empty leaves it out.
struct FileLimits {
    std::uintmax_t max_bytes = std::numeric_limits<std::uintmax_t>::max();
    bool allow_empty = true;
    std::string kind;
};

// Reads the regular file at `path` whole. The size is checked before anything is read, so a huge file
// costs no memory.
FileBytes readWholeFile(const std::filesystem::path& path, const FileLimits& limits = {});

}  // namespace shadelab::detail
