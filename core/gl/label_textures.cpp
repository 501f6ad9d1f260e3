#include "core/gl/label_textures.h"

#include "core/gl/texture_upload.h"

namespace cornrow::core::gl {

namespace {

template <typename T> std::span<const std::byte> bytesOf(const std::vector<T>& v)
{
    return std::as_bytes(std::span(v));
}

}  // namespace

GLuint LabelTextures::ids(const LabelLayer& layer)
{
    if (layer.style != LabelStyle::Surface)
        return labels(*layer.map);
    if (!nearestShown_.name() || layer.surface->generation != nearestSource_) {
        nearestShown_ = upload3D(layer.map->name() + ": label ids", layer.map->dims(), bytesOf(layer.surface->nearestShown),
                                 TexelLayout{GL_R16UI, GL_RED_INTEGER, GL_UNSIGNED_SHORT, 2}, {}, GL_NEAREST);
        nearestSource_ = layer.surface->generation;
        bytesUploaded_ += layer.surface->nearestShown.size() * 2;
    }
    return nearestShown_.name();
}

GLuint LabelTextures::labels(const LabelMap& map)
{
    if (!labels_.name() || map.generation() != labelsSource_) {
        labels_ = upload3D(map.name() + ": label ids", map.dims(), bytesOf(map.ids()),
                           TexelLayout{GL_R16UI, GL_RED_INTEGER, GL_UNSIGNED_SHORT, 2}, {}, GL_NEAREST);
        labelsSource_ = map.generation();
        bytesUploaded_ += map.ids().size() * 2;
    }
    return labels_.name();
}

GLuint LabelTextures::inside(const LabelLayer& layer)
{
    if (!inside_.name() || layer.surface->generation != insideSource_) {
        // The indicator's bytes as R8: trilinear filtering interpolates it.
        const std::vector<std::uint8_t>& inside = layer.surface->inside;
        inside_ = upload3D(layer.map->name() + ": label indicator", layer.map->dims(), bytesOf(inside),
                           TexelLayout{GL_R8, GL_RED, GL_UNSIGNED_BYTE, 1});
        insideSource_ = layer.surface->generation;
        bytesUploaded_ += inside.size();
    }
    return inside_.name();
}

GLuint LabelTextures::table(const LabelLayer& layer)
{
    if (!table_.name() || layer.entries != tableEntries_) {
        table_ = uploadIdTable(layer.entries);
        tableEntries_ = layer.entries;
        bytesUploaded_ += layer.entries.size() * sizeof(glm::vec4);
    }
    return table_.name();
}

}  // namespace cornrow::core::gl
