// shadelab-bench — run time against error. docs/performance.md has the figures and how to
// reproduce them.
//
//   shadelab-bench grid [--quick|--full] [--size WxH] [--passes N] [--csv FILE]   time and error of a grid
//   shadelab-bench targets [--size WxH] [--repeat N]                  the ratio targets (docs/performance.md)
//   shadelab-bench images -o FILE.png [configuration flags]           GL | truth | error, to check by eye
//   shadelab-bench reference [Google Benchmark flags]                 CPU reference evaluations per second
// grid, targets and images take --backend egl|osmesa|auto (headless_context.h; default auto).
//
// Timing (frame_timing.h): every frame is timed on its own to glFinish, without read-back; warm-up
// frames (the first pays the compile and llvmpipe's JIT) are excluded; medians are reported.
#include "bench/bench_grid.h"
#include "bench/grid_run.h"
#include "bench/reference_bench.h"
#include "bench/targets.h"
#include "cli/cli.h"
#include "shadelab/file_writer.h"
#include "shadelab/headless_context.h"
#include "shadelab/image_size.h"
#include "shadelab/lighting_models.h"

#include <cstdio>
#include <exception>
#include <initializer_list>
#include <iostream>
#include <map>
#include <optional>
#include <ranges>
#include <string>

namespace {

using namespace shadelab;

template <typename Values>
auto namesOf(const Values& values) {
    std::map<std::string, std::ranges::range_value_t<Values>> names;
    for (auto v : values) names.emplace(toString(v), v);
    return names;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace shadelab::bench;
    // Google Benchmark parses its own flags; CLI11 would refuse them.
    if (argc >= 2 && std::string(argv[1]) == "reference") return runReferenceBenchmarks(argc - 1, argv + 1);

    CLI::App cli{"shadelab-bench: run time against error, headless (EGL or OSMesa). See docs/performance.md."};
    shadelab::cli::addConventions(cli, "shadelab-bench");
    cli.require_subcommand(1);

    auto* grid = cli.add_subcommand("grid", "Time and error against the analytic truth for a grid of configurations");
    bool quick = false, full = false;
    std::string grid_size = "512x512", csv;
    grid->add_flag("--quick", quick, "The CI subset: 19 configurations, under a minute");
    grid->add_flag("--full", full, "Every combination: 1098 configurations");
    grid->add_option("--size", grid_size, "Image size WxH")->capture_default_str();
    grid->add_option("--csv", csv, "Also write the results as CSV (plot with .ci/bench-plot.sh CSV PNG)");
    int passes = 2;
    grid->add_option("--passes", passes, "Time every configuration this many times and keep the lowest median")
        ->check(CLI::Range(1, 10))
        ->capture_default_str();
    grid->callback([&] {
        if (quick && full) throw CLI::ValidationError("--quick and --full", "choose one");
    });

    auto* targets = cli.add_subcommand("targets", "Measure the ratio targets of docs/performance.md (exit code 3 if one is missed)");
    std::string target_size = "512x512";
    int repeats = 3;
    targets->add_option("--size", target_size, "Image size WxH for targets 1, 2 and 4 (target 3 is 800x600)")
        ->capture_default_str();
    targets->add_option("--repeat", repeats, "Runs of the whole set; the range over them is reported")
        ->check(CLI::Range(1, 20))
        ->capture_default_str();

    auto* images = cli.add_subcommand("images", "Write GL | truth | error side by side for one configuration");
    GridConfig image_config;
    std::string image_size = "512x512", image_path;
    double gain = 10.0;
    images->add_option("-o,--output", image_path, "Image to write; its extension picks the format")->required();
    images->add_option("--size", image_size, "Size of each panel WxH")->capture_default_str();
    images->add_option("--shading", image_config.shading, "flat | gouraud | phong")
        ->transform(CLI::CheckedTransformer(namesOf(std::initializer_list{ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})))
        ->default_str("phong");
    images->add_option("--model", image_config.model, "phong | blinn-phong")
        ->transform(CLI::CheckedTransformer(namesOf(lightingModelIds())))
        ->default_str("blinn-phong");
    images->add_option("--specular", image_config.approx, "pow | schlick | spherical-gaussian")
        ->transform(CLI::CheckedTransformer(
            namesOf(std::initializer_list{SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian})))
        ->default_str("pow");
    images->add_option("--detail", image_config.sphere_detail, "UV sphere detail (stacks; slices = 2 x detail)")
        ->check(CLI::Range(3, 512))
        ->capture_default_str();
    images->add_option("--lights", image_config.lights, "Point lights (half of them out of reach)")
        ->check(CLI::Range(1, 16))
        ->capture_default_str();
    images->add_option("--gain", gain, "Factor applied to |GL - truth| in the third panel")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();

    std::string backend_name = shadelab::glBackendFromEnvironment();  // SHADELAB_GL_BACKEND, else auto
    for (CLI::App* rendering : {grid, targets, images})
        rendering->add_option("--backend", backend_name, "Headless GL backend: egl, osmesa or auto (EGL, then OSMesa); "
                                                           "default: $SHADELAB_GL_BACKEND, else auto")
            ->capture_default_str();

    cli.add_subcommand("reference", "Google Benchmark microbenchmarks of the CPU reference (takes its flags)");
    if (const auto exit_code = shadelab::cli::parse(cli, argc, argv)) return *exit_code;

    auto size = [](const std::string& text, int& width, int& height) {
        std::string error;
        const std::optional<ImageSize> parsed = parseImageSize(text, &error);
        if (!parsed) {
            std::cerr << "shadelab-bench: --size: " << error << "\n";
            return false;
        }
        width = parsed->width;
        height = parsed->height;
        return true;
    };
    const auto backend = parseGlBackend(backend_name);
    if (!backend) {
        std::cerr << "shadelab-bench: " << badGlBackendMessage("--backend", backend_name) << "\n";
        return 2;
    }
    int width = 0, height = 0;
    try {
        // An output that cannot be written fails now, not after minutes of measuring.
        if (grid->parsed() && !csv.empty()) checkWritable(csv);
        if (images->parsed()) {
            try {
                imageFormatForPath(image_path);
            } catch (const ImageError& e) {
                std::cerr << "shadelab-bench: -o: " << e.what() << "\n";
                return 2;
            }
            checkWritable(image_path);
        }
        const auto context = createHeadlessContext(*backend);
        if (grid->parsed()) {
            if (!size(grid_size, width, height)) return 2;
            const char* name = quick ? "quick" : full ? "full" : "sampled";
            return runGrid(quick ? quickGrid() : full ? fullGrid() : sampledGrid(), name, width, height, passes, csv);
        }
        if (targets->parsed()) {
            if (!size(target_size, width, height)) return 2;
            return runTargets(width, height, repeats);
        }
        if (!size(image_size, width, height)) return 2;
        return writeComparisonImage(image_config, width, height, gain, image_path);
    } catch (const std::exception& e) {
        std::cerr << "shadelab-bench: " << e.what() << "\n";
        return 1;
    }
}
