// shadelab-render — renders one preset headlessly (EGL or OSMesa, --backend) and writes a PNG (and optionally the
// linear float image as PFM). With --sweep it renders every combination of the swept preset fields into
// one labelled contact sheet instead; with --view it writes a false-colour term view (n·l, 1/A(d), the
// spot factor or the normals) with its labelled scale. See `shadelab-render --help` and docs/headless.md.
#include "shadelab/contact_sheet.h"
#include "shadelab/false_color.h"
#include "shadelab/image.h"
#include "shadelab/mesh.h"
#include "shadelab/gl_loader.h"
#include "shadelab/headless_context.h"
#include "shadelab/preset.h"
#include "shadelab/renderer.h"
#include "shadelab/scene.h"
#include "shadelab/text_raster.h"

#include <CLI/CLI.hpp>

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

struct Size {
    int width = 800;
    int height = 600;
};

// "WxH" with both sides in [1, 16384]; returns nullopt on anything else.
std::optional<Size> parseSize(const std::string& text) {
    const auto x = text.find_first_of("xX");
    if (x == std::string::npos) return std::nullopt;
    try {
        std::size_t used_w = 0, used_h = 0;
        const int w = std::stoi(text.substr(0, x), &used_w);
        const int h = std::stoi(text.substr(x + 1), &used_h);
        if (used_w != x || used_h != text.size() - x - 1) return std::nullopt;
        if (w < 1 || h < 1 || w > 16384 || h > 16384) return std::nullopt;
        return Size{w, h};
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

// The scene a render starts from: the preset (or the built-in default) with the command-line overrides.
struct BaseScene {
    shadelab::Scene scene;
    std::filesystem::path resolved_obj;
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
            const bool overlap = swept == pointer || pointer.rfind(swept + "/", 0) == 0 || swept.rfind(pointer + "/", 0) == 0;
            if (overlap) {
                return "--sweep " + sweep.argument + " and " + field.option +
                       " both set the same field; drop one of them";
            }
        }
    }
    return std::nullopt;
}

void writeOutputs(const shadelab::Image& image, const std::string& output_path, const std::string& raw_path, bool srgb) {
    shadelab::writePng(image, output_path, srgb);
    std::cout << "wrote " << std::filesystem::absolute(output_path).string() << "\n";
    if (!raw_path.empty()) {
        shadelab::writePfm(image, raw_path);
        std::cout << "wrote " << std::filesystem::absolute(raw_path).string() << "\n";
    }
}

