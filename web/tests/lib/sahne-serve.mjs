// The real render server for the tests of "render on the server": `sahne serve` (SAHNE_BIN) on
// 127.0.0.1 at a free port, ready once GET /healthz answers. It serves the web app built into
// it when it was compiled, so it is first checked to serve today's web/ (else: rebuild the CLI).
import { spawn } from 'node:child_process';
import { readFileSync, readdirSync } from 'node:fs';
import { join, relative } from 'node:path';
import { SAHNE_BIN, WEB, requireCli } from './helpers.mjs';

const READY_MS = 30_000;

/** Starts `sahne serve --addr 127.0.0.1:0 --threads 2 ...args`; resolves with { url, close() }. */
export async function sahneServe(args = []) {
  requireCli();
  const child = spawn(SAHNE_BIN, ['serve', '--addr', '127.0.0.1:0', '--threads', '2', ...args],
    { stdio: ['ignore', 'pipe', 'pipe'] });
  const exited = new Promise((ok) => child.once('exit', ok));
  const close = async () => {
    if (child.exitCode === null && child.signalCode === null) child.kill('SIGTERM');
    const timer = setTimeout(() => child.kill('SIGKILL'), 10_000);
    await exited;
    clearTimeout(timer);
  };
  try {
    const url = await announced(child);
    await healthy(url);
    await sameWebApp(url);
    return { url, close };
  } catch (e) {
    await close();
    throw e;
  }
}

/** The URL of the line `Sahne is serving on http://ADDR/` (the port it was given). */
function announced(child) {
  let out = '', err = '';
  return new Promise((ok, fail) => {
    const timer = setTimeout(() => fail(new Error(`sahne serve did not start in ${READY_MS} ms: ${err}`)), READY_MS);
    child.stdout.on('data', (d) => {
      out += d;
      const m = /Sahne is serving on (http:\/\/\S+\/)/.exec(out);
      if (m) { clearTimeout(timer); ok(m[1]); }
    });
    child.stderr.on('data', (d) => { err += d; });
    child.once('exit', (code) => { clearTimeout(timer); fail(new Error(`sahne serve exited (${code}): ${err}`)); });
  });
}

async function healthy(url) {
  const until = Date.now() + READY_MS;
  for (;;) {
    try {
      const r = await fetch(`${url}healthz`);
      if (r.ok && (await r.text()) === 'ok') return;
    } catch {
      // not answering yet
    }
    if (Date.now() > until) throw new Error(`${url}healthz did not answer ok`);
    await new Promise((r) => setTimeout(r, 50));
  }
}

let checked = null; // once per run: every server comes from the same binary

/** Fails unless the server's copy of the page (html, css, js, pkg) is the one in web/. */
function sameWebApp(url) {
  checked ??= (async () => {
    const files = ['index.html', ...['css', 'js', 'pkg'].flatMap((d) => walk(join(WEB, d)))];
    const stale = [];
    for (const f of files) {
      const r = await fetch(url + f);
      const served = r.ok ? Buffer.from(await r.arrayBuffer()) : null;
      if (!served || !served.equals(readFileSync(join(WEB, f)))) stale.push(f);
    }
    if (stale.length) {
      throw new Error(`${SAHNE_BIN} serves an older web/ (${stale.slice(0, 3).join(', ')}…): the server embeds `
        + 'web/ when it is compiled, so run `cargo build -p sahne-cli` after changing web/');
    }
  })();
  return checked;
}

function walk(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    return e.isDirectory() ? walk(p) : [relative(WEB, p).split('\\').join('/')];
  });
}
