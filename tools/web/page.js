// Magic Rays' web page: starts the js-dos player on the game's bundle (or, when the page's
// address ends in `?selftest`, on the bundle that runs `MAGICRAY /selftest`), keeps the keys
// the game uses that the browser would take for itself, and runs the fullscreen button.
//
// js-dos.js is a classic script whose minified top-level names are globals, so everything
// here stays inside one function. Once the emulator runs, its handle is `window.magicRays.ci`
// (the browser test reads the files the game wrote through it; `window.ci` is js-dos's own).
(function startMagicRays() {
  "use strict";

  const selftest = new URLSearchParams(window.location.search).has("selftest");
  const bundle = selftest ? "selftest.jsdos" : "magicray.jsdos";

  // F11 (frame-rate counter), F12 (screenshot) and Tab (automap) are the game's, not the
  // browser's fullscreen, developer tools or focus change; Ctrl, the key such games fire
  // with, is kept too, with the Ctrl+key shortcuts a page may keep (the browser keeps a few,
  // such as Ctrl+W, whatever the page does). preventDefault keeps them from the browser;
  // the event still reaches the player.
  const gameKeys = new Set(["F11", "F12", "Tab", "ControlLeft", "ControlRight"]);
  const keepFromBrowser = (event) => {
    if (gameKeys.has(event.code) || event.ctrlKey) event.preventDefault();
  };
  window.addEventListener("keydown", keepFromBrowser, true);
  window.addEventListener("keyup", keepFromBrowser, true);

  const screen = document.getElementById("screen");
  document.getElementById("fullscreen").addEventListener("click", () => {
    screen.requestFullscreen().catch((error) => console.warn("fullscreen refused:", error));
  });

  window.magicRays = { bundle, ci: null };
  const here = window.location.href;
  window.Dos(document.getElementById("dos"), {
    url: new URL(bundle, here).href,
    // The player's own copy: its default is a remote address.
    pathPrefix: new URL("js-dos/emulators/", here).href,
    backend: "dosbox",
    autoStart: true,
    kiosk: true,
    noCloud: true,
    renderAspect: "4/3",
    imageRendering: "pixelated",
    onEvent: (event, ci) => {
      if (event === "ci-ready") window.magicRays.ci = ci;
    },
  });
})();
