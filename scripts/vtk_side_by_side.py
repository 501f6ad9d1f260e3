#!/usr/bin/python3
"""cornrow beside VTK's two volume mappers, each scene in one run: P1 of issue 8 and, where
Debian's mricron-data is installed, the Colin27 MRI (ch2bet) unlit, DVR and MIP (issue 16).

P1: Marschner-Lobb 256^3 uint8, 512x512, orthographic, azimuth 0, elevation 0, window 0..255,
transfer function grey t, opacity 0.1 t per voxel, emission-absorption, no lighting, black
background. MRI: ch2bet (181x217x181 uint8, 1 mm, RAS), the same camera (superior, ortho: the
one view where the two systems' conventions are the same by construction), window 0..133, a
smooth tissue ramp for DVR, the windowed maximum for MIP.
VTK: vtkFixedPointVolumeRayCastMapper (2 threads) and vtkGPUVolumeRayCastMapper over the same
sample distances and image sample distances as cornrow's steps and render scales; median wall
time of N renders after one warm-up, PSNR against cornrow's CPU reference (cached under
DIR/cache). cornrow: `cornrow bench` on the same scene. Writes DIR/vtk_side_by_side.{md,json},
appends the Markdown to DIR/REPORT.md; the MRI's benches go to DIR/mri_dvr and DIR/mri_mip.

Usage: scripts/vtk_side_by_side.py [--out DIR] [--frames N] [--cornrow PATH] [--skip-cornrow]
                                   [--scenes p1,mri_dvr,mri_mip]
                                   [-- extra cornrow bench flags for P1, e.g. --steps 2,1,0.5]

Runs with Debian's python3 (python3-vtk9, python3-numpy). Debian's VTK draws through GLX, so
without a DISPLAY the script re-runs itself under xvfb-run. Without VTK it says so and runs only
cornrow's P1 bench (the MRI scenes are there to compare with VTK).
Environment: CORNROW_NO_VTK=1 behaves as if VTK were not installed (to test that path).
VTK at its fastest: no multisampling (VTK 9.1's windows ask for 4 samples, which doubled the GPU
mapper's frame), the GPU mapper's voxels as cell data (its box is cornrow's, no clipping planes).
Not done here: VTK reads back the 8-bit framebuffer, so its PSNR is capped by 8-bit rounding
(the table shows the cap: cornrow's reference rounded to 8 bits). VTK's GPU mapper ends rays at
opacity 1 - 1/255 (its shader source), cornrow's ray caster at 1 - 1/510: VTK's images are a
little darker.
"""

import argparse
import gzip
import json
import math
import os
import statistics
import struct
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

try:
    import numpy as np
except ImportError:  # Debian 12's python3-vtk9 does not pull python3-numpy in, and the script needs both
    np = None

REPO = Path(__file__).resolve().parent.parent
SIZE = 512
IMAGE_SAMPLE_DISTANCES = (1, 2, 4)
LEVEL = 45.0  # dB: the quality level at which the issue compares speed
LEVELS = (35.0, 40.0, 45.0, 50.0, 55.0)  # dB: the error levels of the comparison table
MRI = "/usr/share/mricron/templates/ch2bet.nii.gz"
# Issue 8's numbers for the same mappers on P1 (2-core llvmpipe): sample distance -> (ms, PSNR dB).
ISSUE_8 = {"vtkFixedPointVolumeRayCastMapper": {2.0: (155, 47.4), 1.0: (270, 50.8), 0.5: (628, 49.3)},
           "vtkGPUVolumeRayCastMapper": {2.0: (212, 55.3), 1.0: (401, 54.5), 0.5: (813, 53.0)}}


