#include "core/raytrace/ray_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <embree3/rtcore.h>

namespace facet::rt {

namespace {

// What the MASK filter needs for one instance: uvs per vertex, triangles, and the alpha source.
struct MaskData {
    std::vector<glm::vec2> uv;  // the base-colour slot's uv set, per vertex
    std::vector<std::uint32_t> indices;
    glm::mat3 uv_transform{1.0f};
    float factor_alpha = 1.0f;
    float cutoff = 0.5f;
    const Image* image = nullptr;  // points into RayScene::Impl::images (owned copies)
};

float texel_alpha(const Image& img, int x, int y) {
    x = ((x % img.width) + img.width) % img.width;  // repeat wrap (the glTF default sampler)
    y = ((y % img.height) + img.height) % img.height;
    const int c = img.channels;
    const int a = c == 4 ? 3 : (c == 2 ? 1 : -1);
    if (a < 0) return 1.0f;
    const std::size_t i =
        (std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * std::size_t(c) +
        std::size_t(a);
    return img.is_float ? img.f32[i] : float(img.u8[i]) / 255.0f;
}

// Bilinear at level 0; uv (0,0) is the top-left of the image (rows stored top first).
float sample_alpha(const Image& img, glm::vec2 uv) {
    const float x = uv.x * float(img.width) - 0.5f, y = uv.y * float(img.height) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const int x0 = int(fx), y0 = int(fy);
    const float tx = x - fx, ty = y - fy;
    const float a00 = texel_alpha(img, x0, y0), a10 = texel_alpha(img, x0 + 1, y0);
    const float a01 = texel_alpha(img, x0, y0 + 1), a11 = texel_alpha(img, x0 + 1, y0 + 1);
    return (a00 * (1 - tx) + a10 * tx) * (1 - ty) + (a01 * (1 - tx) + a11 * tx) * ty;
}

float mask_alpha(const MaskData& m, unsigned prim, float u, float v) {
    const std::size_t base = std::size_t(prim) * 3;
    if (base + 2 >= m.indices.size()) return 1.0f;
    const glm::vec2 uv = (1.0f - u - v) * m.uv[m.indices[base]] + u * m.uv[m.indices[base + 1]] +
                         v * m.uv[m.indices[base + 2]];
    float alpha = m.factor_alpha;
    if (m.image && !m.image->empty()) {
        const glm::vec3 t = m.uv_transform * glm::vec3(uv, 1.0f);
        alpha *= sample_alpha(*m.image, glm::vec2(t));
    }
    return alpha;
}

// Rejects hits on cut-out texels (alpha < cutoff): the ray goes on as if the triangle had a hole.
void mask_filter(const RTCFilterFunctionNArguments* args) {
    const auto* m = static_cast<const MaskData*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const float u = RTCHitN_u(args->hit, args->N, i), v = RTCHitN_v(args->hit, args->N, i);
        const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
        if (mask_alpha(*m, prim, u, v) < m->cutoff) args->valid[i] = 0;
    }
}

void error_callback(void*, RTCError code, const char* message) {
    // Errors surface as exceptions from the calls that check rtcGetDeviceError; keep the text.
    (void)code;
    (void)message;
}

RTCRay to_rtc(const Ray& r) {
    RTCRay out{};
    out.org_x = r.origin.x;
    out.org_y = r.origin.y;
    out.org_z = r.origin.z;
    out.dir_x = r.direction.x;
    out.dir_y = r.direction.y;
    out.dir_z = r.direction.z;
    out.tnear = r.tnear;
    out.tfar = r.tfar;
    out.mask = 0xffffffffu;
    out.flags = 0;
    out.time = 0.0f;
    out.id = 0;
    return out;
}

}  // namespace

struct RayScene::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<std::unique_ptr<MaskData>> masks;
    std::vector<std::unique_ptr<Image>> images;  // alpha sources of MASK materials (copies)
    std::vector<int> image_of_texture;           // Scene::textures index → images index
    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
    void check(const char* what) const {
        const RTCError e = rtcGetDeviceError(device);
        if (e != RTC_ERROR_NONE)
            throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                                     std::to_string(int(e)) + ")");
    }
};

