"""Helpers of the reader tests: the programs users open results with (ParaView's pvpython, a
headless Chromium), found on PATH, and checks of what they read and show.

`check_xdmf` and `check_render` return a list of problems (empty when all is well) rather than
asserting, so that a test can also show that a corrupted file is caught.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import yaml

from sphcore.view import run_pvpython

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
OUTPUT = ROOT / "results" / "readers"      # renders and screenshots for a person (git-ignored)
FIELDS = ("u", "w", "rho", "p", "kind")
INSTALL = "run `make test-readers`, which installs it (Debian packages)"


def paraview_missing():
    """Why pvpython cannot run here, or None."""
    if not shutil.which("pvpython"):
        return f"ParaView's pvpython is not on PATH; {INSTALL}"
    if not os.environ.get("DISPLAY") and not (shutil.which("Xvfb") or shutil.which("xvfb-run")):
        return f"no X display and no xvfb-run for ParaView's offscreen render; {INSTALL}"
    return None


def pvpython_command():
    """pvpython, under a virtual X server when there is no display (Debian's ParaView renders
    through X: `--force-offscreen-rendering` alone aborts without one)."""
    if os.environ.get("DISPLAY"):
        return ["pvpython"]
    return ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", "pvpython"]


def tiny_dam_break(folder):
    """A shortened coarse dam break (examples/dam_break.yaml at dx 0.05 m to t = 0.1 s, three
    snapshots), written to folder/case.yaml."""
    case = yaml.safe_load((ROOT / "examples" / "dam_break.yaml").read_text())
    case["dx"] = 0.05
    case["time"]["end"] = 0.1
    case["time"]["snapshot_every"] = 0.05
    path = Path(folder) / "case.yaml"
    path.write_text(yaml.safe_dump(case, sort_keys=False))
    return path


def run_sphcore(case, out):
    """`sphcore run case -o out` with the sphcore beside this Python."""
    exe = shutil.which("sphcore", path=str(Path(sys.executable).parent)) or "sphcore"
    proc = subprocess.run([exe, "run", str(case), "-o", str(out), "--progress", "log"],
                          capture_output=True, text=True, timeout=900)
    if proc.returncode != 0:
        raise RuntimeError(f"sphcore run failed ({proc.returncode}): {proc.stderr[-2000:]}")
    return Path(out)


def messages(proc, limit=3000):
    """A subprocess's stderr without ParaView's stack-trace lines (for assertion messages)."""
    return "\n".join(ln for ln in proc.stderr.splitlines() if " 0x" not in ln)[-limit:]


def paraview_dump(xdmf, dump, render=None, timeout=300):
    """Run pv_dump.py under pvpython: (completed process, dict of what ParaView read or None)."""
    cmd = pvpython_command() + [str(HERE / "pv_dump.py"), str(xdmf), str(dump)]
    if render is not None:
        cmd += ["--render", str(render)]
    proc = run_pvpython(cmd, timeout=timeout)    # tried again where the X connection dropped
    data = None
    if proc.returncode == 0 and Path(dump).exists():
        with np.load(dump) as z:
            data = {k: z[k] for k in z.files}
    return proc, data


def compare_with_h5(data, h5_path):
    """Problems where what ParaView read differs from the HDF5 result."""
    problems = []
    with h5py.File(h5_path, "r") as f:
        snaps = f["snapshots"]
        names = sorted(snaps)
        times = np.array([snaps[k].attrs["t"] for k in names])
        if len(data["times"]) != len(names):
            return [f"ParaView sees {len(data['times'])} time steps, the result has {len(names)}"]
        if not np.allclose(data["times"], times, rtol=1e-8, atol=1e-12):
            problems.append(f"time values differ: ParaView {data['times']}, result {times}")
        for k, name in enumerate(names):
            g = snaps[name]
            n = len(g["x"])
            pts = data.get(f"{k}/points")
            if pts is None or len(pts) != n:
                problems.append(f"step {k}: ParaView has {None if pts is None else len(pts)} "
                                f"points, the result {n}")
                continue
            for col, field in ((0, "x"), (1, "z")):
                if not np.array_equal(pts[:, col], g[field][()]):
                    problems.append(f"step {k}: point coordinate {col} differs from {field}")
            if pts.shape[1] > 2 and np.any(pts[:, 2] != 0):
                problems.append(f"step {k}: third coordinate not zero")
            for field in FIELDS:
                got = data.get(f"{k}/{field}")
                if got is None:
                    problems.append(f"step {k}: ParaView has no point field {field!r}")
                elif got.shape != (n,) or not np.array_equal(got, g[field][()]):
                    problems.append(f"step {k}: field {field!r} differs from the result")
    return problems


def check_xdmf(xdmf, h5_path, dump, render=None):
    """Open xdmf in ParaView and compare every step with h5_path; list of problems."""
    proc, data = paraview_dump(xdmf, dump, render=render)
    if data is None:
        return [f"pvpython could not read {xdmf} (exit {proc.returncode}): "
                + " | ".join(messages(proc).strip().splitlines()[-5:])]
    return compare_with_h5(data, h5_path)


def project(data, step):
    """Pixel columns and rows (from the top) of step's particles in the render."""
    cx, cy, scale, width, height, _ = data["camera"]
    pts = data[f"{step}/points"]
    ppm = 0.5 * height / scale                              # pixels per metre
    col = 0.5 * width + (pts[:, 0] - cx) * ppm
    row = 0.5 * height - (pts[:, 1] - cy) * ppm
    return col, row


