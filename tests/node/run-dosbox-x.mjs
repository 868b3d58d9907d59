#!/usr/bin/env node
// Runs one DOS command headless in DOSBox-X (or DOSBox) under Node, through the js-dos
// `emulators` package, and hands back what the program did: its exit code, the files it
// wrote and what it printed. The Magic Rays tests use it (through tools/src/dosbox_x.rs) to
// run MAGICRAY.EXE in a second emulator and to play it with scheduled key presses.
//
// Usage:
//   node tests/node/run-dosbox-x.mjs --dir DIR --cmd "MAGICRAY.EXE /selftest"
//        [--out OUTDIR] [--timeout-ms N] [--backend dosboxx|dosbox] [--cycles VALUE]
//        [--setting SECTION.KEY=VALUE]... [--keys SCHEDULE] [--screenshot OUT.PNG]
//        [--screenshot-at MS] [--clock host|emulated] [--clock-zero start|video]
//        [--sound-out FILE] [--mouse SCHEDULE]
//
// --dir DIR         Every file under DIR (subfolders too) is put on drive C:. Use DOS 8.3
//                   names. DIR must not hold _MRRUN.BAT or _MRRC.TXT (the runner's own).
// --cmd LINE        The DOS command line, run from C:\ inside a generated batch file (so a
//                   `%` in it starts a batch variable, and `>` redirections work).
// --out OUTDIR      Where the files the program wrote go (default: DIR). A file counts as
//                   written when it is new or its contents differ from the one given.
// --timeout-ms N    How long to wait, from the emulator's start, for the program to end
//                   (default 30000). On timeout the runner copies whatever was written so
//                   far, prints what the emulator showed to stderr and exits with 3.
// --backend NAME    dosboxx (default) or dosbox (the js-dos DOSBox 0.74-based core).
// --cycles VALUE    The [cpu] cycles setting (default "max"), e.g. "fixed 8000".
// --setting S.K=V   One more line of the emulator's configuration: KEY=VALUE in [SECTION],
//                   e.g. cpu.core=normal or dosbox.memsize=16 (repeat it for more). It
//                   overrides the runner's own: cpu.cycles (--cycles) and mixer.nosound=true.
// --keys SCHEDULE   Key events, comma-separated, each CODE:ACTION@MS:
//                     CODE    a GLFW key code or one of the names in KEY_NAMES below;
//                     ACTION  down (press and hold), up (release) or press (down at MS,
//                             up PRESS_HOLD_MS = 100 ms later);
//                     MS      milliseconds after the program started (see "Clock").
//                   Example: 262:down@500,262:up@1500,256:press@3000 holds Right for one
//                   second, then taps Escape. Events at the same time go in the order given.
//                   Events still pending when the program ends are dropped.
// --mouse SCHEDULE  Mouse events on the same clock, comma-separated: move:DX:DY@MS sends a
//                   relative motion (sendMouseRelativeMotion, in the emulator's units),
//                   button:N:down@MS and button:N:up@MS press and release button N
//                   (sendMouseButton; 0 is the left one, 1 the right one).
// --screenshot F    Saves an RGB PNG of one frame, at the emulator's output size (mode 13h
//                   is 640x400 on DOSBox-X, 320x200 on DOSBox).
// --screenshot-at MS  Takes that frame MS milliseconds after the program started. Without
//                   it, the frame is the last one shown before the runner saw the program
//                   end, which is the DOS prompt's text screen if the program restored it.
//
// --clock NAME      What MS counts (see "Clock"): host (default) or emulated.
// --clock-zero AT   Where MS counts from: start (default: the start marker) or video (the
//                   first change of the emulator's output size after it, which is the
//                   program setting its graphics mode).
// --sound-out FILE  Saves the sound the emulator makes from the program's start (the start
//                   marker) to its end as raw mono 32-bit float samples, little-endian, at
//                   the mixer's rate, which the result line gives as soundHz. Turns the mixer
//                   on, as --clock emulated does.
//
// GLFW key codes (what sendKeyEvent takes; the emulator turns them into PC scancodes):
//   Right 262, Left 263, Down 264, Up 265, Escape 256, Enter 257, Tab 258, Space 32,
//   Left Shift 340, Left Control 341, Left Alt 342, letters A-Z and digits 0-9 as their
//   uppercase ASCII codes (A = 65). Checked through INT 16h: Right, Left, Down, Up, Escape,
//   Enter, Tab, Space, A, W and 0 arrive as scancodes 0x4D, 0x4B, 0x50, 0x48, 0x01, 0x1C,
//   0x0F, 0x39, 0x1E, 0x11 and 0x0B; Left Shift held makes A an uppercase 'A'. Left Control
//   and Left Alt are GLFW's numbers, not checked here.
//
// Clock: DOSBox-X first shows its BIOS logo for about a second, so times measured from the
// emulator's start would drift with the host's speed. The generated batch file echoes a
// start marker on the line just before the command; the key schedule's clock (and
// --screenshot-at) starts when that marker reaches the runner through onStdout, a few
// milliseconds before the program is loaded (the marker reaches the runner a host's
// moment late, longer on a loaded host; --clock-zero video starts the clock at the
// program's mode switch instead, which the emulator reports the moment it happens). With
// --clock host, times are host wall-clock times; at cycles=max the emulated clock keeps
// roughly in step with them, but a loaded host slows the emulator and not its clock. With
// --clock emulated, the runner turns the mixer on and counts the samples the emulator hands
// to onSoundPush (pushed about every 11 ms, silence included): while the emulator keeps up
// with real time they count its emulated milliseconds, within a push (measured: key holds
// land within a tic of their length, the game's tics 0.6% behind); when it cannot keep up
// (too many fixed cycles for the host) they follow the host's clock instead, and keys land
// early in the emulated time. The frame callback is no clock: it fires only when the
// picture changes.
//
// Exit code: after the command, the batch file runs `ECHO 0 >>_MRRC.TXT` and then
// `IF ERRORLEVEL n ECHO n >>_MRRC.TXT` for n = 1..255 in ascending order, so the file's last
// line is the exit code. It appends (>>) because the DOSBox shell opens a line's redirection
// target before it evaluates the IF: with `>`, every false IF would empty the file. A second
// marker echoed after that tells the runner that the program has ended (getRunningProgram()
// returns null under Node, a library bug).
//
// Output: the runner's stdout is what the program printed (between the two markers, ANSI
// colour codes removed), then one last line `@@magic-rays-result {JSON}` with exitCode,
// files (the paths written, relative, "/"-separated), present (every file on C: at the end,
// the runner's own left out: those given and not deleted, and those written), screenshot
// (path or null) and elapsedMs. Exit status: 0 when the program ran to its end (whatever its own exit code),
// 2 for bad arguments, 3 on timeout, 1 for any other failure; messages go to stderr.

