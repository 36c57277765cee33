// Tangent generation. Conventions (scene.h): uv (0,0) is the image's top-left, so the bitangent
// that a normal map's green channel follows is -dP/dv; B = w * cross(N, T).
#include "core/scene/tangents.h"

#include <algorithm>
#include <cmath>

namespace facet {
namespace {

bool finite3(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

glm::vec2 uv_of(const Vertex& v, int set) {
    return set == 1 ? v.uv1 : v.uv0;
}

// Angle at corner p0 of triangle (p0, p1, p2).
float corner_angle(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
    const glm::vec3 a = p1 - p0, b = p2 - p0;
    const float la = glm::length(a), lb = glm::length(b);
    if (!(la > 0.0f) || !(lb > 0.0f)) return 0.0f;
    return std::acos(glm::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
}

}  // namespace

glm::vec3 any_perpendicular(const glm::vec3& n) {
    // Frisvad-style: cross with the axis least aligned with n.
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 t = glm::cross(axis, n);
    const float len = glm::length(t);
    return len > 0.0f ? t / len : glm::vec3(1, 0, 0);
}

std::size_t repair_normals(MeshData& mesh) {
    std::vector<char> bad(mesh.vertices.size(), 0);
    std::size_t count = 0;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec3 n = mesh.vertices[i].normal;
        const float len = glm::length(n);
        if (!finite3(n) || !(len > 1e-12f) || !std::isfinite(len)) {
            bad[i] = 1;
            ++count;
        }
    }
    if (count) {
        std::vector<glm::vec3> acc(mesh.vertices.size(), glm::vec3(0.0f));
        for (std::size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
            const std::uint32_t i0 = mesh.indices[f], i1 = mesh.indices[f + 1],
                                i2 = mesh.indices[f + 2];
            const glm::vec3 fn =
                glm::cross(mesh.vertices[i1].position - mesh.vertices[i0].position,
                           mesh.vertices[i2].position - mesh.vertices[i0].position);
            if (!finite3(fn)) continue;
            for (std::uint32_t i : {i0, i1, i2})
                if (bad[i]) acc[i] += fn;
        }
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
            if (bad[i]) {
                const float len = glm::length(acc[i]);
                mesh.vertices[i].normal =
                    len > 0.0f && std::isfinite(len) ? acc[i] / len : glm::vec3(0, 1, 0);
            }
    }
    for (auto& v : mesh.vertices)
        v.normal = glm::normalize(v.normal);
    return count;
}

std::size_t generate_tangents(MeshData& mesh, int uv_set) {
    const std::size_t nv = mesh.vertices.size();
    // Accumulators per vertex and handedness (0: w = +1, 1: w = -1).
    struct Acc {
        glm::vec3 t{0.0f}, b{0.0f};
        float weight = 0.0f;
    };
    std::vector<Acc> acc(nv * 2);
    const std::size_t nf = mesh.indices.size() / 3;
    std::vector<signed char> face_sign(nf, 0);  // +1 / -1, 0 = degenerate

    for (std::size_t f = 0; f < nf; ++f) {
        const std::uint32_t idx[3] = {mesh.indices[3 * f], mesh.indices[3 * f + 1],
                                      mesh.indices[3 * f + 2]};
        const Vertex& v0 = mesh.vertices[idx[0]];
        const Vertex& v1 = mesh.vertices[idx[1]];
        const Vertex& v2 = mesh.vertices[idx[2]];
        const glm::vec3 e1 = v1.position - v0.position, e2 = v2.position - v0.position;
        // s = u, t = -v (towards the image's top): the normal map's frame.
        const glm::vec2 w0 = uv_of(v0, uv_set), w1 = uv_of(v1, uv_set), w2 = uv_of(v2, uv_set);
        const float s1 = w1.x - w0.x, t1 = -(w1.y - w0.y);
        const float s2 = w2.x - w0.x, t2 = -(w2.y - w0.y);
        const float det = s1 * t2 - s2 * t1;
        // Relative threshold: uv areas of tiny charts are legitimately small.
        const float scale = std::max({std::abs(s1 * t2), std::abs(s2 * t1), 1e-30f});
        if (!std::isfinite(det) || std::abs(det) <= scale * 1e-6f) continue;
        const glm::vec3 tf = (e1 * t2 - e2 * t1) / det;
        const glm::vec3 bf = (e2 * s1 - e1 * s2) / det;
        if (!finite3(tf) || !finite3(bf)) continue;
        const glm::vec3 fn = glm::cross(e1, e2);
        // Handedness of the face: is (T, B, N_face) right-handed?
        const float orient = glm::dot(glm::cross(fn, tf), bf);
        if (!(std::abs(orient) > 0.0f) || !std::isfinite(orient)) continue;
        const int sign_slot = orient > 0.0f ? 0 : 1;
        face_sign[f] = orient > 0.0f ? 1 : -1;
        for (int c = 0; c < 3; ++c) {
            const Vertex& v = mesh.vertices[idx[c]];
            const float angle = corner_angle(v.position, mesh.vertices[idx[(c + 1) % 3]].position,
                                             mesh.vertices[idx[(c + 2) % 3]].position);
            if (!(angle > 0.0f)) continue;
            const glm::vec3 n = v.normal;
            glm::vec3 tp = tf - n * glm::dot(n, tf);
            glm::vec3 bp = bf - n * glm::dot(n, bf);
            const float lt = glm::length(tp), lb = glm::length(bp);
            if (lt > 0.0f) tp /= lt;
            if (lb > 0.0f) bp /= lb;
            Acc& a = acc[std::size_t(idx[c]) * 2 + std::size_t(sign_slot)];
            a.t += tp * angle;
            a.b += bp * angle;
            a.weight += angle;
        }
    }

    // Split vertices shared by faces of both handednesses: the minority side gets a copy.
    std::vector<std::int64_t> split(nv, -1);
    for (std::size_t i = 0; i < nv; ++i) {
        if (acc[2 * i].weight > 0.0f && acc[2 * i + 1].weight > 0.0f) {
            split[i] = std::int64_t(mesh.vertices.size());
            mesh.vertices.push_back(mesh.vertices[i]);
            if (!mesh.colors.empty()) mesh.colors.push_back(mesh.colors[i]);
        }
    }
    // Which side keeps the original: the heavier one.
    auto keeps_positive = [&](std::size_t i) { return acc[2 * i].weight >= acc[2 * i + 1].weight; };
    for (std::size_t f = 0; f < nf; ++f) {
        if (face_sign[f] == 0) continue;
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t i = mesh.indices[3 * f + std::size_t(c)];
            if (i >= nv || split[i] < 0) continue;
            const bool positive = face_sign[f] > 0;
            if (positive != keeps_positive(i))
                mesh.indices[3 * f + std::size_t(c)] = std::uint32_t(split[i]);
        }
    }

