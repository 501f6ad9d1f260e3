#!/usr/bin/python3
"""Scene P1 of issue 8, rendered by VTK's two volume mappers and by `cornrow bench` in one run.

P1: Marschner-Lobb 256^3 uint8, 512x512, orthographic, azimuth 0, elevation 0, window 0..255,
transfer function grey t, opacity 0.1 t per voxel, emission-absorption, no lighting, black
background. VTK: vtkFixedPointVolumeRayCastMapper (2 threads) and vtkGPUVolumeRayCastMapper at
sample distances 2, 1, 0.5 voxel; median wall time of N renders after one warm-up, PSNR against
cornrow's CPU reference (cached as DIR/cache/p1_reference.tif). cornrow: `cornrow bench` on the
same scene. Writes DIR/vtk_side_by_side.{md,json}, appends the Markdown to DIR/REPORT.md.

Usage: scripts/vtk_side_by_side.py [--out DIR] [--frames N] [--cornrow PATH] [--skip-cornrow]
                                   [-- extra cornrow bench flags, e.g. --steps 2,1,0.5]

Runs with Debian's python3 (python3-vtk9, numpy). Debian's VTK draws through GLX, so without a
DISPLAY the script re-runs itself under xvfb-run. Without VTK it says so and runs only cornrow.
Environment: CORNROW_NO_VTK=1 behaves as if VTK were not installed (to test that path).
Not done here: VTK reads back the 8-bit framebuffer, so its PSNR is capped by 8-bit rounding
(the table shows the cap: cornrow's reference rounded to 8 bits). VTK's GPU mapper ends rays at
opacity 1 - 1/255 (its shader source), cornrow's ray caster at 1 - 1/510: VTK's images are a
little darker.
"""

import argparse
import json
import math
import os
import statistics
import struct
import subprocess
import sys
import time
from pathlib import Path

try:
    import numpy as np
except ImportError:  # Debian 12's python3-vtk9 does not pull python3-numpy in, and the script needs both
    np = None

REPO = Path(__file__).resolve().parent.parent
N, SIZE = 256, 512
VOLUME = f"synthetic:marschner-lobb:n={N},type=uint8"
TF = {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.1]]}
# Both sides explore the same levers: sample distance and image sample distance (render scale).
STEPS = (8.0, 4.0, 2.0, 1.0, 0.5)
IMAGE_SAMPLE_DISTANCES = (1, 2, 4)
LEVEL = 45.0  # dB: the quality level at which the issue compares speed
# Issue 8's numbers for the same mappers (2-core llvmpipe): sample distance -> (ms, PSNR dB).
ISSUE_8 = {"vtkFixedPointVolumeRayCastMapper": {2.0: (155, 47.4), 1.0: (270, 50.8), 0.5: (628, 49.3)},
           "vtkGPUVolumeRayCastMapper": {2.0: (212, 55.3), 1.0: (401, 54.5), 0.5: (813, 53.0)}}
# --view superior: VTK's camera below looks down -z with +y up, cornrow's view from above.
SCENE_FLAGS = ["--volume", VOLUME, "--projection", "ortho", "--view", "superior", "--elevation", "0"]  # render's lighting is off by default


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
                   help="no cornrow bench: VTK only, compared with DIR/results.json if an earlier run left one")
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


def marschner_lobb_uint8(n, fm=6.0, alpha=0.25):
    """datasets/generators.cpp: the field at voxel centres p = (i + 0.5) / n, x = 2p - 1, times 255,
    rounded half away from zero (std::round). Array order z, y, x (x fastest, as in the file)."""
    c = 2.0 * (np.arange(n) + 0.5) / n - 1.0
    z, y, x = np.meshgrid(c, c, c, indexing="ij")
    rho = np.cos(2.0 * np.pi * fm * np.cos(np.pi * np.sqrt(x * x + y * y) / 2.0))
    v = (1.0 - np.sin(np.pi * z / 2.0) + alpha * (1.0 + rho)) / (2.0 * (1.0 + alpha))
    return np.clip(np.floor(255.0 * v + 0.5), 0, 255).astype(np.uint8)


