"""Opens an HTML report in headless Chromium (Debian's, driven by Selenium and chromedriver)
at a given window width, as a farmer's browser would show it, and says what it found: the
images and whether each loaded, the figures and their size on the page, and anything wider
than the window (cut off, or needing a sideways scroll). Writes a screenshot of the whole
page. Prints one JSON object.

    python3 report_in_browser.py report.html WIDTH screenshot.png
"""

import json
import pathlib
import sys

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"

PROBE = """
const imgs = [...document.images];
const width = window.innerWidth;
const wide = [...document.querySelectorAll('body *')]
  .filter(e => e.getBoundingClientRect().right > width + 1)
  .map(e => e.tagName.toLowerCase());
return {
  title: document.title,
  images: imgs.map(i => ({alt: i.alt, loaded: i.complete && i.naturalWidth > 0,
                          shown_px: i.getBoundingClientRect().width})),
  figures: [...document.querySelectorAll('svg')].map(s => {
    const r = s.getBoundingClientRect();
    return {width_px: r.width, height_px: r.height};
  }),
  headings: [...document.querySelectorAll('h1, h2')].map(h => h.textContent),
  window_px: width,
  page_width_px: document.documentElement.scrollWidth,
  page_height_px: document.documentElement.scrollHeight,
  too_wide: [...new Set(wide)],
};
"""


def main() -> None:
    report, width, shot = pathlib.Path(sys.argv[1]).resolve(), int(sys.argv[2]), sys.argv[3]
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                f"--window-size={width},900"):
        options.add_argument(arg)
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    try:
        driver.get(report.as_uri())
        found = driver.execute_script(PROBE)
        # The whole page in one picture: a window as tall as the page.
        driver.set_window_size(width, min(int(found["page_height_px"]) + 200, 16000))
        driver.save_screenshot(shot)
    finally:
        driver.quit()
    print(json.dumps(found))


if __name__ == "__main__":
    main()
