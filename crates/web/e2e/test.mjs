// End-to-end test of the handsynth page, driven in headless Chromium as a person would use it:
// it starts `handsynth serve` on a free loopback port, loads the page, moves a slider and checks
// that the plot and the area change and match the API's answer, submits a bad value and sees the
// error, uses the Atlas (the heat map of `atlas --svg`, a click on a cell), checks that one tab's
// success clears another's stale error and that the page fits a 420 px window, and takes a
// screenshot of each tab into docs/.
//
//   node crates/web/e2e/test.mjs        (after `cargo build --release`)
//
// HANDSYNTH_BIN: the binary (default target/release/handsynth, relative to the repository root);
// CHROMIUM: the browser (default /usr/bin/chromium); SCREENSHOTS=0 skips the screenshots;
// NARROW_SCREENSHOTS=DIR takes the 420 px ones into DIR.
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
// NARROW_SCREENSHOTS=DIR: also take the 420 px wide screenshots of each tab into DIR.
const narrowShots = process.env.NARROW_SCREENSHOTS || "";
const atlasQuery = "base-side=1&grasp-radius=0.3&l1=0.1..1.5&l2=0.1..1.5&grid=15&metric=area&phi=0";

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

  await step("limits and the grasp triangle in the form give the API's answer, with its interference", async () => {
    await page.locator("#ws-theta1").fill("-60..120");
    await page.locator("#ws-theta2").fill("-170..170");
    await page.locator("#ws-psi").fill("120..300");
    await page.locator("#ws-object").check();
    await page.locator("#ws-psi").dispatchEvent("change");
    const query =
      `${hand(0.6, 0.4, 20)}&joint-limits=${encodeURIComponent("-60..120,-170..170")}` +
      `&contact-limits=${encodeURIComponent("120..300")}&object=triangle`;
    const expected = await apiJson(base, `/api/workspace?${query}`);
    await page.waitForFunction(
      (a) => document.querySelector("#area").dataset.value === String(a),
      expected.area,
      { timeout: 10000 },
    );
    const said = await page.locator("#interference").textContent();
    check(expected.witness && expected.witness.interference, "the API checks interference with limits");
    check(said.includes("checked at the pose shown"), `interference shown: ${said}`);
    const plot = await page.locator("#plot").innerHTML();
    check(plot.includes("<svg"), "the plot with limits");
    for (const k of ["theta1", "theta2", "psi"]) await page.locator(`#ws-${k}`).fill("");
    await page.locator("#ws-object").uncheck();
    await page.locator("#ws-psi").dispatchEvent("change");
    const free = await apiJson(base, `/api/workspace?${hand(0.6, 0.4, 20)}`);
    await page.waitForFunction(
      (a) => document.querySelector("#area").dataset.value === String(a),
      free.area,
      { timeout: 10000 },
    );
  });

  await step("the actuated joints trace the API's singularity loci and conditioning", async () => {
    // (The API first, then the page: one heavy request at a time.)
    const expected = await apiJson(base, `/api/workspace?${hand(0.6, 0.4, 20)}&actuated=base`);
    await page.selectOption("#ws-actuated", "base");
    const mode = expected.conditioning.mode;
    const loci = expected.singularities.find((m) => m.mode.join() === mode.join());
    check(expected.singularities.length === 8, "one entry a working mode");
    const want = `${loci.curves.length} curve(s) in mode`;
    await page.waitForFunction(
      (w) => (document.querySelector("#singularities").textContent || "").includes(w),
      want,
      { timeout: 20000 },
    );
    const said = await page.locator("#singularities").textContent();
    check(said.includes(expected.conditioning.gci.toFixed(3).slice(0, 4)), `the GCI shown: ${said}`);
    const shown = Number((said.match(/singularity-free from the pose: area ([0-9.]+)/) || [])[1]);
    check(Math.abs(shown - expected.singularity_free.area) < 1e-3 * expected.singularity_free.area, `the free area shown: ${said}`);
    const plot = await page.locator("#plot").innerHTML();
    check(plot.includes("Type II singular"), "the plot draws the loci");
    check(plot.includes("free of them from P"), "the plot tints the singularity-free part");
    await page.selectOption("#ws-actuated", "");
    await page.waitForFunction(
      () => (document.querySelector("#singularities").textContent || "").startsWith("choose"),
      null,
      { timeout: 10000 },
    );
  });

  await step("the Atlas tab draws the CSV's grid (as atlas --svg's heat map); a click loads the design", async () => {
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

  await step("the atlas picture is the heat map SVG of atlas --svg, with its ticks, palette and best design", async () => {
    const expected = await apiJson(base, `/api/atlas?${atlasQuery}`);
    const response = await fetch(new URL(`/svg/atlas?${atlasQuery}`, base));
    check(response.ok, `/svg/atlas: HTTP ${response.status}`);
    const served = await response.text();
    await page.click("#tab-atlas");
    // The page's picture, element by element (the cell targets left out), against the server's
    // SVG parsed by the same browser: the same elements, attributes and text.
    const { shown, parsed, stops, best, ticks } = await page.evaluate((text) => {
      const describe = (svg) =>
        [svg, ...svg.querySelectorAll("*")]
          .filter((e) => !e.closest("g.cells"))
          .map((e) => {
            const attributes = [...e.attributes].map((a) => `${a.name}=${a.value}`).sort().join(" ");
            const own = [...e.childNodes].filter((c) => c.nodeType === 3).map((c) => c.data).join("");
            return `${e.localName} ${attributes} ${own.trim()}`;
          });
      const svg = document.querySelector("#heatmap svg");
      const doc = new DOMParser().parseFromString(text, "image/svg+xml").documentElement;
      return {
        shown: describe(svg),
        parsed: describe(doc),
        stops: svg.querySelectorAll("linearGradient stop").length,
        best: [...svg.querySelectorAll("text")].map((t) => t.textContent).filter((t) => t.startsWith("best: ")),
        ticks: [...svg.querySelectorAll("text")].map((t) => t.textContent).filter((t) => /^[0-9.]+$/.test(t)).length,
      };
    }, served);
    check(shown.length === parsed.length, `the page shows ${shown.length} elements, atlas --svg has ${parsed.length}`);
    const differ = shown.findIndex((e, i) => e !== parsed[i]);
    check(differ < 0, `element ${differ} differs: page "${shown[differ]}", server "${parsed[differ]}"`);
    check(stops === 11, `the colour bar has ${stops} stops, not the 11 of the palette`);
    check(ticks >= 10, `${ticks} tick labels`);
    check(expected.best && best.length === 1, `best-design label: ${best}`);
    check(best[0] === `best: ${Number(expected.best.value.toPrecision(4))}`, `best label ${best[0]}, API ${expected.best.value}`);
    // The page's style sheet does not restyle it: the title keeps its 18 px, every label the
    // fill its SVG gives it (black unless it says otherwise).
    const style = await page.evaluate(() => {
      const rgb = (hex) => `rgb(${[1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)).join(", ")})`;
      const texts = [...document.querySelectorAll("#heatmap svg text")];
      const wrong = texts
        .map((t) => [t.textContent, getComputedStyle(t).fill, rgb(t.closest("[fill]")?.getAttribute("fill") ?? "#000000")])
        .filter(([, fill, own]) => fill !== own);
      return { title: getComputedStyle(texts[0]).fontSize, wrong };
    });
    check(style.title === "18px", `the picture's title is ${style.title}, not its own 18 px`);
    check(style.wrong.length === 0, `labels painted otherwise than the SVG says: ${JSON.stringify(style.wrong)}`);
    const ring = await page.locator("#heatmap svg circle").count();
    check(ring === 2, `${ring} circles in the best design's ring`);
    const summary = await page.locator("#a-summary").textContent();
    check(summary.startsWith(`${expected.designs} designs, ${expected.nonzero} with a non-zero`), `summary: ${summary}`);
  });

  await step("a click on an atlas cell loads its values rounded to the grid's precision", async () => {
    // The CSV's full-precision values: find a cell whose l1 is not written in one decimal.
    const csv = await (await fetch(new URL(`/csv/atlas?${atlasQuery}`, base))).text();
    const rows = csv.trim().split("\n").slice(1).map((line) => line.split(","));
    const index = rows.findIndex(([l1, l2]) => l1 !== String(Number(Number(l1).toFixed(1))) && l2.length <= 4);
    check(index >= 0, "no cell with a long l1 in the CSV");
    const [rawL1, rawL2] = rows[index];
    const [l1, l2] = [rawL1, rawL2].map((v) => String(Number(Number(v).toFixed(1))));
    // Click where that cell is, as the picture's plot area places it (no cell target asked).
    const column = Math.floor(index / 15);
    const row = index % 15;
    await page.locator("#heatmap svg").scrollIntoViewIfNeeded();
    const box = await page.locator("#heatmap svg rect.plot-area").boundingBox();
    await page.mouse.click(box.x + ((column + 0.5) * box.width) / 15, box.y + box.height - ((row + 0.5) * box.height) / 15);
    await page.waitForSelector("#panel-workspace:not([hidden])", { timeout: 5000 });
    const shown = [await page.locator("#ws-l1").inputValue(), await page.locator("#ws-l2").inputValue()];
    check(shown[0] === l1 && shown[1] === l2, `loaded l1, l2 = ${shown}; the cell is ${rawL1}, ${rawL2}: expected ${l1}, ${l2}`);
    console.log(`     cell ${rawL1}, ${rawL2} loads as ${shown}`);
    const expected = await apiJson(base, `/api/workspace?${hand(l1, l2, 0)}`);
    await page.waitForFunction((a) => document.querySelector("#area").dataset.value === String(a), expected.area, {
      timeout: 10000,
    });
    // A 40 × 40 grid over 0.1..1.5 has no short step (1.4/39): four decimals, a hundredth of a step.
    await page.click("#tab-atlas");
    await page.locator("#a-grid").fill("40");
    await page.click("#a-run");
    await page.waitForFunction(() => document.querySelectorAll("#heatmap rect.cell").length === 1600, null, {
      timeout: 20000,
    });
    const values = await page.evaluate(() =>
      [...document.querySelectorAll("#heatmap rect.cell")].map((r) => [r.dataset.l1, r.dataset.l2]),
    );
    const fine = (await (await fetch(new URL(`/csv/atlas?${atlasQuery.replace("grid=15", "grid=40")}`, base))).text())
      .trim().split("\n").slice(1).map((line) => line.split(",").map(Number));
    check(values.length === fine.length, `${values.length} targets, ${fine.length} designs`);
    values.forEach(([a, b], i) => {
      const [x, y] = fine[i];
      const close = (text, v) => (text.split(".")[1] || "").length <= 4 && Math.abs(Number(text) - v) <= 0.5e-4 + 1e-12;
      check(close(a, x) && close(b, y), `target ${i}: ${a}, ${b} for the design ${x}, ${y}`);
    });
    await page.locator("#a-grid").fill("15");
    await page.click("#a-run");
    await page.waitForFunction(() => document.querySelectorAll("#heatmap rect.cell").length === 225, null, {
      timeout: 20000,
    });
  });

  await step("the Atlas tab maps l2/l1 against L/l3 at l1 + l2, as the API; a cell loads its design", async () => {
    const query = "total-length=1&ratio=0.5..2&palm=1..3&grasp-radius=0.3&grid=9";
    const expected = await apiJson(base, `/api/atlas?${query}`);
    await page.click("#tab-atlas");
    await page.selectOption("#a-axes", "proportions");
    check(await page.locator("#a-base-side").isHidden(), "the palm's input stays shown");
    await page.locator("#a-total").fill("1");
    await page.locator("#a-ratio").fill("0.5..2");
    await page.locator("#a-palm").fill("1..3");
    await page.locator("#a-grid").fill("9");
    await page.click("#a-run");
    await page.waitForFunction(() => document.querySelectorAll("#heatmap rect.cell").length === 81, null, {
      timeout: 20000,
    });
    const said = await page.locator("#a-summary").textContent();
    const b = expected.best;
    check(said.includes(`l2/l1 = ${Number(b.l2_over_l1.toPrecision(6))}`), `the best shown: ${said}`);
    // The centre cell: l2/l1 = 1.25, L/l3 = 2, so l1 = 1/2.25, l2 = 1.25/2.25, L = 0.6.
    await page.locator("#heatmap rect.cell").nth(40).click();
    await page.waitForSelector("#panel-workspace:not([hidden])", { timeout: 5000 });
    const l1 = await page.locator("#ws-l1").inputValue();
    const side = await page.locator("#ws-base-side").inputValue();
    check(Math.abs(Number(l1) - 1 / 2.25) < 1e-6 && Math.abs(Number(side) - 0.6) < 1e-9, `loaded l1 = ${l1}, L = ${side}`);
    await page.click("#tab-atlas");
    await page.selectOption("#a-axes", "links");
    await page.locator("#a-grid").fill("15");
    await page.click("#a-run");
    await page.waitForFunction(() => document.querySelectorAll("#heatmap rect.cell").length === 225, null, {
      timeout: 20000,
    });
  });

  await step("an error is cleared when another tab's request succeeds", async () => {
    // The Workspace's error...
    await page.click("#tab-workspace");
    await page.locator("#ws-base-side").fill("-1");
    await page.waitForSelector("#error:not([hidden])", { timeout: 10000 });
    check((await page.locator("#error").textContent()).includes("--base-side"), "no workspace error");
    // It is the Workspace's: not shown on the Atlas tab, shown again back on the Workspace tab.
    await page.click("#tab-atlas");
    check(await page.locator("#error").isHidden(), "the workspace error is shown on the Atlas tab");
    await page.click("#tab-workspace");
    check(await page.locator("#error").isVisible(), "the workspace error was lost without any success");
    // ...then the Atlas computes (another φ, so that the picture changes)...
    await page.click("#tab-atlas");
    await page.locator("#a-phi").fill("10");
    await page.click("#a-run");
    await page.waitForFunction(() => document.querySelector("#heatmap svg title").textContent.includes("φ = 10°"), null, {
      timeout: 20000,
    });
    // ...and the Workspace's error is gone, on the Workspace tab too (it was stale).
    await page.click("#tab-workspace");
    check(await page.locator("#error").isHidden(), "the stale workspace error stayed after the Atlas succeeded");
    // The Atlas's error, the other way round: cleared by the Workspace's success.
    await page.locator("#ws-base-side").fill("1");
    await page.click("#tab-atlas");
    await page.locator("#a-grid").fill("99");
    await page.click("#a-run");
    await page.waitForSelector("#error:not([hidden])", { timeout: 10000 });
    const message = await page.locator("#error").textContent();
    check(message.includes("grid") && message.includes("99"), `atlas error: ${message}`);
    await page.locator("#a-grid").fill("15");
    await page.click("#tab-workspace");
    await page.locator("#ws-phi-range").fill("21");
    await page.waitForFunction(() => document.querySelector("#plot").dataset.phi === "21", null, { timeout: 10000 });
    check(await page.locator("#error").isHidden(), "the atlas error stayed after the workspace succeeded");
    await page.click("#tab-atlas");
    check(await page.locator("#error").isHidden(), "the stale atlas error came back");
    await page.click("#tab-workspace");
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

  await step("at 420 px wide the page scrolls only down: controls wrap, pictures fit", async () => {
    const narrow = await browser.newPage({ viewport: { width: 420, height: 900 } });
    narrow.on("pageerror", (e) => pageErrors.push(e.message));
    await narrow.goto(base);
    await narrow.waitForFunction(() => document.querySelectorAll("#structures tbody tr").length > 0, null, {
      timeout: 10000,
    });
    const fits = async (tab) => {
      const m = await narrow.evaluate(() => {
        const panel = document.querySelector(".panel:not([hidden])");
        const wide = [...panel.querySelectorAll("svg, table, form, input, select, button")]
          .filter((e) => !e.closest(".scroll") && !e.closest("g.cells") && e.getBoundingClientRect().right > innerWidth + 0.5)
          .map((e) => `${e.localName}#${e.id}`);
        return {
          document: document.documentElement.scrollWidth,
          body: document.body.scrollWidth,
          viewport: document.documentElement.clientWidth,
          wide,
        };
      });
      check(m.document <= m.viewport && m.body <= m.viewport, `${tab}: document ${m.document} px, body ${m.body} px wide in a ${m.viewport} px viewport`);
      check(m.wide.length === 0, `${tab}: wider than the window: ${m.wide.join(", ")}`);
    };
    const shoot = async (name) => {
      if (narrowShots) await narrow.screenshot({ path: join(narrowShots, `narrow-${name}.png`), fullPage: true });
    };
    await narrow.locator("#structures tbody tr").nth(5).click();
    await narrow.waitForSelector("#checks-table tbody tr", { timeout: 10000 });
    await fits("Synthesis");
    await shoot("synthesis");
    await narrow.click("#tab-workspace");
    await narrow.waitForSelector("#profile svg", { timeout: 10000 });
    await fits("Workspace");
    await shoot("workspace");
    await narrow.click("#tab-atlas");
    await narrow.click("#a-run");
    await narrow.waitForFunction(() => document.querySelectorAll("#heatmap rect.cell").length === 225, null, {
      timeout: 20000,
    });
    await fits("Atlas");
    await shoot("atlas");
    // The picture is scaled down to the width, not cut: its whole plot area is on the screen.
    const plot = await narrow.locator("#heatmap svg rect.plot-area").boundingBox();
    check(plot.x >= 0 && plot.x + plot.width <= 420, `the plot area spans ${plot.x}..${plot.x + plot.width}`);
    await narrow.close();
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
  if (narrowShots) mkdirSync(narrowShots, { recursive: true });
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
