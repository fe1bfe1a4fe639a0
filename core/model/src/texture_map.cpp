// texture_map.cpp — the names of the wrap and filter modes, and the default filter (texture_map.h).
#include "shadelab/texture_map.h"

#include "name_table.h"

#include <algorithm>
#include <cctype>

namespace shadelab {
namespace {

constexpr detail::NameTable<Wrap, 3> kWrapNames{
    {{Wrap::Repeat, "repeat"}, {Wrap::Clamp, "clamp"}, {Wrap::Mirror, "mirror"}}};
constexpr detail::NameTable<Filter, 3> kFilterNames{
    {{Filter::Nearest, "nearest"}, {Filter::Linear, "linear"}, {Filter::Trilinear, "trilinear"}}};

}  // namespace

const char* toString(Wrap v) { return detail::nameOf(kWrapNames, v); }
const char* toString(Filter v) { return detail::nameOf(kFilterNames, v); }
bool parse(const std::string& name, Wrap& out) { return detail::valueOf(kWrapNames, name, out); }
bool parse(const std::string& name, Filter& out) { return detail::valueOf(kFilterNames, name, out); }

bool isSoftwareRasterizer(std::string_view gl_renderer) {
    std::string lower(gl_renderer);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const char* name : {"llvmpipe", "softpipe", "swiftshader"})
        if (lower.find(name) != std::string::npos) return true;
    return false;
}

Filter defaultFilter(bool software_rasterizer) { return software_rasterizer ? Filter::Linear : Filter::Trilinear; }

std::string defaultFilterText(std::string_view gl_renderer) {
    const bool software = isSoftwareRasterizer(gl_renderer);
    return std::string(toString(defaultFilter(software))) + (software ? " (software rasteriser)" : "");
}

}  // namespace shadelab