float shadow_ray_offset(const Bounds& b) {
    if (!b.valid()) return 1e-4f;
    const float size = std::max(b.radius(), 1e-6f);
    const float magnitude = std::max({std::abs(b.min.x), std::abs(b.min.y), std::abs(b.min.z),
                                      std::abs(b.max.x), std::abs(b.max.y), std::abs(b.max.z)});
    // 1e-4 of the scene's size (interpolation error scales with it), and at least ~16 float
    // ulps of the largest coordinate (2^-23 · 16 ≈ 1.9e-6): positions 1e4 units out are only
    // known to ~1e-3.
    return std::max(1e-4f * size, 2e-6f * magnitude);
}

RayScene::RayScene(const Scene& scene, RaySceneOptions options)
    : impl_(std::make_unique<Impl>()), options_(options) {
    if (options_.threads < 1) options_.threads = 1;
    const std::string config = "threads=" + std::to_string(options_.threads);
    impl_->device = rtcNewDevice(config.c_str());
    if (!impl_->device) throw std::runtime_error("Embree: cannot create a device");
    rtcSetDeviceErrorFunction(impl_->device, error_callback, nullptr);
    impl_->scene = rtcNewScene(impl_->device);
    rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
    impl_->image_of_texture.assign(scene.textures.size(), -1);

    for (std::size_t inst = 0; inst < scene.instances.size(); ++inst) {
        const MeshInstance& mi = scene.instances[inst];
        // Keep geometry ids equal to instance indices: an unusable instance gets an empty geometry.
        RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        const MeshData* mesh = (mi.mesh >= 0 && std::size_t(mi.mesh) < scene.meshes.size())
                                   ? &scene.meshes[std::size_t(mi.mesh)]
                                   : nullptr;
        const Material* mat = nullptr;
        if (mesh && mesh->material >= 0 && std::size_t(mesh->material) < scene.materials.size())
            mat = &scene.materials[std::size_t(mesh->material)];
        const bool blend = mat && mat->alpha_mode == AlphaMode::Blend;
        std::size_t tris = (mesh && !blend) ? mesh->indices.size() / 3 : 0;
        const std::size_t verts = (mesh && !blend) ? mesh->vertices.size() : 0;

        auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               std::max<std::size_t>(verts, 1)));
        auto* ib = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(unsigned), std::max<std::size_t>(tris, 1)));
        if (!vb || !ib) impl_->check("buffer allocation");
        for (std::size_t v = 0; v < verts; ++v) {
            const glm::vec3 p =
                glm::vec3(mi.transform * glm::vec4(mesh->vertices[v].position, 1.0f));
            vb[3 * v] = p.x;
            vb[3 * v + 1] = p.y;
            vb[3 * v + 2] = p.z;
            bounds_.extend(p);
        }
        if (verts == 0) vb[0] = vb[1] = vb[2] = 0.0f;
        std::size_t kept = 0;
        for (std::size_t t = 0; t < tris; ++t) {
            const std::uint32_t a = mesh->indices[3 * t], b = mesh->indices[3 * t + 1],
                                c = mesh->indices[3 * t + 2];
            // Out-of-range indices would crash Embree: such triangles become degenerate (ignored).
            const bool ok = a < verts && b < verts && c < verts;
            ib[3 * t] = ok ? a : 0;
            ib[3 * t + 1] = ok ? b : 0;
            ib[3 * t + 2] = ok ? c : 0;
            kept += ok ? 1 : 0;
        }
        if (tris == 0) {
            ib[0] = ib[1] = ib[2] = 0;
            rtcSetGeometryMask(geom, 0);  // never hit
        }
        triangles_ += kept;

        if (mat && mat->alpha_mode == AlphaMode::Mask &&
            options_.alpha_mask == AlphaMaskPolicy::Filter && tris) {
            auto md = std::make_unique<MaskData>();
            md->factor_alpha = mat->base_color_factor.a;
            md->cutoff = mat->alpha_cutoff;
            md->indices = mesh->indices;
            const int set = mat->base_color.uv_set;
            md->uv.reserve(verts);
            for (std::size_t v = 0; v < verts; ++v)
                md->uv.push_back(set == 1 ? mesh->vertices[v].uv1 : mesh->vertices[v].uv0);
            md->uv_transform = mat->base_color.uv_transform;
            const int tex = mat->base_color.texture;
            if (tex >= 0 && std::size_t(tex) < scene.textures.size()) {
                int& slot = impl_->image_of_texture[std::size_t(tex)];
                if (slot < 0) {
                    impl_->images.push_back(
                        std::make_unique<Image>(scene.textures[std::size_t(tex)].image));
                    slot = int(impl_->images.size()) - 1;
                }
                md->image = impl_->images[std::size_t(slot)].get();
            }
            rtcSetGeometryUserData(geom, md.get());
            rtcSetGeometryOccludedFilterFunction(geom, mask_filter);
            rtcSetGeometryIntersectFilterFunction(geom, mask_filter);
            impl_->masks.push_back(std::move(md));
        }
        rtcCommitGeometry(geom);
        const unsigned id = rtcAttachGeometry(impl_->scene, geom);
        rtcReleaseGeometry(geom);
        if (id != unsigned(inst))
            throw std::logic_error("Embree: geometry ids must follow instances");
    }
    rtcCommitScene(impl_->scene);
    impl_->check("building the BVH");
}