int renderSingle(const BaseScene& base, const Size& size, bool timing, const std::string& output_path,
                 const std::string& raw_path, shadelab::GlBackend backend) {
    const auto context = shadelab::createHeadlessContext(backend);
    shadelab::Renderer renderer;
    shadelab::Image image = renderer.renderImage(base.scene, size.width, size.height, base.resolved_obj);

    if (timing) {
        // Each frame is timed on its own (render + read-back ends at glFinish inside renderImage);
        // the first frame above paid for compilation and the JIT, so it is excluded.
        std::vector<double> ms;
        for (int i = 0; i < 20; ++i) {
            const auto t0 = std::chrono::steady_clock::now();
            image = renderer.renderImage(base.scene, size.width, size.height, base.resolved_obj);
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(ms.begin(), ms.end());
        std::printf("median %.3f ms per frame (%dx%d, %s, includes float read-back)\n", ms[ms.size() / 2],
                    size.width, size.height, renderer.stats().variant.c_str());
    }
    writeOutputs(image, output_path, raw_path, base.scene.srgb_output);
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
               const std::string& output_path, shadelab::GlBackend backend) {
    const shadelab::Font font = shadelab::Font::loadDefault();
    const auto context = shadelab::createHeadlessContext(backend);
    shadelab::Renderer renderer;
    shadelab::DebugImages images = renderer.renderDebug(base.scene, size.width, size.height, base.resolved_obj);
    const auto compute = [&] {
        return shadelab::computeFalseColor(base.scene, request.view, request.light, images.relative_position,
                                           images.normal, base.scene.camera.eye);
    };
    shadelab::FalseColorField field = compute();
    if (timing) {
        // The two halves separately: what a camera move costs (GPU + read-back) and what a light or
        // material edit costs (the CPU alone, the images reused).
        std::vector<double> gpu_ms, cpu_ms;
        for (int i = 0; i < 10; ++i) {
            auto t0 = std::chrono::steady_clock::now();
            images = renderer.renderDebug(base.scene, size.width, size.height, base.resolved_obj);
            gpu_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            t0 = std::chrono::steady_clock::now();
            field = compute();
            const std::vector<std::uint8_t> rgba = shadelab::falseColorRgba(field);  // what the explorer uploads
            if (rgba.empty() && !field.states.empty()) return 1;  // (keeps the call from being optimised away)
            cpu_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        std::printf("median %.3f ms renderDebug (GPU and read-back), %.3f ms computing the %s view and its colours on "
                    "the CPU (%dx%d)\n",
                    medianOf(gpu_ms), medianOf(cpu_ms), shadelab::toString(request.view), size.width, size.height);
    }
    const shadelab::FalseColorLegend legend = shadelab::falseColorLegend(base.scene, field);
    // The map's colours are display values: never through the sRGB curve.
    shadelab::writePng(shadelab::falseColorPicture(field, legend, font), output_path, false);
    std::cout << "wrote " << std::filesystem::absolute(output_path).string() << "\n";
    std::cout << legend.title << "\n";
    for (const std::string& line : legend.lines) std::cout << "  " << line << "\n";
    return 0;
}

int renderSheet(const BaseScene& base, const std::vector<std::string>& sweep_args, const Size& cell_size,
                const std::string& font_path, bool timing, const std::string& output_path, const std::string& raw_path,
                const Overrides& overrides, shadelab::GlBackend backend) {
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
    const shadelab::Image sheet = shadelab::renderContactSheet(
        plan, layout, font, [&](const shadelab::ContactSheetCell& cell, int width, int height) {
            return renderer.renderImage(cell.scene, width, height, cell.resolved_obj);
        },
        style);
    if (timing) {
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        std::printf("contact sheet: %zu cells in %.1f ms (%.2f ms per cell at %dx%d, including compiles and labels)\n",
                    plan.cells.size(), ms, ms / static_cast<double>(plan.cells.size()), cell_size.width,
                    cell_size.height);
    }
    std::cout << "contact sheet: " << plan.rows << " row(s) x " << plan.columns << " column(s), cells of "
              << cell_size.width << "x" << cell_size.height << ", sheet " << sheet.width << "x" << sheet.height
              << "\n";
    writeOutputs(sheet, output_path, raw_path, base.scene.srgb_output);
    return 0;
}

// --info: which backend started and what GL it gives, without rendering.
int printInfo(shadelab::GlBackend requested) {
    const auto context = shadelab::createHeadlessContext(requested);
    const auto backend = shadelab::backendOf(*context);
    std::cout << "backend:     " << (backend ? shadelab::toString(*backend) : "?") << " (" << context->description()
              << ")\nGL_RENDERER: " << shadelab::currentGlRenderer() << "\nGL_VERSION:  " << shadelab::currentGlVersion()
              << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{"shadelab-render: render a shadelab preset headlessly (EGL or OSMesa) to a PNG.\n"
                 "PNG rows are written top row first (as PNG requires). The --raw PFM holds the linear,\n"
                 "unclamped RGB float image BOTTOM row first, as the PFM format specifies (scale -1:\n"
                 "little-endian).\n"
                 "With one or more --sweep FIELD=V1,V2,... it renders every combination into one labelled\n"
                 "contact sheet: the last --sweep varies along the columns, the others along the rows.\n"
                 "Example: --sweep material.shininess=5,10,50,150 --sweep model=phong,blinn-phong\n"
                 "With --view n-dot-l|attenuation|spot|normal [--view-light N] it writes that false-colour term\n"
                 "view instead: the values come from the CPU reference at each pixel's rendered position and\n"
                 "normal, and a labelled scale is drawn below the picture (PNG only, no sRGB curve).",
                 "shadelab-render"};
    std::string preset_path;
    std::string output_path;
    std::string raw_path;
    std::string size_text = "800x600";
    std::string font_path;
    std::vector<std::string> sweep_args;
    Overrides overrides;
    bool timing = false;
    cli.add_option("preset", preset_path, "Preset JSON file (omit to render the built-in default scene)");
    // Required unless --info (checked after parsing, with CLI11's own message and exit code).
    cli.add_option("-o,--output", output_path, "Output PNG path (required unless --info)");
    std::string backend_name = "auto";
    cli.add_option("--backend", backend_name,
                   "Headless GL backend: egl (surfaceless, or a GPU through the device platform), osmesa, or auto "
                   "(EGL, then OSMesa)")
        ->capture_default_str();
    bool info = false;
    cli.add_flag("--info", info, "Print the backend, GL_RENDERER and GL_VERSION and exit without rendering");
    auto* size_option = cli.add_option("--size", size_text,
                                       "Image size WxH in pixels (with --sweep: the size of each cell, default 320x240)")
                            ->capture_default_str();
    cli.add_option("--shading", overrides.shading, "Override the shading model: flat|gouraud|phong");
    cli.add_option("--model", overrides.model, "Override the lighting model: phong|blinn-phong");
    cli.add_option("--specular", overrides.specular, "Override the specular evaluation: pow|schlick|spherical-gaussian");
    cli.add_option("--raw", raw_path, "Also write the linear float image as PFM (bottom row first)");
    cli.add_flag("--srgb", overrides.srgb, "Encode the PNG with the sRGB curve (default: linear, unless the preset asks)");
    cli.add_flag("--time", timing, "Print the median time per frame over 20 frames after warm-up "
                                   "(with --sweep: the time of the whole sheet; with --view: renderDebug and the view's CPU "
                                   "part, median of 10)");
    cli.add_option("--sweep", sweep_args,
                   "FIELD=V1,V2,... Render a contact sheet of every combination. FIELD is a preset field path "
                   "(material.shininess, model, lights[0].color); values are JSON (5, [1,0,0]) or bare words "
                   "(phong). Repeat for more dimensions; at most 256 cells")
        ->allow_extra_args(false);
    std::string view_name;
    int view_light = 0;
    cli.add_option("--view", view_name,
                   "Write a false-colour term view instead of the shaded picture: n-dot-l (n·l, -1..1), attenuation "
                   "(1/A(d)), spot (the spot factor) or normal (n*0.5+0.5). The picture is --size, with its "
                   "labelled scale in a strip below it");
    auto* view_light_option =
        cli.add_option("--view-light", view_light, "With --view n-dot-l, attenuation or spot: the light, numbered from 1 "
                                                   "(default 1)");
    cli.add_option("--font", font_path,
                   std::string("TrueType font for contact-sheet labels (default ") + shadelab::kDefaultFontPath +
                       ", from the Debian package " + shadelab::kDefaultFontPackage + ")");
    CLI11_PARSE(cli, argc, argv);

    const auto backend = shadelab::parseGlBackend(backend_name);
    if (!backend) {
        std::cerr << "shadelab-render: " << shadelab::badGlBackendMessage("--backend", backend_name) << "\n";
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
    if (output_path.empty()) return cli.exit(CLI::RequiredError("--output"));

    const bool sheet = !sweep_args.empty();
    std::optional<ViewRequest> view_request;
    if (!view_name.empty()) {
        ViewRequest request;
        if (!shadelab::parse(view_name, request.view)) {
            std::cerr << "shadelab-render: --view: expected n-dot-l, attenuation, spot or normal, got \"" << view_name
                      << "\"\n";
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
        std::cerr << "shadelab-render: --view-light needs --view n-dot-l, attenuation or spot\n";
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
    const auto size = parseSize(size_text);
    if (!size) {
        std::cerr << "shadelab-render: --size: expected WxH with sides in 1..16384, got \"" << size_text << "\"\n";
        return 2;
    }

    try {
        BaseScene base;
        base.scene = shadelab::defaultScene();
        base.source_name = "built-in default scene";
        if (!preset_path.empty()) {
            shadelab::LoadedPreset loaded = shadelab::loadPreset(preset_path);
            for (const auto& warning : loaded.warnings) std::cerr << "shadelab-render: warning: " << warning << "\n";
            base.scene = std::move(loaded.scene);
            base.resolved_obj = loaded.resolved_obj;
            base.base_dir = std::filesystem::absolute(preset_path).parent_path();
            base.source_name = preset_path;
        }
        if (!applyOverrides(overrides, base.scene)) return 2;

        if (view_request) {
            const int count = static_cast<int>(base.scene.lights.size());
            if (shadelab::usesLight(view_request->view) && (view_request->light < 0 || view_request->light >= count)) {
                std::cerr << "shadelab-render: --view-light " << view_request->light + 1 << ": the scene has " << count
                          << " light(s), numbered from 1\n";
                return 2;
            }
            return renderView(base, *size, *view_request, timing, output_path, *backend);
        }
        if (sheet)
            return renderSheet(base, sweep_args, *size, font_path, timing, output_path, raw_path, overrides, *backend);
        return renderSingle(base, *size, timing, output_path, raw_path, *backend);
    } catch (const shadelab::ContactSheetError& e) {
        // A --sweep that cannot be applied is a usage error, like a bad --size.
        std::cerr << "shadelab-render: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "shadelab-render: " << e.what() << "\n";
        return 1;
    }
}
