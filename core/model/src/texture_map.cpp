// texture_map.cpp — the names of the wrap and filter modes.
#include "shadelab/texture_map.h"

#include <array>
#include <utility>

namespace shadelab {
namespace {

constexpr std::array<std::pair<Wrap, const char*>, 3> kWrapNames{
    {{Wrap::Repeat, "repeat"}, {Wrap::Clamp, "clamp"}, {Wrap::Mirror, "mirror"}}};
constexpr std::array<std::pair<Filter, const char*>, 3> kFilterNames{
    {{Filter::Nearest, "nearest"}, {Filter::Linear, "linear"}, {Filter::Trilinear, "trilinear"}}};

template <typename Enum, std::size_t N>
const char* nameOf(const std::array<std::pair<Enum, const char*>, N>& table, Enum value) {
    for (const auto& [e, name] : table)
        if (e == value) return name;
    return "?";
}

template <typename Enum, std::size_t N>
bool valueOf(const std::array<std::pair<Enum, const char*>, N>& table, const std::string& name, Enum& out) {
    for (const auto& [e, n] : table) {
        if (name == n) {
            out = e;
            return true;
        }
    }
    return false;
}

}  // namespace

const char* toString(Wrap v) { return nameOf(kWrapNames, v); }
const char* toString(Filter v) { return nameOf(kFilterNames, v); }
bool parse(const std::string& name, Wrap& out) { return valueOf(kWrapNames, name, out); }
bool parse(const std::string& name, Filter& out) { return valueOf(kFilterNames, name, out); }

}  // namespace shadelab
