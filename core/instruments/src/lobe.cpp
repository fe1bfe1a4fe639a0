// lobe.cpp — samples for the explorer's plots. The lighting itself comes from reference.cpp
// (specularPower, energyNormalization, shadeReference), so the plots cannot disagree with it.
#include "shadelab/lobe.h"

#include "shadelab/lighting_models.h"
#include "shadelab/number_format.h"
#include "shadelab/preset.h"
#include "shadelab/reference.h"
#include "shadelab/validity.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace shadelab {
namespace {

double radians(double degrees) { return degrees * (std::numbers::pi / 180.0); }

std::string number(double value) { return formatShort(value); }

// A lobe's exponent follows the scene's one rule for shininess (validity.h).
void requireShininess(const char* what, double shininess) {
    if (const std::string problem = checkShininess(shininess); !problem.empty())
        throw std::invalid_argument(std::string(what) + ": " + problem);
}

void requireCount(int count) {
    if (count < 2 || count > kMaxPlotSamples)
        throw std::invalid_argument("count: the number of samples must be in [2, " + std::to_string(kMaxPlotSamples) +
                                    "], got " + std::to_string(count));
}

void requireAngle(const char* what, double degrees, double lo, double hi, bool lo_open) {
    const bool above_lo = lo_open ? degrees > lo : degrees >= lo;
    if (!std::isfinite(degrees) || !above_lo || degrees > hi)
        throw std::invalid_argument(std::string(what) + ": must be in " + (lo_open ? "(" : "[") + number(lo) + ", " +
                                    number(hi) + "] degrees, got " + number(degrees));
}

double lobe(LightingModel model, double base, double shininess, const Options& options) {
    const double factor = options.energy_normalized ? energyNormalization(model, shininess) : 1.0;
    return specularPower(options.specular_approx, base, shininess) * factor;
}

// Midpoint samples over [0°, 90°]: fine enough that the fit below is stable to ~1e-6 relative.
constexpr int kMismatchSamples = 4096;

constexpr std::array<AttenuationRange, 12> kAttenuationRanges{{
    {7.0, {1.0, 0.7, 1.8}},
    {13.0, {1.0, 0.35, 0.44}},
    {20.0, {1.0, 0.22, 0.20}},
    {32.0, {1.0, 0.14, 0.07}},
    {50.0, {1.0, 0.09, 0.032}},
    {65.0, {1.0, 0.07, 0.017}},
    {100.0, {1.0, 0.045, 0.0075}},
    {160.0, {1.0, 0.027, 0.0028}},
    {200.0, {1.0, 0.022, 0.0019}},
    {325.0, {1.0, 0.014, 0.0007}},
    {600.0, {1.0, 0.007, 0.0002}},
    {3250.0, {1.0, 0.0014, 0.000007}},
}};

}  // namespace

double phongLobe(double angle_deg, double alpha, const Options& options) {
    requireShininess("alpha", alpha);
    requireAngle("angle_deg", angle_deg, 0.0, 180.0, false);
    // specularPower treats a negative base (past 90°) as no highlight.
    return lobe(LightingModel::Phong, std::cos(radians(angle_deg)), alpha, options);
}

double beckmannLobe(double angle_deg, double beta) {
    requireShininess("beta", beta);
    requireAngle("angle_deg", angle_deg, 0.0, 180.0, false);
    const auto distribution = info(LightingModel::CookTorrance).microfacet->distribution;
    const double alpha = beckmannAlphaForBlinnPhong(beta);
    return distribution(std::cos(radians(angle_deg) / 2.0), alpha) / distribution(1.0, alpha);
}

double blinnLobe(double angle_deg, double beta, const Options& options) {
    requireShininess("beta", beta);
    requireAngle("angle_deg", angle_deg, 0.0, 180.0, false);
    // In the plane of incidence h sits halfway between l and v, so it turns half as far as v does.
    return lobe(LightingModel::BlinnPhong, std::cos(radians(angle_deg) / 2.0), beta, options);
}

std::vector<LobeSample> sampleLobes(double alpha, double beta, int count, double max_angle_deg, const Options& options) {
    requireShininess("alpha", alpha);
    requireShininess("beta", beta);
    requireCount(count);
    requireAngle("max_angle_deg", max_angle_deg, 0.0, 180.0, true);
    std::vector<LobeSample> samples;
    samples.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        const double angle = max_angle_deg * i / (count - 1);
        samples.push_back({angle, phongLobe(angle, alpha, options), blinnLobe(angle, beta, options)});
    }
    return samples;
}