import { createRequire } from "node:module";
import fs from "node:fs";
import path from "node:path";
import zlib from "node:zlib";
import { fileURLToPath } from "node:url";

const HERE = path.dirname(fileURLToPath(import.meta.url));
const BATCH_NAME = "_MRRUN.BAT";
const EXIT_CODE_FILE = "_MRRC.TXT";
const START_MARKER = "[[MAGIC-RAYS-START]]";
const DONE_MARKER = "[[MAGIC-RAYS-DONE]]";
const RESULT_PREFIX = "@@magic-rays-result ";
const PRESS_HOLD_MS = 100;
const EXIT_BAD_ARGS = 2;
const EXIT_TIMEOUT = 3;

/** Key names the schedule accepts besides plain GLFW codes. */
const KEY_NAMES = {
  space: 32,
  esc: 256,
  escape: 256,
  enter: 257,
  tab: 258,
  right: 262,
  left: 263,
  down: 264,
  up: 265,
  lshift: 340,
  lctrl: 341,
  lalt: 342,
};

class UsageError extends Error {}

function parseArgs(argv) {
  const options = {
    dir: null,
    cmd: null,
    out: null,
    timeoutMs: 30000,
    backend: "dosboxx",
    cycles: "max",
    settings: [],
    keys: [],
    mouse: [],
    screenshot: null,
    screenshotAtMs: null,
    clock: "host",
    clockZero: "start",
    soundOut: null,
  };
  for (let i = 0; i < argv.length; i += 2) {
    const flag = argv[i];
    const value = argv[i + 1];
    if (value === undefined) throw new UsageError(`${flag} needs a value`);
    switch (flag) {
      case "--dir": options.dir = value; break;
      case "--cmd": options.cmd = value; break;
      case "--out": options.out = value; break;
      case "--timeout-ms": options.timeoutMs = parseMs(flag, value); break;
      case "--backend":
        if (value !== "dosboxx" && value !== "dosbox") {
          throw new UsageError(`--backend must be dosboxx or dosbox, not "${value}"`);
        }
        options.backend = value;
        break;
      case "--cycles": options.cycles = value; break;
      case "--setting": options.settings.push(parseSetting(value)); break;
      case "--keys": options.keys = parseKeySchedule(value); break;
      case "--mouse": options.mouse = parseMouseSchedule(value); break;
      case "--screenshot": options.screenshot = value; break;
      case "--screenshot-at": options.screenshotAtMs = parseMs(flag, value); break;
      case "--clock":
        if (value !== "host" && value !== "emulated") {
          throw new UsageError(`--clock must be host or emulated, not "${value}"`);
        }
        options.clock = value;
        break;
      case "--clock-zero":
        if (value !== "start" && value !== "video") {
          throw new UsageError(`--clock-zero must be start or video, not "${value}"`);
        }
        options.clockZero = value;
        break;
      case "--sound-out": options.soundOut = value; break;
      default: throw new UsageError(`unknown option ${flag}`);
    }
  }
  if (options.dir === null) throw new UsageError("--dir is required");
  if (options.cmd === null) throw new UsageError("--cmd is required");
  if (/[\r\n]/.test(options.cmd)) throw new UsageError("--cmd must be one line");
  if (options.screenshotAtMs !== null && options.screenshot === null) {
    throw new UsageError("--screenshot-at needs --screenshot");
  }
  options.out ??= options.dir;
  return options;
}

