#pragma once
// The tests' scenes, from the one scene builder (renderer/scene_builder.h) as every front end
// builds them: unlit, so the scene holds nothing of the builder's data; a test that lights a
// scene sets its gradient volume itself.

#include "core/scene/scene.h"
#include "renderer/scene_builder.h"

#include <string>

namespace cornrow::test {

inline core::Scene sceneOf(const core::Volume& volume, const core::TransferFunction& tf,
                           core::IntensityWindow window = {0.5, 1.0}, renderer::Mode mode = renderer::Mode::Ray)
{
    renderer::SceneCache data(volume);
    renderer::SceneSettings settings;
    settings.window = window;
    settings.transferFunction = tf;
    return renderer::buildScene(data, mode, settings, {});
}

inline core::Scene sceneOf(const core::Volume& volume, const std::string& tf = "ramp", core::IntensityWindow window = {0.5, 1.0})
{
    return sceneOf(volume, core::TransferFunction::fromSpec(tf.empty() ? "ramp" : tf), window);
}

}  // namespace cornrow::test
