// srgb.h — the sRGB transfer curve, in one place.
//
// Contract: the exact piecewise curve of IEC 61966-2-1, never the 2.2 power approximation.
//   encode: linear <= 0.0031308 ? 12.92 linear : 1.055 linear^(1/2.4) - 0.055
//   decode: encoded <= 0.04045 ? encoded / 12.92 : ((encoded + 0.055) / 1.055)^2.4
// Values are in [0, 1]; inputs outside it are passed through the same formulas (callers clamp first
// where they need to). Each overload computes in its own precision, so float callers (display values,
// texture decoding for the GPU) and double callers (file encoders, the reference) get the same
// results they always did.
#pragma once

#include <algorithm>
#include <cmath>

namespace shadelab {

inline double srgbEncode(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}
inline float srgbEncode(float linear) {
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

inline double srgbDecode(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}
inline float srgbDecode(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

// An 8-bit level of a linear value: clamped to [0, 1] (NaN and below-range values give 0), encoded
// with the sRGB curve when `srgb`, then rounded half up (0.5 -> 128 linear, 188 sRGB).
inline unsigned char byteFromLinear(double linear, bool srgb) {
    double v = linear > 0.0 ? std::min(linear, 1.0) : 0.0;
    if (srgb) v = srgbEncode(v);
    return static_cast<unsigned char>(std::floor(v * 255.0 + 0.5));
}

}  // namespace shadelab
