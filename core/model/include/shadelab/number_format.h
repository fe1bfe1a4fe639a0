// number_format.h — numbers as text that reads back as the same double.
//
// Contract: formatRoundTrip gives the shortest decimal text that parses back to exactly `value`
// (std::to_chars), e.g. 0.1 -> "0.1", 51.2 -> "51.2", 1e-300 -> "1e-300", 2 -> "2"; NaN and the
// infinities come out as "nan", "inf" and "-inf". Presets' error messages quote numbers this way, so a
// message shows exactly what was read, and the code export writes literals from it. Display text that
// only has to be short (panel labels, %g) does not belong here.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <charconv>
#include <string>

namespace shadelab {

inline std::string formatRoundTrip(double value) {
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

// "[x, y, z]", each component as formatRoundTrip writes it.
inline std::string formatRoundTrip(const glm::dvec3& v) {
    return "[" + formatRoundTrip(v.x) + ", " + formatRoundTrip(v.y) + ", " + formatRoundTrip(v.z) + "]";
}

}  // namespace shadelab