@dataclass
class Scene:
    key: str           # file names and --scenes
    title: str
    volume: str        # cornrow's --volume
    dims: tuple        # voxels along x, y, z
    tf: dict           # cornrow's TF file: t in the window, rgb, opacity per voxel
    window: tuple      # centre, width in data units
    compositing: str   # dvr or mip
    steps: tuple       # sample distances, both sides
    bench: list        # cornrow bench's sampling levers
    out: str           # cornrow bench's folder under DIR ("" for DIR itself)
    voxels: object = field(repr=False, default=None)  # () -> uint8 array, z slowest
    # The reference's step (voxels). Rays along z (ortho, superior, elevation 0) cross no cell
    # diagonally: the scalar is linear between the voxel-centre planes the reference cuts at, so
    # its DVR is exact at any step (its own error against twice the step, in the report, is 0),
    # and 1/2 takes a sixth of 1/16's time. MIP takes the largest of its samples: 1/16.
    reference_step: str = "1/2"

    def flags(self):
        # --view superior: VTK's camera below looks down -z with +y up, cornrow's view from above.
        return ["--volume", self.volume, "--projection", "ortho", "--view", "superior", "--elevation", "0",
                "--lighting", "off", "--compositing", self.compositing,
                "--window", f"{self.window[0]:g},{self.window[1]:g}", "--size", f"{SIZE}x{SIZE}"]


def marschner_lobb_uint8(n, fm=6.0, alpha=0.25):
    """datasets/generators.cpp: the field at voxel centres p = (i + 0.5) / n, x = 2p - 1, times 255,
    rounded half away from zero (std::round). Array order z, y, x (x fastest, as in the file)."""
    c = 2.0 * (np.arange(n) + 0.5) / n - 1.0
    z, y, x = np.meshgrid(c, c, c, indexing="ij")
    rho = np.cos(2.0 * np.pi * fm * np.cos(np.pi * np.sqrt(x * x + y * y) / 2.0))
    v = (1.0 - np.sin(np.pi * z / 2.0) + alpha * (1.0 + rho)) / (2.0 * (1.0 + alpha))
    return np.clip(np.floor(255.0 * v + 0.5), 0, 255).astype(np.uint8)


def nifti_uint8(path):
    """The voxels of an uncompressed-in-gzip NIfTI-1 file of uint8 whose sform is the identity
    rotation with 1 mm voxels (ch2bet's: RAS, so the box's axes are the world's and cornrow's
    superior view is VTK's camera below). Anything else is refused: the cameras would differ."""
    data = gzip.open(path).read()
    dims = struct.unpack("<8h", data[40:56])
    datatype = struct.unpack("<h", data[70:72])[0]
    pixdim = struct.unpack("<8f", data[76:108])
    offset = int(struct.unpack("<f", data[108:112])[0])
    srow = [struct.unpack("<4f", data[280 + 16 * i:296 + 16 * i]) for i in range(3)]
    rotation = [[srow[i][j] for j in range(3)] for i in range(3)]
    if dims[0] != 3 or datatype != 2 or pixdim[1:4] != (1.0, 1.0, 1.0) or rotation != [[1, 0, 0], [0, 1, 0], [0, 0, 1]]:
        sys.exit(f"vtk_side_by_side: {path}: not a uint8 RAS volume of 1 mm voxels")
    nx, ny, nz = dims[1:4]
    return np.frombuffer(data, np.uint8, nx * ny * nz, offset).reshape(nz, ny, nx)


def scenes():
    p1 = Scene("p1", "scene P1, issue 8", "synthetic:marschner-lobb:n=256,type=uint8", (256, 256, 256),
               {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.1]]}, (127.5, 255), "dvr", (8.0, 4.0, 2.0, 1.0, 0.5),
               ["--steps", "8,4,2,1,0.5", "--render-scales", "1,auto,1/4"], "", lambda: marschner_lobb_uint8(256))
    # A smooth tissue ramp: no stiff band, so the reference's own error stays far below the modes'.
    mri_tf = {"points": [[0, 0, 0, 0, 0], [0.35, 0, 0, 0, 0], [0.6, 0.8, 0.5, 0.4, 0.03], [0.85, 1, 0.9, 0.8, 0.08],
                         [1, 1, 1, 1, 0.1]]}
    mri = dict(volume=MRI, dims=(181, 217, 181), window=(66.5, 133), steps=(4.0, 2.0, 1.0, 0.5),
               bench=["--steps", "4,2,1,0.5", "--render-scales", "1,1/2,1/4"], voxels=lambda: nifti_uint8(MRI))
    return [p1,
            Scene("mri_dvr", "Colin27 MRI (ch2bet), unlit DVR", tf=mri_tf, compositing="dvr", out="mri_dvr", **mri),
            Scene("mri_mip", "Colin27 MRI (ch2bet), MIP", tf={"points": [[0, 1, 1, 1, 0], [1, 1, 1, 1, 1]]},
                  compositing="mip", out="mri_mip", reference_step="1/16", **mri)]


