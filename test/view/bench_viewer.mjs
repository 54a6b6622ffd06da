// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Load time and frame rate of a viewer page in headless Chromium, in real time (not virtual time):
//   node --experimental-websocket test/view/bench_viewer.mjs DIR [SECONDS] [WIDTHxHEIGHT]
// opens DIR/index.html?test=bench&seconds=S, whose script turns the camera for S seconds with
// requestAnimationFrame and reports its timings; prints them as one JSON object. Uses only Node 20
// and Debian's chromium (the DevTools protocol over a WebSocket); not run by ctest.
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

const dir = resolve(process.argv[2] || '.');
const seconds = Number(process.argv[3] || 5);
const size = process.argv[4] || '1280,800';
const profile = mkdtempSync(join(tmpdir(), 'resy-bench-'));
const url = `file://${dir}/index.html?test=bench&seconds=${seconds}`;
const browser = spawn(process.env.RESY_CHROMIUM || '/usr/bin/chromium', [
  '--headless', '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', `--user-data-dir=${profile}`,
  `--window-size=${size.replace('x', ',')}`, '--remote-debugging-port=0', url], { stdio: ['ignore', 'ignore', 'pipe'] });
const started = Date.now();
const finish = (code, text) => {
  if (text) console.log(text);
  browser.kill('SIGTERM');
  setTimeout(() => { rmSync(profile, { recursive: true, force: true }); process.exit(code); }, 500);
};
setTimeout(() => finish(1, JSON.stringify({ error: 'timeout' })), (seconds + 240) * 1000);

let endpoint = '';
browser.stderr.on('data', chunk => {
  const m = /DevTools listening on (ws:\/\/[^\s]+)/.exec(chunk.toString());
  if (m && !endpoint) { endpoint = m[1]; attach(); }
});

async function attach() {
  const port = new URL(endpoint).port;
  let page = null;
  while (!page) {
    const list = await (await fetch(`http://127.0.0.1:${port}/json/list`)).json();
    page = list.find(t => t.type === 'page');
    if (!page) await new Promise(r => setTimeout(r, 100));
  }
  const ws = new WebSocket(page.webSocketDebuggerUrl);
  let id = 0;
  const waiting = new Map();
  ws.onmessage = e => { const m = JSON.parse(e.data); if (waiting.has(m.id)) { waiting.get(m.id)(m); waiting.delete(m.id); } };
  const evaluate = expression => new Promise(r => {
    waiting.set(++id, m => r(m.result && m.result.result ? m.result.result.value : undefined));
    ws.send(JSON.stringify({ id, method: 'Runtime.evaluate', params: { expression, returnByValue: true } }));
  });
  ws.onopen = async () => {
    for (;;) {
      const title = await evaluate('document.title');
      if (title && title.startsWith('RESY_TEST')) {
        const out = JSON.parse(await evaluate("document.getElementById('resy-output').textContent"));
        out.wall_seconds_until_done = (Date.now() - started) / 1000;
        finish(title === 'RESY_TEST_DONE' ? 0 : 1, JSON.stringify(out));
        return;
      }
      await new Promise(r => setTimeout(r, 200));
    }
  };
}
