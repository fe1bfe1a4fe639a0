// shadelab-render — renders one preset headlessly (EGL or OSMesa, --backend) and writes a PNG (and optionally the
// linear float image as PFM). With --sweep it renders every combination of the swept preset fields into
// one labelled contact sheet instead; with --view it writes a false-colour term view (n·l, 1/A(d), the
// spot factor or the normals) with its labelled scale. See `shadelab-render --help` and docs/headless.md.
#include "cli/cli.h"
#include "progress_line.h"
#include "render_animation.h"
#include "common/data_dir.h"
#include "shadelab/lighting_models.h"
#include "shadelab/animation.h"
#include "shadelab/contact_sheet.h"
#include "shadelab/file_writer.h"
#include "shadelab/false_color.h"
#include "shadelab/field_edit.h"
#include "shadelab/image.h"
#include "shadelab/mesh.h"
#include "shadelab/gl_loader.h"
#include "shadelab/headless_context.h"
#include "shadelab/link_loader.h"
#include "shadelab/preset.h"
#include "shadelab/renderer.h"
#include "shadelab/scene.h"
#include "shadelab/scene_link.h"
#include "shadelab/font_lookup.h"
#include "shadelab/image_size.h"
#include "shadelab/text_raster.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

using Size = shadelab::ImageSize;

// The scene a render starts from: the preset (or the built-in default) with the command-line overrides.
struct BaseScene {
    shadelab::Scene scene;
    shadelab::ResolvedObjs resolved_obj;  // one OBJ path per object (LoadedPreset::resolved_objs)
    std::filesystem::path base_dir;  // where a relative OBJ path resolves: the preset's folder
    std::string source_name;         // prefixes preset messages
};

struct Overrides {
    std::string shading;
    std::string model;
    std::string specular;
    bool srgb = false;
};

// Returns false (after printing why) when an override names an unknown value.
bool applyOverrides(const Overrides& overrides, shadelab::Scene& scene) {
    if (!overrides.shading.empty() && !shadelab::parse(overrides.shading, scene.shading)) {
        std::cerr << "shadelab-render: --shading: expected flat, gouraud or phong, got \"" << overrides.shading << "\"\n";
        return false;
    }
    if (!overrides.model.empty() && !shadelab::parse(overrides.model, scene.model)) {
        std::cerr << "shadelab-render: --model: expected phong or blinn-phong, got \"" << overrides.model << "\"\n";
        return false;
    }
    if (!overrides.specular.empty() && !shadelab::parse(overrides.specular, scene.options.specular_approx)) {
        std::cerr << "shadelab-render: --specular: expected pow, schlick or spherical-gaussian, got \""
                  << overrides.specular << "\"\n";
        return false;
    }
    if (overrides.srgb) scene.srgb_output = true;
    return true;
}

// A sweep of a field that an override also sets would silently beat the override (or lose to it), so
// the two together are refused.
std::optional<std::string> overrideConflict(const Overrides& overrides, const std::vector<shadelab::Sweep>& sweeps) {
    const struct {
        bool given;
        const char* option;
        const char* field;
    } fields[] = {{!overrides.shading.empty(), "--shading", "/shading"},
                  {!overrides.model.empty(), "--model", "/model"},
                  {!overrides.specular.empty(), "--specular", "/options/specular"},
                  {overrides.srgb, "--srgb", "/output/srgb"}};
    for (const auto& field : fields) {
        if (!field.given) continue;
        const std::string pointer = field.field;
        for (const auto& sweep : sweeps) {
            const std::string& swept = sweep.json_pointer;
            if (shadelab::fieldPointersOverlap(swept, pointer)) {
                return "--sweep " + sweep.argument + " and " + field.option +
                       " both set the same field; drop one of them";
            }
        }
    }
    return std::nullopt;
}

// Milliseconds as the timing lines print them: three decimals.
std::string formatMs(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", ms);
    return text;
}

// Where the outputs go and how they are encoded, settled (and checked writable) before any work.
struct Outputs {
    std::string image_path;
    std::string raw_path;  // empty: none
    shadelab::ImageFormat image_format = shadelab::ImageFormat::Png;
    shadelab::ImageFormat raw_format = shadelab::ImageFormat::Pfm;
    int jpeg_quality = 90;
};