/** Turns "cpu.core=normal" into { section: "cpu", key: "core", value: "normal" }. */
function parseSetting(text) {
  const match = /^([a-z]+)\.([a-z_]+)=(.*)$/.exec(text);
  if (match === null) throw new UsageError(`bad --setting "${text}" (want SECTION.KEY=VALUE)`);
  const [, section, key, value] = match;
  if (/[\r\n]/.test(value)) throw new UsageError("a --setting value must be one line");
  return { section, key, value };
}

function parseMs(flag, text) {
  if (!/^\d+$/.test(text)) throw new UsageError(`${flag} takes whole milliseconds, not "${text}"`);
  return Number(text);
}

/** Turns "262:down@500,esc:press@3000" into key events sorted by time (stable). */
function parseKeySchedule(text) {
  const events = [];
  for (const item of text.split(",").map((part) => part.trim()).filter((part) => part !== "")) {
    const match = /^([A-Za-z0-9]+):(down|up|press)@(\d+)$/.exec(item);
    if (match === null) throw new UsageError(`bad key event "${item}" (want CODE:down|up|press@MS)`);
    const [, keyText, action, atText] = match;
    const code = /^\d+$/.test(keyText) ? Number(keyText) : KEY_NAMES[keyText.toLowerCase()];
    if (code === undefined) throw new UsageError(`unknown key name "${keyText}"`);
    const at = Number(atText);
    if (action === "press") {
      events.push({ code, pressed: true, at });
      events.push({ code, pressed: false, at: at + PRESS_HOLD_MS });
    } else {
      events.push({ code, pressed: action === "down", at });
    }
  }
  return events.sort((a, b) => a.at - b.at);
}

/** Turns "move:10:0@500,button:0:down@900" into mouse events, each with the call it makes. */
function parseMouseSchedule(text) {
  const events = [];
  for (const item of text.split(",").map((part) => part.trim()).filter((part) => part !== "")) {
    const move = /^move:(-?\d+):(-?\d+)@(\d+)$/.exec(item);
    const button = /^button:(\d+):(down|up)@(\d+)$/.exec(item);
    if (move !== null) {
      const [, dx, dy, at] = move;
      events.push({ at: Number(at), run: (ci) => ci.sendMouseRelativeMotion(Number(dx), Number(dy)) });
    } else if (button !== null) {
      const [, number, action, at] = button;
      events.push({ at: Number(at), run: (ci) => ci.sendMouseButton(Number(number), action === "down") });
    } else {
      throw new UsageError(`bad mouse event "${item}" (want move:DX:DY@MS or button:N:down|up@MS)`);
    }
  }
  return events;
}

