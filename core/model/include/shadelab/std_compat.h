// std_compat.h — the one home of the C++20 library features that the web build's standard library
// (the libc++ of Debian's Emscripten 3.1.6) lacks: std::bit_cast, and std::from_chars and
// std::to_chars for double, and std::jthread.
// Where the library has them (every desktop build), these are the standard functions themselves.
#pragma once

#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>
#include <thread>
#include <type_traits>
#include <utility>

namespace shadelab::std_compat {

template <class To, class From>
To bitCast(const From& from) {
    static_assert(sizeof(To) == sizeof(From) && std::is_trivially_copyable_v<From> && std::is_trivially_copyable_v<To>);
#if defined(__cpp_lib_bit_cast)
    return std::bit_cast<To>(from);
#else
    To to;
    std::memcpy(&to, &from, sizeof(To));
    return to;
#endif
}

// std::from_chars(first, last, value) for a double in the general format.
inline std::from_chars_result fromChars(const char* first, const char* last, double& value) {
#if defined(__cpp_lib_to_chars)
    return std::from_chars(first, last, value);
#else
    // strtod on a NUL-terminated copy, refusing what from_chars refuses and strtod takes: leading
    // white space, a '+' and hexadecimal.
    const std::string text(first, last);
    const std::size_t digits = !text.empty() && text[0] == '-' ? 1 : 0;
    if (text.empty() || text[0] == '+' || std::isspace(static_cast<unsigned char>(text[0])) ||
        text.compare(digits, 2, "0x") == 0 || text.compare(digits, 2, "0X") == 0)
        return {first, std::errc::invalid_argument};
    errno = 0;
    char* end = nullptr;
    const double parsed = std::strtod(text.c_str(), &end);
    if (end == text.c_str()) return {first, std::errc::invalid_argument};
    const char* stop = first + (end - text.c_str());
    if (errno == ERANGE) return {stop, std::errc::result_out_of_range};
    value = parsed;
    return {stop, std::errc()};
#endif
}

// The shortest text that reads back as exactly `value`: std::to_chars(first, last, value).ptr. Where
// the library lacks it, the fewest %g digits that read back exactly (the same digits; %g may pick
// the exponent form where to_chars picks the plain one, "1e+02" for 100).
inline char* toChars(char* first, char* last, double value) {
#if defined(__cpp_lib_to_chars)
    return std::to_chars(first, last, value).ptr;
#else
    int written = 0;
    for (int digits = 1; digits <= 17; ++digits) {
        written = std::snprintf(first, static_cast<std::size_t>(last - first), "%.*g", digits, value);
        if (written < 0 || written >= last - first) return first;
        if (std::strtod(first, nullptr) == value || value != value) break;
    }
    return first + written;
#endif
}

// A thread that joins when it is destroyed: std::jthread, or the same on a std::thread.
#if defined(__cpp_lib_jthread)
using JoiningThread = std::jthread;
#else
class JoiningThread {
public:
    template <class... Args>
    explicit JoiningThread(Args&&... args) : thread_(std::forward<Args>(args)...) {}
    JoiningThread(JoiningThread&&) noexcept = default;
    JoiningThread& operator=(JoiningThread&&) = delete;
    ~JoiningThread() {
        if (thread_.joinable()) thread_.join();
    }

private:
    std::thread thread_;
};
#endif

}  // namespace shadelab::std_compat
