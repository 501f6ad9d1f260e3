#pragma once
// The GPU copies of a scene's data, made on first use and shared by every renderer of the process
// (the viewer switches modes without uploading again): the 3D texture of normalised values, the
// three stacks of 2D slices (only the stack a view needs), the gradient textures in the packing
// asked for, and the transfer function's lookup table. Nothing a scene does not use is uploaded.

#include "core/box.h"
#include "core/bricks/brick_layout.h"
#include "core/gl/brick_cache.h"
#include "core/gl/label_textures.h"
#include "core/bricks/brick_ranges.h"
#include "core/scene/classifier.h"
#include "core/gl/objects.h"
#include "core/gl/volume_texture.h"
#include "core/volume/gradient_volume.h"
#include "core/scene/preintegration.h"
#include "core/scene/transfer_function.h"
#include "core/volume/volume.h"

#include <array>
#include <map>
#include <memory>
#include <optional>

namespace cornrow::core::gl {

class SceneTextures {
public:
    // `volume` (and every gradient volume given) must outlive this object.
    explicit SceneTextures(const Volume& volume) : volume_(volume) {}

    const Volume& volume() const { return volume_; }
    const VolumeTexture& scalar3D();
    GLuint scalarStack(int axis);
    // The 2D slice view's texture: `count` voxel layers along `axis` from `first`, as a stack of
    // 2D layers (uploadStack), the last asked for kept. A slice needs only these, so the volume
    // may exceed GL_MAX_3D_TEXTURE_SIZE and the GPU budget.
    GLuint scalarLayers(int axis, int first, int count);
    GLuint gradients3D(const GradientVolume& gradients, GradientPacking packing);
    GLuint gradientStack(const GradientVolume& gradients, GradientPacking packing, int axis);
    // Re-uploaded only when the function changes.
    GLuint transferFunction(const TransferFunction& tf);
    // The function premultiplied and opacity corrected for one sample distance
    // (core::classifiedLookupTable); the last few are kept, so modes and steps can alternate.
    GLuint classifiedTransferFunction(const TransferFunction& tf, double distanceRatio, bool correct);
    static constexpr int kTransferTableSize = 1024;
    // The pre-integration table for segments of `length` ds0 (core::preintegrationTable); the
    // last few are kept. RGBA16F and kPreintegrationTableSize entries a side, or `fine`: the exact
    // filter's kFinePreintegrationTableSize, where the field is followed so closely that the
    // table's resolution is what is left of the error; unless set (for measuring them).
    GLuint preintegrationTable(const TransferFunction& tf, double length, bool fine);
    void setPreintegrationFormat(int size, bool halfFloat);
    int preintegrationSize(bool fine) const
    {
        return explicitPreintegrationSize_.value_or(fine ? kFinePreintegrationTableSize : kPreintegrationTableSize);
    }
    // How long the last table took to build and upload (ms), for the viewer's edits.
    std::optional<double> lastPreintegrationBuildMs() const { return preintegrationBuildMs_; }
    // For a window (centre, width > 0) in texture units: (x, y) such that a texture value v reads
    // its classified entry at v * x + y (the window's t, mapped onto the table's texel centres).
    static glm::vec2 classifiedTableMap(glm::vec2 textureWindow)
    {
        const double n = kTransferTableSize, low = textureWindow.x - 0.5 * textureWindow.y;
        const double perValue = (n - 1.0) / (textureWindow.y * n);
        return {static_cast<float>(perValue), static_cast<float>(0.5 / n - low * perValue)};
    }

    // The mapping of the scalar textures to data units (computed without uploading).
    const TextureMapping& textureMapping() { return texelConversion().mapping; }
    // The largest gradient magnitude the packed textures are scaled by.
    float gradientScale(const GradientVolume& gradients, GradientPacking packing);

    std::size_t bytesUploaded() const;
    // The label layer's textures (each scene has at most one layer).
    LabelTextures& labels() { return labels_; }
    // An overlay volume's own textures (its 3D texture, its transfer function), made on first use
    // and kept by the volume's address: a front end that drops an overlay volume calls
    // dropOverlays() before another may take its place.
    SceneTextures& overlay(const Volume& volume);
    void dropOverlays() { overlays_.clear(); }

