// name_table.h — the one table of an enum's names in presets and on the command line, and its two
// look-ups. Private to shadelab_model: callers use the toString/parse overloads in scene.h and
// texture_map.h.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <utility>

namespace shadelab::detail {

template <typename Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, const char*>, N>;

// The name of `value`, or "?" for a value the table does not list (a corrupt enum; never a preset's).
template <typename Enum, std::size_t N>
const char* nameOf(const NameTable<Enum, N>& table, Enum value) {
    for (const auto& [e, name] : table)
        if (e == value) return name;
    return "?";
}

// Sets `out` and returns true when `name` is in the table (exact, case-sensitive match); else leaves
// `out` alone and returns false, so the caller can name the field and the choices in its error.
template <typename Enum, std::size_t N>
bool valueOf(const NameTable<Enum, N>& table, const std::string& name, Enum& out) {
    for (const auto& [e, n] : table) {
        if (name == n) {
            out = e;
            return true;
        }
    }
    return false;
}

}  // namespace shadelab::detail
