"""The report as a reader meets it, in a real browser: Debian's headless Chromium driven through
chromedriver (selenium) opens results/report/index.html and erratum.html. Every image loads,
every internal link resolves, the audit table sorts and filters, and a screenshot of the first
screen is made. Skips, saying why, only where no browser is installed (the Makefile's test
set-up installs Debian's chromium and chromium-driver)."""
from __future__ import annotations

import os
import shutil
from pathlib import Path
from urllib.parse import unquote, urlparse

import pytest

ROOT = Path(__file__).resolve().parents[2]
REPORT = Path(os.environ.get("DIPTERAN_REPORT_DIR", ROOT / "results" / "report"))
CHROMIUM, DRIVER = shutil.which("chromium"), shutil.which("chromedriver")
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--window-size=1280,1000")


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    if not (CHROMIUM and DRIVER):
        pytest.skip("no browser: install Debian's chromium and chromium-driver (make test does)")
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for flag in FLAGS:
        opts.add_argument(flag)
    opts.add_argument(f"--user-data-dir={tmp_path_factory.mktemp('chromium')}")
    driver = webdriver.Chrome(service=Service(DRIVER), options=opts)
    driver.set_page_load_timeout(60)
    yield driver
    driver.quit()


def _open(browser, page: str):
    browser.get((REPORT / page).as_uri())
    return browser


@pytest.mark.parametrize("page", ["index.html", "erratum.html"])
def test_every_image_loads(browser, page):
    _open(browser, page)
    images = browser.execute_script(
        "return [...document.images].map(i => [i.getAttribute('src'), i.complete, i.naturalWidth])")
    assert page == "erratum.html" or images, "the report shows no figure"
    broken = [src for src, complete, width in images if not complete or width == 0]
    assert not broken, broken


@pytest.mark.parametrize("page", ["index.html", "erratum.html"])
def test_every_internal_link_resolves(browser, page):
    _open(browser, page)
    links = browser.execute_script(
        "return [...document.links].map(a => a.href)")
    missing, fragments = [], {}
    for href in links:
        url = urlparse(href)
        if url.scheme != "file":
            missing.append(f"{href}: not a local link (the report must work offline)")
            continue
        target = Path(unquote(url.path))
        if not target.exists():
            missing.append(f"{href}: no such file")
        elif url.fragment:
            fragments.setdefault(target, []).append((href, unquote(url.fragment)))
    for target, wanted in fragments.items():          # each linked page loaded once
        browser.get(target.as_uri())
        ids = set(browser.execute_script(
            "return [...document.querySelectorAll('[id]')].map(e => e.id)"))
        missing += [f"{href}: no element with that id" for href, f in wanted if f not in ids]
    assert not missing, missing


def _column(browser, index: int) -> list[str]:
    return browser.execute_script(
        "return [...document.querySelectorAll('#audit tbody tr')]"
        ".filter(r => r.style.display !== 'none').map(r => r.children[arguments[0]].textContent)",
        index)


def test_the_audit_table_sorts_and_filters(browser):
    _open(browser, "index.html")
    verdicts = _column(browser, 1)
    assert len(verdicts) > 100
    heading = browser.find_elements("css selector", "#audit thead th")[1]
    heading.click()
    assert _column(browser, 1) == sorted(verdicts)                 # ascending
    heading.click()
    assert _column(browser, 1) == sorted(verdicts, reverse=True)   # and back
    browser.find_elements("css selector", "#audit thead th")[0].click()
    eqs = _column(browser, 0)
    assert eqs[0] == "1"                                          # paper order restored
    select = browser.find_element("id", "audit-verdict")
    select.send_keys("disagrees")
    shown = _column(browser, 1)
    assert shown and set(shown) == {"disagrees"} and len(shown) == verdicts.count("disagrees")
    assert browser.find_element("id", "audit-shown").text == str(len(shown))
    box = browser.find_element("id", "audit-filter")
    box.send_keys("kappa")
    narrowed = _column(browser, 0)
    assert 0 < len(narrowed) < len(shown)


def test_a_screenshot_of_the_first_screen(browser, tmp_path):
    _open(browser, "index.html")
    shot = tmp_path / "first_screen.png"
    assert browser.save_screenshot(str(shot))
    assert shot.stat().st_size > 20_000          # a rendered page, not a blank one
    text = browser.find_element("tag name", "body").text
    for must in ("rebuilt and audited", "The paper's figures", "Provenance", "agrees"):
        assert must in text