def write_float_tiff(path, rgba):
    """Uncompressed little-endian TIFF, one strip, 4 x float32 per pixel, associated alpha: what
    core/image_io.cpp reads. rgba: (H, W, 4), first row the top of the image."""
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


def reference(args, out):
    """cornrow's CPU reference of P1: double precision, step 1/16 voxel, the same image as the bench's
    own reference (whose cache name is the bench's business). About a minute on two cores, so kept."""
    path = out / "cache" / "p1_reference.tif"
    if not path.exists():
        print(f"rendering cornrow's reference of P1 (once: kept as {path})", file=sys.stderr)
        temp = path.with_suffix(".partial.tif")
        subprocess.run([args.cornrow, "render", *SCENE_FLAGS, "--mode", "reference", "--azimuth", "0",
                        "--window", "127.5,255", "--tf", str(out / "P1.json"), "--size", f"{SIZE}x{SIZE}",
                        "--out-float", str(temp), "--out", str(path.with_suffix(".png"))], check=True)
        os.replace(temp, path)
    return path


def point_image(vtk, numpy_support):
    """For the fixed-point mapper, which takes point data: padded by one voxel with edge
    replication. VTK's box spans the sample points, cornrow's the voxel cells; with the original
    centres at cornrow's places ((i + 0.5) - 128) and clipping to cornrow's box, trilinear sampling
    in the outer half voxel is cornrow's clamp-to-edge."""
    padded = np.pad(marschner_lobb_uint8(N), 1, mode="edge")
    image = vtk.vtkImageData()
    image.SetDimensions(N + 2, N + 2, N + 2)
    image.SetOrigin(*([-N / 2 - 0.5] * 3))
    image.SetSpacing(1, 1, 1)
    image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(padded.ravel(), deep=True))
    return image


def cell_image(vtk, numpy_support):
    """For the GPU mapper: the voxels as cell data, so its box is the cells' box, cornrow's, and its
    3D texture holds the voxels themselves, sampled linearly between their centres and clamped at
    the edge, as cornrow's is. No padding and no clipping planes: each plane costs the GPU mapper
    a test per sample (measured: 8.2 against 7.3 ms at sample distance 8, image sample distance 4)."""
    image = vtk.vtkImageData()
    image.SetDimensions(N + 1, N + 1, N + 1)
    image.SetOrigin(*([-N / 2] * 3))
    image.SetSpacing(1, 1, 1)
    image.GetCellData().SetScalars(numpy_support.numpy_to_vtk(marschner_lobb_uint8(N).ravel(), deep=True))
    return image


def clip_to_cornrow_box(vtk, mapper):
    for axis in range(3):
        for side in (-1, 1):
            plane = vtk.vtkPlane()
            origin, normal = [0, 0, 0], [0, 0, 0]
            origin[axis], normal[axis] = side * N / 2, -side  # the normal points inside
            plane.SetOrigin(origin)
            plane.SetNormal(normal)
            mapper.AddClippingPlane(plane)


