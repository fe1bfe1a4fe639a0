// file_writer.h — the one way shadelab writes a file: images, presets, CSV, exports, the explorer's
// own settings. It behaves like the tools users already trust (cp, the shell's `>`, editors that save
// atomically), decided by what the path names when the write starts:
//
//   a new path or a regular file  write "<name>.tmp-XXXXXX" in the same folder, fsync it, rename it
//                                 over the target, then fsync the folder. An existing file keeps its
//                                 permission bits. On any failure the temporary file is removed and
//                                 the old file is left byte for byte as it was.
//   a symlink (or a chain)        the same, beside the file the link finally points to; the link stays.
//   a FIFO, a character device,   written in place, streaming, like `>`: never replaced, unlinked or
//   a socket                      renamed. /dev/null works; /dev/full fails with ENOSPC.
//   a directory                   refused.
//   "-"                           standard output (for pipes).
//
// Every failure throws WriteError, whose message names the path and the OS's reason (strerror), e.g.
// `cannot write /dev/full: No space left on device`. Short writes (EFBIG under RLIMIT_FSIZE, ENOSPC,
// EIO, EPIPE) are errors like any other. So that they come back as errors instead of killing the
// process, the first writer created sets SIGPIPE and SIGXFSZ to be ignored for the whole process
// (shadelab's executables never rely on either signal).
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace shadelab {

// what() is "cannot write <path>: <reason>"; reason() is the part after the path, for callers that
// name the path in words of their own ("cannot save preset <path>: <reason>").
class WriteError : public std::runtime_error {
public:
    WriteError(const std::string& path, const std::string& reason)
        : std::runtime_error("cannot write " + path + ": " + reason), reason_(reason) {}
    const std::string& reason() const { return reason_; }

private:
    std::string reason_;
};

// The path that means standard output on every command line ("-o -").
inline constexpr std::string_view kStdoutPath = "-";
bool isStdoutPath(const std::filesystem::path& path);
// True for "-" and for a path that names (through any links) a FIFO, character device or socket:
// what the writer streams into instead of replacing.
bool isStreamPath(const std::filesystem::path& path);

// Refuses, before any work starts, a path that a write would certainly fail on: a directory, a
// missing folder, a folder where no file can be created (no permission, a read-only file system,
// /proc), a FIFO or device without write permission. It creates and removes a probe file in the
// target's folder, so the answer is the OS's own. Throws WriteError naming the path and the reason;
// a pass is not a promise (the disk can still fill up), which is why writes check every step too.
void checkWritable(const std::filesystem::path& path);

// Streams one file. Bytes go to the temporary file (or straight into a FIFO, device or stdout);
// commit() makes them the file's contents. A FileWriter destroyed without commit() (an exception
// thrown in between, say) removes its temporary file and leaves the target as it was; a stream has
// already received what was written.
class FileWriter {
public:
    explicit FileWriter(const std::filesystem::path& path);  // throws WriteError
    FileWriter(FileWriter&&) noexcept;
    FileWriter& operator=(FileWriter&&) noexcept;
    FileWriter(const FileWriter&) = delete;
    FileWriter& operator=(const FileWriter&) = delete;
    ~FileWriter();

    void write(const void* data, std::size_t size);  // throws WriteError
    void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
    void commit();                                  // throws WriteError; at most once

    // The path the user named, and the file the bytes end up in (the link's target for a symlink).
    const std::filesystem::path& path() const;
    const std::filesystem::path& destination() const;
    bool isStream() const;  // FIFO, device, socket or stdout: no temporary file, no rename

private:
    struct State;
    std::unique_ptr<State> state_;
};

// For outputs that must never replace anything (the explorer's headless render, screenshots): creates
// the first free "<stem>-001<extension>", "<stem>-002<extension>", ... in `folder` (O_EXCL, so two
// processes never get the same name) as an empty file, and returns its path. A write through
// FileWriter then replaces that empty placeholder. Throws WriteError after 999 taken names or when
// the folder cannot take a new file.
std::filesystem::path claimNumberedFile(const std::filesystem::path& folder, const std::string& stem,
                                        const std::string& extension);

// The whole file in one call: FileWriter, write, commit.
void writeFile(const std::filesystem::path& path, std::string_view bytes);

// For messages: "standard output" for "-", else the path as given.
std::string describePath(const std::filesystem::path& path);

}  // namespace shadelab
