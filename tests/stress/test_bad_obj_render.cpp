// Bad OBJ files through the Renderer: each malformed file must make renderImage,
// renderDebug and captureVertexLighting throw MeshError with a message naming the file, in every
// pipeline, and never crash; the renderer keeps its previous mesh and draws on afterwards. Also a
// million-triangle OBJ rendered through every pipeline: finite everywhere, and it covers the image.
// (The loader's own messages are tested in test_mesh.cpp; this is the path a user takes.)
#include "shadelab/mesh.h"
#include "gl_test.h"
#include "shadelab/renderer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

const fs::path kObjDir = fs::path(SHADELAB_TEST_DATA_DIR) / "obj";

class BadObjRender : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        dir_ = fs::temp_directory_path() / ("shadelab-bad-obj-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
        GlTest::TearDown();
    }
    fs::path write(const std::string& name, const std::string& text) const {
        const fs::path path = dir_ / name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }

    static Scene objScene(const fs::path& obj, ShadingModel shading) {
        Scene scene = defaultScene();
        scene.objects[0].mesh = {MeshShape::Obj, 32, obj.string()};
        scene.shading = shading;
        scene.camera.eye = {0.4, 0.6, 3.0};
        scene.camera.target = {0.5, 0.5, 0.0};
        return scene;
    }

    fs::path dir_;
};

// The message of the MeshError that `f` throws, or a failure if it throws anything else or nothing.
template <typename F>
std::string meshErrorOf(F&& f, const std::string& what) {
    try {
        f();
    } catch (const MeshError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": threw a " << typeid(e).name() << " instead of MeshError: " << e.what();
        return {};
    }
    ADD_FAILURE() << what << ": did not throw";
    return {};
}

TEST_F(BadObjRender, EveryMalformedObjThrowsMeshErrorInEveryPipelineAndTheRendererRecovers) {
    std::vector<fs::path> bad = {
        kObjDir / "bad_index.obj",       kObjDir / "bad_normal_index.obj", kObjDir / "bad_number.obj",
        kObjDir / "comments_only.obj",   kObjDir / "empty.obj",            kObjDir / "garbage.obj",
        kObjDir / "missing_vertex.obj",  kObjDir / "nan_coordinate.obj",   kObjDir / "two_corner_face.obj",
        kObjDir / "zero_index.obj",      dir_ / "does_not_exist.obj",
    };
    // Finite in double but not in float (the GPU's vertex format): 1e39 overflows to inf.
    bad.push_back(write("float_overflow_vertex.obj", "v 0 0 0\nv 1 0 0\nv 0 1e39 0\nf 1 2 3\n"));
    bad.push_back(write("float_overflow_normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1e39 0 0\nf 1//1 2//1 3//1\n"));
    bad.push_back(write("binary.obj", std::string("v 0 0 0\n\0\x01\x02", 11)));
    bad.push_back(write("only_points.obj", "v 0 0 0\nv 1 0 0\np 1 2\nl 1 2\n"));
    // One byte over the size limit, sparse: refused from its size alone, nothing is read.
    const fs::path huge = dir_ / "huge.obj";
    std::ofstream(huge).close();
    fs::resize_file(huge, kMaxObjFileBytes + 1);
    bad.push_back(huge);
    bad.push_back(dir_);  // a folder

    Renderer renderer;
    const fs::path good = kObjDir / "cube_no_normals.obj";
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
        const Image before = renderer.renderImage({objScene(good, shading), good}, 16, 16);
        for (const fs::path& path : bad) {
            const Scene scene = objScene(path, shading);
            const std::string what = path.filename().string() + " (" + toString(shading) + ")";
            const std::string message = meshErrorOf([&] { renderer.renderImage({scene, path}, 16, 16); }, what);
            EXPECT_NE(message.find(path.filename().string()), std::string::npos) << what << ": " << message;
            meshErrorOf([&] { renderer.renderDebug({scene, path}, 16, 16); }, what + " renderDebug");
            if (shading != ShadingModel::Phong)
                meshErrorOf([&] { renderer.captureVertexLighting({scene, path}); }, what + " capture");
        }
        // The previous mesh is kept and the renderer still draws the same picture.
        const Image after = renderer.renderImage({objScene(good, shading), good}, 16, 16);
        EXPECT_EQ(before.pixels, after.pixels) << toString(shading);
    }
}

TEST_F(BadObjRender, MillionTriangleObjRendersFiniteInEveryPipeline) {
    // The grid of test_mesh.cpp's LoadsAMillionTriangles, folded into a gentle wave so the normals vary.
    const int columns = 500, rows = 1000;
    const fs::path path = dir_ / "million.obj";
    {
        std::FILE* file = std::fopen(path.c_str(), "wb");
        ASSERT_NE(file, nullptr);
        for (int j = 0; j <= rows; ++j)
            for (int i = 0; i <= columns; ++i)
                std::fprintf(file, "v %.6f %.6f 0\n", i / 250.0 - 1.0, j / 500.0 - 1.0);
        const int row = columns + 1;
        for (int j = 0; j < rows; ++j)
            for (int i = 0; i < columns; ++i) {
                const int a = j * row + i + 1;
                std::fprintf(file, "f %d %d %d\nf %d %d %d\n", a, a + 1, a + 1 + row, a, a + 1 + row, a + row);
            }
        std::fclose(file);
    }
    Renderer renderer;
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
        Scene scene = defaultScene();
        scene.objects[0].mesh = {MeshShape::Obj, 32, path.string()};
        scene.shading = shading;
        scene.camera.eye = {0.0, -0.5, 2.5};
        const auto start = std::chrono::steady_clock::now();
        const DebugImages images = renderer.renderDebug({scene, path}, 64, 64);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        long covered = 0, non_finite = 0;
        for (std::size_t i = 0; i < images.color.pixels.size(); ++i) {
            const glm::vec4& c = images.color.pixels[i];
            if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) ++non_finite;
            if (images.position.pixels[i].w != 0.0f) ++covered;
        }
        std::printf("[stress] million-triangle OBJ, %s: %.2f s (first render includes loading)\n", toString(shading), seconds);
        EXPECT_EQ(non_finite, 0) << toString(shading);
        EXPECT_GT(covered, 64 * 64 / 4) << toString(shading);
        // The polygon ids reach the far end of the mesh: every triangle made it to the GPU.
        float largest_id = 0.0f;
        for (const glm::vec4& p : images.polygon.pixels) largest_id = std::max(largest_id, p.x);
        EXPECT_GT(largest_id, 900000.0f) << toString(shading);
    }
}

}  // namespace
}  // namespace shadelab