/** Every file under `root`, as "/"-separated paths relative to it. */
function listFiles(root, prefix = "") {
  const found = [];
  for (const entry of fs.readdirSync(path.join(root, prefix), { withFileTypes: true })) {
    const relative = prefix === "" ? entry.name : `${prefix}/${entry.name}`;
    if (entry.isDirectory()) found.push(...listFiles(root, relative));
    else if (entry.isFile()) found.push(relative);
  }
  return found;
}

/** Every file in an emulator fsTree() node, as "/"-separated paths below the root. */
function treeFiles(node, prefix = "") {
  const found = [];
  for (const child of node.nodes ?? []) {
    const relative = prefix === "" ? child.name : `${prefix}/${child.name}`;
    if (child.nodes === null) found.push(relative);
    else found.push(...treeFiles(child, relative));
  }
  return found;
}

function batchFile(command) {
  const lines = ["@ECHO OFF", `ECHO ${START_MARKER}`, command, `ECHO 0 >>${EXIT_CODE_FILE}`];
  for (let level = 1; level <= 255; level++) {
    lines.push(`IF ERRORLEVEL ${level} ECHO ${level} >>${EXIT_CODE_FILE}`);
  }
  lines.push(`ECHO ${DONE_MARKER}`);
  return lines.join("\r\n") + "\r\n";
}

/** The emulator's configuration: the runner's own settings, the --setting lines over them,
 *  and the [autoexec] that runs the batch file. */
function dosboxConf(cycles, settings, mixerOn) {
  const sections = new Map([
    ["cpu", new Map([["cycles", cycles]])],
    ["mixer", new Map([["nosound", mixerOn ? "false" : "true"]])],
  ]);
  for (const { section, key, value } of settings) {
    if (!sections.has(section)) sections.set(section, new Map());
    sections.get(section).set(key, value);
  }
  const lines = [];
  for (const [section, values] of sections) {
    lines.push(`[${section}]`);
    for (const [key, value] of values) lines.push(`${key}=${value}`);
  }
  lines.push("[autoexec]", "mount c .", "c:", BATCH_NAME, "");
  return lines.join("\n");
}

/** A copy in a buffer of its own: the emulator reads `.buffer` whole, so a view into Node's
 *  shared 8 KiB Buffer pool would hand it the neighbouring bytes too. */
function ownBytes(bytes) {
  return new Uint8Array(bytes);
}

const CRC_TABLE = (() => {
  const table = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let bit = 0; bit < 8; bit++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
})();

function crc32(bytes) {
  let crc = 0xffffffff;
  for (const byte of bytes) crc = CRC_TABLE[(crc ^ byte) & 0xff] ^ (crc >>> 8);
  return (crc ^ 0xffffffff) >>> 0;
}

function pngChunk(type, data) {
  const typeAndData = Buffer.concat([Buffer.from(type, "ascii"), data]);
  const length = Buffer.alloc(4);
  length.writeUInt32BE(data.length);
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(typeAndData));
  return Buffer.concat([length, typeAndData, crc]);
}

/** An 8-bit RGB PNG: every row filtered with filter 0 (none), the whole deflated by zlib. */
function encodePng(width, height, rgb) {
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  header[8] = 8; // bits per channel
  header[9] = 2; // colour type: truecolour
  const rowBytes = width * 3;
  const raw = Buffer.alloc((rowBytes + 1) * height);
  for (let y = 0; y < height; y++) {
    raw[y * (rowBytes + 1)] = 0;
    raw.set(rgb.subarray(y * rowBytes, (y + 1) * rowBytes), y * (rowBytes + 1) + 1);
  }
  const signature = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  return Buffer.concat([
    signature,
    pngChunk("IHDR", header),
    pngChunk("IDAT", zlib.deflateSync(raw)),
    pngChunk("IEND", Buffer.alloc(0)),
  ]);
}

