// The feature report for formats read through Assimp alone (OBJ, FBX, ...): what Assimp imported
// that import_assimp.cpp does not turn into something drawn.
#include <map>

#include <assimp/scene.h>

#include "core/scene/ignored_features.h"

namespace facet {

namespace {

FileFeature feature(const char* kind, const std::string& name, int count, const char* unit,
                    const char* effect) {
    FileFeature f;
    f.kind = kind;
    f.name = name;
    f.count = count;
    f.unit = unit;
    f.effect = effect;
    return f;
}

const char* light_kind(aiLightSourceType t) {
    switch (t) {
    case aiLightSource_POINT:
        return "point";
    case aiLightSource_SPOT:
        return "spot";
    case aiLightSource_AMBIENT:
        return "ambient";
    case aiLightSource_AREA:
        return "area";
    default:
        return "untyped";
    }
}

const char* light_effect(aiLightSourceType t) {
    switch (t) {
    case aiLightSource_POINT:
        return "drawn with unlimited range (Assimp gives attenuation coefficients, not a "
               "distance); colour x intensity read as candela";
    case aiLightSource_SPOT:
        return "drawn with unlimited range (Assimp gives attenuation coefficients, not a "
               "distance); colour x intensity read as candela; cone angles read as whole "
               "cone widths and halved";
    default:
        return "skipped (Facet draws directional, point and spot lights)";
    }
}

}  // namespace

std::vector<FileFeature> scan_assimp_features(const aiScene* ai) {
    std::vector<FileFeature> out;
    int bones = 0, morphs = 0, colors = 0;
    std::map<unsigned, int> extra_uv;  // uv set index ≥ 2 → meshes
    for (unsigned i = 0; i < ai->mNumMeshes; ++i) {
        const aiMesh* m = ai->mMeshes[i];
        bones += m->mNumBones > 0;
        morphs += m->mNumAnimMeshes > 0;
        colors += m->HasVertexColors(1);  // set 0 multiplies base colour; the rest are not read
        for (unsigned set = 2; set < AI_MAX_NUMBER_OF_TEXTURECOORDS; ++set)
            if (m->HasTextureCoords(set)) ++extra_uv[set];
    }
    if (colors)
        out.push_back(feature("attribute", "vertex colour sets 1+", colors, "meshes",
                              "only the first vertex colour set is drawn"));
    for (const auto& [set, n] : extra_uv)
        out.push_back(feature("attribute", "uv set " + std::to_string(set), n, "meshes",
                              "Facet reads uv sets 0 and 1 only"));
    if (bones)
        out.push_back(
            feature("bones", "", bones, "meshes", "meshes are drawn undeformed (bind pose)"));
    if (morphs)
        out.push_back(feature("morph targets", "", morphs, "meshes", "the base shape is drawn"));
    if (ai->mNumAnimations)
        out.push_back(
            feature("animation", "", int(ai->mNumAnimations), "", "the static pose is drawn"));
    std::map<aiLightSourceType, int> lights;
    for (unsigned i = 0; i < ai->mNumLights; ++i)
        if (ai->mLights[i]->mType != aiLightSource_DIRECTIONAL) ++lights[ai->mLights[i]->mType];
    for (const auto& [type, n] : lights) {
        FileFeature f = feature("light", light_kind(type), n, "", light_effect(type));
        // Point and spot lights are drawn, with what Assimp cannot say approximated
        // (core/scene/assimp_lights.h); the other kinds are skipped.
        if (type == aiLightSource_POINT || type == aiLightSource_SPOT) f.support = Support::Partial;
        out.push_back(f);
    }
    return out;
}

}  // namespace facet
