// grid_run.cpp — the grid run, its Pareto front, summary tables, CSV and comparison image.
#include "bench/grid_run.h"

#include "shadelab/file_writer.h"
#include "shadelab/image.h"
#include "shadelab/lighting_models.h"
#include "shadelab/renderer.h"
#include "bench/truth_image.h"

#include <glm/common.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <functional>
#include <map>
#include <optional>
#include <string_view>

namespace shadelab::bench {
namespace {

using Clock = std::chrono::steady_clock;

RenderOptions optionsFor(const GridConfig& config) {
    RenderOptions options;
    options.specialize = config.specialize;
    options.cull_lights = config.cull;
    return options;
}

// The truth depends on the lighting model, the lights, the objects and the maps only (each filter has its
// own truth: nearest samples texels, the others bilinearly, see truth_image.h): tessellation, shading, program,
// culling and the specular approximation are what is measured against it (the truth uses exact pow).
std::string textureText(const GridConfig& config) { return config.textures ? toString(config.filter) : "off"; }

std::string truthKey(const GridConfig& config) {
    return std::string(toString(config.model)) + "/" + std::to_string(config.lights) + "/" + std::to_string(config.objects) +
           "/" + textureText(config);
}

Image truthFor(const GridConfig& config, int width, int height) {
    Scene exact = gridScene(config);
    exact.options.specular_approx = SpecularApprox::Pow;
    return renderTruthImage(exact, width, height);
}

// Configurations are compared (Pareto front) only when they draw the same lighting: errors of
// different scenes are not comparable.
bool sameScene(const GridConfig& a, const GridConfig& b) {
    return a.model == b.model && a.lights == b.lights && a.objects == b.objects && a.textures == b.textures &&
           (!a.textures || a.filter == b.filter);
}

const GridResult* find(const std::vector<GridResult>& results, const std::function<bool(const GridConfig&)>& match) {
    for (const GridResult& r : results)
        if (match(r.config)) return &r;
    return nullptr;
}

void printRow(const GridResult& r, int pixels) {
    std::printf("%-58s %8.3f %7.3f %9.5f %9.6f %7.2f %9.5f %6.2f %3d%s\n", r.config.name().c_str(), r.timing.median_ms,
                r.timing.p75_ms - r.timing.p25_ms, r.error.max_abs, r.error.rmse, r.error.psnr_db, r.error.p999_abs,
                100.0 * double(r.error.differ_8bit) / double(pixels), r.lights_drawn, r.pareto ? "  *" : "");
}

void printHeader() {
    std::printf("%-58s %8s %7s %9s %9s %7s %9s %6s %3s\n", "configuration", "ms/frame", "iqr_ms", "max_abs", "rmse",
                "psnr", "p99.9", "8bit%", "drawn");
}

// The object counts: 1, 24 and 256 spheres of 16x32 covering about the same pixels (Blinn-Phong,
// specialised, culled, pow), per shading and light count; the overhead per object is
// (frame(N) - frame(1)) / (N - 1).
void printObjectCounts(const std::vector<GridResult>& results) {
    std::printf("\nObject count (16x32 spheres covering about the same pixels): ms/frame for 1 | 24 | 256, overhead"
                " per object (ms)\n");
    for (ShadingModel s : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (int lights : {1, 4, 16}) {
            const GridResult* by_count[3] = {};
            const int counts[3] = {1, 24, 256};
            for (int k = 0; k < 3; ++k)
                by_count[k] = find(results, [&](const GridConfig& c) {
                    return !c.textures && c.shading == s && c.sphere_detail == 16 && c.model == LightingModel::BlinnPhong &&
                           c.lights == lights && c.specialize && c.cull && c.approx == SpecularApprox::Pow &&
                           c.objects == counts[k];
                });
            if (!by_count[0] || (!by_count[1] && !by_count[2])) continue;
            std::printf("  %-8s L%-3d %9.3f", toString(s), lights, by_count[0]->timing.median_ms);
            for (int k = 1; k < 3; ++k) {
                if (!by_count[k]) {
                    std::printf(" %9s %12s", "-", "");
                    continue;
                }
                const double overhead = (by_count[k]->timing.median_ms - by_count[0]->timing.median_ms) / (counts[k] - 1);
                std::printf(" %9.3f (%+.4f/obj)", by_count[k]->timing.median_ms, overhead);
            }
            std::printf("\n");
        }
}

// Textures off and on with each filter (32x64, Blinn-Phong, specialised, culled, pow), per shading and
// light count: ms/frame, the ratio to untextured, and the rmse against each one's own truth.
void printTextures(const std::vector<GridResult>& results) {
    bool header = false;
    for (ShadingModel s : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (int lights : {1, 4, 16}) {
            const auto get = [&](bool textures, Filter filter) {
                return find(results, [&](const GridConfig& c) {
                    return c.objects == 1 && c.shading == s && c.sphere_detail == 32 && c.model == LightingModel::BlinnPhong &&
                           c.lights == lights && c.specialize && c.cull && c.approx == SpecularApprox::Pow &&
                           c.textures == textures && (!textures || c.filter == filter);
                });
            };
            const GridResult* off = get(false, Filter::Nearest);
            const GridResult* on[3] = {get(true, Filter::Nearest), get(true, Filter::Linear), get(true, Filter::Trilinear)};
            if (!off || (!on[0] && !on[1] && !on[2])) continue;
            if (!header) {
                std::printf("\nTextures (32x64, Blinn-Phong, specialised, culled, pow; 256x256 diffuse + specular map, uv "
                            "scale 4x2): ms/frame (x untextured) rmse\n");
                std::printf("%-16s %-24s %-24s %-24s %-24s\n", "shading", "off", "nearest", "linear", "trilinear");
                header = true;
            }
            char cells[4][64];
            std::snprintf(cells[0], sizeof cells[0], "%.3f %.5f", off->timing.median_ms, off->error.rmse);
            for (int k = 0; k < 3; ++k) {
                if (on[k])
                    std::snprintf(cells[k + 1], sizeof cells[k + 1], "%.3f (x%.2f) %.5f", on[k]->timing.median_ms,
                                  on[k]->timing.median_ms / off->timing.median_ms, on[k]->error.rmse);
                else
                    std::snprintf(cells[k + 1], sizeof cells[k + 1], "-");
            }
            const std::string row = std::string(toString(s)) + " L" + std::to_string(lights);
            std::printf("%-16s %-24s %-24s %-24s %-24s\n", row.c_str(), cells[0], cells[1], cells[2], cells[3]);
        }
}

// Summary tables: each holds everything else fixed and varies one choice.
void printSummaries(const std::vector<GridResult>& results) {
    printObjectCounts(results);
    printTextures(results);
    std::printf("\nTessellation x shading (Blinn-Phong, 4 lights, specialised, culled, pow): ms/frame | rmse | max_abs\n");
    std::printf("%-8s", "detail");
    for (ShadingModel s : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        std::printf(" %-31s", toString(s));
    std::printf("\n");
    for (int detail : {8, 16, 32, 64, 128}) {
        bool any = false;
        std::string line = std::to_string(detail) + "x" + std::to_string(2 * detail);
        char cell[96];
        std::printf("%-8s", line.c_str());
        for (ShadingModel s : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
            const GridResult* r = find(results, [&](const GridConfig& c) {
                return c.objects == 1 && !c.textures && c.shading == s && c.sphere_detail == detail && c.model == LightingModel::BlinnPhong &&
                       c.lights == 4 && c.specialize && c.cull && c.approx == SpecularApprox::Pow;
            });
            if (r) {
                any = true;
                std::snprintf(cell, sizeof cell, "%6.3f | %.5f | %.4f", r->timing.median_ms, r->error.rmse, r->error.max_abs);
            } else {
                std::snprintf(cell, sizeof cell, "-");
            }
            std::printf(" %-31s", cell);
        }
        std::printf("%s\n", any ? "" : "  (not in this grid)");
    }

    std::printf("\nSpecular approximations (specialised, culled, Blinn-Phong): ms/frame, rmse, max_abs\n");
    std::printf("%-22s %-6s %-34s %-34s %-34s\n", "mesh", "lights", "pow", "schlick", "spherical-gaussian");
    for (ShadingModel s : {ShadingModel::Gouraud, ShadingModel::Phong})
        for (int detail : {16, 64})
            for (int lights : {1, 4, 16}) {
                std::string cells[3];
                bool any = false;
                int i = 0;
                for (SpecularApprox a : {SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian}) {
                    const GridResult* r = find(results, [&](const GridConfig& c) {
                        return c.objects == 1 && !c.textures && c.shading == s && c.sphere_detail == detail && c.model == LightingModel::BlinnPhong &&
                               c.lights == lights && c.specialize && c.cull && c.approx == a;
                    });
                    char cell[96] = "-";
                    if (r) {
                        any = true;
                        std::snprintf(cell, sizeof cell, "%6.3f  %.6f  %.5f", r->timing.median_ms, r->error.rmse,
                                      r->error.max_abs);
                    }
                    cells[i++] = cell;
                }
                if (!any) continue;
                const std::string mesh = std::string(toString(s)) + " " + std::to_string(detail) + "x" +
                                         std::to_string(2 * detail);
                std::printf("%-22s %-6d %-34s %-34s %-34s\n", mesh.c_str(), lights, cells[0].c_str(), cells[1].c_str(),
                            cells[2].c_str());
            }

    std::printf("\nProgram and culling (Blinn-Phong, pow): ms/frame; generic/specialised and nocull/cull ratios; "
                "rmse equal?\n");
    std::printf("%-22s %-6s %9s %9s %9s %9s %8s %8s %s\n", "mesh", "lights", "spec+cull", "spec", "gen+cull", "generic",
                "gen/spec", "nocull/c", "same error");
    for (ShadingModel s : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (int detail : {8, 16, 32, 64, 128})
            for (int lights : {1, 4, 16}) {
                auto get = [&](bool specialize, bool cull) {
                    return find(results, [&](const GridConfig& c) {
                        return c.objects == 1 && !c.textures && c.shading == s && c.sphere_detail == detail && c.model == LightingModel::BlinnPhong &&
                               c.lights == lights && c.specialize == specialize && c.cull == cull &&
                               c.approx == SpecularApprox::Pow;
                    });
                };
                const GridResult* sc = get(true, true);
                const GridResult* sn = get(true, false);
                const GridResult* gc = get(false, true);
                const GridResult* gn = get(false, false);
                if (!sc || !sn || !gc || !gn) continue;
                const double worst_difference =
                    std::max({std::abs(sn->error.rmse - sc->error.rmse), std::abs(gc->error.rmse - sc->error.rmse),
                              std::abs(gn->error.rmse - sc->error.rmse)});
                const std::string mesh = std::string(toString(s)) + " " + std::to_string(detail) + "x" +
                                         std::to_string(2 * detail);
                std::printf("%-22s %-6d %9.3f %9.3f %9.3f %9.3f %8.2f %8.2f %s (%.1e)\n", mesh.c_str(), lights,
                            sc->timing.median_ms, sn->timing.median_ms, gc->timing.median_ms, gn->timing.median_ms,
                            gc->timing.median_ms / sc->timing.median_ms, sn->timing.median_ms / sc->timing.median_ms,
                            worst_difference < 1e-5 ? "yes" : "NO", worst_difference);
            }
}

// Throws WriteError naming the path and the reason.
void writeCsv(const std::vector<GridResult>& results, const std::string& path) {
    std::ostringstream csv;
    csv << "shading,detail,model,lights,program,culling,specular,ms_per_frame,ms_p25,ms_p75,first_frame_ms,frames,"
           "max_abs,rmse,psnr_db,p999_abs,differ_8bit,coverage_mismatch,covered,lights_drawn,pareto,textures,filter,name,"
           "variant\n";
    for (const GridResult& r : results) {
        const GridConfig& c = r.config;
        csv << toString(c.shading) << ',' << c.sphere_detail << ',' << toString(c.model) << ',' << c.lights << ','
            << (c.specialize ? "specialised" : "generic") << ',' << (c.cull ? "on" : "off") << ','
            << toString(c.approx) << ',' << r.timing.median_ms << ',' << r.timing.p25_ms << ',' << r.timing.p75_ms
            << ',' << r.timing.first_ms << ',' << r.timing.frames << ',' << r.error.max_abs << ',' << r.error.rmse
            << ',' << r.error.psnr_db << ',' << r.error.p999_abs << ',' << r.error.differ_8bit << ','
            << r.error.coverage_mismatch << ',' << r.error.covered << ',' << r.lights_drawn << ','
            << (r.pareto ? 1 : 0) << ',' << (c.textures ? "on" : "off") << ','
            << (c.textures ? toString(c.filter) : "-") << ",\"" << c.name() << "\",\"" << r.variant << "\"\n";
    }
    writeFile(path, csv.str());
}

}  // namespace

void markParetoFront(std::vector<GridResult>& results) {
    for (GridResult& a : results) {
        a.pareto = std::none_of(results.begin(), results.end(), [&](const GridResult& b) {
            if (&a == &b || !sameScene(a.config, b.config)) return false;
            const bool no_worse = b.timing.median_ms <= a.timing.median_ms && b.error.rmse <= a.error.rmse;
            const bool better = b.timing.median_ms < a.timing.median_ms || b.error.rmse < a.error.rmse;
            return no_worse && better;
        });
    }
}

int runGrid(const std::vector<GridConfig>& grid, const std::string& grid_name, int width, int height, int passes,
            const std::string& csv_path) {
    const auto start = Clock::now();
    Renderer renderer;
    std::printf("shadelab-bench grid (%s, %zu configurations, %dx%d, best of %d pass%s) on %s, %s\n", grid_name.c_str(),
                grid.size(), width, height, passes, passes == 1 ? "" : "es", Renderer::glRendererString().c_str(),
                llvmpipeThreadsNote().c_str());
    std::printf("Time: median of >= 15 frames and >= 0.3 s, each frame timed to glFinish; the lowest median over the "
                "passes is kept (other processes only ever add time); iqr = p75 - p25 of that pass.\n"
                "Error: against the analytic sphere lit by the double reference (exact pow), over pixels both "
                "cover; 8bit%% = pixels whose 8-bit RGB differs (all pixels).\n\n");
    std::map<std::string, Image> truths;
    std::vector<GridResult> results(grid.size());
    for (int pass = 0; pass < passes; ++pass) {
        const bool last = pass + 1 == passes;
        if (last) printHeader();
        else std::printf("pass %d of %d ...\n", pass + 1, passes);
        std::fflush(stdout);
        for (std::size_t i = 0; i < grid.size(); ++i) {
            const GridConfig& config = grid[i];
            const Contender contender{gridScene(config), optionsFor(config)};
            GridResult& r = results[i];
            const FrameTiming timing = timeFrames(renderer, contender, width, height);
            if (pass == 0) {
                r.config = config;
                r.timing = timing;
                r.variant = renderer.stats().variant;
                r.lights_drawn = renderer.stats().lights_drawn;
                auto truth = truths.find(truthKey(config));
                if (truth == truths.end()) truth = truths.emplace(truthKey(config), truthFor(config, width, height)).first;
                renderer.options() = contender.options;
                r.error = compareImages(renderer.renderImage(contender.scene, width, height), truth->second);
            } else if (timing.median_ms < r.timing.median_ms) {
                const double first_ms = r.timing.first_ms;  // the pass that compiled the program
                r.timing = timing;
                r.timing.first_ms = first_ms;
            }
            if (last) {
                printRow(r, width * height);
                std::fflush(stdout);
            }
        }
    }
    markParetoFront(results);
    std::printf("\nPareto fronts per scene (lighting model, lights and texture filter), fastest first: no other "
                "configuration of the same scene is at least as fast and as accurate (RMSE), and better in one.\n");
    for (LightingModel model : lightingModelIds())
        for (int lights : {1, 4, 16})
            for (const char* textures : {"off", "nearest", "linear", "trilinear"}) {
                std::vector<const GridResult*> front;
                for (const GridResult& r : results)
                    if (r.pareto && r.config.model == model && r.config.lights == lights && textureText(r.config) == textures)
                        front.push_back(&r);
                if (front.empty()) continue;
                std::sort(front.begin(), front.end(), [](const GridResult* a, const GridResult* b) {
                    return a->timing.median_ms < b->timing.median_ms;
                });
                std::printf(" %s, %d light%s%s%s:\n", toString(model), lights, lights == 1 ? "" : "s",
                            std::string_view(textures) == "off" ? "" : ", textures ", std::string_view(textures) == "off" ? "" : textures);
                for (const GridResult* r : front)
                    std::printf("  %-58s %8.3f ms  rmse %.6f  max %.5f\n", r->config.name().c_str(), r->timing.median_ms,
                                r->error.rmse, r->error.max_abs);
            }
    printSummaries(results);

    if (!csv_path.empty()) {
        writeCsv(results, csv_path);
        std::printf("\nwrote %s (plot: .ci/bench-plot.sh %s PLOT.png)\n", csv_path.c_str(), csv_path.c_str());
    }
    std::printf("grid run took %.1f s\n", std::chrono::duration<double>(Clock::now() - start).count());
    return 0;
}

int writeComparisonImage(const GridConfig& config, int width, int height, double error_gain,
                         const std::string& png_path) {
    Renderer renderer;
    renderer.options() = optionsFor(config);
    const Scene scene = gridScene(config);
    const Image gl = renderer.renderImage(scene, width, height);
    const Image truth = truthFor(config, width, height);
    const ImageMetrics m = compareImages(gl, truth);
    Image strip;
    strip.width = 3 * width;
    strip.height = height;
    strip.pixels.resize(static_cast<std::size_t>(strip.width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec4& a = gl.at(x, y);
            const glm::vec4& b = truth.at(x, y);
            strip.at(x, y) = a;
            strip.at(width + x, y) = b;
            glm::vec4 difference{0.0f, 0.0f, 0.0f, 1.0f};
            if ((a.a > 0.5f) != (b.a > 0.5f))
                difference = {1.0f, 0.0f, 1.0f, 1.0f};
            else if (a.a > 0.5f)
                difference = glm::vec4(glm::abs(glm::vec3(a) - glm::vec3(b)) * static_cast<float>(error_gain), 1.0f);
            strip.at(2 * width + x, y) = difference;
        }
    writeImage(strip, png_path);  // the format follows the extension
    std::printf("%s: GL | truth | |GL - truth| x %g (magenta: covered in one only)\n  rmse %.6f, max_abs %.5f, "
                "coverage mismatch %zu px\nwrote %s\n",
                config.name().c_str(), error_gain, m.rmse, m.max_abs, m.coverage_mismatch, png_path.c_str());
    return 0;
}

}  // namespace shadelab::bench
