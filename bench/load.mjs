// A bounded load test of `handsynth serve`'s workspace endpoint, on loopback only.
//
//   node bench/load.mjs [--requests 2000] [--clients 8]      (after `cargo build --release`)
//
// Starts `handsynth serve --addr 127.0.0.1:0` (HANDSYNTH_BIN, default target/release/handsynth),
// sends a fixed number of requests to /api/workspace from several concurrent clients, φ varying
// from request to request, then stops the server and prints the throughput, the p50/p90/p99/max
// latency and the number of failed requests (any status but 200, or an answer that is not the
// workspace JSON). Exits non-zero if any request failed. It also times one redraw of the page's
// Workspace tab: /api/workspace and /svg/workspace for a three-finger hand, side by side, as the
// page asks for them.
import { spawn } from "node:child_process";
import { dirname, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import os from "node:os";

const root = resolve(dirname(fileURLToPath(import.meta.url)), "..");
const binary = resolve(root, process.env.HANDSYNTH_BIN || "target/release/handsynth");
const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
};
const total = arg("requests", 2000);
const clients = arg("clients", 8);
const redraws = arg("redraws", 200);

function startServer() {
  return new Promise((ok, fail) => {
    const server = spawn(binary, ["serve", "--addr", "127.0.0.1:0"], { stdio: ["ignore", "pipe", "inherit"] });
    let out = "";
    const timer = setTimeout(() => fail(new Error(`no URL from the server: ${out}`)), 10000);
    server.stdout.on("data", (chunk) => {
      out += chunk;
      const m = out.match(/serving on (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) {
        clearTimeout(timer);
        ok({ server, base: m[1] });
      }
    });
    server.on("error", fail);
  });
}

const quantile = (sorted, q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
const ms = (x) => `${x.toFixed(2)} ms`;

const { server, base } = await startServer();
const query = (phi) => `base-side=1&links=0.6,0.4&grasp-radius=0.3&phi=${phi}`;
let failures = 0;
const latencies = [];
let next = 0;

async function client() {
  for (;;) {
    const i = next++;
    if (i >= total) return;
    const phi = ((i * 7.3) % 360) - 180; // every request a different orientation
    const started = performance.now();
    try {
      const response = await fetch(`${base}api/workspace?${query(phi.toFixed(3))}`);
      const body = await response.json();
      if (response.status !== 200 || typeof body.area !== "number") failures++;
    } catch (_) {
      failures++;
    }
    latencies.push(performance.now() - started);
  }
}

// Warm up the connections and the server (not counted).
for (let i = 0; i < 20; i++) await (await fetch(`${base}api/workspace?${query(i)}`)).text();

const started = performance.now();
await Promise.all(Array.from({ length: clients }, client));
const seconds = (performance.now() - started) / 1000;
latencies.sort((a, b) => a - b);

// One page redraw: the JSON and the SVG at once, one request after another.
const redraw = [];
for (let i = 0; i < redraws; i++) {
  const q = query(((i * 11.7) % 360) - 180);
  const t = performance.now();
  const [a, b] = await Promise.all([fetch(`${base}api/workspace?${q}`), fetch(`${base}svg/workspace?${q}`)]);
  await a.text();
  await b.text();
  if (a.status !== 200 || b.status !== 200) failures++;
  redraw.push(performance.now() - t);
}
redraw.sort((a, b) => a - b);
server.kill("SIGINT");

console.log(`machine: ${os.cpus().length} × ${os.cpus()[0]?.model ?? "cpu"}, load average ${os.loadavg().map((x) => x.toFixed(1)).join(" ")}`);
console.log(`workspace endpoint: ${total} requests from ${clients} concurrent clients in ${seconds.toFixed(2)} s`);
console.log(`throughput: ${(total / seconds).toFixed(0)} requests/s`);
console.log(`latency: p50 ${ms(quantile(latencies, 0.5))}, p90 ${ms(quantile(latencies, 0.9))}, p99 ${ms(quantile(latencies, 0.99))}, max ${ms(latencies[latencies.length - 1])}`);
console.log(`redraw (JSON + SVG, three-finger hand, ${redraws} in a row): p50 ${ms(quantile(redraw, 0.5))}, p99 ${ms(quantile(redraw, 0.99))}, max ${ms(redraw[redraw.length - 1])}`);
console.log(`failed requests: ${failures}`);
process.exit(failures === 0 ? 0 : 1);
