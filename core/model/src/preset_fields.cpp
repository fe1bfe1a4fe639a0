// preset_fields.cpp — message formatting and the typed field readers shared by the preset reader.
#include "preset_fields.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace shadelab::preset_detail {
namespace {

// The first `max_bytes` of `text`, without a UTF-8 sequence cut in half (the cut one is dropped).
std::string cutAtUtf8Boundary(std::string_view text, std::size_t max_bytes) {
    if (text.size() <= max_bytes) return std::string(text);
    std::size_t end = max_bytes;
    // Back up over continuation bytes (10xxxxxx) to the lead byte of the sequence that was cut.
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
    return std::string(text.substr(0, end));
}

// Stops early once `out` is long enough, so a huge or deeply nested value costs little (and the
// recursion depth stays bounded by what fits in kMaxQuotedChars).
void describeInto(const Json& value, std::string& out) {
    if (out.size() > kMaxQuotedChars) return;
    switch (value.type()) {
        case Json::value_t::array: {
            out += '[';
            bool first = true;
            for (const auto& element : value) {
                if (out.size() > kMaxQuotedChars) return;
                if (!first) out += ", ";
                first = false;
                describeInto(element, out);
            }
            out += ']';
            return;
        }
        case Json::value_t::object: {
            out += '{';
            bool first = true;
            for (const auto& [key, element] : value.items()) {
                if (out.size() > kMaxQuotedChars) return;
                if (!first) out += ", ";
                first = false;
                out += Json(key).dump();
                out += ": ";
                describeInto(element, out);
            }
            out += '}';
            return;
        }
        case Json::value_t::number_float: out += formatRoundTrip(value.get<double>()); return;
        default: out += value.dump(); return;  // integers, strings (quoted, escaped), bools, null
    }
}

}  // namespace

// A JSON value as a message quotes it: "[1, 0]", "\"smooth\"", "-3". Long values are shortened.
std::string describe(const Json& value) {
    std::string out;
    describeInto(value, out);
    if (out.size() > kMaxQuotedChars) {
        out = cutAtUtf8Boundary(out, kMaxQuotedChars) + "…";
    }
    return out;
}

std::string shortenedKey(std::string_view key) {
    return key.size() <= kMaxQuotedKeyChars ? std::string(key) : cutAtUtf8Boundary(key, kMaxQuotedKeyChars) + "…";
}

std::string joinPath(const std::string& parent, std::string_view key) {
    return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}



std::string osError(int error_number) { return std::generic_category().message(error_number); }

void ObjectReader::warnAboutUnknownKeys() {
    for (const auto& [key, value] : object_.items()) {
        if (known_.count(key) != 0) continue;
        std::string warning = pathOf(shortenedKey(key)) + ": unknown key (ignored)";
        const std::string* closest = nullptr;
        std::size_t best = 3;  // suggest only near misses (typos), not unrelated keys
        // Typos of known keys are short; a long key is compared with none (keeps the cost linear).
        for (const auto& candidate : known_) {
            if (key.size() > kMaxQuotedKeyChars) break;
            const std::size_t distance = editDistance(key, candidate);
            if (distance < best) {
                best = distance;
                closest = &candidate;
            }
        }
        if (closest != nullptr) warning += "; did you mean \"" + *closest + "\"?";
        context_.warnings.push_back(std::move(warning));
    }
}


double readNumber(const Json& value, const std::string& path) {
    if (!value.is_number()) fail(path, "expected a number, got " + describe(value));
    const double number = value.get<double>();
    failIf(path, checkNumber(number));
    return number;
}

// A JSON integer as int64, or nothing when it does not fit (nlohmann stores non-negative integers as
// uint64, so 2^63 and above would wrap if read as signed).
std::optional<std::int64_t> integerValue(const Json& value) {
    if (value.is_number_unsigned()) {
        const std::uint64_t u = value.get<std::uint64_t>();
        if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return std::nullopt;
        return static_cast<std::int64_t>(u);
    }
    if (value.is_number_integer()) return value.get<std::int64_t>();
    return std::nullopt;
}

bool readBool(const Json& value, const std::string& path) {
    if (!value.is_boolean()) fail(path, "expected true or false, got " + describe(value));
    return value.get<bool>();
}

std::string readString(const Json& value, const std::string& path) {
    if (!value.is_string()) fail(path, "expected a string, got " + describe(value));
    return value.get<std::string>();
}

Vec3 readVec3(const Json& value, const std::string& path) {
    const bool shape_ok = value.is_array() && value.size() == 3 &&
                          std::all_of(value.begin(), value.end(), [](const Json& e) { return e.is_number(); });
    if (!shape_ok) fail(path, "expected an array of 3 numbers, got " + describe(value));
    const Vec3 v{value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
    failIf(path, checkPosition(v));
    return v;
}

Vec3 readColour(const Json& value, const std::string& path) {
    const Vec3 c = readVec3(value, path);
    failIf(path, checkColor(c));
    return c;
}

Vec3 readDirection(const Json& value, const std::string& path) {
    const Vec3 d = readVec3(value, path);
    failIf(path, checkDirection(d));
    return d;
}

void optionalNumber(ObjectReader& object, std::string_view key, double& field) {
    if (const Json* v = object.find(key)) field = readNumber(*v, object.pathOf(key));
}
void optionalBool(ObjectReader& object, std::string_view key, bool& field) {
    if (const Json* v = object.find(key)) field = readBool(*v, object.pathOf(key));
}
void optionalColour(ObjectReader& object, std::string_view key, Vec3& field) {
    if (const Json* v = object.find(key)) field = readColour(*v, object.pathOf(key));
}
void optionalVec3(ObjectReader& object, std::string_view key, Vec3& field) {
    if (const Json* v = object.find(key)) field = readVec3(*v, object.pathOf(key));
}

}  // namespace shadelab::preset_detail

namespace shadelab {

std::string withoutExceptionTag(const char* what) {
    std::string text = what;
    if (!text.empty() && text.front() == '[') {
        const std::size_t close = text.find("] ");
        if (close != std::string::npos) text.erase(0, close + 2);
    }
    return text;
}

}  // namespace shadelab
