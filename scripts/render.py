#!/usr/bin/python3
"""3D pictures of a meshfrac run with ParaView: OUTPUT_DIR/render/.

Usage: scripts/render.py OUTPUT_DIR [--field NAME] [--times T1,T2,...]
                         [--size WIDTHxHEIGHT] [--warp FACTOR] [--mp4]

Reads OUTPUT_DIR/solution.pvd (the EFG particles, or the Mindlin shell's
mid-surface; 1 or N ranks), OUTPUT_DIR/crack.pvd if there is one (the crack
facets) and OUTPUT_DIR/parameters.prm (where the notch is), and writes into
OUTPUT_DIR/render/
  FIELD_NNN.png   the deformed structure (Warp By Vector with the
                  displacement, times FACTOR; default 1, true scale) at each
                  output time of solution.pvd, or at the output times
                  nearest to the chosen times T1,T2,... [s]; coloured by
                  FIELD, the crack facets in black, the camera on the notch
                  (on the middle of the tube without a notch); the field's
                  frames of an earlier render are removed first;
  FIELD.gif       the animation of these frames (and FIELD.mp4 with --mp4,
                  through ffmpeg);
  index.json      the field, its colour range, and the time of every frame
                  (and the number of crack facet cells drawn in it).
FIELD is one of effective_stress, max_principal_stress, damage,
equivalent_plastic_strain, temperature; by default damage if any bond has
broken, else effective_stress. The colour range is the field's range over
all frames; damage and plastic strain are drawn light where 0. Default
size 1280x720. Bad input stops it with one line and exit status 1.

Needs ParaView's Python module (Debian: paraview, python3-paraview) and an
X display: without DISPLAY the script starts a virtual one (Xvfb, Debian:
xvfb) and runs itself again on it. It runs under /usr/bin/python3 or
pvpython.
"""
import argparse
import importlib.util
import json
import os
import random
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from meshfrac_output import fail, read_prm, require_output  # noqa: E402

PROGRAM = "render.py"
ATTEMPTS = 8
# name -> (scale, colour-bar title, colour map)
FIELDS = {
    "effective_stress": (1e-6, "von Mises stress [MPa]", "Turbo"),
    "max_principal_stress": (1e-6, "max principal stress [MPa]", "Turbo"),
    "damage": (1.0, "damage (broken / initial bonds)",
               "Inferno (matplotlib)"),
    "equivalent_plastic_strain": (1.0, "equivalent plastic strain",
                                  "Inferno (matplotlib)"),
    "temperature": (1.0, "temperature [K]", "Turbo"),
}


def arguments():
    parser = argparse.ArgumentParser(
        prog=PROGRAM, description="3D pictures of a meshfrac run")
    parser.add_argument("directory")
    parser.add_argument("--field", choices=sorted(FIELDS))
    parser.add_argument("--times", help="comma-separated times [s]")
    parser.add_argument("--size", default="1280x720")
    parser.add_argument("--warp", type=float, default=1.0)
    parser.add_argument("--mp4", action="store_true")
    args = parser.parse_args()
    require_output(PROGRAM, args.directory)
    if not os.path.isfile(os.path.join(args.directory, "solution.pvd")):
        fail(PROGRAM, "%s has no solution.pvd (a run with End time = 0 "
             "writes none)" % args.directory)
    try:
        size = [int(n) for n in args.size.lower().split("x")]
        assert len(size) == 2 and min(size) >= 16
    except (ValueError, AssertionError):
        fail(PROGRAM, "--size %s: expected WIDTHxHEIGHT, e.g. 1280x720"
             % args.size)
    args.size = size
    try:
        args.times = ([float(t) for t in args.times.split(",")]
                      if args.times else None)
    except ValueError:
        fail(PROGRAM, "--times %s: expected comma-separated times in "
             "seconds" % args.times)
    if args.mp4 and not shutil.which("ffmpeg"):
        fail(PROGRAM, "--mp4 needs ffmpeg (apt-get install ffmpeg)")
    return args


