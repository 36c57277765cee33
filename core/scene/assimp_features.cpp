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

} // namespace

std::vector<FileFeature> scan_assimp_features(const aiScene* ai) {
    std::vector<FileFeature> out;
    int bones = 0, morphs = 0, colors = 0;
    std::map<unsigned, int> extra_uv; // uv set index ≥ 2 → meshes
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
    std::map<std::string, int> lights;
    for (unsigned i = 0; i < ai->mNumLights; ++i)
        if (ai->mLights[i]->mType != aiLightSource_DIRECTIONAL)
            ++lights[light_kind(ai->mLights[i]->mType)];
    for (const auto& [kind, n] : lights)
        out.push_back(feature("light", kind, n, "", "skipped (Facet draws directional lights)"));
    return out;
}

} // namespace facet
