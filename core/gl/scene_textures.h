#pragma once
// The GPU copies of a scene's data, made on first use and shared by every renderer of the process
// (the viewer switches modes without uploading again): the 3D texture of normalised values, the
// three stacks of 2D slices (only the stack a view needs), the gradient textures in the packing
// asked for, and the transfer function's lookup table. Nothing a scene does not use is uploaded.

#include "core/gl/objects.h"
#include "core/gl/volume_texture.h"
#include "core/gradient_volume.h"
#include "core/transfer_function.h"
#include "core/volume.h"

#include <array>
#include <map>
#include <memory>
#include <optional>

namespace cornrow::core::gl {

class SceneTextures {
public:
    // `volume` (and `gradients`, once given) must outlive this object.
    explicit SceneTextures(const Volume& volume) : volume_(volume) {}

    const Volume& volume() const { return volume_; }
    const VolumeTexture& scalar3D();
    GLuint scalarStack(int axis);
    GLuint gradients3D(const GradientVolume& gradients, GradientPacking packing);
    GLuint gradientStack(const GradientVolume& gradients, GradientPacking packing, int axis);
    // Re-uploaded only when the function changes.
    GLuint transferFunction(const TransferFunction& tf);

    // The mapping of the scalar textures back to data units (computed without uploading).
    double dataAtZero();
    double dataAtOne();
    // The largest gradient magnitude the packed textures are scaled by.
    float gradientScale(const GradientVolume& gradients, GradientPacking packing);

    std::size_t bytesUploaded() const { return bytesUploaded_; }

private:
    const NormalisedVoxels& normalised();
    const PackedGradients& packed(const GradientVolume& gradients, GradientPacking packing);

    const Volume& volume_;
    std::optional<NormalisedVoxels> normalised_;
    std::unique_ptr<VolumeTexture> scalar3D_;
    std::array<TextureName, 3> scalarStacks_;
    std::map<GradientPacking, PackedGradients> packed_;
    std::map<GradientPacking, TextureName> gradients3D_;
    std::map<std::pair<GradientPacking, int>, TextureName> gradientStacks_;
    TextureName transferFunction_;
    std::vector<TransferPoint> transferPoints_;
    std::size_t bytesUploaded_ = 0;
};

}  // namespace cornrow::core::gl
