// false_color.h — the false-colour term views: n·l, the attenuation factor 1/A(d), the spot factor
// and, for a microfacet model, the distribution D and the Fresnel factor F of one light, and the
// normal as a colour, per pixel of a rendered picture. No GL.
//
// How a view is made:
//  1. The GPU renders the pane's surface once (Renderer::renderDebug): for every pixel the
//     camera-relative world position, the world-space normal and the coverage (alpha).
//  2. computeFalseColor evaluates the view's quantity per pixel in double with the reference's own
//     functions (reference.h: attenuationAt, spotFactor under scene.options.convention) and the
//     reference's way of turning vectors into unit directions, so every number shown IS the
//     reference's (the tests compare them with shadeReference's LightTerms exactly).
//  3. A colour map turns the values into a picture (falseColorRgba / falseColorImage), and
//     falseColorLegend describes its labelled scale bar.
// The images of step 1 depend only on what sameSurfaceGeometry compares. When only a light or the
// material changes, the caller keeps them and runs steps 2 and 3 again: no GPU work.
//
// The views are a display mode, not part of the Scene: they are never saved in presets.
//
// Units and ranges (per pixel; "l" is the unit vector from the point to the light, -direction for a
// directional light; "n" the unit normal):
//   NDotL        n·l, signed, in [-1, 1]. Diverging map: > 0 (lit side) from black at 0 through red
//                and orange to pale yellow at 1; < 0 (unlit side) in blues, from a clearly visible
//                blue just below 0 to light blue at -1, so the n·l > 0 gate is a visible edge.
//   Attenuation  1/A(d), A(d) = a + b·d + c·d², d = |light - point| in scene units: the factor the
//                light's contribution is multiplied by (dimensionless, in (0, 1/a]). Sequential map
//                from 0 to the largest value in the picture. Point and spot lights only.
//   Spot         the spot factor in [0, 1] exactly as spotFactor defines it under the scene's
//                convention (hard cone, soft edge, LearnOpenGL ramp). Sequential map 0 .. 1. Spot
//                lights only.
//   Distribution the microfacet distribution D(n·h) of the scene's model (lighting_models.h: Beckmann
//                for Cook-Torrance, GGX for GGX) at alpha = r² of the pixel's object, h = (l+v)/|l+v|
//                with v the reference's viewVector, per steradian, in [0, 1/(π α²)] (its peak, at
//                n·h = 1). Sequential map from 0 to the largest value in the picture. Wherever h is
//                defined, on the unlit side too (the lobe's gates are the spec term's, not D's).
//   Fresnel      Schlick's F = F0 + (1 - F0)(1 - v·h)^5 with F0 = the object's k_s, shown as the mean
//                of its three channels, in [0, 1]. Sequential map 0 .. 1. The specular map is not
//                applied: F0 is the material's k_s. Both views apply to microfacet models only: for
//                Phong and Blinn-Phong the field does not apply and its message says the model has
//                no D (or F).
//   Normal       the unit world-space normal n as the colour n·0.5 + 0.5 (x→R, y→G, z→B).
//   Uv           the mesh uv read back per pixel (DebugImages::uv, before a map's uv_scale and
//                uv_offset) as (fract(u), fract(v), 0): u→R, v→G. fract keeps repeating uvs (a uv
//                beyond 1 on an icosphere's seam, a tiled OBJ) in range; the legend says so. Only
//                textured objects have their uv read back: every other object is kNoDataColour.
//   Texture      the diffuse map's texel alone, unlit: sampleMap (the reference's sampler) at the
//                pixel's uv, with the map's uv transform, wrap and filter; trilinear maps get their
//                derivatives from the neighbouring pixels of the same object (one-sided at an edge).
//                Shown sRGB-encoded, so it looks like the file. Objects without a diffuse map (or
//                without a uv read back) are kNoDataColour.
// Uv and Texture come from computeMapFalseColor (they need the uv image and the maps).
// Pixels without a surface (coverage 0) and pixels where the quantity is undefined (a zero or
// non-finite normal for n·l and the normal view; the light exactly at the point, d = 0, for n·l and
// the spot factor; a view that does not apply to the light) are shown in kNoDataColour and are never
// part of the minimum or maximum. No pixel's value is NaN or infinite.
#pragma once

#include "shadelab/image.h"
#include "shadelab/scene.h"
#include "shadelab/text_raster.h"
#include "shadelab/texture_reference.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace shadelab {

