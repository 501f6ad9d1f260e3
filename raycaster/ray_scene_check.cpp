#include "raycaster/ray_scene_check.h"

namespace cornrow::raycaster {

void checkDrawable(const core::Scene& scene)
{
    if (scene.showsGradients())
        throw core::SceneError({core::Setting::Mode, core::Setting::ShowGradients},
                               "the slicers show gradients as colours; the ray caster and the reference shade with them");
    scene.checkClassification();
    scene.checkLayers();
}

}  // namespace cornrow::raycaster
