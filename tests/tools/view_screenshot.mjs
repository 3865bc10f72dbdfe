// Opens a spax view page in Debian's headless Chromium (no network), waits for it to draw, and
// saves the canvas's pixels as PNG; prints every console error and page error, exit 1 if there was one.
// Usage: node view_screenshot.mjs DIR/index.html "QUERY" OUT.png
// SPAX_FRAMES=N: then draws N more frames, each finished (a pixel read back), and prints
// "frame: MEAN ms (N frames at WxH)".
import { writeFile } from "node:fs/promises";
import { createRequire } from "node:module";
import path from "node:path";
import { pathToFileURL } from "node:url";

const require = createRequire(import.meta.url);
const { chromium } = require("playwright-core");
const [page_path, query, out] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.SPAX_CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
const errors = [];
try {
  const page = await browser.newPage();
  page.on("console", (m) => { if (m.type() === "error") errors.push("console: " + m.text()); });
  page.on("pageerror", (e) => errors.push("page: " + e.message));
  // Nothing may leave the machine: every request but the page's own files is refused.
  await page.route("**/*", (r) => (r.request().url().startsWith("file://") ? r.continue() : r.abort()));
  await page.goto(pathToFileURL(path.resolve(page_path)).href + (query ? "?" + query : ""));
  await page.waitForFunction(() => window.spaxReady === true, null, { timeout: 60000 });
  // The canvas's own pixels (an element screenshot rounds the layout box to whole device pixels).
  const url = await page.evaluate(() => document.getElementById("view").toDataURL("image/png"));
  await writeFile(out, Buffer.from(url.slice(url.indexOf(",") + 1), "base64"));
  const frames = Number(process.env.SPAX_FRAMES || 0);
  if (frames > 0) {
    const [ms, w, h] = await page.evaluate((n) => {
      const canvas = document.getElementById("view"), gl = canvas.getContext("webgl2"), pixel = new Uint8Array(4);
      const start = performance.now();
      for (let i = 0; i < n; ++i) { window.spaxDraw(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel); }
      return [(performance.now() - start) / n, canvas.width, canvas.height];
    }, frames);
    console.log(`frame: ${ms.toFixed(1)} ms (${frames} frames at ${w}x${h})`);
  }
} catch (e) {
  errors.push("driver: " + e.message);
} finally {
  await browser.close();
}
for (const e of errors) console.log(e);
process.exit(errors.length ? 1 : 0);
