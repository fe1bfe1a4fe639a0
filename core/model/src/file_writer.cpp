// file_writer.cpp — see file_writer.h for the rules; this file says why each step is there.
#include "shadelab/file_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <optional>
#include <system_error>
#include <utility>

namespace shadelab {
namespace fs = std::filesystem;

namespace {

std::string reason(int error_number) { return std::generic_category().message(error_number); }

[[noreturn]] void fail(const fs::path& path, const std::string& what, int error_number) {
    throw WriteError(describePath(path), what + (what.empty() ? "" : ": ") + reason(error_number));
}

[[noreturn]] void refuse(const fs::path& path, const std::string& why) { throw WriteError(describePath(path), why); }

// A short write into a pipe whose reader left, or past RLIMIT_FSIZE, kills the process by default.
// Ignoring both signals turns them into EPIPE and EFBIG, which the writer reports and cleans up after.
void ignoreWriteSignals() {
    static std::once_flag once;
    std::call_once(once, [] {
        std::signal(SIGPIPE, SIG_IGN);
        std::signal(SIGXFSZ, SIG_IGN);
    });
}

fs::path folderOf(const fs::path& path) {
    const fs::path parent = path.parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

// What the write goes into, once symlinks are followed.
struct Resolved {
    fs::path destination;  // the file that ends up holding the bytes
    bool exists = false;
    struct stat info {};
};

// Follows a chain of links by hand (not canonical(): a dangling link must still name its target, and
// a relative link is relative to the link's own folder). Loops are reported as the OS would (ELOOP).
Resolved resolve(const fs::path& path) {
    Resolved out;
    out.destination = path;
    for (int depth = 0; depth < 40; ++depth) {
        struct stat link_info {};
        if (::lstat(out.destination.c_str(), &link_info) != 0) {
            // A new file (possibly a dangling link's target); ENOTDIR: a file where a folder should
            // be, which requireFolder names.
            if (errno == ENOENT || errno == ENOTDIR) return out;
            fail(path, "", errno);
        }
        if (!S_ISLNK(link_info.st_mode)) {
            out.exists = true;
            out.info = link_info;
            return out;
        }
        std::array<char, 4096> buffer{};
        const ssize_t n = ::readlink(out.destination.c_str(), buffer.data(), buffer.size() - 1);
        if (n < 0) fail(path, "cannot read the link " + out.destination.string(), errno);
        const fs::path target(std::string(buffer.data(), static_cast<std::size_t>(n)));
        out.destination = target.is_absolute() ? target : folderOf(out.destination) / target;
    }
    fail(path, "", ELOOP);
}

bool isStreamNode(const struct stat& info) {
    return S_ISFIFO(info.st_mode) || S_ISCHR(info.st_mode) || S_ISSOCK(info.st_mode);
}

void requireFolder(const fs::path& path, const fs::path& destination) {
    const fs::path folder = folderOf(destination);
    struct stat info {};
    if (::stat(folder.c_str(), &info) != 0) {
        if (errno == ENOENT) fail(path, "the folder " + folder.string() + " does not exist", ENOENT);
        fail(path, "cannot reach the folder " + folder.string(), errno);
    }
    if (!S_ISDIR(info.st_mode)) fail(path, folder.string() + " is not a folder", ENOTDIR);
}

// "<name>.tmp-XXXXXX" beside the destination, created with O_EXCL (never an existing file) and mode
// 0666 minus the umask, like any new file. Returns the descriptor; `name` receives the path.
int createTemporary(const fs::path& path, const fs::path& destination, fs::path& name) {
    std::uint64_t seed = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
                         (static_cast<std::uint64_t>(::getpid()) << 32);
    for (int attempt = 0; attempt < 100; ++attempt) {
        seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
        std::array<char, 8> suffix{};
        std::snprintf(suffix.data(), suffix.size(), "%06x", static_cast<unsigned>(seed >> 40) & 0xFFFFFFu);
        name = destination.string() + ".tmp-" + suffix.data();
        const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) return fd;
        if (errno != EEXIST) {
            const int error_number = errno;
            fail(path, "cannot create a file in " + folderOf(destination).string(), error_number);
        }
    }
    fail(path, "no free temporary file name in " + folderOf(destination).string(), EEXIST);
}

}  // namespace

bool isStdoutPath(const fs::path& path) { return path.native() == kStdoutPath; }

bool isStreamPath(const fs::path& path) {
    if (isStdoutPath(path)) return true;
    if (path.empty()) return false;
    try {
        const Resolved target = resolve(path);
        return target.exists && isStreamNode(target.info);
    } catch (const WriteError&) {
        return false;  // a link loop: not a stream; the write itself reports it
    }
}

std::string describePath(const fs::path& path) {
    return isStdoutPath(path) ? std::string("standard output") : path.string();
}

namespace {

// What a write into `path` (not "-") goes into, with everything refused that no write could take:
// an empty path, a folder, a node that is neither a regular file nor a stream, a missing folder.
// The check and the writer share it, so they can never disagree about a path.
struct Target {
    Resolved resolved;
    bool stream = false;  // a FIFO, device or socket: written in place
};

Target classify(const fs::path& path) {
    if (path.empty()) refuse(path, "the path is empty");
    Target target{resolve(path)};
    const Resolved& r = target.resolved;
    if (r.exists && S_ISDIR(r.info.st_mode)) fail(path, "", EISDIR);
    if (r.exists && isStreamNode(r.info)) {
        target.stream = true;
        return target;
    }
    if (r.exists && !S_ISREG(r.info.st_mode)) refuse(path, "it is not a regular file");
    requireFolder(path, r.destination);
    return target;
}

}  // namespace

void checkWritable(const fs::path& path) {
    if (isStdoutPath(path)) return;
    const Target target = classify(path);
    const fs::path& destination = target.resolved.destination;
    if (target.stream) {
        if (::access(destination.c_str(), W_OK) != 0) fail(path, "", errno);
        return;
    }
    // The OS's own answer: create and remove the file the write would create. access() would not do,
    // since it says yes to root on a read-only mount or in /proc.
    fs::path probe;
    const int fd = createTemporary(path, destination, probe);
    ::close(fd);
    ::unlink(probe.c_str());
}

struct FileWriter::State {
    fs::path path;
    fs::path destination;
    fs::path temporary;  // empty for a stream
    int fd = -1;
    bool owns_fd = true;  // false for stdout
    bool stream = false;
    bool committed = false;
    std::optional<mode_t> keep_mode;  // an existing file's permission bits