def ensure_display():
    """Without an X display, run this script again on a virtual one (Xvfb)
    and exit with its status."""
    if importlib.util.find_spec("paraview") is None:
        fail(PROGRAM, "ParaView's Python module is not installed (Debian: "
             "apt-get install paraview python3-paraview xvfb, or bash "
             "scripts/install_dependencies.sh)")
    if os.environ.get("DISPLAY"):
        return
    if not shutil.which("Xvfb"):
        fail(PROGRAM, "no X display (DISPLAY is unset) and no Xvfb "
             "(apt-get install xvfb)")
    server, display = start_xvfb()
    try:
        # VTK aborts the process when the server refuses a connection, which
        # some virtual machines' X servers do at random (a third of the
        # connections on the machine this was written on): run again.
        for attempt in range(ATTEMPTS):
            run = subprocess.run(
                [sys.executable, os.path.abspath(__file__)] + sys.argv[1:],
                env=dict(os.environ, DISPLAY=display),
                stderr=subprocess.PIPE, text=True)
            if run.returncode in (0, 1, 2):
                break
    finally:
        server.terminate()
        server.wait()
    sys.stderr.write(run.stderr if run.returncode in (0, 1, 2) else
                     "%s: error: the renderer failed %d times on Xvfb %s; "
                     "the last time with:\n%s" % (PROGRAM, ATTEMPTS, display,
                                                  run.stderr[-2000:]))
    sys.exit(run.returncode)


def start_xvfb():
    """An Xvfb server on a display number that no other server uses, and
    its DISPLAY. Not xvfb-run -a: it looks only for lock files in this
    machine's /tmp, while the abstract sockets of X servers in other
    containers on the same network namespace (/proc/net/unix) take the
    same numbers, and a client would connect to those."""
    def used():
        names = set(os.listdir("/tmp/.X11-unix")) \
            if os.path.isdir("/tmp/.X11-unix") else set()
        try:
            with open("/proc/net/unix") as f:
                names |= {line.split()[-1].rsplit("/", 1)[-1]
                          for line in f if ".X11-unix/X" in line}
        except OSError:
            pass
        return names
    for attempt in range(5):
        taken = used()
        number = next(n for n in range(random.randrange(200, 30000), 60000)
                      if "X%d" % n not in taken
                      and not os.path.exists("/tmp/.X%d-lock" % n))
        read, write = os.pipe()
        server = subprocess.Popen(
            ["Xvfb", ":%d" % number, "-displayfd", str(write), "-screen", "0",
             "1920x1080x24", "-nolisten", "tcp"], pass_fds=(write,),
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write)
        with os.fdopen(read) as ready:
            started = ready.readline().strip() == str(number)
        if started:
            return server, ":%d" % number
        server.kill()
        server.wait()
    fail(PROGRAM, "Xvfb did not start (5 display numbers tried)")


def camera_target(prm):
    """Focal point, view direction and visible width: the notch seen from
    outside (the notch is at angle 0, the +y side), or the middle of an
    unnotched tube."""
    diameter = float(prm.get("Geometry/Outer diameter", "0.0413"))
    length = float(prm.get("Geometry/Tube length", "0.1"))
    notch = float(prm.get("Geometry/Notch length", "0"))
    x = float(prm.get("Geometry/Notch axial position", str(length / 2))) \
        if notch > 0 else length / 2
    width = min(max(2.5 * notch, 3 * diameter), 1.1 * length)
    return [x, 0.5 * diameter / 2, 0.], [-0.35, 1.0, 0.45], width