def parse_args():
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    argv = argv[:argv.index("--")] if "--" in argv else argv
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default="out/p1", help="output folder (default out/p1)")
    p.add_argument("--frames", type=int, default=5, help="timed frames per configuration (default 5)")
    p.add_argument("--cornrow", default=str(REPO / os.environ.get("CORNROW_BUILD_DIR", "build") / "app/cornrow"),
                   help="the cornrow executable (default: CORNROW_BUILD_DIR's, else build/'s)")
    p.add_argument("--skip-cornrow", action="store_true",
                   help="no cornrow bench: VTK only, compared with the results.json an earlier run left")
    p.add_argument("--scenes", default="p1,mri_dvr,mri_mip", help="which scenes (default all)")
    args = p.parse_args(argv)
    args.bench_flags = extra
    return args


def import_vtk():
    if os.environ.get("CORNROW_NO_VTK") == "1" or np is None:
        return None
    try:
        import vtkmodules.all as vtk
        from vtkmodules.util import numpy_support
        return vtk, numpy_support
    except ImportError:
        return None


def write_float_tiff(path, rgba):
    """Uncompressed little-endian TIFF, one strip, 4 x float32 per pixel, associated alpha: what
    core/image/image_io.cpp reads. rgba: (H, W, 4), first row the top of the image."""
    h, w, _ = rgba.shape
    data = np.ascontiguousarray(rgba, dtype="<f4").tobytes()
    entries = 12
    extra_at = 8 + 2 + 12 * entries + 4  # the two 4-short arrays follow the IFD
    data_at = extra_at + 16
    tags = [(256, 4, 1, w), (257, 4, 1, h), (258, 3, 4, extra_at), (259, 3, 1, 1), (262, 3, 1, 2),
            (273, 4, 1, data_at), (277, 3, 1, 4), (278, 4, 1, h), (279, 4, 1, len(data)), (284, 3, 1, 1),
            (338, 3, 1, 1), (339, 3, 4, extra_at + 8)]
    out = bytearray(b"II*\x00" + struct.pack("<I", 8) + struct.pack("<H", entries))
    for tag, kind, count, value in tags:
        # A SHORT that fits sits in the first two bytes of the value field.
        packed = struct.pack("<HH", value, 0) if kind == 3 and count == 1 else struct.pack("<I", value)
        out += struct.pack("<HHI", tag, kind, count) + packed
    out += struct.pack("<I", 0) + struct.pack("<4H", 32, 32, 32, 32) + struct.pack("<4H", 3, 3, 3, 3)
    Path(path).write_bytes(bytes(out) + data)


def compare(cornrow, image, reference):
    result = subprocess.run([cornrow, "compare", str(image), str(reference), "--json"],
                            check=True, capture_output=True, text=True)
    psnr = json.loads(result.stdout)["psnr"]
    return math.inf if psnr is None else psnr


def tf_path(out, scene):
    return out / "cache" / f"{scene.key}_tf.json"


def reference(args, out, scene):
    """cornrow's CPU reference of the scene: double precision, at the scene's reference step, the
    same image as the bench's own reference (whose cache name is the bench's business). Minutes
    on two cores, so kept."""
    path = out / "cache" / f"{scene.key}_reference_{scene.reference_step.replace('/', '-')}.tif"
    if not path.exists():
        print(f"rendering cornrow's reference of {scene.key} (once: kept as {path})", file=sys.stderr)
        temp = path.with_suffix(".partial.tif")
        subprocess.run([args.cornrow, "render", *scene.flags(), "--azimuth", "0", "--mode", "reference",
                        "--step", scene.reference_step,
                        "--tf", str(tf_path(out, scene)), "--out-float", str(temp), "--out", str(path.with_suffix(".png"))],
                       check=True)
        os.replace(temp, path)
    return path


