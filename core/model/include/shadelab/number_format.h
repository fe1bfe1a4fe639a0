// number_format.h — numbers as text that reads back as the same double.
//
// Contract: formatRoundTrip gives the shortest decimal text that parses back to exactly `value`
// (std::to_chars), e.g. 0.1 -> "0.1", 51.2 -> "51.2", 1e-300 -> "1e-300", 2 -> "2"; NaN and the
// infinities come out as "nan", "inf" and "-inf". Presets' error messages quote numbers this way, so a
// message shows exactly what was read, and the code export writes literals from it.
// formatShort gives display text that only has to be short: `significant` digits as printf's %g
// writes them (51.2 -> "51.2", 1/3 -> "0.333333", 1e10 -> "1e+10", NaN -> "nan"), for validity
// messages about an edit, legends and labels.
#pragma once

#include "shadelab/std_compat.h"

#include <glm/vec3.hpp>

#include <array>
#include <charconv>
#include <cstdio>
#include <string>

namespace shadelab {

inline std::string formatRoundTrip(double value) {
    std::array<char, 64> buffer{};
    return std::string(buffer.data(), std_compat::toChars(buffer.data(), buffer.data() + buffer.size(), value));
}

inline std::string formatShort(double value, int significant = 6) {
    std::array<char, 64> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "%.*g", significant, value);
    return buffer.data();
}

// "[x, y, z]", each component as formatRoundTrip writes it.
inline std::string formatRoundTrip(const glm::dvec3& v) {
    return "[" + formatRoundTrip(v.x) + ", " + formatRoundTrip(v.y) + ", " + formatRoundTrip(v.z) + "]";
}

}  // namespace shadelab
