// link_payload.cpp — a link's payload: the format letter, base64url, the LEB128 lengths and the zlib
// stream (scene_link.h). Pure bytes: no file, no JSON.
//
// stb (libstb-dev) compresses and inflates. stb_image does not check the zlib stream's Adler-32, and
// reads zeros past the end of a cut stream, so the lengths and the checksum are checked here.
#include "shadelab/scene_link.h"

#include <stb_image.h>

// libstb.so exports stbi_zlib_compress, but stb_image_write.h declares it only in its implementation part.
extern "C" unsigned char* stbi_zlib_compress(unsigned char* data, int data_len, int* out_len, int quality);

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace shadelab {
namespace {

using Bytes = std::vector<unsigned char>;

// The alphabet as a table: the value of each byte, or -1.
constexpr std::array<int, 256> kValues = [] {
    std::array<int, 256> values{};
    values.fill(-1);
    for (std::size_t i = 0; i < kLinkAlphabet.size(); ++i) values[static_cast<unsigned char>(kLinkAlphabet[i])] = static_cast<int>(i);
    return values;
}();

[[noreturn]] void fail(const std::string& problem) { throw LinkError("scene=: " + problem); }

std::string describeChar(char c) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte > 0x20 && byte < 0x7f) return std::string("'") + c + "'";
    if (c == ' ') return "a space";
    char text[16];
    std::snprintf(text, sizeof text, "byte 0x%02X", byte);
    return text;
}

// `text` is the payload after its format letter; positions in messages count the letter as 1.
Bytes fromBase64url(std::string_view text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (kValues[static_cast<unsigned char>(c)] >= 0) continue;
        const std::string where = describeChar(c) + " at position " + std::to_string(i + 2) + " of the scene data";
        if (c == '+' || c == '/') {
            fail(where + " belongs to standard base64; a link is base64url, which writes '-' and '_' in place of "
                         "'+' and '/' (standard base64 is refused)");
        }
        if (c == '=') fail(where + " is base64 padding; a link carries none (was text added after it?)");
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
            fail(where + ": a link holds no whitespace (was it broken across lines?)");
        }
        fail(where + " is not base64url (A-Z, a-z, 0-9, '-' and '_')");
    }
    if (text.size() % 4 == 1) {
        fail(std::to_string(text.size()) + " characters after the format letter is not a possible base64url length "
             "(4 per 3 bytes, the last group 2 or 3): characters are missing or extra, so the link is cut or was changed");
    }
    Bytes out;
    out.reserve(text.size() * 3 / 4);
    std::uint32_t bits = 0;
    int count = 0;
    for (const char c : text) {
        bits = (bits << 6) | static_cast<std::uint32_t>(kValues[static_cast<unsigned char>(c)]);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out.push_back(static_cast<unsigned char>((bits >> count) & 0xff));
        }
    }
    return out;
}

void appendLength(Bytes& out, std::size_t value) {
    do {
        const auto low = static_cast<unsigned char>(value & 0x7f);
        value >>= 7;
        out.push_back(value != 0 ? static_cast<unsigned char>(low | 0x80) : low);
    } while (value != 0);
}

// Reads one LEB128 length at `at`; `what` names it in messages. Refuses a value over `limit` as soon as
// it is known, and a length of more than 5 bytes (over 2^35) at once.
std::size_t readLength(const Bytes& bytes, std::size_t& at, const char* what, std::size_t limit) {
    std::uint64_t value = 0;
    for (int shift = 0; shift <= 28; shift += 7) {
        if (at >= bytes.size()) fail(std::string("the link is cut: its data ends inside ") + what);
        const unsigned char byte = bytes[at++];
        value |= std::uint64_t{byte & 0x7fu} << shift;
        if ((byte & 0x80) == 0) {
            if (value > limit) {
                fail(std::string(what) + " is " + std::to_string(value) + " bytes, over the limit of " +
                     std::to_string(limit) + " bytes");
            }
            return static_cast<std::size_t>(value);
        }
    }
    fail(std::string(what) + " is not a length (more than 5 bytes long): the data is damaged or forged");
}

// The data after the header: exactly `length` bytes must follow it.
void checkDataLength(const Bytes& bytes, std::size_t header, std::size_t length) {
    const std::size_t held = bytes.size() - header;
    if (held < length) {
        fail("the link is cut: it holds " + std::to_string(held) + " of the " + std::to_string(length) +
             " bytes of data its header declares");
    }
    if (held > length) {
        fail("the link holds " + std::to_string(held - length) + " bytes more than the " + std::to_string(length) +
             " its header declares: it was pasted twice, or text follows it");
    }
}

std::uint32_t adler32(const std::string& data) {
    std::uint32_t a = 1, b = 0;
    for (const char c : data) {
        a = (a + static_cast<unsigned char>(c)) % 65521u;
        b = (b + a) % 65521u;
    }
    return (b << 16) | a;
}

