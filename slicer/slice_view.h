#pragma once
// SliceView: one planar slice through the volume texture, windowed to grey and fitted into the
// image with the slice's physical aspect (`cornrow render --mode slice`). Where the plane lies and
// which way it faces is a core::SliceFrame (orientation.h: axial, coronal or sagittal in world
// space, in either convention). Supports: any plane and position, any window (width 0 is a step).
// With a label layer, its regions in their colours with outlines; with overlays, each painted
// over the grey (a statistical map over the anatomy).
// Leaves out: the transfer function, lighting and compositing, which belong to the volume
// renderers of this folder, and oblique planes (the frame follows the nearest box axis, so the
// plane lies at one texture coordinate along one texture axis).

#include "core/gl/framebuffer.h"
#include "core/gl/objects.h"
#include "core/gl/program_cache.h"
#include "core/gl/scene_textures.h"
#include "core/scene/intensity_window.h"
#include "core/scene/label_layer.h"
#include "core/scene/overlay_layer.h"
#include "core/volume/orientation.h"

#include <vector>

namespace cornrow::slicer {

struct SliceViewSettings {
    core::SliceFrame frame;        // image uv -> texture coordinates
    core::IntensityWindow window;  // data units
    // Where set, its shown labels in their table colours over the grey (mixed by each label's
    // opacity: at 1 the table's colour exactly), each region outlined in its colour halved, on
    // the pixels whose neighbour (one pixel across or up) holds another label.
    const core::LabelLayer* labels = nullptr;
    // Where set, each overlay painted over the grey by its transfer function's opacity, in order;
    // one whose operator is mask keeps the grey only where it reaches its threshold.
    const std::vector<core::OverlayLayer>* overlays = nullptr;
};

// Image uv -> slice-plane uv: (scale.xy, offset.xy), letterboxing the slice's physical aspect.
glm::vec4 fitSliceIntoImage(glm::dvec2 slicePhysicalSize, glm::ivec2 imageSize);

class SliceView {
public:
    explicit SliceView(core::gl::ProgramCache& programs) : programs_(programs) {}

    // Draws into `target` (cleared first), from the two voxel layers around the plane
    // (SceneTextures::scalarLayers), interpolated between them as the 3D texture would: the
    // rest of the volume is never uploaded, so any volume whose layers fit a 2D texture draws.
    void draw(core::gl::SceneTextures& textures, const SliceViewSettings& settings, const core::gl::Framebuffer& target);

private:
    core::gl::ProgramCache& programs_;
    core::gl::VertexArrayName emptyVertexArray_ = core::gl::makeVertexArray();
};

}  // namespace cornrow::slicer
