// End-to-end test of the handsynth page, driven in headless Chromium as a person would use it:
// it starts `handsynth serve` on a free loopback port, loads the page, moves a slider and checks
// that the plot and the area change and match the API's answer, submits a bad value and sees the
// error, uses the Atlas, and takes a screenshot of each tab into docs/.
//
//   node crates/web/e2e/test.mjs        (after `cargo build --release`)
//
// HANDSYNTH_BIN: the binary (default target/release/handsynth, relative to the repository root);
// CHROMIUM: the browser (default /usr/bin/chromium); SCREENSHOTS=0 skips the screenshots.
import { spawn } from "node:child_process";
import { existsSync, mkdirSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const root = resolve(dirname(fileURLToPath(import.meta.url)), "../../..");
const binary = resolve(root, process.env.HANDSYNTH_BIN || "target/release/handsynth");
const browserPath = process.env.CHROMIUM || "/usr/bin/chromium";
const screenshots = process.env.SCREENSHOTS !== "0";
const docs = join(root, "docs");

const results = [];
let server;
let browser;

function fail(message) {
  throw new Error(message);
}

function check(condition, message) {
  if (!condition) fail(message);
}

/** Starts `handsynth serve --addr 127.0.0.1:0` and resolves to its base URL. */
function startServer() {
  return new Promise((resolveUrl, reject) => {
    if (!existsSync(binary)) {
      reject(new Error(`no binary at ${binary}: run cargo build --release`));
      return;
    }
    server = spawn(binary, ["serve", "--addr", "127.0.0.1:0"], { stdio: ["ignore", "pipe", "inherit"] });
    let out = "";
    const timer = setTimeout(() => reject(new Error(`the server printed no URL: ${out}`)), 10000);
    server.stdout.on("data", (chunk) => {
      out += chunk;
      const m = out.match(/serving on (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) {
        clearTimeout(timer);
        resolveUrl(m[1]);
      }
    });
    server.once("exit", (code) => reject(new Error(`the server exited with ${code}`)));
    server.once("error", reject);
  });
}

async function apiJson(base, path) {
  const response = await fetch(new URL(path, base));
  check(response.ok, `${path}: HTTP ${response.status}`);
  return response.json();
}

async function step(name, body) {
  const started = performance.now();
  try {
    await body();
    results.push({ name, ok: true });
    console.log(`ok   ${name} (${(performance.now() - started).toFixed(0)} ms)`);
  } catch (e) {
    results.push({ name, ok: false });
    console.log(`FAIL ${name}: ${e.message}`);
    throw e;
  }
}

const hand = (l1, l2, phi, base = 1, l3 = 0.3) =>
  `base-side=${base}&links=${l1},${l2}&grasp-radius=${l3}&phi=${phi}`;

async function main() {
  const base = await startServer();
  console.log(`server at ${base}`);
  browser = await chromium.launch({
    executablePath: browserPath,
    headless: true,
    args: [
      "--no-sandbox",
      "--disable-gpu",
      "--disable-quic",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
    ],
  });
  const page = await browser.newPage({ viewport: { width: 1280, height: 980 } });
  const pageErrors = [];
  page.on("pageerror", (e) => pageErrors.push(e.message));
  await page.goto(base);

  await step("the Synthesis tab lists the API's structures and shows mobility's checks", async () => {
    const expected = await apiJson(base, "/api/synthesize");
    await page.waitForFunction(
      (n) => document.querySelectorAll("#structures tbody tr").length === n,
      expected.structures.length,
      { timeout: 10000 },
    );
    const first = expected.structures[0];
    const cells = await page.locator("#structures tbody tr").first().locator("td").allTextContents();
    check(cells[3] === first.joints.join(","), `first row ${cells} is not ${JSON.stringify(first)}`);
    await page.locator("#structures tbody tr").nth(5).click();
    await page.waitForSelector("#checks-table tbody tr", { timeout: 10000 });
    const heading = await page.locator("#checks h3").textContent();
    check(/admissible/.test(heading), `checks heading: ${heading}`);
    if (screenshots) await page.screenshot({ path: join(docs, "web-synthesis.png") });
  });

  await step("the Workspace tab shows the API's area for the default design", async () => {
    await page.click("#tab-workspace");
    await page.waitForFunction(() => document.querySelector("#area").dataset.value !== undefined, null, {
      timeout: 10000,
    });
    await page.waitForSelector("#profile svg", { timeout: 10000 });
    const expected = await apiJson(base, `/api/workspace?${hand(0.6, 0.4, 20)}`);
    const shown = await page.locator("#area").getAttribute("data-value");
    check(Number(shown) === expected.area, `area ${shown}, API ${expected.area}`);
  });

  await step("moving the φ slider redraws the plot and the area, matching the API", async () => {
    const plotBefore = await page.locator("#plot").innerHTML();
    const areaBefore = await page.locator("#area").getAttribute("data-value");
    // A fast drag: many values in a row; only the latest must end up on the page.
    for (const phi of [22, 26, 31, 37, 44, 52, 60]) await page.locator("#ws-phi-range").fill(String(phi));
    await page.waitForFunction(() => document.querySelector("#plot").dataset.phi === "60", null, {
      timeout: 10000,
    });
    const expected = await apiJson(base, `/api/workspace?${hand(0.6, 0.4, 60)}`);
    const areaAfter = await page.locator("#area").getAttribute("data-value");
    const plotAfter = await page.locator("#plot").innerHTML();
    check(Number(areaAfter) === expected.area, `area ${areaAfter}, API ${expected.area} at φ = 60`);
    check(areaAfter !== areaBefore, `the area did not change (${areaBefore})`);
    check(plotAfter !== plotBefore && plotAfter.includes("<svg"), "the plot did not change");
    check((await page.locator("#ws-phi").inputValue()) === "60", "the number box did not follow");
    const latency = await page.locator("#latency").textContent();
    console.log(`     redraw as seen by the page: ${latency}`);
  });

  await step("moving the l3 slider with the keyboard redraws too, matching the API", async () => {
    await page.locator("#ws-grasp-radius-range").focus();
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowRight");
    await page.waitForFunction(() => document.querySelector("#ws-grasp-radius").value === "0.32", null, {
      timeout: 5000,
    });
    const expected = await apiJson(base, `/api/workspace?${hand(0.6, 0.4, 60, 1, 0.32)}`);
    await page.waitForFunction(
      (a) => document.querySelector("#area").dataset.value === String(a),
      expected.area,
      { timeout: 10000 },
    );
    const c = expected.report_criterion;
    const report = await page.locator("#crit-report").textContent();
    check(report.includes(c.eq20_holds ? "holds" : "fails"), `criterion shown: ${report}`);
  });

  await step("a bad value shows the API's error, and a good one clears it", async () => {
    await page.locator("#ws-base-side").fill("-1");
    await page.waitForSelector("#error:not([hidden])", { timeout: 10000 });
    const message = await page.locator("#error").textContent();
    check(message.includes("--base-side") && message.includes("-1"), `error shown: ${message}`);
    const response = await fetch(new URL(`/api/workspace?${hand(0.6, 0.4, 60, -1)}`, base));
    check(response.status === 400, `API status ${response.status}`);
    const body = await response.json();
    check(body.error === message, `page says "${message}", API "${body.error}"`);
    await page.locator("#ws-base-side").fill("1");
    await page.waitForSelector("#error", { state: "hidden", timeout: 10000 });
    await page.locator("#ws-phi-range").fill("20");
    await page.locator("#ws-grasp-radius-range").fill("0.3");
    await page.waitForFunction(() => document.querySelector("#plot").dataset.phi === "20", null, {
      timeout: 10000,
    });
    await page.waitForTimeout(300);
    await page.evaluate(() => document.activeElement && document.activeElement.blur());
    if (screenshots) await page.screenshot({ path: join(docs, "web-workspace.png"), fullPage: true });
  });

  await step("the Atlas tab draws the CSV's grid; a click loads the design", async () => {
    await page.click("#tab-atlas");
    await page.locator("#a-grid").fill("15");
    await page.click("#a-run");
    await page.waitForFunction(() => document.querySelectorAll("#heatmap rect.cell").length === 225, null, {
      timeout: 20000,
    });
    if (screenshots) await page.screenshot({ path: join(docs, "web-atlas.png") });
    const cell = page.locator("#heatmap rect.cell").nth(100);
    const l1 = await cell.getAttribute("data-l1");
    const l2 = await cell.getAttribute("data-l2");
    await cell.click();
    await page.waitForSelector("#panel-workspace:not([hidden])", { timeout: 5000 });
    check((await page.locator("#ws-l1").inputValue()) === l1, "l1 not loaded");
    check((await page.locator("#ws-l2").inputValue()) === l2, "l2 not loaded");
    const expected = await apiJson(base, `/api/workspace?${hand(l1, l2, 0)}`);
    await page.waitForFunction(
      (a) => document.querySelector("#area").dataset.value === String(a),
      expected.area,
      { timeout: 10000 },
    );
  });

  await step("an uploaded hand file is drawn and measured as POST /api/workspace answers", async () => {
    const toml = [
      "[[finger]]\nbase = [0.0, 0.0]\nlinks = [0.7, 0.4]\ncontact = [-0.2, -0.1]",
      "[[finger]]\nbase = [1.2, 0.0]\nlinks = [0.6, 0.5]\ncontact = [0.2, -0.1]",
      "[[finger]]\nbase = [0.5, 1.0]\nlinks = [0.6, 0.4]\ncontact = [0.0, 0.2]",
    ].join("\n");
    const phi = await page.locator("#ws-phi").inputValue();
    const response = await fetch(new URL(`/api/workspace?phi=${phi}`, base), { method: "POST", body: toml });
    check(response.status === 200, `POST status ${response.status}`);
    const expected = await response.json();
    await page.setInputFiles("#ws-hand", { name: "hand.toml", mimeType: "text/plain", buffer: Buffer.from(toml) });
    await page.waitForFunction(
      (a) => document.querySelector("#area").dataset.value === String(a),
      expected.area,
      { timeout: 10000 },
    );
    const crit = await page.locator("#crit-report").textContent();
    check(crit.includes("symmetric hand"), `criterion cell: ${crit}`);
    await page.click("#ws-symmetric");
    await page.waitForSelector("#ws-symmetric", { state: "hidden", timeout: 5000 });
  });

  await step("the page raised no script error", async () => {
    check(pageErrors.length === 0, pageErrors.join("; "));
  });

  await step("Ctrl-C stops the server cleanly", async () => {
    await browser.close();
    browser = null;
    const exited = new Promise((ok) => server.once("exit", (code, signal) => ok({ code, signal })));
    server.kill("SIGINT");
    const timeout = new Promise((ok) => setTimeout(() => ok(null), 5000));
    const result = await Promise.race([exited, timeout]);
    check(result !== null, "the server did not stop within 5 s of SIGINT");
    check(result.code === 0, `the server exited with ${JSON.stringify(result)}`);
    server = null;
  });
}

let code = 0;
try {
  if (screenshots) mkdirSync(docs, { recursive: true });
  await main();
} catch (e) {
  if (!results.some((r) => !r.ok)) console.log(`FAIL setup: ${e.message}`);
  code = 1;
} finally {
  if (browser) await browser.close();
  if (server && server.pid && server.exitCode === null) server.kill("SIGKILL");
}
const passed = results.filter((r) => r.ok).length;
const failed = results.length - passed + (code && results.every((r) => r.ok) ? 1 : 0);
console.log(`e2e: ${passed} passed, ${failed} failed`);
process.exit(code);
