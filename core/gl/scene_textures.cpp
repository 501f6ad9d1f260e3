#include "core/gl/scene_textures.h"

#include "core/scene/classifier.h"
#include "core/error.h"
#include "core/gl/texture_upload.h"
#include "core/volume/texture_data.h"

#include <algorithm>
#include <chrono>

namespace cornrow::core::gl {

std::size_t SceneTextures::bytesUploaded() const
{
    std::size_t bytes = bytesUploaded_ + labels_.bytesUploaded();
    for (const auto& [volume, textures] : overlays_)
        bytes += textures->bytesUploaded();
    return bytes;
}

SceneTextures& SceneTextures::overlay(const Volume& volume)
{
    auto& textures = overlays_[&volume];
    if (!textures)
        textures = std::make_unique<SceneTextures>(volume);
    return *textures;
}

namespace {

TexelLayout gradientLayout(GradientPacking packing)
{
    return packing == GradientPacking::Rgb8 ? TexelLayout{GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE, 3}
                                            : TexelLayout{GL_RGB16F, GL_RGB, GL_HALF_FLOAT, 6};
}

}  // namespace

const NormalisedVoxels& SceneTextures::normalised()
{
    if (!normalised_)
        normalised_ = normaliseForTexture(volume_);
    return *normalised_;
}

const BrickRanges& SceneTextures::brickRanges()
{
    if (!brickRanges_)
        brickRanges_ = normalised_ ? computeBrickRanges(*normalised_, volume_.dims())
                                   : computeBrickRanges(volume_, texelConversion());
    return *brickRanges_;
}

const EmptySpace& SceneTextures::emptySpace(const Classifier& classifier, const Box& clip, bool mip)
{
    const auto& k = emptySpaceKey_;
    const bool same = k && samePoints(k->points, classifier.transferFunction.points()) &&
                      k->window.centre == classifier.window.centre && k->window.width == classifier.window.width &&
                      k->classification == classifier.classification && k->transferFunction2D == classifier.transferFunction2D &&
                      k->clip.min == clip.min && k->clip.max == clip.max && k->mip == mip;
    if (!same) {
        const BrickRanges& ranges = brickRanges();
        const Box box = Box::centred(volume_.extent());
        const bool preintegrated = classifier.classification == Classification::Preintegrated;
        emptySpace_.visible = mip ? brightBricks(ranges, classifier.window)
                                  : core::visibleBricks(ranges, classifier,
                                                  preintegrated ? preintegrationMargin(preintegrationSize(false)) : kPostClassificationMargin);
        emptySpace_.bounds = visibleBounds(ranges, emptySpace_.visible, box, volume_.spacing(), clip);
        emptySpace_.brickSize = ranges.brickSize;
        for (int axis = 0; axis < 3; ++axis)
            emptySpace_.layers[static_cast<std::size_t>(axis)] =
                visibleLayers(ranges, emptySpace_.visible, box, volume_.spacing(), clip, axis);
        emptySpace_.grid = visibleGrid(ranges, emptySpace_.visible, box, volume_.spacing(), clip);
        emptySpace_.fillsBounds = fillsBounds(ranges, emptySpace_.visible, box, volume_.spacing(), emptySpace_.bounds);
        ++emptySpace_.generation;
        emptySpaceKey_ = EmptySpaceKey{classifier.transferFunction.points(), classifier.window, classifier.classification,
                                       classifier.transferFunction2D, clip, mip};
    }
    return emptySpace_;
}


const VolumeTexture& SceneTextures::scalar3D()
{
    if (!scalar3D_) {
        scalar3D_ = std::make_unique<VolumeTexture>(volume_);
        bytesUploaded_ += scalar3D_->byteSize();
    }
    return *scalar3D_;
}

GLuint SceneTextures::scalarStack(int axis)
{
    TextureName& stack = scalarStacks_[static_cast<std::size_t>(axis)];
    if (!stack.name()) {
        const NormalisedVoxels& n = normalised();
        stack = uploadStack(volume_.name(), volume_.dims(), n.texels, scalarLayout(n.format), axis);
        bytesUploaded_ += n.texels.size();
    }
    return stack.name();
}

GLuint SceneTextures::scalarLayers(int axis, int first, int count)
{
    if (!scalarLayers_ || scalarLayers_->axis != axis || scalarLayers_->first != first || scalarLayers_->count != count) {
        const TexelConversion& conversion = texelConversion();
        glm::ivec3 origin(0), dims = volume_.dims();
        origin[axis] = first;
        dims[axis] = count;
        const std::vector<std::byte> texels = normaliseRegion(volume_, conversion, origin, dims);
        // Out of core: the pages read leave resident memory (the page cache keeps them).
        const glm::ivec3 d = volume_.dims();
        volume_.releaseVoxels(0, static_cast<std::size_t>(d.x) * d.y * d.z);
        scalarLayers_.reset();  // the old texture goes before the new one is made
        scalarLayers_ = Layers{axis, first, count, uploadStack(volume_.name(), dims, texels, scalarLayout(conversion.format), axis)};
        bytesUploaded_ += texels.size();
    }
    return scalarLayers_->texture.name();
}

const PackedGradients& SceneTextures::packed(const GradientVolume& gradients, GradientPacking packing)
{
    if (!gradients.whole())
        throw InputError(gradients.refusal);
    const GradientKey key{&gradients, packing};
    auto it = packed_.find(key);
    if (it == packed_.end())
        it = packed_.emplace(key, packGradients(gradients, packing)).first;
    return it->second;
}

float SceneTextures::gradientScale(const GradientVolume& gradients, GradientPacking packing)
{
    if (!gradients.whole())
        return packingScale(gradients);
    return packed(gradients, packing).scale;
}

GLuint SceneTextures::gradients3D(const GradientVolume& gradients, GradientPacking packing)
{
    TextureName& texture = gradients3D_[{&gradients, packing}];
    if (!texture.name()) {
        const PackedGradients& p = packed(gradients, packing);
        texture = upload3D(volume_.name() + " gradients", p.dims, p.texels, gradientLayout(packing));
        bytesUploaded_ += p.texels.size();
    }
    return texture.name();
}

GLuint SceneTextures::gradientStack(const GradientVolume& gradients, GradientPacking packing, int axis)
{
    TextureName& texture = gradientStacks_[{{&gradients, packing}, axis}];
    if (!texture.name()) {
        const PackedGradients& p = packed(gradients, packing);
        texture = uploadStack(volume_.name() + " gradients", p.dims, p.texels, gradientLayout(packing), axis);
        bytesUploaded_ += p.texels.size();
    }
    return texture.name();
}


GLuint SceneTextures::transferFunction(const TransferFunction& tf)
{
    if (!transferFunction_.name() || !samePoints(tf.points(), transferPoints_)) {
        transferFunction_ = uploadLookupTable(tf.lookupTable(kTransferTableSize));
        transferPoints_ = tf.points();
    }
    return transferFunction_.name();
}

GLuint SceneTextures::classifiedTransferFunction(const TransferFunction& tf, double distanceRatio, bool correct)
{
    for (const ClassifiedTable& c : classified_)
        if (c.distanceRatio == distanceRatio && c.correct == correct && samePoints(c.points, tf.points()))
            return c.texture.name();
    constexpr std::size_t kKept = 8;
    if (classified_.size() == kKept)
        classified_.erase(classified_.begin());
    classified_.push_back({tf.points(), distanceRatio, correct,
                           uploadLookupTable(classifiedLookupTable(tf, kTransferTableSize, distanceRatio, correct))});
    return classified_.back().texture.name();
}

GLuint SceneTextures::preintegrationTable(const TransferFunction& tf, double length, bool fine)
{
    const int size = preintegrationSize(fine);
    for (const PreintegrationTable& p : preintegration_)
        if (p.length == length && p.size == size && samePoints(p.points, tf.points()))
            return p.texture.name();
    constexpr std::size_t kKept = 8;
    if (preintegration_.size() == kKept)
        preintegration_.erase(preintegration_.begin());
    const auto start = std::chrono::steady_clock::now();
    preintegration_.push_back({tf.points(), length, size,
                               uploadTable2D(core::preintegrationTable(tf, size, length), size,
                                             preintegrationHalf_ ? GL_RGBA16F : GL_RGBA32F)});
    preintegrationBuildMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return preintegration_.back().texture.name();
}

void SceneTextures::setPreintegrationFormat(int size, bool halfFloat)
{
    if (size != explicitPreintegrationSize_ || halfFloat != preintegrationHalf_) {
        preintegration_.clear();
        emptySpaceKey_.reset();
    }
    explicitPreintegrationSize_ = size;
    preintegrationHalf_ = halfFloat;
}

const TexelConversion& SceneTextures::texelConversion()
{
    if (!conversion_)
        conversion_ = texelConversionFor(volume_);
    return *conversion_;
}

void SceneTextures::useLayout(const BrickLayout& layout)
{
    if (!brickLayout_ || !(*brickLayout_ == layout)) {
        bricks_.clear();
        brickLayout_ = layout;
    }
}

GLuint SceneTextures::scalarBrick(const BrickLayout& layout, glm::ivec3 brick, std::optional<int> stackAxis)
{
    useLayout(layout);
    const TexelConversion& conversion = texelConversion();
    const glm::ivec3 dims = layout.textureDims(brick);
    const std::size_t bytes = static_cast<std::size_t>(dims.x) * dims.y * dims.z * bytesPerTexel(conversion.format);
    const int form = stackAxis ? *stackAxis + 1 : 0;
    const TexelLayout texelLayout = scalarLayout(conversion.format);
    return bricks_.get({nullptr, 0, form, layout.index(brick)}, bytes, {dims, form, texelLayout.internalFormat}, [&](TextureName reuse) {
        const std::vector<std::byte> texels = normaliseRegion(volume_, conversion, layout.textureOrigin(brick), dims);
        // Out of core: the slices read leave resident memory (the page cache keeps them).
        const std::size_t slice = static_cast<std::size_t>(volume_.dims().x) * volume_.dims().y;
        volume_.releaseVoxels(static_cast<std::size_t>(layout.textureOrigin(brick).z) * slice, static_cast<std::size_t>(dims.z) * slice);
        if (stackAxis)
            return uploadStack(volume_.name(), dims, texels, texelLayout, *stackAxis, std::move(reuse));
        return upload3D(volume_.name(), dims, texels, texelLayout, std::move(reuse));
    });
}

GLuint SceneTextures::gradientBrick(const GradientVolume& gradients, GradientPacking packing, const BrickLayout& layout,
                                    glm::ivec3 brick, std::optional<int> stackAxis)
{
    useLayout(layout);
    const TexelLayout texel = gradientLayout(packing);
    const glm::ivec3 dims = layout.textureDims(brick);
    const std::size_t bytes = static_cast<std::size_t>(dims.x) * dims.y * dims.z * texel.bytes;
    const int form = stackAxis ? *stackAxis + 1 : 0;
    return bricks_.get({&gradients, static_cast<int>(packing) + 1, form, layout.index(brick)}, bytes, {dims, form, texel.internalFormat},
                       [&](TextureName reuse) {
        // Out of core the brick's gradients are made now, packed as the whole volume's would be.
        const std::vector<std::byte> texels =
            gradients.whole() ? copyRegion(packed(gradients, packing).texels.data(), gradients.dims, texel.bytes,
                                           layout.textureOrigin(brick), dims)
                              : packGradients(gradients.region(layout.textureOrigin(brick), dims), packing, packingScale(gradients)).texels;
        if (!gradients.whole()) {
            const std::size_t slice = static_cast<std::size_t>(volume_.dims().x) * volume_.dims().y;
            const int first = std::max(layout.textureOrigin(brick).z - 1, 0);
            const int last = std::min(layout.textureOrigin(brick).z + dims.z + 1, volume_.dims().z);
            volume_.releaseVoxels(static_cast<std::size_t>(first) * slice, static_cast<std::size_t>(last - first) * slice);
        }
        if (stackAxis)
            return uploadStack(volume_.name() + " gradients", dims, texels, texel, *stackAxis, std::move(reuse));
        return upload3D(volume_.name() + " gradients", dims, texels, texel, std::move(reuse));
    });
}

std::size_t SceneTextures::brickBytes(const BrickLayout& layout, std::optional<GradientPacking> gradients) const
{
    const std::size_t perVoxel = bytesPerTexel(textureFormatFor(volume_.type())) +
                                 (gradients ? gradientLayout(*gradients).bytes : 0);
    return layout.largestTextureVoxels() * perVoxel;
}

const std::vector<bool>& SceneTextures::visibleBricks(const BrickLayout& layout, const EmptySpace& empty)
{
    if (!visibleBricks_ || !(visibleBricks_->layout == layout) || visibleBricks_->generation != empty.generation)
        visibleBricks_ = VisibleBricks{layout, empty.generation, core::visibleBricks(layout, brickRanges(), empty.visible)};
    return visibleBricks_->visible;
}

}  // namespace cornrow::core::gl
