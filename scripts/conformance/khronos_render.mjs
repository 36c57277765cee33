// Renders glTF models with the Khronos glTF Sample Renderer (@khronosgroup/gltf-viewer) in
// Debian's headless Chromium, driven by playwright-core. Loopback only: a static HTTP server on
// 127.0.0.1 serves the page, the viewer bundle, the model copies and the HDRs; every request the
// page makes to any other host is aborted and logged.
//
//   node khronos_render.mjs --jobs JOBS.json --results OUT.json
//   node khronos_render.mjs --probe   (checks that WebGL2 works and that a request to another
//                                      host is aborted and logged; exit 1 if not)
//
// JOBS.json: {"width": W, "height": H, "mode": "punctual"|"ibl", "toneMap": "NONE", "clear": [r,g,b],
//             "timeout_s": 60, "roots": {"models": DIR, "hdr": DIR},
//             "jobs": [{"name": N, "url": "/models/N/model.gltf", "camera": 0, "out": "/abs/x.png",
//                       "env": "/hdr/x.hdr"}]}
// OUT.json: {"webgl": {...}, "blocked": [urls], "results": {N: {"ok": bool, "error": str,
//            "seconds": s, "console_errors": [...]}}}
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const viewerDist = path.join(here, 'node_modules', '@khronosgroup', 'gltf-viewer', 'dist');
const CHROMIUM = process.env.CONFORMANCE_CHROMIUM || '/usr/bin/chromium';

function arg(name, fallback = undefined) {
    const i = process.argv.indexOf(name);
    return i >= 0 ? process.argv[i + 1] : fallback;
}

const MIME = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript',
    '.wasm': 'application/wasm', '.json': 'application/json', '.gltf': 'model/gltf+json',
    '.glb': 'model/gltf-binary', '.bin': 'application/octet-stream', '.png': 'image/png',
    '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.webp': 'image/webp', '.hdr': 'application/octet-stream',
    '.ktx2': 'image/ktx2' };

// The viewer bundle as served: `patch` maps a source snippet to its replacement (each must occur
// exactly once). Used to size the IBL prefiltering for a CPU rasteriser (see conformance.py).
function patchedViewer(patch) {
    let src = fs.readFileSync(path.join(viewerDist, 'gltf-viewer.module.js'), 'utf8');
    for (const [from, to] of Object.entries(patch || {})) {
        const n = src.split(from).length - 1;
        if (n !== 1) throw new Error(`viewer patch: '${from}' occurs ${n} times in the bundle`);
        src = src.replace(from, to);
    }
    return src;
}

function startServer(roots, viewerSource) {
    // roots: URL prefix -> folder. Paths are resolved inside their root only.
    const server = http.createServer((req, res) => {
        const url = new URL(req.url, 'http://127.0.0.1');
        let pathname = decodeURIComponent(url.pathname);
        if (pathname === '/' || pathname === '/index.html') pathname = '/page/page.html';
        if (pathname === '/viewer/gltf-viewer.module.js') {
            res.writeHead(200, { 'Content-Type': 'text/javascript' });
            res.end(viewerSource);
            return;
        }
        for (const [prefix, dir] of Object.entries(roots)) {
            if (!pathname.startsWith(`/${prefix}/`)) continue;
            const rel = pathname.slice(prefix.length + 2);
            const file = path.resolve(dir, rel);
            if (!file.startsWith(path.resolve(dir) + path.sep)) break;
            fs.readFile(file, (err, data) => {
                if (err) {
                    res.writeHead(404);
                    res.end('not found');
                    return;
                }
                res.writeHead(200, { 'Content-Type': MIME[path.extname(file).toLowerCase()] || 'application/octet-stream' });
                res.end(data);
            });
            return;
        }
        res.writeHead(404);
        res.end('not found');
    });
    return new Promise(resolve => server.listen(0, '127.0.0.1', () => resolve(server)));
}

function isLoopback(u) {
    try {
        const url = new URL(u);
        if (url.protocol === 'data:' || url.protocol === 'blob:') return true;
        return url.hostname === '127.0.0.1' || url.hostname === 'localhost' || url.hostname === '[::1]';
    } catch {
        return u.startsWith('data:') || u.startsWith('blob:');
    }
}

