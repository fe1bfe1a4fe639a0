#include "bench/truth_image.h"

#include "shadelab/camera.h"
#include "shadelab/reference.h"
#include "shadelab/texture_reference.h"

#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>
#include <stdexcept>

namespace shadelab {

bool hasAnalyticTruth(const Scene& scene) {
    if (scene.objects.empty()) return false;
    for (const Object& object : scene.objects)
        if (object.mesh.shape != MeshShape::Sphere && object.mesh.shape != MeshShape::Icosphere) return false;
    return true;
}

namespace {
// One sphere object: the ray's nearest hit in front of the eye (t in (0, 1], 1 being the far plane),
// or -1.
double hitSphere(const glm::dmat4& inv_model, const Vec3& eye, const Vec3& to_far) {
    // The ray in object space, where the surface is the unit sphere.
    const Vec3 origin = Vec3(inv_model * glm::dvec4(eye, 1.0));
    const Vec3 dir = Vec3(inv_model * glm::dvec4(to_far, 0.0));
    const double a = glm::dot(dir, dir);
    const double b = 2.0 * glm::dot(origin, dir);
    const double c = glm::dot(origin, origin) - 1.0;
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0 || a <= 0.0) return -1.0;
    // Numerically stable roots (avoids cancellation when b is large).
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double t0 = q / a, t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
    const double t = t0 > 0.0 ? t0 : t1;
    return t > 0.0 && t <= 1.0 ? t : -1.0;
}
}  // namespace

Image renderTruthImage(const Scene& scene, int width, int height, const ResolvedObjs& resolved) {
    if (!hasAnalyticTruth(scene))
        throw std::invalid_argument("renderTruthImage: no analytic surface: every object must be a sphere or an icosphere");
    struct Sphere {
        glm::dmat4 model, inv_model;
        glm::dmat3 normal_matrix;
    };
    std::vector<Sphere> spheres;
    std::vector<MaterialMaps> maps;
    for (const Object& object : scene.objects) {
        const glm::dmat4 model = modelMatrix(object.transform);
        spheres.push_back({model, glm::inverse(model), normalMatrix(model)});
        maps.push_back(loadMaterialMaps(object.material, resolved));
    }
    const glm::dmat4 inv_view_proj =
        glm::inverse(projectionMatrix(scene.camera, double(width) / double(height)) * viewMatrix(scene.camera));
    const Vec3 eye = scene.camera.eye;

    Image image;
    image.width = width;
    image.height = height;
    image.pixels.resize(static_cast<std::size_t>(width) * height);
    for (int row = 0; row < height; ++row) {
        for (int x = 0; x < width; ++x) {
            // Row 0 is the top of the picture; GL's window y runs bottom-up.
            const double ndc_x = 2.0 * (x + 0.5) / width - 1.0;
            const double ndc_y = 1.0 - 2.0 * (row + 0.5) / height;
            glm::dvec4 far_point = inv_view_proj * glm::dvec4(ndc_x, ndc_y, 1.0, 1.0);
            far_point /= far_point.w;
            const Vec3 to_far = Vec3(far_point) - eye;
            glm::vec4& out = image.at(x, row);
            out = glm::vec4(glm::vec3(scene.background), 0.0f);
            // The nearest object along the ray (the depth test's choice).
            double t = -1.0;
            std::size_t nearest = 0;
            for (std::size_t i = 0; i < spheres.size(); ++i) {
                const double ti = hitSphere(spheres[i].inv_model, eye, to_far);
                if (ti > 0.0 && (t < 0.0 || ti < t)) {
                    t = ti;
                    nearest = i;
                }
            }
            if (t < 0.0) continue;
            const Sphere& sphere = spheres[nearest];
            const Vec3 object_point = Vec3(sphere.inv_model * glm::dvec4(eye, 1.0)) +
                                      t * Vec3(sphere.inv_model * glm::dvec4(to_far, 0.0));
            const Vec3 world_point = Vec3(sphere.model * glm::dvec4(object_point, 1.0));
            // From inside the sphere we see the inside: light the face that points to the eye.
            Vec3 world_normal = glm::normalize(sphere.normal_matrix * object_point);
            if (glm::dot(world_normal, eye - world_point) < 0.0) world_normal = -world_normal;
            // The UV sphere's uv at the exact point (docs/textures.md): u = φ/2π from +z towards +x, v from
            // the south pole (0) to the north pole (1). Sampled without derivatives: level 0, so a
            // trilinear map's truth is its bilinear value at the exact uv.
            const Vec3 unit = glm::normalize(object_point);
            double u = std::atan2(unit.x, unit.z) / (2.0 * std::numbers::pi);
            if (u < 0.0) u += 1.0;
            const double v = 1.0 - std::acos(std::clamp(unit.y, -1.0, 1.0)) / std::numbers::pi;
            const Material material = materialAt(scene.objects[nearest].material, maps[nearest], {u, v});
            const Vec3 color = shadeColor(scene, material, world_point, world_normal, eye);
            out = glm::vec4(glm::vec3(color), 1.0f);
        }
    }
    return image;
}

}  // namespace shadelab