// "wrote ..." goes to standard output, unless the image itself does.
std::ostream& messages(const Outputs& outputs) {
    return shadelab::isStdoutPath(outputs.image_path) || shadelab::isStdoutPath(outputs.raw_path) ? std::cerr
                                                                                                 : std::cout;
}

void reportWritten(const Outputs& outputs, const std::string& path) {
    if (shadelab::isStdoutPath(path)) return;
    messages(outputs) << "wrote " << std::filesystem::absolute(path).string() << "\n";
}

void writeOutputs(const shadelab::Image& image, const Outputs& outputs, bool srgb) {
    shadelab::ImageWriteOptions options;
    options.srgb = srgb;
    options.jpeg_quality = outputs.jpeg_quality;
    shadelab::writeImage(image, outputs.image_path, options, outputs.image_format);
    reportWritten(outputs, outputs.image_path);
    if (!outputs.raw_path.empty()) {
        shadelab::writeImage(image, outputs.raw_path, {}, outputs.raw_format);
        reportWritten(outputs, outputs.raw_path);
    }
}

int renderSingle(const BaseScene& base, const Size& size, bool timing, const Outputs& outputs,
                 shadelab::GlBackend backend) {
    const auto context = shadelab::createHeadlessContext(backend);
    shadelab::Renderer renderer;
    shadelab::Image image = renderer.renderImage({base.scene, base.resolved_obj}, size.width, size.height);

    if (timing) {
        // Each frame is timed on its own (render + read-back ends at glFinish inside renderImage);
        // the first frame above paid for compilation and the JIT, so it is excluded.
        std::vector<double> ms;
        for (int i = 0; i < 20; ++i) {
            const auto t0 = std::chrono::steady_clock::now();
            image = renderer.renderImage({base.scene, base.resolved_obj}, size.width, size.height);
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(ms.begin(), ms.end());
        messages(outputs) << "median " << formatMs(ms[ms.size() / 2]) << " ms per frame (" << size.width << "x"
                          << size.height << ", " << renderer.stats().variant << ", includes float read-back)\n";
    }
    writeOutputs(image, outputs, base.scene.srgb_output);
    return 0;
}

// What --view asks for, checked before any GL work.
struct ViewRequest {
    shadelab::FalseColorView view = shadelab::FalseColorView::NDotL;
    int light = 0;  // 0-based; --view-light is 1-based, as the explorer numbers lights
};

double medianOf(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}

// The GPU renders the surface (renderDebug); the view's values come from the reference in double.
int renderView(const BaseScene& base, const Size& size, const ViewRequest& request, bool timing,
               const Outputs& outputs, shadelab::GlBackend backend) {
    const shadelab::Font font = shadelab::Font::loadDefault();
    const auto context = shadelab::createHeadlessContext(backend);
    shadelab::Renderer renderer;
    shadelab::DebugImages images = renderer.renderDebug({base.scene, base.resolved_obj}, size.width, size.height);
    // The uv and texture views sample each object's maps (loaded once, resolved as the renderer resolves them).
    std::vector<shadelab::MaterialMaps> maps;
    if (shadelab::usesMaps(request.view))
        for (const shadelab::Object& object : base.scene.objects)
            maps.push_back(shadelab::loadMaterialMaps(object.material, base.resolved_obj));
    const auto compute = [&] {
        if (shadelab::usesMaps(request.view))
            return shadelab::computeMapFalseColor(base.scene, request.view, images.relative_position, images.uv,
                                                  images.polygon, maps);
        return shadelab::computeFalseColor(base.scene, request.view, request.light, images.relative_position,
                                           images.normal, base.scene.camera.eye, &images.polygon);
    };
    shadelab::FalseColorField field = compute();
    if (timing) {
        // The two halves separately: what a camera move costs (GPU + read-back) and what a light or
        // material edit costs (the CPU alone, the images reused).
        std::vector<double> gpu_ms, cpu_ms;
        for (int i = 0; i < 10; ++i) {
            auto t0 = std::chrono::steady_clock::now();
            images = renderer.renderDebug({base.scene, base.resolved_obj}, size.width, size.height);
            gpu_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            t0 = std::chrono::steady_clock::now();
            field = compute();
            const std::vector<std::uint8_t> rgba = shadelab::falseColorRgba(field);  // what the explorer uploads
            if (rgba.empty() && !field.states.empty()) return 1;  // (keeps the call from being optimised away)
            cpu_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        messages(outputs) << "median " << formatMs(medianOf(gpu_ms)) << " ms renderDebug (GPU and read-back), "
                          << formatMs(medianOf(cpu_ms)) << " ms computing the " << shadelab::toString(request.view)
                          << " view and its colours on the CPU (" << size.width << "x" << size.height << ")\n";
    }
    const shadelab::FalseColorLegend legend = shadelab::falseColorLegend(base.scene, field);
    // The map's colours are display values: never through the sRGB curve.
    writeOutputs(shadelab::falseColorPicture(field, legend, font), outputs, false);
    messages(outputs) << legend.title << "\n";
    for (const std::string& line : legend.lines) messages(outputs) << "  " << line << "\n";
    return 0;
}

int renderSheet(const BaseScene& base, const std::vector<std::string>& sweep_args, const Size& cell_size,
                const std::string& font_path, bool timing, const Outputs& outputs, const Overrides& overrides,
                shadelab::GlBackend backend) {
    std::vector<shadelab::Sweep> sweeps;
    for (const std::string& argument : sweep_args) sweeps.push_back(shadelab::parseSweep(argument));
    if (const auto conflict = overrideConflict(overrides, sweeps)) {
        std::cerr << "shadelab-render: " << *conflict << "\n";
        return 2;
    }
    // Everything that can be refused is checked before the GL context exists: sweeps, every
    // combination, the font and the sheet's size.
    const shadelab::ContactSheetPlan plan =
        shadelab::planContactSheet(base.scene, sweeps, base.base_dir, base.source_name);
    const shadelab::Font font =
        font_path.empty() ? shadelab::Font::loadDefault() : shadelab::Font::fromFile(font_path);
    const shadelab::ContactSheetStyle style = shadelab::contactSheetStyleFor(base.scene.srgb_output);
    const shadelab::ContactSheetLayout layout =
        shadelab::layoutContactSheet(plan, cell_size.width, cell_size.height, font, style);

    // One context and one renderer for every cell: programs and meshes are cached across cells.
    const auto context = shadelab::createHeadlessContext(backend);
    shadelab::Renderer renderer;
    const auto t0 = std::chrono::steady_clock::now();
    shadelab::app::ProgressLine progress("cell", static_cast<int>(plan.cells.size()));
    const shadelab::Image sheet = shadelab::renderContactSheet(
        plan, layout, font, [&](const shadelab::ContactSheetCell& cell, int width, int height) {
            shadelab::Image image = renderer.renderImage({cell.scene, cell.resolved_objs}, width, height);
            progress.step();
            return image;
        },
        style);
    if (timing) {
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        messages(outputs) << "contact sheet: " << plan.cells.size() << " cells in " << formatMs(ms) << " ms ("
                          << formatMs(ms / static_cast<double>(plan.cells.size())) << " ms per cell at "
                          << cell_size.width << "x" << cell_size.height << ", including compiles and labels)\n";
    }
    messages(outputs) << "contact sheet: " << plan.rows << " row(s) x " << plan.columns << " column(s), cells of "
              << cell_size.width << "x" << cell_size.height << ", sheet " << sheet.width << "x" << sheet.height
              << "\n";
    writeOutputs(sheet, outputs, base.scene.srgb_output);
    return 0;
}

// The preset, a link (scene_link.h, link_loader.h) or the built-in default scene, its warnings printed.
BaseScene loadBase(const std::string& preset_path) {
    BaseScene base;
    base.scene = shadelab::defaultScene();
    base.source_name = "built-in default scene";
    if (shadelab::looksLikeLink(preset_path)) {
        shadelab::LoadedLink link = shadelab::loadLink(preset_path, shadelab::app::examplesDir());
        for (const auto& warning : link.warnings) std::cerr << "shadelab-render: warning: " << warning << "\n";
        base.scene = std::move(link.scene);
        base.resolved_obj = std::move(link.files);
        base.base_dir = std::move(link.base_dir);
        base.source_name = std::move(link.source_name);
    } else if (!preset_path.empty()) {
        shadelab::LoadedPreset loaded = shadelab::loadPreset(preset_path);
        for (const auto& warning : loaded.warnings) std::cerr << "shadelab-render: warning: " << warning << "\n";
        base.scene = std::move(loaded.scene);
        base.resolved_obj = loaded.resolved();
        base.base_dir = std::filesystem::absolute(preset_path).parent_path();
        base.source_name = preset_path;
    }
    return base;
}

// --link: the scene's link on standard output, or the files it cannot carry (exit 1).
int printLink(const BaseScene& base) {
    const shadelab::SceneLink link =
        shadelab::makeSceneLink(base.scene, base.resolved_obj, shadelab::app::examplesDir(), shadelab::webSiteUrl());
    if (link.local_files.empty()) {
        std::cout << link.url << "\n";
        return 0;
    }
    std::cerr << "shadelab-render: --link: the scene uses files a link cannot carry (only the examples' own models "
                 "and textures travel); share the preset file instead:\n";
    for (const auto& file : link.local_files) std::cerr << "  " << file.field << ": " << file.file.string() << "\n";
    return 1;
}

// Picks each output's format and refuses, before any rendering, what cannot work: an unknown
// extension or --format, a float format for --raw that is not one, two outputs on standard output.
// Prints why and returns nullopt (a usage error).
std::optional<Outputs> settleOutputs(const std::string& image_path, const std::string& raw_path,
                                     const std::string& format_name, int jpeg_quality) {
    Outputs outputs;
    outputs.image_path = image_path;
    outputs.raw_path = raw_path;
    outputs.jpeg_quality = jpeg_quality;
    const std::string supported(shadelab::supportedImageExtensions());
    try {
        if (!format_name.empty()) {
            const auto format = shadelab::parseImageFormat(format_name);
            if (!format) {
                std::cerr << "shadelab-render: --format: expected one of " << supported << ", got \"" << format_name
                          << "\"\n";
                return std::nullopt;
            }
            outputs.image_format = *format;
        } else if (shadelab::isStdoutPath(image_path)) {
            std::cerr << "shadelab-render: -o -: standard output has no extension; name the format with --format ("
                      << supported << ")\n";
            return std::nullopt;
        } else if (shadelab::isStreamPath(image_path) && std::filesystem::path(image_path).extension().empty()) {
            outputs.image_format = shadelab::ImageFormat::Png;  // a FIFO or device such as /dev/null: PNG unless told
        } else {
            outputs.image_format = shadelab::imageFormatForPath(image_path);
        }
        if (jpeg_quality < 1 || jpeg_quality > 100) {
            std::cerr << "shadelab-render: --quality: expected 1..100, got " << jpeg_quality << "\n";
            return std::nullopt;
        }
        if (!raw_path.empty()) {
            if (shadelab::isStdoutPath(raw_path)) {
                std::cerr << "shadelab-render: --raw -: only -o can write to standard output\n";
                return std::nullopt;
            }
            outputs.raw_format = shadelab::imageFormatForPath(raw_path);
            if (!shadelab::isFloatFormat(outputs.raw_format)) {
                std::cerr << "shadelab-render: --raw " << raw_path
                          << ": the raw image is float, so its extension must be .pfm or .hdr\n";
                return std::nullopt;
            }
        }
    } catch (const std::exception& e) {
        std::cerr << "shadelab-render: " << e.what() << "\n";
        return std::nullopt;
    }
    return outputs;
}

// --info: which backend started and what GL it gives, without rendering.
int printInfo(shadelab::GlBackend requested) {
    const auto context = shadelab::createHeadlessContext(requested);
    const auto backend = shadelab::backendOf(*context);
    std::cout << "backend:     " << (backend ? shadelab::toString(*backend) : "?") << " (" << context->description()
              << ")\nGL_RENDERER: " << shadelab::currentGlRenderer() << "\nGL_VERSION:  " << shadelab::currentGlVersion()
              << "\nmap filter:  " << shadelab::defaultFilterText(shadelab::currentGlRenderer())
              << " for texture maps that name none\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{"shadelab-render: render a shadelab preset headlessly (EGL or OSMesa) to an image.\n"
                 "The output's extension picks its format: .png, .jpg/.jpeg (--quality), .bmp, .tga, or the\n"
                 "float formats .pfm and .hdr (Radiance), which hold the linear values unclamped. `-o -`\n"
                 "writes to standard output, in the format --format names. A FIFO or device is written in\n"
                 "place; a symlink's target is replaced and the link kept. PNG rows are written top row\n"
                 "first (as PNG requires). The --raw PFM holds the linear, unclamped RGB float image BOTTOM\n"
                 "row first, as the PFM format specifies (scale -1: little-endian).\n"
                 "With one or more --sweep FIELD=V1,V2,... it renders every combination into one labelled\n"
                 "contact sheet: the last --sweep varies along the columns, the others along the rows.\n"
                 "Example: --sweep material.shininess=5,10,50,150 --sweep model=phong,blinn-phong\n"
                 "With --view " + shadelab::falseColorViewNames("|", "|") + " [--view-light N]\n"
                 "it writes that false-colour term view instead: the values come from the CPU reference at each pixel's rendered position and\n"
                 "normal, and a labelled scale is drawn below the picture (no sRGB curve).",
                 "shadelab-render"};
    std::string preset_path;
    std::string output_path;
    std::string raw_path;
    std::string size_text = "800x600";
    std::string font_path;
    std::vector<std::string> sweep_args;
    Overrides overrides;
    bool timing = false;
    cli.add_option("preset", preset_path,
                   "Preset JSON file, or a link: " + std::string(shadelab::kDefaultWebUrl) + std::string(shadelab::kLinkPage) +
                       "#scene=..., its fragment #scene=..., or ?preset=NAME&FIELD=VALUE (docs/links.md); omit to "
                       "render the built-in default scene");
    shadelab::cli::addConventions(cli, "shadelab-render");
    std::string format_name;
    int jpeg_quality = 90;
    // Required unless --info (checked after parsing).
    cli.add_option("-o,--output", output_path,
                   "Output image (required unless --info or --link); its extension picks the format, - is standard output");
    cli.add_option("--format", format_name,
                   "The output's format, whatever its name: " + std::string(shadelab::supportedImageExtensions()) +
                       " (required with -o -)");
    cli.add_option("--quality", jpeg_quality, "JPEG quality, 1..100")->capture_default_str();
    std::string backend_name = shadelab::glBackendFromEnvironment();  // SHADELAB_GL_BACKEND, else auto
    auto* backend_option =
        cli.add_option("--backend", backend_name,
                       "Headless GL backend: egl (surfaceless, or a GPU through the device platform), osmesa, or auto "
                       "(EGL, then OSMesa); default: $SHADELAB_GL_BACKEND, else auto")
            ->capture_default_str();
    bool info = false;
    cli.add_flag("--info", info,
                 "Print the backend, GL_RENDERER, GL_VERSION and the default texture map filter and exit without rendering");
    auto* size_option = cli.add_option("--size", size_text,
                                       "Image size WxH in pixels (with --sweep: the size of each cell, default 320x240)")
                            ->capture_default_str();
    cli.add_option("--shading", overrides.shading, "Override the shading model: flat|gouraud|phong");
    std::string model_keys;
    for (const shadelab::LightingModelInfo& m : shadelab::lightingModels()) model_keys += (model_keys.empty() ? "" : "|") + std::string(m.key);
    cli.add_option("--model", overrides.model, "Override the lighting model: " + model_keys);
    cli.add_option("--specular", overrides.specular, "Override the specular evaluation: pow|schlick|spherical-gaussian");
    cli.add_option("--raw", raw_path, "Also write the linear float image as .pfm (bottom row first) or .hdr");
    cli.add_flag("--srgb", overrides.srgb, "Encode the PNG with the sRGB curve (default: linear, unless the preset asks)");
    cli.add_flag("--time", timing, "Print the median time per frame over 20 frames after warm-up "
                                   "(with --sweep: the time of the whole sheet; with --view: renderDebug and the view's CPU "
                                   "part, median of 10)");
    cli.add_option("--sweep", sweep_args,
                   "FIELD=V1,V2,... Render a contact sheet of every combination. FIELD is a preset field path "
                   "(material.shininess, model, lights[0].color); values are JSON (5, [1,0,0]) or bare words "
                   "(phong). Repeat for more dimensions; at most 256 cells")
        ->allow_extra_args(false);
    shadelab::app::AnimationRequest animation;
    auto* animate_option = cli.add_option(
        "--animate", animation.argument,
        "FIELD=FROM:TO Render an animation instead: FIELD moves from FROM to TO over --frames frames. FIELD is a "
        "numeric preset field (material.shininess=5:500, lights[0].color=[1,0,0]:[0,0,1]), lights[N].orbit=0:360 "
        "(light N circles the camera's target, in degrees) or camera.orbit=0:360. -o names a .gif or numbered "
        "images (frame-%03d.png)");
    auto* frames_option = cli.add_option("--frames", animation.frames, "With --animate: the number of frames")
                              ->capture_default_str();
    auto* fps_option =
        cli.add_option("--fps", animation.fps, "With --animate and a .gif: frames per second")->capture_default_str();
    std::string view_name;
    int view_light = 0;
    cli.add_option("--view", view_name,
                   "Write a false-colour term view instead of the shaded picture: n-dot-l (n·l, -1..1), attenuation "
                   "(1/A(d)), spot (the spot factor), normal (n*0.5+0.5), uv (the mesh uv as fract(u), fract(v)), texture (the "
                   "diffuse map's texel, unlit), distribution (a microfacet model's D) or fresnel (its Schlick F, the mean "
                   "of R, G, B). The picture is --size, with its "
                   "labelled scale in a strip below it");
    auto* view_light_option =
        cli.add_option("--view-light", view_light, "With --view n-dot-l, attenuation, spot, distribution or fresnel: the light, numbered from 1 "
                                                   "(default 1)");
    cli.add_option("--font", font_path,
                   std::string("TrueType font for contact-sheet labels (default: ") +
                       std::string(shadelab::kUiFontFamily) + " as fontconfig finds it, from the Debian package " +
                       shadelab::kUiFontPackage + ")");
    bool print_link = false;
    cli.add_flag("--link", print_link,
                 std::string("Print the scene's link (site: $") + shadelab::kWebUrlVariable + ", default " +
                     std::string(shadelab::kDefaultWebUrl) + ") and exit without rendering");
    if (const auto exit_code = shadelab::cli::parse(cli, argc, argv)) return *exit_code;

    const auto backend = shadelab::parseGlBackend(backend_name);
    if (!backend) {
        const char* source = backend_option->count() > 0 ? "--backend" : shadelab::kGlBackendVariable;
        std::cerr << "shadelab-render: " << shadelab::badGlBackendMessage(source, backend_name) << "\n";
        return 2;
    }
    if (info) {
        try {
            return printInfo(*backend);
        } catch (const std::exception& e) {
            std::cerr << "shadelab-render: " << e.what() << "\n";
            return 1;
        }
    }
    if (print_link) {
        try {
            BaseScene base = loadBase(preset_path);
            return applyOverrides(overrides, base.scene) ? printLink(base) : 2;
        } catch (const std::exception& e) {
            std::cerr << "shadelab-render: " << e.what() << "\n";
            return 1;
        }
    }
    if (output_path.empty()) {
        cli.exit(CLI::RequiredError("--output"));  // CLI11's message and hint; the exit code is ours
        return shadelab::cli::kExitUsage;
    }

    const bool sheet = !sweep_args.empty();
    if (animate_option->count() == 0 && (frames_option->count() > 0 || fps_option->count() > 0)) {
        std::cerr << "shadelab-render: --frames and --fps need --animate\n";
        return 2;
    }
    if (animate_option->count() > 0 && (sheet || !view_name.empty() || !raw_path.empty() || timing)) {
        std::cerr << "shadelab-render: --animate renders frames of its own; it cannot be combined with "
                  << (sheet ? "--sweep" : !view_name.empty() ? "--view" : !raw_path.empty() ? "--raw" : "--time") << "\n";
        return 2;
    }
    std::optional<ViewRequest> view_request;
    if (!view_name.empty()) {
        ViewRequest request;
        if (!shadelab::parse(view_name, request.view)) {
            std::cerr << "shadelab-render: --view: expected " << shadelab::falseColorViewNames(", ", " or ") << ", got \""
                      << view_name << "\"\n";
            return 2;
        }
        if (sheet || !raw_path.empty()) {
            std::cerr << "shadelab-render: --view writes one false-colour picture; it cannot be combined with "
                      << (sheet ? "--sweep" : "--raw") << "\n";
            return 2;
        }
        if (view_light_option->count() > 0 && !shadelab::usesLight(request.view)) {
            std::cerr << "shadelab-render: --view-light does not apply to --view " << view_name << " (it shows no light)\n";
            return 2;
        }
        request.light = view_light_option->count() > 0 ? view_light - 1 : 0;
        view_request = request;
    } else if (view_light_option->count() > 0) {
        std::cerr << "shadelab-render: --view-light needs --view n-dot-l, attenuation, spot, distribution or fresnel\n";
        return 2;
    }
    if (!sheet && !font_path.empty()) {
        std::cerr << "shadelab-render: --font only applies to contact sheets (--sweep)\n";
        return 2;
    }
    if (sheet && size_option->count() == 0) {
        size_text = std::to_string(shadelab::kDefaultContactSheetCellWidth) + "x" +
                    std::to_string(shadelab::kDefaultContactSheetCellHeight);
    }
    std::string size_error;
    const auto size = shadelab::parseImageSize(size_text, &size_error);
    if (!size) {
        std::cerr << "shadelab-render: --size: " << size_error << "\n";
        return 2;
    }
    const bool animating = animate_option->count() > 0;
    std::optional<Outputs> outputs;
    if (animating) {
        if (const auto error = shadelab::app::checkAnimationOutput(output_path, animation.output)) {
            std::cerr << "shadelab-render: " << *error << "\n";
            return 2;
        }
        animation.width = size->width;
        animation.height = size->height;
    } else {
        outputs = settleOutputs(output_path, raw_path, format_name, jpeg_quality);
        if (!outputs) return 2;
    }

    try {
        // A path that cannot be written fails now, not after the render (a runtime failure, exit 1;
        // renderAnimation checks its own output before its first frame).
        if (outputs) {
            shadelab::checkWritable(outputs->image_path);
            if (!outputs->raw_path.empty()) shadelab::checkWritable(outputs->raw_path);
        }
        BaseScene base = loadBase(preset_path);
        if (!applyOverrides(overrides, base.scene)) return 2;
        if (animating) {
            const auto context = shadelab::createHeadlessContext(*backend);
            shadelab::app::renderAnimation(base.scene, base.base_dir, base.source_name, animation,
                                           base.scene.srgb_output, std::cout);
            return 0;
        }

        if (view_request) {
            const int count = static_cast<int>(base.scene.lights.size());
            if (shadelab::usesLight(view_request->view) && (view_request->light < 0 || view_request->light >= count)) {
                std::cerr << "shadelab-render: --view-light " << view_request->light + 1 << ": the scene has " << count
                          << " light(s), numbered from 1\n";
                return 2;
            }
            return renderView(base, *size, *view_request, timing, *outputs, *backend);
        }
        if (sheet) return renderSheet(base, sweep_args, *size, font_path, timing, *outputs, overrides, *backend);
        return renderSingle(base, *size, timing, *outputs, *backend);
    } catch (const shadelab::ContactSheetError& e) {
        // A --sweep that cannot be applied is a usage error, like a bad --size.
        std::cerr << "shadelab-render: " << e.what() << "\n";
        return 2;
    } catch (const shadelab::AnimationError& e) {
        std::cerr << "shadelab-render: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "shadelab-render: " << e.what() << "\n";
        return 1;
    }
}