    ~State() {
        if (fd >= 0 && owns_fd) ::close(fd);
        if (!committed && !temporary.empty()) ::unlink(temporary.c_str());
    }
};

FileWriter::FileWriter(const fs::path& path) : state_(std::make_unique<State>()) {
    ignoreWriteSignals();
    State& s = *state_;
    s.path = path;
    if (isStdoutPath(path)) {
        s.destination = path;
        s.fd = STDOUT_FILENO;
        s.owns_fd = false;
        s.stream = true;
        return;
    }
    const Target target = classify(path);
    s.destination = target.resolved.destination;
    if (target.stream) {
        // Like the shell's `>`: into the node itself. A FIFO blocks here until it has a reader.
        s.stream = true;
        s.fd = ::open(s.destination.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
        if (s.fd < 0) fail(path, "", errno);
        return;
    }
    if (target.resolved.exists) s.keep_mode = target.resolved.info.st_mode & 07777;
    s.fd = createTemporary(path, s.destination, s.temporary);
}

FileWriter::FileWriter(FileWriter&&) noexcept = default;
FileWriter& FileWriter::operator=(FileWriter&&) noexcept = default;
FileWriter::~FileWriter() = default;

void FileWriter::write(const void* data, std::size_t size) {
    State& s = *state_;
    if (s.committed || s.fd < 0) refuse(s.path, "the file was already committed");
    const auto* bytes = static_cast<const unsigned char*>(data);
    std::size_t written = 0;
    while (written < size) {
        const ssize_t n = ::write(s.fd, bytes + written, size - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail(s.path, "", errno);
        }
        if (n == 0) fail(s.path, "", EIO);
        written += static_cast<std::size_t>(n);
    }
}

void FileWriter::commit() {
    State& s = *state_;
    if (s.committed) refuse(s.path, "the file was already committed");
    if (s.stream) {
        // A pipe or device has no temporary file; for a regular file behind stdout (a shell `>`),
        // fsync reports a delayed write error. EINVAL means the node cannot be synced, which is fine.
        if (::fsync(s.fd) != 0 && errno != EINVAL && errno != EROFS) fail(s.path, "", errno);
        if (s.owns_fd) {
            const int fd = std::exchange(s.fd, -1);
            if (::close(fd) != 0) fail(s.path, "", errno);
        }
        s.committed = true;
        return;
    }
    if (s.keep_mode && ::fchmod(s.fd, *s.keep_mode) != 0) fail(s.path, "cannot keep the file's permissions", errno);
    // fsync before rename: otherwise a crash could leave the new name pointing at an empty file.
    if (::fsync(s.fd) != 0) fail(s.path, "", errno);
    const int fd = std::exchange(s.fd, -1);
    if (::close(fd) != 0) fail(s.path, "", errno);
    if (::rename(s.temporary.c_str(), s.destination.c_str()) != 0) {
        fail(s.path, "cannot replace " + s.destination.string(), errno);
    }
    s.committed = true;
    // Make the rename itself durable. A failure is not reported: the new file is already in place,
    // and some file systems cannot sync a folder.
    const int folder = ::open(folderOf(s.destination).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (folder >= 0) {
        ::fsync(folder);
        ::close(folder);
    }
}

const fs::path& FileWriter::path() const { return state_->path; }
const fs::path& FileWriter::destination() const { return state_->destination; }
bool FileWriter::isStream() const { return state_->stream; }

fs::path claimNumberedFile(const fs::path& folder, const std::string& stem, const std::string& extension) {
    const fs::path where = folder.empty() ? fs::path(".") : folder;
    for (int number = 1; number <= 999; ++number) {
        char suffix[8];
        std::snprintf(suffix, sizeof suffix, "-%03d", number);
        const fs::path candidate = where / (stem + suffix + extension);
        const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            return candidate;
        }
        if (errno != EEXIST) fail(candidate, "", errno);
    }
    refuse(where / (stem + "-NNN" + extension), "every number from 001 to 999 is taken");
}

void writeFile(const fs::path& path, std::string_view bytes) {
    FileWriter writer(path);
    writer.write(bytes);
    writer.commit();
}

}  // namespace shadelab