    // Bricked rendering (core/bricks/brick_layout.h): per brick a texture of the scalar and one of the
    // gradients, cut from the volume (and the packed gradients) on first use and kept within the
    // GPU budget, least recently used out first; a 3D texture, or with `stackAxis` (axis2d) a
    // stack of 2D layers along that axis. A new layout drops the old one's bricks.
    void setGpuBudget(std::size_t bytes) { bricks_.setBudget(bytes); }
    std::size_t gpuBudget() const { return bricks_.budget(); }
    GLuint scalarBrick(const BrickLayout& layout, glm::ivec3 brick, std::optional<int> stackAxis = std::nullopt);
    GLuint gradientBrick(const GradientVolume& gradients, GradientPacking packing, const BrickLayout& layout, glm::ivec3 brick,
                         std::optional<int> stackAxis = std::nullopt);
    // The bytes of one brick's scalar and gradient textures at most (budgets are checked against it).
    std::size_t brickBytes(const BrickLayout& layout, std::optional<GradientPacking> gradients) const;
    const BrickCache& brickCache() const { return bricks_; }
    // Which of the layout's bricks the last emptySpace() leaves visible (all, before one).
    const std::vector<bool>& visibleBricks(const BrickLayout& layout, const EmptySpace& empty);
    // How stored values become texels (one pass over a float volume, none otherwise).
    const TexelConversion& texelConversion();

    // CPU-side, for empty-space skipping: the value range of each brick of the normalised
    // voxels, computed on first use; and what a classifier and clip box (world units) leave
    // visible, kept for the last pair asked (a frame's classification is not redone per frame).
    const BrickRanges& brickRanges();
    // MIP: what the window leaves above 0 (core::brightBricks), whatever the transfer function.
    const EmptySpace& emptySpace(const Classifier& classifier, const Box& clip, bool mip = false);

private:
    const NormalisedVoxels& normalised();
    const PackedGradients& packed(const GradientVolume& gradients, GradientPacking packing);

    const Volume& volume_;
    std::optional<NormalisedVoxels> normalised_;
    std::optional<BrickRanges> brickRanges_;
    struct EmptySpaceKey {
        std::vector<TransferPoint> points;
        IntensityWindow window;
        Classification classification;
        std::optional<TransferFunction2D> transferFunction2D;
        Box clip;
        bool mip;
    };
    std::optional<EmptySpaceKey> emptySpaceKey_;
    EmptySpace emptySpace_;
    std::unique_ptr<VolumeTexture> scalar3D_;
    std::array<TextureName, 3> scalarStacks_;
    struct Layers {
        int axis, first, count;
        TextureName texture;
    };
    std::optional<Layers> scalarLayers_;
    // Per gradient volume (a bench run can compare filters) and packing; the stacks per axis too.
    using GradientKey = std::pair<const GradientVolume*, GradientPacking>;
    std::map<GradientKey, PackedGradients> packed_;
    std::map<GradientKey, TextureName> gradients3D_;
    std::map<std::pair<GradientKey, int>, TextureName> gradientStacks_;
    TextureName transferFunction_;
    std::vector<TransferPoint> transferPoints_;
    struct ClassifiedTable {
        std::vector<TransferPoint> points;
        double distanceRatio;
        bool correct;
        TextureName texture;
    };
    std::vector<ClassifiedTable> classified_;  // most recent last
    struct PreintegrationTable {
        std::vector<TransferPoint> points;
        double length;
        int size;
        TextureName texture;
    };
    std::vector<PreintegrationTable> preintegration_;  // most recent last
    std::optional<int> explicitPreintegrationSize_;
    std::optional<double> preintegrationBuildMs_;
    bool preintegrationHalf_ = true;  // RGBA16F: the error and frame time of RGBA32F at half the memory (stiff_test)
    std::size_t bytesUploaded_ = 0;
    LabelTextures labels_;
    std::map<const Volume*, std::unique_ptr<SceneTextures>> overlays_;
    std::optional<TexelConversion> conversion_;
    std::optional<BrickLayout> brickLayout_;
    BrickCache bricks_;
    struct VisibleBricks {
        BrickLayout layout;
        unsigned generation;
        std::vector<bool> visible;
    };
    std::optional<VisibleBricks> visibleBricks_;
    void useLayout(const BrickLayout& layout);
};

}  // namespace cornrow::core::gl