function withTimeout(promise, seconds, what) {
    let timer;
    return Promise.race([
        promise.finally(() => clearTimeout(timer)),
        new Promise((_, reject) => { timer = setTimeout(() => reject(new Error(`${what}: timed out after ${seconds} s`)), seconds * 1000); }),
    ]);
}

async function main() {
    const probe = process.argv.includes('--probe');
    const spec = probe ? { width: 64, height: 64, roots: {}, jobs: [] } : JSON.parse(fs.readFileSync(arg('--jobs'), 'utf8'));
    const roots = { page: here, viewer: viewerDist, ...(spec.roots || {}) };
    const server = await startServer(roots, patchedViewer(spec.viewerPatch));
    const base = `http://127.0.0.1:${server.address().port}`;
    const blocked = [];
    const browser = await chromium.launch({
        executablePath: CHROMIUM,
        headless: true,
        // WebGL2 without a GPU: ANGLE on SwiftShader (CPU). No network besides loopback.
        args: ['--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
            '--ignore-gpu-blocklist', '--disable-gpu-sandbox', '--no-first-run', '--disable-extensions',
            '--disable-background-networking', '--disable-component-update', '--disable-sync',
            '--disable-default-apps', '--metrics-recording-only', '--disable-domain-reliability'],
    });
    const out = { webgl: null, blocked, results: {} };
    const context = await browser.newContext({ serviceWorkers: 'block' });
    await context.route('**/*', route => {
        const u = route.request().url();
        if (isLoopback(u)) return route.continue();
        blocked.push(u);
        console.error(`conformance: blocked non-loopback request ${u}`);
        return route.abort('blockedbyclient');
    });
    try {
        {
            const page = await context.newPage();
            await page.goto(`${base}/`);
            await page.waitForFunction(() => window.viewerReady === true, null, { timeout: 30000 });
            out.webgl = await page.evaluate(() => window.probeWebGL2());
            if (probe) {
                // The network guard: a request to another host must fail and be logged.
                out.external_fetch = await page.evaluate(() => fetch('http://example.com/probe')
                    .then(() => 'loaded', () => 'failed'));
            }
            await page.close();
        }
        if (probe) {
            console.log(JSON.stringify({ webgl: out.webgl, external_fetch: out.external_fetch, blocked }));
            if (!out.webgl.ok || out.external_fetch !== 'failed' || blocked.length === 0) process.exitCode = 1;
            return;
        }
        for (const job of spec.jobs) {
            const t0 = Date.now();
            const consoleErrors = [];
            const page = await context.newPage();
            page.on('console', m => { if (m.type() === 'error') consoleErrors.push(m.text().slice(0, 300)); });
            page.on('pageerror', e => consoleErrors.push(String(e).slice(0, 300)));
            let r;
            try {
                await withTimeout((async () => {
                    await page.goto(`${base}/`);
                    await page.waitForFunction(() => window.viewerReady === true, null, { timeout: 30000 });
                    const res = await page.evaluate(o => window.renderModel(o), {
                        url: job.url, camera: job.camera, width: spec.width, height: spec.height,
                        mode: spec.mode, env: job.env, envRotation: spec.envRotation ?? 90.0,
                        clear: spec.clear, frames: spec.frames ?? 2, toneMap: spec.toneMap,
                    });
                    const png = Buffer.from(res.png.split(',')[1], 'base64');
                    fs.writeFileSync(job.out, png);
                    r = { ok: true, glError: res.glError, gltf_s: res.gltfSeconds, env_s: res.envSeconds,
                          render_s: res.renderSeconds };
                })(), spec.timeout_s ?? 90, job.name);
            } catch (e) {
                r = { ok: false, error: String(e.message || e).split('\n')[0].slice(0, 300) };
            }
            r.seconds = (Date.now() - t0) / 1000;
            r.console_errors = consoleErrors.slice(0, 10);
            out.results[job.name] = r;
            console.error(`khronos: ${job.name}: ${r.ok ? 'ok' : 'FAILED ' + r.error} (${r.seconds.toFixed(1)} s)`);
            await withTimeout(page.close(), 20, 'close').catch(() => {});
        }
    } finally {
        if (arg('--results')) fs.writeFileSync(arg('--results'), JSON.stringify(out, null, 1));
        await browser.close().catch(() => {});
        server.close();
    }
}

main().catch(e => { console.error(e); process.exit(1); });