function stripAnsi(text) {
  return text.replace(/\u001b\[[0-9;]*[A-Za-z]/g, "");
}

function loadEmulators() {
  const require = createRequire(path.join(HERE, "package.json"));
  let entry;
  try {
    entry = require.resolve("emulators");
  } catch {
    throw new Error("the npm package `emulators` is missing: run `npm ci --prefix tests/node`");
  }
  require(entry); // the bundle sets globalThis.emulators
  const emulators = globalThis.emulators;
  // Without this the backends look for wdosbox-x.js next to the caller and fail to start.
  emulators.pathPrefix = path.dirname(entry) + path.sep;
  return emulators;
}

async function main() {
  const options = parseArgs(process.argv.slice(2));
  const startedAt = Date.now();
  const inputFiles = listFiles(options.dir);
  const inputs = new Map();
  for (const relative of inputFiles) {
    const upper = relative.toUpperCase();
    if (upper === BATCH_NAME || upper === EXIT_CODE_FILE) {
      throw new UsageError(`${relative} in --dir clashes with the runner's own file`);
    }
    inputs.set(upper, fs.readFileSync(path.join(options.dir, relative)));
  }

  const emulators = loadEmulators();
  const init = [
    ...inputFiles.map((relative) => ({
      path: relative,
      contents: ownBytes(inputs.get(relative.toUpperCase())),
    })),
    { path: BATCH_NAME, contents: ownBytes(Buffer.from(batchFile(options.cmd), "latin1")) },
    { dosboxConf: dosboxConf(
      options.cycles,
      options.settings,
      options.clock === "emulated" || options.soundOut !== null,
    ), jsdosConf: { version: emulators.version } },
  ];
  const start = options.backend === "dosboxx" ? emulators.dosboxXNode : emulators.dosboxNode;
  const ci = await start.call(emulators, init);

  let consoleText = "";
  let programStartedAt = null;
  let latestFrame = null;
  let shot = null;
  const timers = [];
  let finish;
  const finished = new Promise((resolve) => (finish = resolve));

  const grabFrame = () => {
    if (latestFrame === null) return null;
    const width = ci.width();
    const height = latestFrame.length / 3 / width;
    return { width, height, rgb: Buffer.from(latestFrame) };
  };

  ci.events().onFrame((rgb, rgba) => {
    if (rgb !== null) {
      latestFrame = rgb;
    } else if (rgba !== null) {
      latestFrame = Buffer.alloc((rgba.length / 4) * 3);
      for (let i = 0, j = 0; i < rgba.length; i += 4, j += 3) {
        latestFrame[j] = rgba[i];
        latestFrame[j + 1] = rgba[i + 1];
        latestFrame[j + 2] = rgba[i + 2];
      }
    }
  });
  // The scheduled actions (key events, the screenshot), in time order, and the clock that
  // fires them: host timers, or the emulated milliseconds the mixer's samples count.
  const scheduled = options.keys.map((event) => ({
    at: event.at,
    run: () => ci.sendKeyEvent(event.code, event.pressed),
  }));
  for (const event of options.mouse) scheduled.push({ at: event.at, run: () => event.run(ci) });
  if (options.screenshotAtMs !== null) {
    scheduled.push({ at: options.screenshotAtMs, run: () => (shot = grabFrame()) });
  }
  scheduled.sort((a, b) => a.at - b.at);
  let samplesSinceStart = null;
  const sound = [];
  if (options.clock === "emulated" || options.soundOut !== null) {
    ci.events().onSoundPush((samples) => {
      if (options.soundOut !== null && programStartedAt !== null) {
        sound.push(Buffer.from(Float32Array.from(samples).buffer));
      }
      if (samplesSinceStart === null) return;
      samplesSinceStart += samples.length;
      const emulatedMs = (samplesSinceStart * 1000) / ci.soundFrequency();
      while (scheduled.length > 0 && scheduled[0].at <= emulatedMs) scheduled.shift().run();
    });
  }
  let clockStarted = false;
  const startClock = () => {
    clockStarted = true;
    if (options.clock === "emulated") {
      samplesSinceStart = 0;
    } else {
      for (const action of scheduled) timers.push(setTimeout(action.run, action.at));
    }
  };
  ci.events().onFrameSize(() => {
    if (programStartedAt !== null && !clockStarted && options.clockZero === "video") startClock();
  });
  ci.events().onStdout((message) => {
    consoleText += message;
    if (programStartedAt === null && consoleText.includes(START_MARKER)) {
      programStartedAt = Date.now();
      if (options.clockZero === "start") startClock();
    }
    if (consoleText.includes(DONE_MARKER)) finish(true);
  });

  const timeoutLeft = Math.max(0, options.timeoutMs - (Date.now() - startedAt));
  const timeout = setTimeout(() => finish(false), timeoutLeft);
  const ended = await finished;
  clearTimeout(timeout);
  timers.forEach(clearTimeout);
  if (options.screenshot !== null && shot === null) shot = grabFrame();

  const written = await copyWrittenFiles(ci, inputs, options.out);
  const exitCode = written.exitCode;
  const soundHz = options.soundOut !== null ? ci.soundFrequency() : null;
  if (options.soundOut !== null) fs.writeFileSync(options.soundOut, Buffer.concat(sound));
  if (options.screenshot !== null && shot !== null) {
    fs.writeFileSync(options.screenshot, encodePng(shot.width, shot.height, shot.rgb));
  }
  await ci.exit();

  const plain = stripAnsi(consoleText);
  if (!ended) {
    process.stderr.write(
      `run-dosbox-x: timed out after ${options.timeoutMs} ms ` +
        `(program ${programStartedAt === null ? "never started" : "still running"}); ` +
        `files written so far: ${written.files.join(", ") || "none"}\n` +
        `--- emulator console so far ---\n${plain}\n`,
    );
    process.exit(EXIT_TIMEOUT);
  }
  if (exitCode === null) {
    throw new Error(`the program ended but ${EXIT_CODE_FILE} holds no exit code\n${plain}`);
  }
  const afterStart = plain.slice(plain.indexOf(START_MARKER) + START_MARKER.length);
  const programOutput = afterStart
    .slice(0, afterStart.indexOf(DONE_MARKER))
    .replace(/^\r?\n/, "");
  process.stdout.write(withoutExitCodeEchoes(programOutput, exitCode));
  const result = {
    exitCode,
    files: written.files,
    present: written.present,
    screenshot: options.screenshot !== null && shot !== null ? options.screenshot : null,
    elapsedMs: Date.now() - startedAt,
    soundHz,
  };
  process.stdout.write(`${RESULT_PREFIX}${JSON.stringify(result)}\n`);
  process.exit(0);
}

/** The console hook also sees the redirected exit-code ECHOs (0, then 1 up to the code):
 *  drop exactly those lines from the end of the program's output. */
function withoutExitCodeEchoes(output, exitCode) {
  const echoes = Array.from({ length: exitCode + 1 }, (_, level) => `${level}\r\n`).join("");
  return output.endsWith(echoes) ? output.slice(0, output.length - echoes.length) : output;
}

/** Copies new or changed files to `outDir`; reads the exit code from the runner's file;
 *  lists every file present but the runner's own. */
async function copyWrittenFiles(ci, inputs, outDir) {
  // fsTree() first: reading a missing file rejects, and a second read of it then throws.
  const present = treeFiles(await ci.fsTree()).filter((relative) => !relative.startsWith(".jsdos/"));
  const files = [];
  const onDrive = [];
  let exitCode = null;
  for (const relative of present) {
    const upper = relative.toUpperCase();
    if (upper === BATCH_NAME) continue;
    const contents = Buffer.from(await ci.fsReadFile(relative));
    if (upper === EXIT_CODE_FILE) {
      const levels = contents.toString("latin1").split(/\r?\n/).map((line) => line.trim());
      const last = levels.filter((line) => /^\d+$/.test(line)).pop();
      exitCode = last === undefined ? null : Number(last);
      continue;
    }
    onDrive.push(relative);
    const given = inputs.get(upper);
    if (given !== undefined && given.equals(contents)) continue;
    const target = path.join(outDir, ...relative.split("/"));
    fs.mkdirSync(path.dirname(target), { recursive: true });
    fs.writeFileSync(target, contents);
    files.push(relative);
  }
  return { exitCode, files, present: onDrive };
}

main().catch((error) => {
  process.stderr.write(`run-dosbox-x: ${error.message ?? error}\n`);
  process.exit(error instanceof UsageError ? EXIT_BAD_ARGS : 1);
});