RayScene::~RayScene() = default;

bool RayScene::occluded(const Ray& ray) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r = to_rtc(ray);
    rtcOccluded1(impl_->scene, &ctx, &r);
    return r.tfar == -std::numeric_limits<float>::infinity();
}

std::optional<Hit> RayScene::intersect(const Ray& ray) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray = to_rtc(ray);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    Hit h;
    h.t = rh.ray.tfar;
    h.instance = int(rh.hit.geomID);
    h.primitive = int(rh.hit.primID);
    h.barycentric = {rh.hit.u, rh.hit.v};
    const glm::vec3 n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    const float len = glm::length(n);
    h.geom_normal = len > 0.0f ? n / len : n;
    return h;
}

void RayScene::occluded(std::span<const Ray> rays, std::span<std::uint8_t> blocked,
                        int threads) const {
    if (blocked.size() < rays.size())
        throw std::invalid_argument("RayScene::occluded: result span too small");
    const int n_threads = std::max(1, threads > 0 ? threads : options_.threads);
    const std::size_t count = rays.size();
    // Streams of this many rays per rtcOccluded1M call: large enough for Embree to regroup them
    // into packets, small enough to stay in cache.
    constexpr std::size_t kStream = 256;
    auto work = [&](std::size_t begin, std::size_t end) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        RTCRay stream[kStream];
        for (std::size_t i = begin; i < end; i += kStream) {
            const std::size_t m = std::min(kStream, end - i);
            for (std::size_t k = 0; k < m; ++k)
                stream[k] = to_rtc(rays[i + k]);
            rtcOccluded1M(impl_->scene, &ctx, stream, unsigned(m), sizeof(RTCRay));
            for (std::size_t k = 0; k < m; ++k)
                blocked[i + k] = stream[k].tfar == -std::numeric_limits<float>::infinity() ? 1 : 0;
        }
    };
    if (n_threads == 1 || count < 4096) {
        work(0, count);
        return;
    }
    // Interleaved chunks balance the load when one part of the image is much costlier.
    const std::size_t chunk = 16384;
    std::vector<std::thread> pool;
    pool.reserve(std::size_t(n_threads));
    for (int t = 0; t < n_threads; ++t)
        pool.emplace_back([&, t] {
            for (std::size_t b = std::size_t(t) * chunk; b < count;
                 b += std::size_t(n_threads) * chunk)
                work(b, std::min(count, b + chunk));
        });
    for (auto& th : pool)
        th.join();
}

}  // namespace facet::rt
