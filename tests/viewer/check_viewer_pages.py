#!/usr/bin/env python3
"""Browser test of the HTML viewer (issue 15; io/html_viewer.h), Python 3 standard library only.

Writes one page of each kind from data/ with `poinsot ... --html` (contacts, synth3d, grasp,
fixture analyse, check3d), opens each in headless Chromium (SwiftShader WebGL) and checks:
  - the page's scripts ran to the end without an error (the page counts script errors,
    unhandled rejections and console.error on <body data-errors>; Chromium's own log of
    uncaught errors is checked too) and read the embedded scene (data-state "ready");
  - every result's parts were found in the scene (data-loaded) and the results table has as
    many rows as the command printed results (its JSON on stdout, counted independently);
  - the 3D view is not blank: in a screenshot, the canvas area has enough pixels that differ
    from the background, with a spread of grey levels (pixel variance);
  - with WebGL switched off, the text fallback is shown and the table is still there.
Exit 0: passed; 1: failed; 77 (ctest's skip code): Chromium is not installed.
"""

import argparse
import concurrent.futures
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

SKIP = 77
WINDOW = (1000, 640)
BACKGROUND = (0xF4, 0xF5, 0xF7)  # the view's clear colour (viewer_script.js)


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def run_poinsot(binary, arguments, expect_status=(0,)):
    result = subprocess.run([binary] + arguments, capture_output=True, text=True, timeout=600)
    if result.returncode not in expect_status:
        raise AssertionError("poinsot %s: exit %d\n%s" % (" ".join(arguments), result.returncode, result.stderr))
    return result.stdout


def open_page(chromium, page, screenshot, webgl=True):
    """returns (DOM after the scripts ran, Chromium's log) of the page, screenshot written"""
    arguments = [chromium, "--headless", "--no-sandbox", "--no-first-run", "--disable-extensions",
                 "--hide-scrollbars", "--enable-logging=stderr", "--v=0",
                 "--window-size=%d,%d" % WINDOW, "--virtual-time-budget=15000",
                 "--user-data-dir=" + os.path.join(os.path.dirname(screenshot), "profile-" + os.path.basename(page)),
                 "--screenshot=" + screenshot, "--dump-dom"]
    arguments += ["--use-angle=swiftshader", "--enable-unsafe-swiftshader"] if webgl else ["--disable-webgl", "--disable-3d-apis"]
    arguments.append("file://" + os.path.abspath(page))
    environment = dict(os.environ, DBUS_SESSION_BUS_ADDRESS="/dev/null")
    result = subprocess.run(arguments, capture_output=True, text=True, timeout=180, env=environment)
    if result.returncode != 0:
        raise AssertionError("chromium failed on %s (exit %d):\n%s" % (page, result.returncode, result.stderr[-2000:]))
    return result.stdout, result.stderr