def point_image(vtk, numpy_support, scene):
    """For the fixed-point mapper, which takes point data: padded by one voxel with edge
    replication. VTK's box spans the sample points, cornrow's the voxel cells; with the original
    centres at cornrow's places ((i + 0.5) - n / 2) and clipping to cornrow's box, trilinear
    sampling in the outer half voxel is cornrow's clamp-to-edge."""
    padded = np.pad(scene.voxels(), 1, mode="edge")
    image = vtk.vtkImageData()
    image.SetDimensions(*[n + 2 for n in scene.dims])
    image.SetOrigin(*[-n / 2 - 0.5 for n in scene.dims])
    image.SetSpacing(1, 1, 1)
    image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(padded.ravel(), deep=True))
    return image


def cell_image(vtk, numpy_support, scene):
    """For the GPU mapper: the voxels as cell data, so its box is the cells' box, cornrow's, and its
    3D texture holds the voxels themselves, sampled linearly between their centres and clamped at
    the edge, as cornrow's is. No padding and no clipping planes: each plane costs the GPU mapper
    a test per sample (measured on P1: 8.2 against 7.3 ms at sample distance 8, image sample
    distance 4)."""
    image = vtk.vtkImageData()
    image.SetDimensions(*[n + 1 for n in scene.dims])
    image.SetOrigin(*[-n / 2 for n in scene.dims])
    image.SetSpacing(1, 1, 1)
    image.GetCellData().SetScalars(numpy_support.numpy_to_vtk(np.ascontiguousarray(scene.voxels()).ravel(), deep=True))
    return image


def clip_to_cornrow_box(vtk, mapper, scene):
    for axis in range(3):
        for side in (-1, 1):
            plane = vtk.vtkPlane()
            origin, normal = [0, 0, 0], [0, 0, 0]
            origin[axis], normal[axis] = side * scene.dims[axis] / 2, -side  # the normal points inside
            plane.SetOrigin(origin)
            plane.SetNormal(normal)
            mapper.AddClippingPlane(plane)


def vtk_side(vtk, numpy_support, args, out, scene, ref):
    fixed = vtk.vtkFixedPointVolumeRayCastMapper()
    fixed.SetNumberOfThreads(2)
    fixed.SetImageSampleDistance(1)
    fixed.SetInteractiveSampleDistance(1)
    fixed.SetInputData(point_image(vtk, numpy_support, scene))
    clip_to_cornrow_box(vtk, fixed, scene)
    gpu = vtk.vtkGPUVolumeRayCastMapper()
    gpu.SetInputData(cell_image(vtk, numpy_support, scene))
    mappers = {"vtkFixedPointVolumeRayCastMapper": fixed, "vtkGPUVolumeRayCastMapper": gpu}

    rows = []
    for name, mapper in mappers.items():
        mapper.AutoAdjustSampleDistancesOff()
        if scene.compositing == "mip":
            mapper.SetBlendModeToMaximumIntensity()
        volume = vtk.vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(volume_property(vtk, scene))
        window = render_window(vtk, volume, scene)
        renderer = window.GetRenderers().GetFirstRenderer()
        # Image sample distance k is VTK's own way of drawing at 1/k of the resolution (cornrow's
        # --render-scale), so the comparison holds with that lever on both sides.
        for step, isd in [(step, isd) for isd in IMAGE_SAMPLE_DISTANCES for step in scene.steps]:
            mapper.SetSampleDistance(step)
            mapper.SetImageSampleDistance(isd)
            times = []
            for frame in range(args.frames + 1):  # the first is the warm-up
                start = time.perf_counter()
                window.Render()
                window.WaitForCompletion()
                times.append(1e3 * (time.perf_counter() - start))
            pixels = vtk.vtkFloatArray()
            window.GetRGBAPixelData(0, 0, SIZE - 1, SIZE - 1, 0, pixels)
            # VTK's first row is the bottom. Its shader composites premultiplied colour, as cornrow does.
            rgba = numpy_support.vtk_to_numpy(pixels).reshape(SIZE, SIZE, 4)[::-1]
            path = out / "vtk" / f"{scene.key}_{name}_step{step:g}_isd{isd}.tif"
            write_float_tiff(path, rgba)
            row = {"scene": scene.key, "mapper": name, "sample_distance": step, "image_sample_distance": isd,
                   "frame_ms_median": statistics.median(times[1:]), "frame_ms_min": min(times[1:]),
                   "psnr": compare(args.cornrow, path, ref), "image": str(path.relative_to(out))}
            print(f"{scene.key}: {name} step {step:g} image sample distance {isd}: {row['frame_ms_median']:.1f} ms, "
                  f"PSNR {row['psnr']:.2f} dB", file=sys.stderr)
            rows.append(row)
            if name == "vtkGPUVolumeRayCastMapper" and step == scene.steps[-1] and isd == 1:
                write_preview(vtk, numpy_support, rgba, ref.with_suffix(".png"), out / "vtk" / f"{scene.key}_preview.png")
        renderer.RemoveVolume(volume)
        mapper.ReleaseGraphicsResources(window)
    return rows