def _ranks(a):
    r = np.empty(len(a))
    r[np.argsort(a, kind="stable")] = np.arange(len(a))
    return r


def check_render(png, data, min_hit=0.99, max_stray=0.005, min_colour_corr=0.8):
    """Problems of the pressure render: coloured pixels where particles project (>= min_hit of
    the particles have one within 1 px), white background elsewhere (<= max_stray of the
    coloured pixels farther than point size + 1 px from every particle), and red-to-blue
    following the pressure (rank correlation >= min_colour_corr)."""
    import matplotlib.image as mpimg
    img = mpimg.imread(png)[..., :3]
    h, w = img.shape[:2]
    step = int(data["render_step"])
    cx, cy, scale, width, height, size = data["camera"]
    if (w, h) != (int(width), int(height)):
        return [f"render is {w}x{h} px, asked for {int(width)}x{int(height)}"]
    coloured = np.any(img < 0.9, axis=2)
    col, row = project(data, step)
    inside = (col >= 1) & (col < w - 1) & (row >= 1) & (row < h - 1)
    if inside.sum() < 0.9 * len(col):
        return [f"only {inside.sum()} of {len(col)} particles project into the image"]
    ci, ri = np.floor(col[inside]).astype(int), np.floor(row[inside]).astype(int)
    near = np.zeros((h, w), dtype=bool)
    reach = int(np.ceil(size / 2)) + 1
    hit = np.zeros(len(ci), dtype=bool)
    best = np.full((len(ci), 3), np.nan)
    for dr in range(-reach, reach + 1):
        for dc in range(-reach, reach + 1):
            rr, cc = np.clip(ri + dr, 0, h - 1), np.clip(ci + dc, 0, w - 1)
            near[rr, cc] = True
            if abs(dr) <= 1 and abs(dc) <= 1:
                new = coloured[rr, cc] & ~hit
                best[new] = img[rr[new], cc[new]]
                hit |= coloured[rr, cc]
    problems = []
    if hit.mean() < min_hit:
        problems.append(f"only {hit.mean():.1%} of the particles have a coloured pixel where "
                        f"they project (need {min_hit:.0%})")
    stray = (coloured & ~near).sum() / max(coloured.sum(), 1)
    if stray > max_stray:
        problems.append(f"{stray:.2%} of the coloured pixels lie where no particle projects")
    p = data[f"{step}/p"][inside][hit]
    rgb = best[hit]
    redness = rgb[:, 0] / np.maximum(rgb[:, 0] + rgb[:, 2], 1e-6)
    lo, hi = np.percentile(p, [2, 98])
    corr = np.corrcoef(_ranks(np.clip(p, lo, hi)), _ranks(redness))[0, 1]
    if not corr >= min_colour_corr:
        problems.append(f"colour does not follow the pressure (rank correlation {corr:.2f})")
    return problems