def png_pixels(path):
    """returns (width, height, rows of RGB tuples) of an 8-bit RGB or RGBA PNG"""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise AssertionError(path + ": not a PNG")
    position, idat, width, height, colour_type = 8, b"", 0, 0, 0
    while position < len(data):
        length, kind = struct.unpack(">I4s", data[position:position + 8])
        chunk = data[position + 8:position + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour_type, _, _, interlace = struct.unpack(">IIBBBBB", chunk)
            if depth != 8 or colour_type not in (2, 6) or interlace:
                raise AssertionError(path + ": unexpected PNG format")
        elif kind == b"IDAT":
            idat += chunk
        position += 12 + length
    channels = 4 if colour_type == 6 else 3
    raw = zlib.decompress(idat)
    stride = width * channels
    previous = bytearray(stride)
    rows = []
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        if kind == 1:
            for i in range(channels, stride):
                line[i] = (line[i] + line[i - channels]) & 255
        elif kind == 2:
            line = bytearray((a + b) & 255 for a, b in zip(line, previous))
        elif kind == 3:
            for i in range(stride):
                left = line[i - channels] if i >= channels else 0
                line[i] = (line[i] + ((left + previous[i]) >> 1)) & 255
        elif kind == 4:
            for i in range(stride):
                a = line[i - channels] if i >= channels else 0
                b = previous[i]
                c = previous[i - channels] if i >= channels else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        previous = line
    return width, height, channels, rows


def canvas_statistics(path, rect):
    """returns (share of pixels unlike the background, grey-level variance) inside rect"""
    width, height, channels, rows = png_pixels(path)
    x0, y0, w, h = rect
    x1, y1 = min(width, x0 + w), min(height, y0 + h)
    unlike, count, total, total_squares = 0, 0, 0.0, 0.0
    for y in range(max(0, y0), y1, 2):
        line = rows[y]
        for x in range(max(0, x0), x1, 2):
            r, g, b = line[x * channels], line[x * channels + 1], line[x * channels + 2]
            grey = 0.299 * r + 0.587 * g + 0.114 * b
            count += 1
            total += grey
            total_squares += grey * grey
            if abs(r - BACKGROUND[0]) + abs(g - BACKGROUND[1]) + abs(b - BACKGROUND[2]) > 24:
                unlike += 1
    if count == 0:
        raise AssertionError(path + ": the canvas rectangle %s is outside the screenshot" % (rect,))
    mean = total / count
    return unlike / count, total_squares / count - mean * mean


def body_attributes(dom):
    match = re.search(r"<body([^>]*)>", dom)
    if not match:
        raise AssertionError("no <body> in the DOM")
    return dict(re.findall(r'([\w-]+)="([^"]*)"', match.group(1)))


def check_page(chromium, page, expected_rows, scratch, webgl=True):
    """returns the failures of one page (empty: passed)"""
    name = os.path.basename(page) + ("" if webgl else " (WebGL off)")
    screenshot = os.path.join(scratch, os.path.basename(page) + (".png" if webgl else ".nowebgl.png"))
    dom, log = open_page(chromium, page, screenshot, webgl)
    failures = []
    body = body_attributes(dom)
    errors = re.findall(r'<ul id="errors"[^>]*>(.*?)</ul>', dom, re.S)
    if body.get("data-errors") != "0":
        failures.append("%s: %s script errors: %s" % (name, body.get("data-errors", "uncounted (the error script did not run)"),
                                                    errors[0] if errors else ""))
    uncaught = [line for line in log.splitlines() if "CONSOLE" in line and "Uncaught" in line]
    if uncaught:
        failures.append("%s: Chromium logged uncaught errors: %s" % (name, uncaught[:3]))
    rows = len(re.findall(r'<tr data-result="\d+"', dom))
    if rows != expected_rows:
        failures.append("%s: %d result rows, expected %d" % (name, rows, expected_rows))
    if webgl:
        if body.get("data-state") != "ready":
            failures.append("%s: state %r, expected 'ready' (the scene was not drawn)" % (name, body.get("data-state")))
            return failures
        if body.get("data-loaded") != str(expected_rows):
            failures.append("%s: %s results found in the scene, expected %d" % (name, body.get("data-loaded"), expected_rows))
        rect = [int(v) for v in body.get("data-canvas", "0,0,0,0").split(",")]
        unlike, variance = canvas_statistics(screenshot, rect)
        print("%s: %d rows, canvas %s: %.1f %% of pixels drawn, grey variance %.0f" % (name, rows, rect, 100 * unlike, variance))
        if unlike < 0.003 or variance < 20.0:
            failures.append("%s: the 3D view looks blank (%.2f %% drawn, variance %.1f)" % (name, 100 * unlike, variance))
    else:
        if body.get("data-state") != "no-webgl":
            failures.append("%s: state %r, expected 'no-webgl'" % (name, body.get("data-state")))
        if re.search(r'<div id="fallback"[^>]*hidden', dom) or 'id="fallback"' not in dom:
            failures.append("%s: the text fallback is not shown" % name)
        print("%s: %d rows, text fallback shown" % (name, rows))
    return failures


# Appended to a copy of the grasp page: once the scene is drawn, sorts the table by Q1 (two
# clicks on its heading: descending), records the row order, then clicks the first row.
INTERACTION = """<script>
(function wait() {
  if (document.body.dataset.state !== 'ready') { setTimeout(wait, 50); return; }
  var headings = Array.prototype.slice.call(document.querySelectorAll('#results thead th'));
  var q1 = headings.filter(function (h) { return h.textContent === 'Q1'; })[0];
  q1.click();
  q1.click();
  var rows = document.querySelectorAll('#results tbody tr');
  document.body.dataset.sortedOrder = Array.prototype.map.call(rows, function (r) { return r.dataset.result; }).join(',');
  rows[0].click();
})();
</script>
"""


def check_interaction(chromium, page, q1_values, scratch):
    """sorting by Q1 and clicking a row, in the browser: returns the failures"""
    copy = os.path.join(scratch, "interaction.html")
    with open(page) as f:
        html = f.read()
    with open(copy, "w") as f:
        f.write(html.replace("</body>", INTERACTION + "</body>"))
    dom, _ = open_page(chromium, copy, os.path.join(scratch, "interaction.png"))
    body = body_attributes(dom)
    expected = sorted(range(len(q1_values)), key=lambda k: -q1_values[k])
    failures = []
    if body.get("data-errors") != "0":
        failures.append("interaction: script errors")
    if body.get("data-sorted-order") != ",".join(str(k) for k in expected):
        failures.append("interaction: sorted by Q1 descending gave rows %s, expected %s" % (body.get("data-sorted-order"), expected))
    if body.get("data-shown") != str(expected[0] + 1) or body.get("data-shown-results") != "1":
        failures.append("interaction: clicking the first row showed %s (%s results drawn), expected result %d alone" %
                        (body.get("data-shown"), body.get("data-shown-results"), expected[0] + 1))
    print("interaction: rows sorted by Q1 %s, clicked row shows result %s alone" % (body.get("data-sorted-order"), body.get("data-shown")))
    return failures


def write_pages(binary, data, scratch):
    """writes one page of each kind; returns [(page, expected rows)]"""
    cylinder = os.path.join(data, "meshes", "cylinder.obj")
    pages = []

    page = os.path.join(scratch, "contacts.html")
    out = run_poinsot(binary, ["contacts", cylinder, "--count", "300", "--best", "6", "--seed", "2", "--threads", "2", "--html", page])
    pages.append((page, min(6, len(out.splitlines()))))

    page = os.path.join(scratch, "synth3d.html")
    out = run_poinsot(binary, ["synth3d", cylinder, "--contacts", "4", "--top", "3", "--steps", "25", "--seed", "1",
                               "--threads", "2", "--html", page])
    pages.append((page, len(json.loads(out)["layouts"])))

    page = os.path.join(scratch, "grasp.html")
    out = run_poinsot(binary, ["grasp", cylinder, "--hand", "barrett", "--postures", "120", "--top", "4", "--seed", "1",
                               "--table", "lowest", "--threads", "2", "--html", page])
    grasps = json.loads(out)["grasps"]
    pages.append((page, len(grasps)))
    q1_values = [grasp["quality"]["q1"] for grasp in grasps]

    page = os.path.join(scratch, "fixture.html")
    out = run_poinsot(binary, ["fixture", "analyse", os.path.join(data, "fixtures", "block-3-2-1.json"), "--html", page])
    pages.append((page, len(out.splitlines())))

    page = os.path.join(scratch, "check3d.html")
    out = run_poinsot(binary, ["check3d", os.path.join(data, "box_form_closure_3d.jsonl"), "--html", page])
    pages.append((page, len(out.splitlines())))
    return pages, q1_values


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poinsot", required=True, help="the poinsot binary")
    parser.add_argument("--data", required=True, help="the data/ directory")
    parser.add_argument("--keep", help="copy the pages and screenshots into this directory")
    arguments = parser.parse_args()
    chromium = find_chromium()
    if not chromium:
        print("SKIPPED: Chromium is not installed (Debian package chromium, installed by scripts/install-deps.sh); "
              "the HTML viewer was not tested in a browser")
        return SKIP
    with tempfile.TemporaryDirectory(prefix="poinsot_viewer_") as scratch:
        pages, q1_values = write_pages(arguments.poinsot, arguments.data, scratch)
        for page, rows in pages:
            if rows == 0:
                print("FAILED: %s: the command returned no result to show" % os.path.basename(page))
                return 1
        jobs = [(page, rows, True) for page, rows in pages] + [(pages[2][0], pages[2][1], False)]
        failures = []
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            futures = [pool.submit(check_page, chromium, page, rows, scratch, webgl) for page, rows, webgl in jobs]
            futures.append(pool.submit(check_interaction, chromium, pages[2][0], q1_values, scratch))
            for future in futures:
                failures += future.result()
        if arguments.keep:
            os.makedirs(arguments.keep, exist_ok=True)
            for name in os.listdir(scratch):
                if name.endswith((".html", ".png")) and os.path.isfile(os.path.join(scratch, name)):
                    shutil.copy(os.path.join(scratch, name), arguments.keep)
    for failure in failures:
        print("FAILED: " + failure)
    failed = len({failure.split(":")[0] for failure in failures})
    print("viewer pages: %d passed, %d failed" % (len(jobs) + 1 - failed, failed))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