def volume_property(vtk, scene):
    """The scene's classification in data units; one per mapper (see the comment on gradient
    opacity)."""
    colour = vtk.vtkColorTransferFunction()
    opacity = vtk.vtkPiecewiseFunction()
    centre, width = scene.window
    for t, r, g, b, a in scene.tf["points"]:
        value = centre - width / 2 + t * width
        colour.AddRGBPoint(value, r, g, b)
        opacity.AddPoint(value, a)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(1.0)  # TF opacity is per voxel (1 mm), as cornrow's
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    # The fixed-point mapper calls GetGradientOpacity(), which creates a default (constant 1)
    # function; a GPU mapper sharing the property then fetches gradients at every sample
    # (seen: 3.2 s instead of 1.0 s at step 1).
    prop.DisableGradientOpacityOn()
    return prop


WINDOW = []  # the one window of the run: a second window was seen to lose its X connection


def render_window(vtk, volume, scene):
    """The run's offscreen window, showing only `volume`, with cornrow's ortho camera at azimuth 0,
    elevation 0: the box's projection fits the square image (half its larger side in x and y)."""
    if WINDOW:
        window = WINDOW[0]
        renderer = window.GetRenderers().GetFirstRenderer()
        renderer.AddVolume(volume)
        place_camera(renderer.GetActiveCamera(), scene)
        return window
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(0, 0, 0)
    renderer.AddVolume(volume)
    window = vtk.vtkRenderWindow()
    WINDOW.append(window)
    window.SetOffScreenRendering(1)
    window.SetAlphaBitPlanes(1)
    # VTK 9.1's windows ask for 4x multisampling by default (GetMultiSamples() is 4 here): every
    # pass then runs on a 4-sample buffer that is resolved at the end. A volume needs none, and it
    # doubled the GPU mapper's frame (17.4 against 8.9 ms at sample distance 8, image sample
    # distance 4).
    window.SetMultiSamples(0)
    window.SetSize(SIZE, SIZE)
    window.AddRenderer(renderer)
    place_camera(renderer.GetActiveCamera(), scene)
    return window


def place_camera(camera, scene):
    camera.ParallelProjectionOn()
    camera.SetParallelScale(max(scene.dims[0], scene.dims[1]) / 2)  # half the image height in world units
    depth = max(scene.dims)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(0, 0, 2 * depth)
    camera.SetViewUp(0, 1, 0)
    camera.SetClippingRange(depth / 2, 3.5 * depth)


def write_preview(vtk, numpy_support, rgba, cornrow_png, path):
    """VTK's image (left) beside cornrow's reference (right), to check orientation and brightness."""
    left = np.clip(np.rint(rgba[..., :3] * 255), 0, 255).astype(np.uint8)
    reader = vtk.vtkPNGReader()
    reader.SetFileName(str(cornrow_png))
    reader.Update()
    right = numpy_support.vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    right = right.reshape(SIZE, SIZE, -1)[::-1, :, :3]
    both = np.concatenate([left, np.zeros((SIZE, 8, 3), np.uint8), right], axis=1)[::-1]  # VTK: bottom row first
    png = vtk.vtkImageData()
    png.SetDimensions(both.shape[1], both.shape[0], 1)
    png.GetPointData().SetScalars(numpy_support.numpy_to_vtk(both.reshape(-1, 3).copy(), deep=True))
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(png)
    writer.Write()


