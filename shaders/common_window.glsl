// Intensity window (docs/cli.md), in texture units: t = clamp((v - (c - w/2)) / w, 0, 1). Width 0 is
// a step at c, never a division by zero. Twin of core/scene/intensity_window.h.
uniform vec2 uWindow;  // (centre, width) in normalised texture units

float applyWindowOf(float value, vec2 window)
{
    if (window.y <= 0.0)
        return value >= window.x ? 1.0 : 0.0;
    return clamp((value - (window.x - 0.5 * window.y)) / window.y, 0.0, 1.0);
}

float applyWindow(float value)
{
    return applyWindowOf(value, uWindow);
}