def main():
    args = arguments()
    ensure_display()
    from paraview import simple as pv  # noqa: E402 (needs the display)

    directory = os.path.abspath(args.directory)
    prm = read_prm(os.path.join(directory, "parameters.prm"))
    solution = pv.PVDReader(FileName=os.path.join(directory, "solution.pvd"))
    solution.UpdatePipelineInformation()
    times = list(solution.TimestepValues) or [0.0]
    if args.times:
        times = sorted({min(times, key=lambda s: abs(s - t))
                        for t in args.times})

    field = args.field
    if field is None:
        solution.UpdatePipeline(times[-1])
        damage = solution.PointData["damage"].GetRange()[1] \
            if "damage" in solution.PointData.keys() else 0
        field = "damage" if damage > 0 else "effective_stress"
    if field not in solution.PointData.keys():
        fail(PROGRAM, "solution.pvd has no field %s" % field)
    scale, title, colour_map = FIELDS[field]

    warped = pv.WarpByVector(Input=solution, Vectors=["POINTS",
                                                      "displacement"])
    warped.ScaleFactor = args.warp
    coloured = pv.Calculator(Input=warped, ResultArrayName=title,
                             Function="%s*%g" % (field, scale))
    low, high = float("inf"), -float("inf")
    for t in times:
        coloured.UpdatePipeline(t)
        a, b = coloured.PointData[title].GetRange()
        low, high = min(low, a), max(high, b)
    if field in ("damage", "equivalent_plastic_strain"):
        low = 0.0
    if not high > low:
        high = low + 1.0

    view = pv.CreateView("RenderView")
    view.ViewSize = args.size
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 1
    view.OrientationAxesLabelColor = [0, 0, 0]
    pv.SetActiveView(view)

    display = pv.Show(coloured, view)
    info = solution.GetDataInformation()
    particles = info.GetNumberOfCells() == info.GetNumberOfPoints()
    if particles:
        display.SetRepresentationType("Points")
        display.PointSize = max(2, round(args.size[0] / 400))
        display.RenderPointsAsSpheres = 1
    else:
        display.SetRepresentationType("Surface")
    pv.ColorBy(display, ("POINTS", title))
    lut = pv.GetColorTransferFunction(title)
    lut.ApplyPreset(colour_map, True)
    if colour_map.startswith("Inferno"):
        lut.InvertTransferFunction()  # intact (0) light, broken dark
    lut.RescaleTransferFunction(low, high)
    lut.AutomaticRescaleRangeMode = "Never"
    bar = pv.GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Lower Center"
    bar.Visibility = 1

    crack_file = os.path.join(directory, "crack.pvd")
    if os.path.isfile(crack_file):
        crack = pv.PVDReader(FileName=crack_file)
        crack_warped = pv.WarpByVector(
            Input=crack, Vectors=["POINTS", "displacement"])
        crack_warped.ScaleFactor = args.warp
        crack_display = pv.Show(crack_warped, view)
        crack_display.SetRepresentationType("Surface")
        crack_display.ColorArrayName = ["POINTS", ""]
        crack_display.AmbientColor = crack_display.DiffuseColor = [0, 0, 0]

    label = pv.Text()
    label_display = pv.Show(label, view)
    label_display.WindowLocation = "Upper Left Corner"
    label_display.Color = [0, 0, 0]
    label_display.FontSize = max(10, args.size[1] // 30)

    focus, direction, width = camera_target(prm)
    norm = sum(d * d for d in direction) ** 0.5
    distance = 0.5 * width / 0.2679 / norm  # half the 30 deg view angle
    view.CameraFocalPoint = focus
    view.CameraPosition = [f + distance * d for f, d in zip(focus, direction)]
    view.CameraViewUp = [0, 0, 1]
    view.CameraViewAngle = 30

    out = os.path.join(directory, "render")
    os.makedirs(out, exist_ok=True)
    for name in os.listdir(out):  # the frames of an earlier render
        if name.startswith(field + "_") and name.endswith(".png"):
            os.remove(os.path.join(out, name))
    method = prm.get("Solver/Method", "EFG")
    frames = []
    for k, t in enumerate(times):
        view.ViewTime = t
        label.Text = "%s, t = %.1f us" % (method, t * 1e6)
        name = "%s_%03d.png" % (field, k)
        pv.SaveScreenshot(os.path.join(out, name), view,
                          ImageResolution=args.size)
        frame = {"time": t, "file": name}
        if os.path.isfile(crack_file):
            # The facet polygons ParaView read and drew at this time.
            crack.UpdatePipeline(t)
            frame["crack_cells"] = crack.GetDataInformation().GetNumberOfCells()
        frames.append(frame)

    animation = field + ".gif"
    write_gif(out, [f["file"] for f in frames], animation)
    index = {"field": field, "title": title, "range": [low, high],
             "frames": frames, "animation": animation}
    if args.mp4:
        subprocess.check_call(
            ["ffmpeg", "-loglevel", "error", "-y", "-framerate", "2", "-i",
             os.path.join(out, field + "_%03d.png"), "-vf",
             "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p",
             os.path.join(out, field + ".mp4")])
        index["mp4"] = field + ".mp4"
    with open(os.path.join(out, "index.json"), "w") as f:
        json.dump(index, f, indent=1)
    print("render.py: wrote %d frames of %s and %s in %s"
          % (len(frames), field, animation, out))


def write_gif(directory, names, animation):
    """The frames as a looping GIF, half a second each (Pillow)."""
    from PIL import Image
    images = [Image.open(os.path.join(directory, n)).convert(
        "P", palette=Image.ADAPTIVE) for n in names]
    images[0].save(os.path.join(directory, animation), save_all=True,
                   append_images=images[1:], duration=500, loop=0)


if __name__ == "__main__":
    main()