std::vector<PolarSample> samplePlaneOfIncidence(const Scene& scene, double incident_deg, int count) {
    requireAngle("incident_deg", incident_deg, 0.0, 90.0, false);
    requireCount(count);
    // The plane of incidence is the x-y plane, n = +y, and the light arrives from the -x side, so
    // the mirror direction leans to +x and a positive outgoing angle is on the mirror side.
    Scene probe = scene;
    Light light;
    light.type = LightType::Directional;
    light.color = Vec3{1.0};
    const double ti = radians(incident_deg);
    const Vec3 to_light{-std::sin(ti), std::cos(ti), 0.0};
    light.direction = -to_light;  // a directional light's direction is the way it travels
    probe.lights = {light};
    probe.options.terms.ambient = false;
    const Vec3 origin{0.0};
    const Vec3 normal{0.0, 1.0, 0.0};

    std::vector<PolarSample> samples;
    samples.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        const double outgoing = -90.0 + 180.0 * i / (count - 1);
        const double to = radians(outgoing);
        // At ±90° the view is grazing: n·v is exactly 0 there (std::cos(pi/2) would leave 6e-17 and
        // let the n·v > 0 gate pass), so the ends show no highlight, as the reference defines it.
        const Vec3 eye{std::sin(to), std::abs(outgoing) == 90.0 ? 0.0 : std::cos(to), 0.0};
        const ShadeResult shaded = shadeReference(probe, origin, normal, eye);
        samples.push_back({outgoing, shaded.diffuse, shaded.specular, shaded.diffuse + shaded.specular});
    }
    return samples;
}

double blinnExponentFromPhong(double alpha) {
    requireShininess("alpha", alpha);
    return kBlinnPerPhongExponent * alpha;
}

double phongExponentFromBlinn(double beta) {
    requireShininess("beta", beta);
    return beta / kBlinnPerPhongExponent;
}

double lobeMismatch(double alpha, double beta) {
    requireShininess("alpha", alpha);
    requireShininess("beta", beta);
    double sum = 0.0;
    for (int i = 0; i < kMismatchSamples; ++i) {
        const double theta = (i + 0.5) * (std::numbers::pi / 2.0) / kMismatchSamples;
        const double difference = std::pow(std::cos(theta), alpha) - std::pow(std::cos(theta / 2.0), beta);
        sum += difference * difference;
    }
    return sum / kMismatchSamples;
}

double fitBlinnExponent(double alpha) {
    if (!std::isfinite(alpha) || !(alpha > 0.0))
        throw std::invalid_argument("alpha: the Phong exponent to fit must be a finite number > 0, got " + number(alpha));
    // The mismatch is unimodal in β on [α, 8α] (the Blinn lobe is wider than Phong's at β = α and
    // narrower at β = 8α), so golden-section search finds its minimum.
    const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;
    double lo = alpha, hi = 8.0 * alpha;
    double x1 = hi - inv_phi * (hi - lo), x2 = lo + inv_phi * (hi - lo);
    double f1 = lobeMismatch(alpha, x1), f2 = lobeMismatch(alpha, x2);
    while (hi - lo > 1e-6 * alpha) {
        if (f1 < f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - inv_phi * (hi - lo);
            f1 = lobeMismatch(alpha, x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + inv_phi * (hi - lo);
            f2 = lobeMismatch(alpha, x2);
        }
    }
    return (lo + hi) / 2.0;
}

std::span<const AttenuationRange> attenuationRangeTable() { return kAttenuationRanges; }

std::optional<std::size_t> findAttenuationRange(const Attenuation& a) {
    for (std::size_t i = 0; i < kAttenuationRanges.size(); ++i)
        if (kAttenuationRanges[i].attenuation == a) return i;
    return std::nullopt;
}

double distanceForFraction(const Attenuation& a, double fraction) {
    if (!std::isfinite(fraction) || !(fraction > 0.0) || fraction > 1.0)
        throw std::invalid_argument("fraction: must be in (0, 1], got " + number(fraction));
    if (const std::string problem = validateAttenuation(a); !problem.empty())
        throw std::invalid_argument("attenuation: " + problem);
    // Solve c d² + b d − k = 0 with k = 1/fraction − a, in the form 2k / (b + sqrt(b² + 4ck)), which
    // stays accurate when c is tiny (no cancellation) and reduces to k/b for c = 0.
    const double k = 1.0 / fraction - a.constant;
    if (k <= 0.0) return 0.0;
    const double denominator = a.linear + std::sqrt(a.linear * a.linear + 4.0 * a.quadratic * k);
    if (!(denominator > 0.0)) return std::numeric_limits<double>::infinity();
    return 2.0 * k / denominator;
}

}  // namespace shadelab
