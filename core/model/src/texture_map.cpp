// texture_map.cpp — the names of the wrap and filter modes.
#include "shadelab/texture_map.h"

#include "name_table.h"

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

}  // namespace shadelab
