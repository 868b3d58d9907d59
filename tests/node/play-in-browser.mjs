#!/usr/bin/env node
// Plays Magic Rays' web page (target/web, built by `cargo web`) in headless Chromium through
// the npm package `puppeteer-core`, and reports what it saw, for the Rust test
// tools/tests/web_page.rs, which judges it. The page must already be served (the test runs
// the tools' static server on 127.0.0.1).
//
// Usage:
//   node tests/node/play-in-browser.mjs --url http://127.0.0.1:PORT/ --chromium /usr/bin/chromium
//        --profile EMPTY_DIR --screenshot OUT.PNG [--timeout-ms N]
//
// What it does, in one browser with a fresh profile (js-dos keeps what a program wrote in
// the browser's storage, per bundle):
//   1. opens the page and waits for the emulator's handle (window.magicRays.ci) and for the
//      first frame in mode 13h (320x200): the title screen; notes where the game's area and
//      the player's canvas are, then again with the page made smaller for a moment;
//   2. presses Enter (level 1 starts), waits for the level's name to go, takes two frames
//      with no key held and saves a screenshot of the whole page (OUT.PNG), then holds Up,
//      then Left, taking a frame after each;
//   3. holds Tab (a frame while it is held, one after), taps F11 twice (a frame between),
//      taps F12 (the game saves SHOTnnnn.BMP: the files in the emulator's C: are listed)
//      and Ctrl, noting for each key whether the page kept it from the browser
//      (defaultPrevented, seen by a listener added after the page's own), then clicks the
//      fullscreen button and notes what went fullscreen and where the canvas is;
//   4. opens the page again with `?selftest` and waits for SELFTEST.TXT's `result=` line.
// Every request the pages make is noted; any that is not for 127.0.0.1 (or a data: or
// blob: address) is aborted and listed under "outside".
//
// A frame is summarised in the page from the emulator's own screenshot (ci.screenshot(), the
// emulated screen's pixels, not the page's scaling): width, height, an FNV-1a hash of its RGB
// bytes, the number of distinct colours, and the number of distinct colours in its top 80%
// (the game's view above the status bar). Output: progress lines on stderr, then on stdout
// one line `@@magic-rays-browser {JSON}`. Exit status: 0 when every step ran (the test
// judges the result), 2 for bad arguments, 3 on timeout, 1 for any other failure.

import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";
import { fileURLToPath } from "node:url";

const HERE = path.dirname(fileURLToPath(import.meta.url));
const RESULT_PREFIX = "@@magic-rays-browser ";
const EXIT_BAD_ARGS = 2;
const EXIT_TIMEOUT = 3;
/** How often a waiting step looks at the emulator again. */
const POLL_MS = 150;
/** The level's name shows over the view for two seconds after it starts. */
const LEVEL_NAME_MS = 2500;
/** The page's size, and the smaller one it is resized to for a while. */
const VIEWPORT = { width: 960, height: 800 };
const SMALL_VIEWPORT = { width: 640, height: 600 };

class UsageError extends Error {}

function parseArgs(argv) {
  const options = { url: null, chromium: null, profile: null, screenshot: null, timeoutMs: 100000 };
  for (let i = 0; i < argv.length; i += 2) {
    const [flag, value] = [argv[i], argv[i + 1]];
    if (value === undefined) throw new UsageError(`${flag} needs a value`);
    switch (flag) {
      case "--url": options.url = value; break;
      case "--chromium": options.chromium = value; break;
      case "--profile": options.profile = value; break;
      case "--screenshot": options.screenshot = value; break;
      case "--timeout-ms": options.timeoutMs = Number(value); break;
      default: throw new UsageError(`unknown option ${flag}`);
    }
  }
  for (const name of ["url", "chromium", "profile", "screenshot"]) {
    if (options[name] === null) throw new UsageError(`--${name} is required`);
  }
  return options;
}

function loadPuppeteer() {
  const require = createRequire(path.join(HERE, "package.json"));
  try {
    return require("puppeteer-core");
  } catch {
    throw new Error("the npm package `puppeteer-core` is missing: run `npm ci --prefix tests/node`");
  }
}