def vtk_side(vtk, numpy_support, args, out, ref):
    fixed = vtk.vtkFixedPointVolumeRayCastMapper()
    fixed.SetNumberOfThreads(2)
    fixed.SetImageSampleDistance(1)
    fixed.SetInteractiveSampleDistance(1)
    fixed.SetInputData(point_image(vtk, numpy_support))
    clip_to_cornrow_box(vtk, fixed)
    gpu = vtk.vtkGPUVolumeRayCastMapper()
    gpu.SetInputData(cell_image(vtk, numpy_support))
    mappers = {"vtkFixedPointVolumeRayCastMapper": fixed, "vtkGPUVolumeRayCastMapper": gpu}

    rows = []
    for name, mapper in mappers.items():
        mapper.AutoAdjustSampleDistancesOff()
        volume = vtk.vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(volume_property(vtk))
        window = render_window(vtk, volume)
        # Image sample distance k is VTK's own way of drawing at 1/k of the resolution (cornrow's
        # --render-scale), so the comparison holds with that lever on both sides.
        for step, isd in [(step, isd) for isd in IMAGE_SAMPLE_DISTANCES for step in STEPS]:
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
            path = out / "vtk" / f"{name}_step{step:g}_isd{isd}.tif"
            write_float_tiff(path, rgba)
            row = {"mapper": name, "sample_distance": step, "image_sample_distance": isd, "frame_ms_median": statistics.median(times[1:]),
                   "frame_ms_min": min(times[1:]), "psnr": compare(args.cornrow, path, ref),
                   "image": str(path.relative_to(out))}
            print(f"{name} step {step:g} image sample distance {isd}: {row['frame_ms_median']:.1f} ms, PSNR {row['psnr']:.2f} dB", file=sys.stderr)
            rows.append(row)
            if name == "vtkGPUVolumeRayCastMapper" and step == STEPS[-1] and isd == 1:
                write_preview(vtk, numpy_support, rgba, ref.with_suffix(".png"), out / "vtk" / "preview.png")
        window.Finalize()
    return rows


def volume_property(vtk):
    """P1's classification; one per mapper (see the comment on gradient opacity)."""
    colour = vtk.vtkColorTransferFunction()
    colour.AddRGBPoint(0, 0, 0, 0)
    colour.AddRGBPoint(255, 1, 1, 1)
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(0, 0)
    opacity.AddPoint(255, 0.1)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(1.0)  # TF opacity is per voxel, as cornrow's
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    # The fixed-point mapper calls GetGradientOpacity(), which creates a default (constant 1)
    # function; a GPU mapper sharing the property then fetches gradients at every sample
    # (seen: 3.2 s instead of 1.0 s at step 1).
    prop.DisableGradientOpacityOn()
    return prop


def render_window(vtk, volume):
    """An offscreen window looking at `volume` with cornrow's ortho camera at azimuth 0, elevation 0."""
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(0, 0, 0)
    renderer.AddVolume(volume)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetAlphaBitPlanes(1)
    # VTK 9.1's windows ask for 4x multisampling by default (GetMultiSamples() is 4 here): every
    # pass then runs on a 4-sample buffer that is resolved at the end. A volume needs none, and it
    # doubled the GPU mapper's frame (17.4 against 8.9 ms at sample distance 8, image sample
    # distance 4).
    window.SetMultiSamples(0)
    window.SetSize(SIZE, SIZE)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    camera.SetParallelScale(N / 2)  # half the image height in world units: the y extent
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(0, 0, 2 * N)
    camera.SetViewUp(0, 1, 0)
    camera.SetClippingRange(N, 3 * N)
    return window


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


def cornrow_side(args, out):
    flags = [*SCENE_FLAGS, "--lighting", "off", "--azimuths", "0", "--tf", str(out / "P1.json"),
             "--size", f"{SIZE}x{SIZE}", "--frames", str(args.frames), "--out", str(out), "--window", "127.5,255"]
    # By default every step of VTK's, a coarser one, and the image at full and at the volume's
    # projected resolution (P1 has four pixels a voxel face).
    defaults = ["--steps", "8,4,2,1,0.5", "--render-scales", "1,auto,1/4"]
    done = subprocess.run([args.cornrow, "bench", *flags, *(args.bench_flags or defaults)])
    if done.returncode != 0:  # cornrow has said why on stderr
        print(f"vtk_side_by_side: cornrow bench failed (exit {done.returncode})", file=sys.stderr)
        sys.exit(done.returncode)
    return bench_rows(out)


def bench_rows(out):
    """The rows of DIR/results.json (None without one), PSNR null read as infinite."""
    if not (out / "results.json").exists():
        return None
    rows = json.loads((out / "results.json").read_text())["rows"]
    for r in rows:
        r["psnr"] = math.inf if r["psnr"] is None else r["psnr"]
    return rows


def fastest(rows, key):
    good = [r for r in rows if r["psnr"] >= LEVEL]
    return min(good, key=lambda r: r[key]) if good else None