std::string inflate(const Bytes& bytes, std::size_t at, std::size_t stream_length, std::size_t json_length) {
    if (stream_length < 6) fail("the deflated data is " + std::to_string(stream_length) + " bytes, too short for a zlib stream");
    // Exactly the declared size: stb refuses to write past it ("output buffer limit").
    std::string json(json_length, '\0');
    const int written = stbi_zlib_decode_buffer(json.data(), static_cast<int>(json_length),
                                                reinterpret_cast<const char*>(bytes.data() + at), static_cast<int>(stream_length));
    if (written < 0) {
        const char* reason = stbi_failure_reason();
        const std::string why = reason != nullptr ? reason : "no reason given";
        if (why == "output buffer limit") {
            fail("the deflated data inflates to more than the " + std::to_string(json_length) +
                 " bytes of JSON its header declares: the data is damaged or forged");
        }
        fail("the deflated data is damaged: stb_image cannot inflate it (" + why + ")");
    }
    if (static_cast<std::size_t>(written) != json_length) {
        fail("the deflated data inflates to " + std::to_string(written) + " bytes of JSON, but its header declares " +
             std::to_string(json_length));
    }
    const unsigned char* tail = bytes.data() + at + stream_length - 4;
    const std::uint32_t stored = (std::uint32_t{tail[0]} << 24) | (std::uint32_t{tail[1]} << 16) |
                                 (std::uint32_t{tail[2]} << 8) | tail[3];
    if (stored != adler32(json)) fail("the deflated data's Adler-32 checksum does not match what it inflates to: the data is damaged");
    return json;
}

}  // namespace

std::string encodeBase64url(std::string_view bytes) {
    const auto at = [&](std::size_t i) { return std::uint32_t{static_cast<unsigned char>(bytes[i])}; };
    std::string out;
    out.reserve((bytes.size() * 4 + 2) / 3);
    std::size_t i = 0;
    for (; i + 3 <= bytes.size(); i += 3) {
        const std::uint32_t v = (at(i) << 16) | (at(i + 1) << 8) | at(i + 2);
        for (int shift = 18; shift >= 0; shift -= 6) out += kLinkAlphabet[(v >> shift) & 63];
    }
    const std::size_t rest = bytes.size() - i;
    if (rest > 0) {
        const std::uint32_t v = (at(i) << 16) | (rest == 2 ? at(i + 1) << 8 : 0u);
        out += kLinkAlphabet[(v >> 18) & 63];
        out += kLinkAlphabet[(v >> 12) & 63];
        if (rest == 2) out += kLinkAlphabet[(v >> 6) & 63];
    }
    return out;
}

std::string zlibStream(std::string_view bytes) {
    int length = 0;
    // stbi_zlib_compress takes a mutable pointer but only reads the data.
    unsigned char* data = const_cast<unsigned char*>(reinterpret_cast<const unsigned char*>(bytes.data()));
    const std::unique_ptr<unsigned char, void (*)(void*)> stream(
        stbi_zlib_compress(data, static_cast<int>(bytes.size()), &length, kLinkDeflateQuality), &std::free);
    if (!stream) throw LinkError("cannot deflate the scene's JSON (out of memory)");
    return std::string(reinterpret_cast<const char*>(stream.get()), static_cast<std::size_t>(length));
}

std::string encodeScenePayload(const std::string& json) {
    if (json.size() > kMaxLinkJsonBytes) {
        throw LinkError("the scene's JSON is " + std::to_string(json.size()) + " bytes, over a link's limit of " +
                        std::to_string(kMaxLinkJsonBytes) + " bytes");
    }
    Bytes raw;
    appendLength(raw, json.size());
    raw.insert(raw.end(), json.begin(), json.end());
    std::string payload = kRawJsonFormat + encodeBase64url(std::string_view(reinterpret_cast<const char*>(raw.data()), raw.size()));
    const std::string stream = zlibStream(json);
    Bytes header;
    appendLength(header, stream.size());
    appendLength(header, json.size());
    const std::string deflated =
        kDeflatedJsonFormat + encodeBase64url(std::string(header.begin(), header.end()) + stream);
    return deflated.size() < payload.size() ? deflated : payload;
}

std::string decodeScenePayload(std::string_view payload) {
    if (payload.size() > kMaxLinkChars) {
        fail("the scene data is " + std::to_string(payload.size()) + " characters, over the limit of " +
             std::to_string(kMaxLinkChars));
    }
    if (payload.empty()) fail("no scene data after \"scene=\"");
    const char format = payload.front();
    if (format != kRawJsonFormat && format != kDeflatedJsonFormat) {
        fail("unknown format " + describeChar(format) + " at position 1 (a link's scene data starts with '" +
             std::string(1, kRawJsonFormat) + "' for JSON or '" + std::string(1, kDeflatedJsonFormat) +
             "' for deflated JSON)");
    }
    if (payload.size() == 1) fail("the scene data ends after its format letter '" + std::string(1, format) + "'");
    const Bytes bytes = fromBase64url(payload.substr(1));
    std::size_t at = 0;
    if (format == kRawJsonFormat) {
        const std::size_t length = readLength(bytes, at, "the JSON's length", kMaxLinkJsonBytes);
        checkDataLength(bytes, at, length);
        return std::string(bytes.begin() + static_cast<std::ptrdiff_t>(at), bytes.end());
    }
    // The stream cannot be longer than the text it came in; the JSON is limited on its own.
    const std::size_t stream_length = readLength(bytes, at, "the deflated data's length", kMaxLinkChars);
    const std::size_t json_length = readLength(bytes, at, "the JSON's length", kMaxLinkJsonBytes);
    checkDataLength(bytes, at, stream_length);
    return inflate(bytes, at, stream_length, json_length);
}

}  // namespace shadelab
