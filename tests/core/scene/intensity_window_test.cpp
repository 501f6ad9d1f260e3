#include "core/scene/intensity_window.h"

#include <catch2/catch.hpp>

#include <cmath>

using cornrow::core::IntensityWindow;

TEST_CASE("the window maps centre +- width/2 onto [0,1] and clamps", "[core]")
{
    const IntensityWindow w{100.0, 50.0};
    CHECK(w.apply(75.0) == 0.0);
    CHECK(w.apply(100.0) == 0.5);
    CHECK(w.apply(125.0) == 1.0);
    CHECK(w.apply(0.0) == 0.0);
    CHECK(w.apply(1e9) == 1.0);
}

TEST_CASE("width 0 is a step at the centre, never NaN", "[core][stability]")
{
    const IntensityWindow w{10.0, 0.0};
    CHECK(w.apply(9.999) == 0.0);
    CHECK(w.apply(10.0) == 1.0);
    CHECK(w.apply(10.001) == 1.0);
    CHECK(w.apply(std::nan("")) == 0.0);
    const auto r = IntensityWindow::fromRange(3.0, 3.0);
    CHECK(r.width == 0.0);
    CHECK(r.apply(3.0) == 1.0);
}