def sampling(row):
    # The slicers' step is their plane spacing, and the plane count what that came to.
    scale = row.get("render_scale", 1.0)
    return (f"step {row['step']:g}" + (f" ({row['slices']} slices)" if row.get("slices") else "") +
            (f", render scale {scale:g}" if scale != 1.0 else ""))


def summary(vtk_rows, cornrow_rows, ceiling):
    lines = ["## VTK side by side (scene P1, issue 8)", "",
             f"Marschner-Lobb {N}^3 uint8, {SIZE}x{SIZE}, ortho, azimuth 0, elevation 0, grey TF with opacity "
             "0.1 per voxel, no lighting. PSNR against cornrow's CPU reference (step 1/16 voxel).", ""]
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
                   if r["image_sample_distance"] == 1 and r["sample_distance"] in ISSUE_8[r["mapper"]] else "- |")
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
    if vtk_rows is not None and best:
        # Overall, and with both sides at full resolution (cornrow render scale 1, VTK image
        # sample distance 1).
        full = fastest([r for r in cornrow_rows if r.get("render_scale", 1.0) == 1.0], "frame_ms_median")
        lines += [f"| VTK mapper | fastest >= {LEVEL:g} dB (ms) | / cornrow's fastest >= {LEVEL:g} dB "
                  f"({best['mode']}, {sampling(best)}: {best['frame_ms_median']:.1f} ms) | at full resolution: VTK ms "
                  f"/ cornrow's ({full['mode']}, {sampling(full)}: {full['frame_ms_median']:.1f} ms) |"
                  if full else "| - |", "| --- | --- | --- | --- |"]
        for name in dict.fromkeys(r["mapper"] for r in vtk_rows):
            f = fastest([r for r in vtk_rows if r["mapper"] == name], "frame_ms_median")
            ff = fastest([r for r in vtk_rows if r["mapper"] == name and r["image_sample_distance"] == 1], "frame_ms_median")
            lines.append(f"| {name} | " + (f"{f['frame_ms_median']:.1f} (step {f['sample_distance']:g}, image sample "
                                          f"distance {f['image_sample_distance']}) | "
                                          f"{f['frame_ms_median'] / best['frame_ms_median']:.2f}x |"
                                          if f else "none reaches it | - |") +
                         (f" {ff['frame_ms_median']:.1f} / {full['frame_ms_median']:.1f} = "
                          f"{ff['frame_ms_median'] / full['frame_ms_median']:.2f}x |" if ff and full else " - |"))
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
    (out / "P1.json").write_text(json.dumps(TF) + "\n")

    vtk_rows = ceiling = None
    if found:
        ref = reference(args, out)
        ceiling = compare(args.cornrow, ref.with_suffix(".png"), ref)  # its PNG is the reference rounded to 8 bits
        (out / "vtk").mkdir(exist_ok=True)
        vtk_rows = vtk_side(*found, args, out, ref)
    else:
        print("python3-vtk9 is not installed: VTK side by side skipped (apt-get install python3-vtk9 python3-numpy)")
    # --skip-cornrow still compares with an earlier bench in DIR, when there is one.
    cornrow_rows = bench_rows(out) if args.skip_cornrow else cornrow_side(args, out)

    text, best = summary(vtk_rows, cornrow_rows, ceiling)
    print(text)
    (out / "vtk_side_by_side.md").write_text(text)
    (out / "vtk_side_by_side.json").write_text(json.dumps({
        "scene": "P1", "volume": VOLUME, "size": [SIZE, SIZE], "frames": args.frames, "psnr_level": LEVEL,
        "vtk_version": found[0].vtkVersion.GetVTKVersion() if found else None, "eight_bit_cap_psnr": ceiling,
        "vtk": vtk_rows, "cornrow_fastest": best}, indent=2) + "\n")
    if not args.skip_cornrow:  # the bench has just written REPORT.md afresh
        with open(out / "REPORT.md", "a") as report:
            report.write("\n" + text)


if __name__ == "__main__":
    main()
