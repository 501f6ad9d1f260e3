#pragma once
// NIfTI-1 single-file volumes, `.nii` or gzipped `.nii.gz` (zlib reads both). The 348-byte header
// is parsed by its byte offsets, in either byte order (sizeof_hdr tells which); extensions
// between the header and vox_offset are skipped.
//
// Voxel types: uint8, int16, uint16 and float32 load as stored; int8 widens to int16; float64,
// int32 and uint32 become float32 (int32 and uint32 lose precision above 2^24, float64 values
// beyond float's range become infinite). scl_slope/scl_inter become the volume's rescale.
//
// Geometry: spacing |pixdim[1..3]|, in mm (xyzt_units metres and microns are converted; unknown
// units are taken as mm). index-to-world from the sform (sform_code > 0), else from the qform
// quaternion (qform_code > 0), else the spacing; a degenerate matrix falls through to the next.
// NIfTI's i, j, k are x, y, z as stored: nothing is flipped or resampled.
//
// Accepted shapes: dim[0] = 3, or up to 7 when every dimension past the third is 1. A 4D file with
// several volumes (fMRI, DTI) is refused rather than silently cut to its first volume.
//
// Left out: NIfTI-2, Analyze and .hdr/.img pairs (refused by magic), complex, RGB and 64-bit
// integer types, intent codes, extensions' contents, time units.
//
// Every problem is a core::InputError with one line naming the file.

#include "core/volume/volume.h"

#include <filesystem>

namespace cornrow::datasets {

core::Volume loadNifti(const std::filesystem::path& path);

}  // namespace cornrow::datasets