def bench_dir(out, scene):
    return out / scene.out if scene.out else out


def cornrow_side(args, out, scene):
    where = bench_dir(out, scene)
    flags = [*scene.flags(), "--azimuths", "0", "--tf", str(tf_path(out, scene)), "--frames", str(args.frames),
             "--reference-step", scene.reference_step, "--out", str(where)]
    levers = args.bench_flags if scene.key == "p1" and args.bench_flags else scene.bench
    modes = ["--modes", "axis2d,axis3d,view,ray"]
    done = subprocess.run([args.cornrow, "bench", *flags, *modes, *levers])
    if done.returncode != 0:  # cornrow has said why on stderr
        print(f"vtk_side_by_side: cornrow bench of {scene.key} failed (exit {done.returncode})", file=sys.stderr)
        sys.exit(done.returncode)
    return bench_rows(where)


def bench_rows(where):
    """The rows of results.json in `where` (None without one), PSNR null read as infinite."""
    if not (where / "results.json").exists():
        return None
    rows = json.loads((where / "results.json").read_text())["rows"]
    for r in rows:
        r["psnr"] = math.inf if r["psnr"] is None else r["psnr"]
    return rows


def fastest(rows, key, level=LEVEL):
    good = [r for r in rows if r["psnr"] >= level]
    return min(good, key=lambda r: r[key]) if good else None


def sampling(row):
    # The slicers' step is their plane spacing, and the plane count what that came to.
    scale = row.get("render_scale", 1.0)
    return (f"step {row['step']:g}" + (f" ({row['slices']} slices)" if row.get("slices") else "") +
            (f", render scale {scale:g}" if scale != 1.0 else ""))


def vtk_config(row):
    return f"{row['mapper'].replace('VolumeRayCastMapper', '')}, step {row['sample_distance']:g}, ISD {row['image_sample_distance']}"


def summary(scene, vtk_rows, cornrow_rows, ceiling):
    centre, width = scene.window
    lines = [f"## VTK side by side ({scene.title})", "",
             f"{scene.volume}, {SIZE}x{SIZE}, ortho, superior view, azimuth 0, elevation 0, window "
             f"{centre - width / 2:g}..{centre + width / 2:g}, {scene.compositing.upper()}, no lighting. PSNR against "
             f"cornrow's CPU reference (step {scene.reference_step} voxel). VTK at its fastest: no multisampling, the GPU mapper's voxels "
             "as cell data with no clipping planes.", ""]
    if vtk_rows is None:
        lines += ["python3-vtk9 is not installed: VTK side by side skipped.", ""]
    else:
        lines += [f"VTK reads back the 8-bit framebuffer: the reference rounded to 8 bits scores {ceiling:.2f} dB, "
                  "the cap for VTK's numbers.", ""]
        lines += ["| VTK mapper | sample distance | image sample distance | median ms | min ms | PSNR dB | issue 8: ms, dB |",
                  "| --- | --- | --- | --- | --- | --- | --- |"]
        lines += [f"| {r['mapper']} | {r['sample_distance']:g} | {r['image_sample_distance']} | {r['frame_ms_median']:.1f} | "
                  f"{r['frame_ms_min']:.1f} | {r['psnr']:.2f} | " +
                  ("{}, {} |".format(*ISSUE_8[r["mapper"]][r["sample_distance"]])
                   if scene.key == "p1" and r["image_sample_distance"] == 1 and r["sample_distance"] in ISSUE_8[r["mapper"]]
                   else "- |")
                  for r in vtk_rows]
        lines.append("")
    best = None
    if cornrow_rows:
        lines += [f"| cornrow mode | fastest sampling with PSNR >= {LEVEL:g} dB | median ms | PSNR dB |",
                  "| --- | --- | --- | --- |"]
        for mode in dict.fromkeys(r["mode"] for r in cornrow_rows):
            f = fastest([r for r in cornrow_rows if r["mode"] == mode], "frame_ms_median")
            lines.append(f"| {mode} | " + (f"{sampling(f)} | {f['frame_ms_median']:.1f} | {f['psnr']:.2f} |"
                                          if f else "none reaches it | - | - |"))
        best = fastest(cornrow_rows, "frame_ms_median")
        lines.append("")
    if vtk_rows is not None and cornrow_rows:
        # At every error level: each side's fastest configuration that reaches it.
        lines += ["| PSNR >= | VTK's fastest (any mapper) | ms | cornrow's fastest | ms | VTK / cornrow |",
                  "| --- | --- | --- | --- | --- | --- |"]
        for level in LEVELS:
            v = fastest(vtk_rows, "frame_ms_median", level)
            c = fastest(cornrow_rows, "frame_ms_median", level)
            lines.append(f"| {level:g} dB | " + (f"{vtk_config(v)} | {v['frame_ms_median']:.1f} | " if v else "none reaches it | - | ") +
                         (f"{c['mode']}, {sampling(c)} | {c['frame_ms_median']:.1f} | " if c else "none reaches it | - | ") +
                         (f"{v['frame_ms_median'] / c['frame_ms_median']:.2f}x |" if v and c else "- |"))
        lines.append("")
    return "\n".join(lines), best