const log = (message) => process.stderr.write(`play-in-browser: ${message}\n`);
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

/** Whether a request stays on this machine's loopback server (or inside the page). */
function isLocal(address) {
  const url = new URL(address);
  if (url.protocol === "data:" || url.protocol === "blob:") return true;
  return (url.protocol === "http:" || url.protocol === "https:") && url.hostname === "127.0.0.1";
}

/** Runs in the page: the summary of the emulator's current frame. */
async function frameSummaryInPage() {
  const image = await window.magicRays.ci.screenshot();
  const { width, height, data } = image;
  const viewRows = Math.floor((height * 4) / 5);
  let hash = 0x811c9dc5;
  const colours = new Set();
  const viewColours = new Set();
  for (let i = 0; i < width * height; i++) {
    const rgb = (data[4 * i] << 16) | (data[4 * i + 1] << 8) | data[4 * i + 2];
    for (let channel = 0; channel < 3; channel++) {
      hash = Math.imul(hash ^ data[4 * i + channel], 0x01000193) >>> 0;
    }
    colours.add(rgb);
    if (i < width * viewRows) viewColours.add(rgb);
  }
  return { width, height, hash, colours: colours.size, viewColours: viewColours.size };
}

/** Runs in the page: where the game's area and the player's canvas are, and how it scales. */
function layoutInPage() {
  const box = (element) => {
    const { x, y, width, height } = element.getBoundingClientRect();
    return { x, y, width, height };
  };
  const canvas = document.querySelector("#screen canvas");
  return {
    window: { width: window.innerWidth, height: window.innerHeight },
    screen: box(document.getElementById("screen")),
    canvas: canvas === null ? null : box(canvas),
    imageRendering: canvas === null ? null : getComputedStyle(canvas).imageRendering,
  };
}

/** Runs in the page: every file in the emulator's C:, "/"-separated, upper case. */
async function filesInPage() {
  const tree = await window.magicRays.ci.fsTree();
  const found = [];
  const walk = (node, prefix) => {
    for (const child of node.nodes ?? []) {
      const name = prefix === "" ? child.name : `${prefix}/${child.name}`;
      if (child.nodes === null) found.push(name.toUpperCase());
      else walk(child, name);
    }
  };
  walk(tree, "");
  return found;
}

/** Runs in the page: SELFTEST.TXT's text once it has its last line, else null. */
async function selftestReportInPage() {
  const tree = await window.magicRays.ci.fsTree();
  // Reading a missing file rejects and spoils the next read of that name: look first.
  const entry = (tree.nodes ?? []).find((node) => node.name.toUpperCase() === "SELFTEST.TXT");
  if (entry === undefined) return null;
  const text = new TextDecoder().decode(await window.magicRays.ci.fsReadFile(entry.name));
  return /^result=/m.test(text) ? text : null;
}

