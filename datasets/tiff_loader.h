#pragma once
// TIFF volumes through libtiff: a multi-page file (one page per slice) or a folder of single-page
// files (*.tif / *.tiff, natural name order so slice2 comes before slice10; hidden files such as
// macOS "._slice1.tif" are skipped). Pages hold one sample per pixel: 8- or 16-bit unsigned,
// 16-bit signed or 32-bit float; strips or tiles, any compression this libtiff was built with.
// All pages must share width, height and type.
//
// Layout: page k becomes z = k; the file's first row becomes y = 0 and its first column x = 0.
// The Orientation tag is not applied (nor MinIsWhite inversion): values and rows stay as stored.
//
// Spacing in mm: x and y from XResolution/YResolution and ResolutionUnit (inch 25.4/res,
// centimetre 10/res, none 1/res: then the unit is the file's own); z from an ImageJ description
// ("spacing=" line, converted by its "unit=" line when x and y are in mm), else equal to x when
// resolution tags exist, else 1. Resolution is taken from the first page only.
//
// Left out: RGB and palette images, several samples per pixel, 1-, 4-, 32-bit integer and
// 64-bit float samples, ImageJ's "virtual" stacks beyond 4 GiB (raw data after one IFD), and
// multi-page files inside a folder (refused: which pages would be slices is ambiguous).
//
// Every problem is a core::InputError with one line naming the file (and page).

#include "core/volume/volume.h"

#include <filesystem>

namespace cornrow::datasets {

core::Volume loadTiff(const std::filesystem::path& path);

}  // namespace cornrow::datasets