def corrupt_point_count(xdmf, dest, delta=-1):
    """A copy of xdmf (beside it, so the HDF5 paths still resolve) whose grids all claim
    n + delta points."""
    text = Path(xdmf).read_text()
    import re
    n = int(re.search(r'NumberOfElements="(\d+)"', text).group(1))
    text = text.replace(f'NumberOfElements="{n}"', f'NumberOfElements="{n + delta}"')
    text = text.replace(f'Dimensions="{n}"', f'Dimensions="{n + delta}"')
    text = text.replace(f'Dimensions="{n} 2"', f'Dimensions="{n + delta} 2"')
    Path(dest).write_text(text)
    return Path(dest)


# ---- the report in a headless Chromium (Selenium + chromedriver, both from Debian's chromium) --

CHROMIUM = ("chromium", "chromium-browser", "google-chrome")
ERROR_HOOK = """
window.__readerErrors = [];
window.addEventListener('error', function (e) {
  var where = e.filename ? ' (' + e.filename.slice(0, 80) + ':' + e.lineno + ')' : '';
  window.__readerErrors.push('uncaught: ' + (e.message || (e.target && e.target.outerHTML
    && e.target.outerHTML.slice(0, 120)) || e) + where);
}, true);
window.addEventListener('unhandledrejection', function (e) {
  window.__readerErrors.push('unhandled rejection: ' + e.reason);
});
(function () {
  var original = console.error;
  console.error = function () {
    window.__readerErrors.push('console.error: ' + Array.prototype.join.call(arguments, ' '));
    return original.apply(console, arguments);
  };
})();
"""


def browser_missing():
    """Why the headless browser cannot run here, or None."""
    if not any(shutil.which(name) for name in CHROMIUM):
        return f"Chromium is not on PATH; {INSTALL}"
    if not shutil.which("chromedriver"):
        return f"chromedriver (Debian package chromium-driver) is not on PATH; {INSTALL}"
    try:
        import selenium  # noqa: F401
    except ImportError:
        return f"the Python package selenium is not installed; {INSTALL}"
    return None


