// Intensity window (docs/cli.md), in texture units: t = clamp((v - (c - w/2)) / w, 0, 1). Width 0 is
// a step at c, never a division by zero. Twin of core/scene/intensity_window.h.
uniform vec2 uWindow;  // (centre, width) in normalised texture units

float applyWindow(float value)
{
    if (uWindow.y <= 0.0)
        return value >= uWindow.x ? 1.0 : 0.0;
    return clamp((value - (uWindow.x - 0.5 * uWindow.y)) / uWindow.y, 0.0, 1.0);
}