async function main() {
  const options = parseArgs(process.argv.slice(2));
  const puppeteer = loadPuppeteer();
  const deadline = setTimeout(() => {
    log(`timed out after ${options.timeoutMs} ms`);
    process.exit(EXIT_TIMEOUT);
  }, options.timeoutMs);
  const startedAt = Date.now();
  const requests = [];
  const outside = [];
  const pageErrors = [];

  const browser = await puppeteer.launch({
    executablePath: options.chromium,
    headless: true,
    userDataDir: options.profile,
    defaultViewport: VIEWPORT,
    args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--no-first-run", "--mute-audio"],
  });

  const openPage = async (address) => {
    const page = await browser.newPage();
    await page.setRequestInterception(true);
    page.on("request", (request) => {
      requests.push(request.url());
      if (isLocal(request.url())) {
        request.continue();
      } else {
        outside.push(request.url());
        request.abort();
      }
    });
    page.on("pageerror", (error) => pageErrors.push(String(error.message ?? error)));
    await page.goto(address, { waitUntil: "load" });
    await page.waitForFunction(() => window.magicRays?.ci != null, {
      timeout: 30000,
      polling: POLL_MS,
    });
    log(`${address}: the emulator runs (${Date.now() - startedAt} ms)`);
    return page;
  };

  const frame = (page) => page.evaluate(frameSummaryInPage);
  const waitForFrame = async (page, what, accept, timeoutMs) => {
    const until = Date.now() + timeoutMs;
    let last = null;
    while (Date.now() < until) {
      last = await frame(page);
      if (accept(last)) return last;
      await sleep(POLL_MS);
    }
    throw new Error(`no frame showed ${what} within ${timeoutMs} ms (last: ${JSON.stringify(last)})`);
  };
  const hold = async (page, key, ms) => {
    await page.keyboard.down(key);
    await sleep(ms);
    await page.keyboard.up(key);
  };

  const page = await openPage(options.url);
  await page.focus("#dos");
  const frames = {};
  frames.title = await waitForFrame(
    page,
    "the game in mode 13h",
    (shown) => shown.width === 320 && shown.height === 200 && shown.colours > 1,
    30000,
  );
  log("the title is up");
  const layouts = { large: await page.evaluate(layoutInPage) };
  await page.setViewport(SMALL_VIEWPORT);
  await sleep(300);
  layouts.small = await page.evaluate(layoutInPage);
  await page.setViewport(VIEWPORT);

  // A listener added now runs after the page's own capture listener on window.
  await page.evaluate(() => {
    window.magicRaysKeysSeen = [];
    window.addEventListener(
      "keydown",
      (event) => window.magicRaysKeysSeen.push({ code: event.code, prevented: event.defaultPrevented }),
      true,
    );
  });

  await page.keyboard.press("Enter");
  frames.level = await waitForFrame(page, "a change after Enter", (shown) => shown.hash !== frames.title.hash, 5000);
  await sleep(LEVEL_NAME_MS);
  frames.still = await frame(page);
  await sleep(400);
  frames.stillAgain = await frame(page);
  // Level 1 as it starts, with nothing moving: the same picture every run.
  await page.screenshot({ path: options.screenshot });
  await hold(page, "ArrowUp", 600);
  await sleep(200);
  frames.walked = await frame(page);
  await hold(page, "ArrowLeft", 500);
  await sleep(200);
  frames.turned = await frame(page);
  log("walked and turned");

  await page.keyboard.down("Tab");
  await sleep(500);
  frames.automap = await frame(page);
  await page.keyboard.up("Tab");
  await sleep(500);
  frames.afterAutomap = await frame(page);
  await page.keyboard.press("F11");
  await sleep(500);
  frames.frameRate = await frame(page);
  await page.keyboard.press("F11");
  await page.keyboard.press("F12");
  await page.keyboard.press("Control");
  await sleep(1000);
  const filesAfterF12 = await page.evaluate(filesInPage);
  const keysSeen = await page.evaluate(() => window.magicRaysKeysSeen);
  await page.click("#fullscreen");
  await sleep(300);
  const fullscreen = {
    element: await page.evaluate(() => document.fullscreenElement?.id ?? null),
    layout: await page.evaluate(layoutInPage),
  };
  log("automap, frame rate, screenshot keys done");
  await page.close();

  const selftestPage = await openPage(new URL("?selftest", options.url).href);
  let selftest = null;
  while (selftest === null) {
    selftest = await selftestPage.evaluate(selftestReportInPage);
    if (selftest === null) await sleep(500);
  }
  log(`the self-test ended (${Date.now() - startedAt} ms)`);
  await browser.close();
  clearTimeout(deadline);

  const result = {
    frames,
    filesAfterF12,
    layouts,
    fullscreen,
    keysSeen,
    selftest,
    requests,
    outside,
    pageErrors,
    elapsedMs: Date.now() - startedAt,
  };
  process.stdout.write(`${RESULT_PREFIX}${JSON.stringify(result)}\n`);
  process.exit(0);
}

main().catch((error) => {
  log(error.stack ?? String(error));
  process.exit(error instanceof UsageError ? EXIT_BAD_ARGS : 1);
});