def main():
    args = parse_args()
    found = import_vtk()
    if found and not os.environ.get("DISPLAY") and not os.environ.get("CORNROW_UNDER_XVFB"):
        os.environ["CORNROW_UNDER_XVFB"] = "1"  # once: a failing X server must not loop
        os.execvp("xvfb-run", ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", sys.executable,
                               __file__, *sys.argv[1:]])
    out = Path(args.out)
    (out / "cache").mkdir(parents=True, exist_ok=True)
    wanted = args.scenes.split(",")
    chosen = [s for s in scenes() if s.key in wanted]
    if not found:
        print("python3-vtk9 is not installed: VTK side by side skipped (apt-get install python3-vtk9 python3-numpy)")
        chosen = [s for s in chosen if s.key == "p1"]  # the MRI scenes are there to compare with VTK
    else:
        chosen = [s for s in chosen if s.key == "p1" or os.path.exists(MRI)]
    texts, record = [], {"size": [SIZE, SIZE], "frames": args.frames, "psnr_level": LEVEL,
                         "vtk_version": found[0].vtkVersion.GetVTKVersion() if found else None, "scenes": {}}
    for scene in chosen:
        tf_path(out, scene).write_text(json.dumps(scene.tf) + "\n")
        if scene.key == "p1":
            (out / "P1.json").write_text(json.dumps(scene.tf) + "\n")  # the TF file the README names
        vtk_rows = ceiling = None
        if found:
            ref = reference(args, out, scene)
            ceiling = compare(args.cornrow, ref.with_suffix(".png"), ref)  # its PNG is the reference rounded to 8 bits
            (out / "vtk").mkdir(exist_ok=True)
            vtk_rows = vtk_side(*found, args, out, scene, ref)
        # --skip-cornrow still compares with an earlier bench, when there is one.
        cornrow_rows = bench_rows(bench_dir(out, scene)) if args.skip_cornrow else cornrow_side(args, out, scene)
        text, best = summary(scene, vtk_rows, cornrow_rows, ceiling)
        print(text)
        texts.append(text)
        record["scenes"][scene.key] = {"volume": scene.volume, "compositing": scene.compositing, "eight_bit_cap_psnr": ceiling,
                                       "vtk": vtk_rows, "cornrow_fastest": best}
    if WINDOW:
        WINDOW[0].Finalize()
    (out / "vtk_side_by_side.md").write_text("\n".join(texts))
    (out / "vtk_side_by_side.json").write_text(json.dumps(record, indent=2) + "\n")
    if not args.skip_cornrow:  # the P1 bench has just written REPORT.md afresh
        with open(out / "REPORT.md", "a") as report:
            report.write("\n" + "\n".join(texts))


if __name__ == "__main__":
    main()