    std::size_t fallbacks = 0;
    auto finish = [&](Vertex& v, const Acc& a, float w) {
        const glm::vec3 n = v.normal;
        glm::vec3 t = a.t - n * glm::dot(n, a.t);
        float len = glm::length(t);
        if (!(len > 1e-6f * std::max(a.weight, 1e-30f)) || !std::isfinite(len)) {
            // Tangents cancelled out: derive one from the bitangents.
            t = glm::cross(a.b, n) * w;
            t -= n * glm::dot(n, t);
            len = glm::length(t);
        }
        if (len > 0.0f && std::isfinite(len)) {
            v.tangent = glm::vec4(t / len, w);
        } else {
            v.tangent = glm::vec4(any_perpendicular(n), 1.0f);
            ++fallbacks;
        }
    };
    for (std::size_t i = 0; i < nv; ++i) {
        const Acc& pos = acc[2 * i];
        const Acc& neg = acc[2 * i + 1];
        Vertex& v = mesh.vertices[i];
        if (pos.weight <= 0.0f && neg.weight <= 0.0f) {
            v.tangent = glm::vec4(any_perpendicular(v.normal), 1.0f);
            ++fallbacks;
            continue;
        }
        if (split[i] >= 0) {
            const bool keep_pos = keeps_positive(i);
            finish(v, keep_pos ? pos : neg, keep_pos ? 1.0f : -1.0f);
            finish(mesh.vertices[std::size_t(split[i])], keep_pos ? neg : pos,
                   keep_pos ? -1.0f : 1.0f);
        } else if (pos.weight > 0.0f) {
            finish(v, pos, 1.0f);
        } else {
            finish(v, neg, -1.0f);
        }
    }
    return fallbacks;
}

std::size_t repair_tangents(MeshData& mesh) {
    std::size_t count = 0;
    for (auto& v : mesh.vertices) {
        const glm::vec3 n = v.normal;
        glm::vec3 t(v.tangent);
        t -= n * glm::dot(n, t);
        const float len = glm::length(t);
        const float w = v.tangent.w < 0.0f ? -1.0f : 1.0f;
        if (finite3(t) && len > 1e-6f && std::isfinite(len)) {
            v.tangent = glm::vec4(t / len, w);
        } else {
            v.tangent = glm::vec4(any_perpendicular(n), std::isfinite(v.tangent.w) ? w : 1.0f);
            ++count;
        }
    }
    return count;
}

}  // namespace facet