enum class FalseColorView {
    NDotL,        // n·l of one light, [-1, 1]
    Attenuation,  // 1/A(d) of one point or spot light, (0, 1/a]
    Spot,         // the spot factor of one spot light, [0, 1]
    Normal,       // the unit normal as n·0.5 + 0.5
    Uv,           // the mesh uv as (fract u, fract v, 0)
    Texture,      // the diffuse map's texel, unlit
    Distribution, // the microfacet D(n·h) of one light, [0, 1/(π α²)]
    Fresnel,      // Schlick's F of one light, mean over channels, [0, 1]
};

inline constexpr std::array<FalseColorView, 8> kFalseColorViews{
    FalseColorView::NDotL, FalseColorView::Attenuation,  FalseColorView::Spot,    FalseColorView::Normal,
    FalseColorView::Uv,    FalseColorView::Texture,      FalseColorView::Distribution, FalseColorView::Fresnel};

// Command-line names: "n-dot-l", "attenuation", "spot", "normal", "uv", "texture", "distribution",
// "fresnel".
const char* toString(FalseColorView view);
// Every view's command-line name in kFalseColorViews order, joined by `separator` and, before the
// last, `last_separator`: ("|", "|") gives "n-dot-l|attenuation|...|fresnel", (", ", " or ") a list
// for an error message.
std::string falseColorViewNames(const std::string& separator, const std::string& last_separator);
// False (and `out` untouched) for an unknown name.
bool parse(const std::string& name, FalseColorView& out);
// What the UI calls it: "n·l", "attenuation 1/A(d)", "spot factor", "normal as colour", "uv as colour",
// "texture (unlit)", "distribution D", "Fresnel F (mean of RGB)".
const char* label(FalseColorView view);
// Whether the view belongs to one light (n·l, attenuation, spot, D, F).
bool usesLight(FalseColorView view);
// Whether the view reads the uv image and the maps (Uv, Texture: computeMapFalseColor).
bool usesMaps(FalseColorView view);

enum class PixelState : std::uint8_t {
    Value,       // the quantity was computed: shown through the map, part of min/max
    Background,  // no surface at this pixel (coverage 0)
    Undefined,   // a surface, but no value (see the top of this file); shown as no data
};

// One view of one picture.
struct FalseColorField {
    FalseColorView view = FalseColorView::Normal;
    int light = -1;  // 0-based index into scene.lights; -1 for the normal view
    int width = 0, height = 0;
    std::vector<PixelState> states;  // width*height, top row first (as Image)
    // NDotL, Attenuation, Spot: the value per pixel (0 where the state is not Value). Normal: empty.
    std::vector<double> values;
    // Normal: the unit normal per pixel ({0,0,0} where the state is not Value). Other views: empty.
    std::vector<Vec3> normals;
    // Uv and Texture: the display colour per pixel (kNoDataColour where the state is not Value).
    std::vector<glm::vec3> colours;
    // Uv: the smallest and largest u and v over the Value pixels (before fract).
    glm::dvec2 uv_min{0.0}, uv_max{0.0};
    int covered = 0;    // pixels with a surface (Value or Undefined)
    int undefined = 0;  // covered pixels without a value
    // Smallest and largest value over the Value pixels (both 0 when there is none; unused by Normal).
    double min = 0.0, max = 0.0;
    // Attenuation only, over the Value pixels: the range of A(d) and of the distance d (scene units).
    double attenuation_min = 0.0, attenuation_max = 0.0;
    double distance_min = 0.0, distance_max = 0.0;
    // False when the view has nothing to show for this light (attenuation of a directional light,
    // spot factor of a point or directional light): every covered pixel is then Undefined.
    bool applies = true;
    // Why the view does not apply ("no attenuation (directional)"), or a note the legend prints
    // ("light 2 is switched off: it adds nothing"). Empty when there is nothing to say.
    std::string message;
};

// Evaluates `view` for light `light` (0-based; ignored by the normal view) at every pixel of a picture
// rendered from `eye`: the world position of a pixel is eye + relative_position (in double), as
// Renderer::renderDebug's DebugImages::relative_position holds it (xyz; alpha > 0.5 means covered),
// and `normal` is DebugImages::normal (xyz world space, any length). Uses scene.lights and
// scene.options.convention; D and F also scene.model, scene.options (the view vector) and the
// material of the pixel's object, which `polygon` (DebugImages::polygon, y = object id + 1) names
// (without it, or for an id out of range: firstMaterial). The images stand for the mesh and camera.
// Throws std::invalid_argument naming the problem when the images differ in size, a pixel count is
// not width*height, or the view needs a light and `light` is not an index into scene.lights.
// Large pictures are evaluated in bands on up to 8 threads (joined before it returns); the result
// does not depend on how many.
// Uv and Texture views, which it refuses (std::invalid_argument): they need computeMapFalseColor.
FalseColorField computeFalseColor(const Scene& scene, FalseColorView view, int light, const Image& relative_position,
                                  const Image& normal, const Vec3& eye, const Image* polygon = nullptr);