def start_browser(width=1400, height=1000):
    """Headless Chromium driven by chromedriver, with every page's JavaScript errors collected
    from before its first script runs (window.__readerErrors) and the console log kept."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    options = webdriver.ChromeOptions()
    options.binary_location = next(shutil.which(n) for n in CHROMIUM if shutil.which(n))
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                f"--window-size={width},{height}", "--hide-scrollbars"):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)
    driver.execute_cdp_cmd("Page.addScriptToEvaluateOnNewDocument", {"source": ERROR_HOOK})
    return driver


def page_errors(driver):
    """JavaScript errors of the current page so far: uncaught exceptions, unhandled rejections,
    console.error calls, and SEVERE entries of the browser log (failed loads among them)."""
    errors = list(driver.execute_script("return window.__readerErrors || []") or [])
    errors += [f"browser log: {e['message'][:300]}" for e in driver.get_log("browser")
               if e.get("level") == "SEVERE"]
    return errors


def open_page(driver, url, ready_xpath, timeout=30):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support import expected_conditions as EC
    from selenium.webdriver.support.ui import WebDriverWait
    driver.get(url)
    WebDriverWait(driver, timeout).until(EC.presence_of_element_located((By.XPATH, ready_xpath)))


def _menu_link(label):
    lit = "concat('" + label.replace("'", "', \"'\", '") + "', '')"
    return f"//a[span[normalize-space()={lit}]]"


def click(driver, xpath, timeout):
    """Click the first element at xpath once a click reaches it. The report's menu slides in
    (CSS transitions): while it moves, a click at a link's centre can land on a neighbour
    (ElementClickInterceptedException), and a re-render can replace the link (stale element).
    Both are retried, finding the element again, until timeout, and then raise TimeoutException
    naming the last one. Returns False where no such element exists."""
    from selenium.common.exceptions import (ElementClickInterceptedException,
                                            ElementNotInteractableException,
                                            StaleElementReferenceException, TimeoutException)
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait
    if not driver.find_elements(By.XPATH, xpath):
        return False
    last = []

    def clicked(_):
        try:
            found = driver.find_elements(By.XPATH, xpath)
            if found:
                found[0].click()
                return True
        except (ElementClickInterceptedException, ElementNotInteractableException,
                StaleElementReferenceException) as err:
            last[:] = [type(err).__name__]
        return False
    try:
        WebDriverWait(driver, timeout, poll_frequency=0.2).until(clicked)
    except TimeoutException:
        raise TimeoutException(f"{xpath} not clickable ({', '.join(last) or 'gone'})") from None
    return True


def check_report(driver, url, items, intro, shots, timeout=20):
    """Open the Snakemake report at url and show each item (dicts of report_items.py): its
    category (and subcategory) in the menu, its row in the results table, its content (an image
    that decodes, or an HTML page with text) and its caption. Screenshots of the start page and
    of every item go to the folder shots. Returns a list of problems (JavaScript errors
    included)."""
    from selenium.common.exceptions import TimeoutException
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait
    shots = Path(shots)
    shots.mkdir(parents=True, exist_ok=True)
    problems = []
    wait = WebDriverWait(driver, timeout)
    results_menu = "//li[normalize-space()='Results']"
    open_page(driver, url, results_menu)
    app = driver.find_element(By.ID, "app").text
    if intro and intro not in " ".join(app.split()):
        problems.append(f"start page lacks the workflow description ({intro!r})")
    driver.save_screenshot(str(shots / "report.png"))
    problems += [f"start page: {e}" for e in page_errors(driver)]
    for item in items:
        path, where = item["path"], f"{item['path']}"
        try:
            open_page(driver, url, results_menu)
            if not click(driver, _menu_link(item["category"]), timeout):
                problems.append(f"{where}: no menu entry for category {item['category']!r}")
                continue
            row_xpath = f"//table//tbody/tr[td[1][normalize-space()='{path}']]"
            if not driver.find_elements(By.XPATH, row_xpath):   # several subcategories
                click(driver, _menu_link(item["subcategory"]), timeout)
                wait.until(lambda d: d.find_elements(By.XPATH, row_xpath))
            click(driver, row_xpath + "//a[@iconname='eye']", timeout)
            if path.endswith((".png", ".svg", ".jpg", ".jpeg")):
                img = wait.until(lambda d: d.find_elements(
                    By.XPATH, "//img[starts-with(@src, 'data:image')]"))[0]
                wait.until(lambda d: d.execute_script(
                    "return arguments[0].complete && arguments[0].naturalWidth > 0", img))
                size = driver.execute_script(
                    "return [arguments[0].naturalWidth, arguments[0].naturalHeight]", img)
                if min(size) < 50:
                    problems.append(f"{where}: image only {size[0]}x{size[1]} px")
            elif path.endswith((".html", ".htm")):
                frame = wait.until(lambda d: d.find_elements(
                    By.XPATH, "//iframe[starts-with(@src, 'data:text/html')]"))[0]
                driver.switch_to.frame(frame)
                body = wait.until(lambda d: d.find_element(By.TAG_NAME, "body").text.strip())
                driver.switch_to.default_content()
                if len(body) < 20:
                    problems.append(f"{where}: HTML page shows almost nothing ({body!r})")
            driver.save_screenshot(str(shots / (Path(path).name.replace(".", "_") + ".png")))
            if item.get("caption"):
                click(driver, row_xpath + "//a[@iconname='information-circle']", timeout)
                shown = " ".join(driver.find_element(By.ID, "app").text.split())
                if item["caption"] not in shown:
                    problems.append(f"{where}: caption {item['caption']!r} not shown")
        except TimeoutException as err:
            problems.append(f"{where}: not shown within {timeout} s"
                            + (f" ({err.msg})" if err.msg else ""))
        problems += [f"{where}: {e}" for e in page_errors(driver)]
    return problems
