#!/usr/bin/python3
"""The picture of a detect result, looked at as a person would: detect writes view.html and
--svg on bundled and generated clouds; headless Chromium opens the page, the test takes a
screenshot and checks that the page drew without an error or a network request, that each kind
of loop the result has shows in its colour where its loops are (and kinds it has not do not
show), that a row and a click focus a loop and "reset view" comes back; and that the SVG is valid
XML with one polyline per loop in its kind's colour, rendering in Chromium too.

    view_test.py HOLES3D DATA_DIR [--artefacts DIR]

Screenshots are kept in DIR (default: a temporary directory, removed). Exit code 77 (ctest:
skipped) only when Chromium cannot start, with the reason printed.
"""

import argparse
import io
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

import numpy
from PIL import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import chromium  # noqa: E402

SKIPPED = 77
# A pixel shows a colour when each channel is within this of it.
TOLERANCE = 12
SVG = "{http://www.w3.org/2000/svg}"


class Checks:
    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, name, condition, detail=""):
        if condition:
            self.passed += 1
            print("PASS " + name)
        else:
            self.failed += 1
            print("FAIL %s: %s" % (name, detail))
        return condition


def detect(holes3d, cloud, out, svg, *options):
    command = [holes3d, "detect", cloud, "-o", out, "--svg", svg, "-q"] + list(options)
    result = subprocess.run(command,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if result.returncode != 0:
        raise RuntimeError("holes3d detect %r failed (%d): %s"
                           % (cloud, result.returncode, result.stderr.decode(errors="replace")))


def expected_kinds(out):
    """The kind of each loop, in loops.txt order: its type, or rimless."""
    with open(os.path.join(out, "report.json")) as report:
        reported = json.load(report)["loops"]
    with open(os.path.join(out, "loops.txt")) as loops:
        types = [line.split()[0] for line in loops if line.strip()]
    assert len(types) == len(reported), "loops.txt and report.json disagree"
    return ["rimless" if loop["rimless"] else kind for loop, kind in zip(reported, types)]


def page_data(view_html):
    """The scene JSON the page carries (for the colours of the kinds and the counts)."""
    text = open(view_html, encoding="utf-8").read()
    start = text.index('<script type="application/json" id="holes3d-data">')
    start = text.index(">", start) + 1
    return json.loads(text[start:text.index("</script>", start)])


def colour_of(hex_colour):
    return numpy.array([int(hex_colour[i:i + 2], 16) for i in (1, 3, 5)], dtype=int)


def colour_mask(pixels, hex_colour):
    return (numpy.abs(pixels - colour_of(hex_colour)) <= TOLERANCE).all(axis=2)


def near_fraction(mask, points, radius=4):
    """The fraction of screen points with a pixel of the mask within `radius` pixels."""
    height, width = mask.shape
    hits = 0
    for x, y in points:
        x, y = int(round(x)), int(round(y))
        window = mask[max(0, y - radius):max(0, y + radius + 1),
                      max(0, x - radius):max(0, x + radius + 1)]
        hits += 1 if window.any() else 0
    return hits / len(points) if points else 0.0


def extent(points):
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    return max(max(xs) - min(xs), max(ys) - min(ys)) if points else 0.0


def screenshot(page, path):
    png = page.screenshot()
    with open(path, "wb") as file:
        file.write(png)
    return numpy.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def canvas_pixels(page, pixels):
    rect = page.evaluate("(() => { const r = document.getElementById('canvas')"
                         ".getBoundingClientRect(); "
                         "return [r.left, r.top, r.width, r.height]; })()")
    left, top, width, height = (int(round(v)) for v in rect)
    return pixels[top:top + height, left:left + width], (left, top)


def check_page(checks, browser, case, out, kinds, data, artefacts):
    name = case["name"]
    colours = {kind["name"]: kind["colour"] for kind in data["kinds"]}
    url = pathlib.Path(out, "view.html").resolve().as_uri()
    page = browser.open(url)
    state = page.wait_for("window.holes3dView && (holes3dView.ready || holes3dView.error) && "
                          "{ready: holes3dView.ready, error: holes3dView.error}", timeout=60)
    checks.check(name + ": the page drew", state["ready"] and not state["error"], str(state))
    foreign = [request for request in page.requests if request != url]
    checks.check(name + ": no network request", not foreign, str(foreign))

    shown = page.evaluate("({title: document.getElementById('title').textContent, rows: "
                          "document.querySelectorAll('#loops tbody tr[data-index]').length})")
    checks.check(name + ": the title is the file name", shown["title"] == case["title"],
                 "%r, expected %r" % (shown["title"], case["title"]))
    checks.check(name + ": one table row per loop", shown["rows"] == len(kinds),
                 "%d rows, %d loops" % (shown["rows"], len(kinds)))

    pixels, (left, top) = canvas_pixels(page, screenshot(page, os.path.join(artefacts,
                                                                             name + ".png")))
    present = set(kinds)
    for kind, colour in sorted(colours.items()):
        count = int(colour_mask(pixels, colour).sum())
        if kind in present:
            checks.check("%s: %s loops drawn in %s" % (name, kind, colour), count >= 30,
                         "%d pixels of that colour" % count)
        else:
            checks.check("%s: no %s colour (no %s loop)" % (name, kind, kind), count <= 3,
                         "%d pixels of %s" % (count, colour))

    projections = [page.evaluate("holes3dView.project(%d)" % i) for i in range(len(kinds))]
    for i, kind in enumerate(kinds):
        fraction = near_fraction(colour_mask(pixels, colours[kind]), projections[i])
        checks.check("%s: loop %d (%s) drawn where its vertices are" % (name, i + 1, kind),
                     fraction >= 0.8, "%.2f of its vertices have its colour nearby" % fraction)
    if not kinds:
        return

    # A row focuses its loop: the smallest on screen grows, in its colour, its row marked.
    smallest = min(range(len(kinds)), key=lambda i: extent(projections[i]))
    page.evaluate("document.querySelector('#loops tbody tr[data-index=\"%d\"]').click()"
                  % smallest)
    pixels_focused, _ = canvas_pixels(page, screenshot(page, os.path.join(
        artefacts, name + "-selected.png")))
    focused = page.evaluate("holes3dView.project(%d)" % smallest)
    height, width = pixels.shape[:2]
    centre = [(min(p[i] for p in focused) + max(p[i] for p in focused)) / 2 for i in (0, 1)]
    off_centre = max(abs(centre[0] - width / 2), abs(centre[1] - height / 2))
    share = extent(focused) / min(width, height)
    checks.check("%s: clicking row %d centres loop %d, large" % (name, smallest + 1, smallest + 1),
                 off_centre < 0.1 * min(width, height) and 0.2 <= share <= 0.9
                 and page.evaluate("holes3dView.selected") == smallest
                 and page.evaluate("document.querySelector('#loops tr.selected')"
                                   ".dataset.index") == str(smallest),
                 "%.0f px off the centre, %.2f of the view" % (off_centre, share))
    fraction = near_fraction(colour_mask(pixels_focused, colours[kinds[smallest]]), focused)
    checks.check("%s: the focused loop is drawn" % name, fraction >= 0.8,
                 "%.2f of its vertices have its colour nearby" % fraction)

    # Reset view: the first view again, nothing selected.
    page.evaluate("document.getElementById('reset').click()")
    again = page.evaluate("holes3dView.project(%d)" % smallest)
    moved = max((abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in
                 zip(again, projections[smallest])), default=0)
    checks.check("%s: reset view returns to the first view" % name,
                 len(again) == len(projections[smallest]) and moved < 0.5
                 and page.evaluate("holes3dView.selected") == -1, "moved %.2f px" % moved)

    # A drag orbits the view; reset view comes back.
    height, width = pixels.shape[:2]
    page.drag((left + width / 2, top + height / 2), (left + width / 2 + 80, top + height / 2 - 140))
    screenshot(page, os.path.join(artefacts, name + "-orbited.png"))
    orbited = page.evaluate("holes3dView.project(%d)" % smallest)
    moved = max((abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in
                 zip(orbited, projections[smallest])), default=0)
    checks.check("%s: a drag turns the view" % name, moved > 20, "moved %.1f px" % moved)
    page.evaluate("document.getElementById('reset').click()")

    # A click on a loop in the picture selects it (the largest: nothing else under it).
    largest = max(range(len(kinds)), key=lambda i: extent(projections[i]))
    x, y = projections[largest][len(projections[largest]) // 2]
    page.click(left + x, top + y)
    selected = page.evaluate("holes3dView.selected")
    checks.check("%s: a click on loop %d selects it" % (name, largest + 1), selected == largest,
                 "selected %s" % selected)
    checks.check(name + ": no console error, warning or exception", not page.problems,
                 "; ".join(page.problems))


def check_svg(checks, browser, case, svg, kinds, data, artefacts):
    name = case["name"] + " svg"
    colours = {kind["name"]: kind["colour"] for kind in data["kinds"]}
    try:
        root = ElementTree.parse(svg).getroot()
    except ElementTree.ParseError as error:
        checks.check(name + ": valid XML", False, str(error))
        return
    checks.check(name + ": valid XML with an svg root", root.tag == SVG + "svg", root.tag)
    title = root.find(SVG + "title")
    checks.check(name + ": the title names the cloud",
                 title is not None and title.text.startswith(case["title"]),
                 title.text if title is not None else "no title")
    strokes = []
    closed = True
    for group in root.iter(SVG + "g"):
        if "loop" not in group.get("class", "").split():
            continue
        for line in group.findall(SVG + "polyline"):
            if line.get("stroke") == "#ffffff":
                continue  # the halo
            strokes.append(line.get("stroke"))
            points = line.get("points").split()
            closed = closed and len(points) >= 4 and points[0] == points[-1]
    expected = sorted(colours[kind] for kind in kinds)
    checks.check(name + ": one closed polyline per loop in its kind's colour",
                 sorted(strokes) == expected and closed, "%s, expected %s" % (strokes, expected))

    page = browser.open(pathlib.Path(svg).resolve().as_uri())
    parsed = page.evaluate("document.documentElement.localName === 'svg' && "
                           "!document.querySelector('parsererror')")
    pixels = screenshot(page, os.path.join(artefacts, case["name"] + "-svg.png"))
    missing = [kind for kind in set(kinds) if colour_mask(pixels, colours[kind]).sum() < 30]
    checks.check(name + ": Chromium renders it with every kind's colour", parsed and not missing,
                 "parsed %s, missing %s" % (parsed, missing))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("holes3d")
    parser.add_argument("data")
    parser.add_argument("--artefacts", help="keep the screenshots here")
    arguments = parser.parse_args()
    work = tempfile.mkdtemp(prefix="holes3d-view-")
    artefacts = arguments.artefacts or os.path.join(work, "screenshots")
    os.makedirs(artefacts, exist_ok=True)
    try:
        # A directory and a file name that need escaping everywhere: markup, a script end tag
        # in the path, and a byte that is not UTF-8.
        odd = os.path.join(os.fsencode(work), b"odd <&'\" \xff", b"script><!--")
        os.makedirs(odd)
        odd_cloud = os.path.join(odd, b"plane <i>&amp;\xff.ply")
        shutil.copyfile(os.path.join(arguments.data, "plane_holes.ply"), odd_cloud)
        torus_scan = os.path.join(work, "torus_scan.ply")
        subprocess.run([arguments.holes3d, "generate", "torus_scan", "-n", "4000", "--seed", "1",
                        "-o", torus_scan, "-q"], check=True, stdout=subprocess.DEVNULL)
        cases = [
            {"name": "plate_drilled_scan", "title": "plate_drilled_scan.ply",
             "cloud": os.path.join(arguments.data, "plate_drilled_scan.ply")},
            {"name": "torus_full", "title": "torus_full.ply",
             "cloud": os.path.join(arguments.data, "torus_full.ply")},
            {"name": "torus_scan", "title": "torus_scan.ply", "cloud": torus_scan},
            {"name": "plane_holes_odd_name", "title": "plane <i>&amp;\ufffd.ply",
             "cloud": odd_cloud},
        ]
        for case in cases:
            case["out"] = os.path.join(work, case["name"])
            case["svg"] = os.path.join(work, case["name"] + ".svg")
            detect(arguments.holes3d, case["cloud"], case["out"], case["svg"])
            case["kinds"] = expected_kinds(case["out"])
            case["data"] = page_data(os.path.join(case["out"], "view.html"))
        seen = sorted(set(kind for case in cases for kind in case["kinds"]))
        print("loop kinds in the test data: " + ", ".join(seen))

        checks = Checks()
        # The pictures are a function of the result: the same bytes on one thread.
        first = cases[0]
        again = os.path.join(work, "sequential")
        detect(arguments.holes3d, first["cloud"], again, again + ".svg", "--threads", "1")
        same = [open(a, "rb").read() == open(b, "rb").read() for a, b in
                ((os.path.join(first["out"], "view.html"), os.path.join(again, "view.html")),
                 (first["svg"], again + ".svg"))]
        checks.check("view.html and the SVG are the same bytes with --threads 1", all(same),
                     "same: %s" % same)
        try:
            browser = chromium.Chromium(width=1280, height=800).__enter__()
        except chromium.Unavailable as error:
            print("SKIP: headless Chromium cannot start here, so view.html is not looked at: %s"
                  % error)
            return SKIPPED
        try:
            print("browser: " + browser.version)
            for case in cases:
                check_page(checks, browser, case, case["out"], case["kinds"], case["data"],
                           artefacts)
                check_svg(checks, browser, case, case["svg"], case["kinds"], case["data"],
                          artefacts)
        finally:
            browser.__exit__(None, None, None)
        if arguments.artefacts:
            print("screenshots in " + artefacts)
        print("%d passed, %d failed" % (checks.passed, checks.failed))
        return 0 if checks.failed == 0 else 1
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