// The Uv and Texture views. `relative_position` gives the coverage (alpha > 0.5), `uv` is
// DebugImages::uv (alpha > 0.5: the uv was read back), `polygon` DebugImages::polygon (y = object id
// + 1), all of one size, and `maps[k]` holds the loaded maps of scene.objects[k] (loadMaterialMaps;
// the Uv view needs none, an object past the end of `maps` has none). Throws std::invalid_argument for
// another view or images of different sizes.
FalseColorField computeMapFalseColor(const Scene& scene, FalseColorView view, const Image& relative_position,
                                     const Image& uv, const Image& polygon, std::span<const MaterialMaps> maps);

// True when renderDebug would return the same position, normal and uv images for both scenes (the same
// mesh, transform, camera and shading model, and the same objects with texture maps, whose uv it
// reads back): only the lights, material colours and map options, background or options differ, so a
// view can be recomputed on the CPU from the images it already has.
bool sameSurfaceGeometry(const Scene& a, const Scene& b);

// ---- colours ------------------------------------------------------------------------------------

// Background and undefined pixels: a neutral grey that no map below produces (not a unit normal's
// colour either: a grey normal colour has every channel 0.5 ± 0.289).
inline constexpr glm::vec3 kNoDataColour{0.35f, 0.35f, 0.35f};

// The n·l map (see the top of this file). Values outside [-1, 1] show as the nearest end; NaN shows as
// kNoDataColour (a display mapping, not an edit of any value).
glm::vec3 nDotLColour(double n_dot_l);
// The sequential map for t in [0, 1] (a viridis-like ramp: dark violet, blue, green, yellow; its
// brightness rises monotonically). Outside [0, 1]: the nearest end; NaN: kNoDataColour.
glm::vec3 sequentialColour(double t);
// n·0.5 + 0.5 per channel for a unit normal (each channel clamped to [0, 1]).
glm::vec3 normalColour(const Vec3& unit_normal);

// The value at the right end of the view's scale bar: 1 for n·l (whose bar runs from -1), the spot
// factor and F; the largest value in the picture for the attenuation factor and D (1 when there is
// none); 0 for the normal, uv and texture views, which have no bar.
double scaleTop(const FalseColorField& field);
// The colour of pixel i (top row first): the view's map, or kNoDataColour.
glm::vec3 pixelColour(const FalseColorField& field, std::size_t i);
// The field as a picture: 8-bit RGBA, opaque, top row first (for a texture), and as a linear float
// Image with alpha 1 where the state is Value and 0 elsewhere (writePng makes it opaque). The colours
// are display values: write the PNG without the sRGB curve.
std::vector<std::uint8_t> falseColorRgba(const FalseColorField& field);
Image falseColorImage(const FalseColorField& field);

// ---- the labelled scale -------------------------------------------------------------------------

struct LegendTick {
    double at = 0.0;   // position along the bar: 0 = left end, 1 = right end
    std::string text;  // the value there, e.g. "-1", "0", "0.5", "1"
};
struct LegendSwatch {
    glm::vec3 colour{0.0f};
    std::string text;  // e.g. "+x"
};

struct FalseColorLegend {
    std::string title;                // e.g. "n·l, light 1 (point)"
    std::vector<glm::vec3> bar;       // the bar's colours, evenly spaced left to right (empty: no bar)
    std::vector<LegendTick> ticks;    // n·l: -1, 0, 1; attenuation: 0, top/2, top; spot: 0, 0.5, 1
    std::vector<LegendSwatch> swatches;  // normal view: the colours of ±x, ±y, ±z
    std::vector<std::string> lines;   // the picture's statistics and notes, one per line
};

// The scale of `field`, with `bar_colours` (>= 2; std::invalid_argument otherwise) colours in its bar.
// Light names are 1-based as the explorer's panel numbers them.
FalseColorLegend falseColorLegend(const Scene& scene, const FalseColorField& field, int bar_colours = 64);

// The picture (falseColorImage, made opaque) with its legend drawn in a strip below it, for the
// headless renderer: the result is field.width wide and field.height + the strip's height tall.
// `pixel_height` is the legend's text size (see text_raster.h).
Image falseColorPicture(const FalseColorField& field, const FalseColorLegend& legend, const Font& font,
                        float pixel_height = 14.0f);

}  // namespace shadelab
