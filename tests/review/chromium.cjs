// Chromium, driven over the DevTools protocol by puppeteer-core (from the folder npm
// installed it into: tests/review/browser.py), with a profile of its own and nothing that
// reaches the network by itself.
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');

async function launch(folder) {
  const puppeteer = require(path.join(folder, 'node_modules', 'puppeteer-core'));
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'foon-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    userDataDir: profile,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  return {
    browser,
    close: async () => {
      await browser.close();
      fs.rmSync(profile, {recursive: true, force: true});
    },
  };
}

// The checks of a script: each failure said, and the exit code 1 if any.
const failures = [];
function check(ok, what) {
  if (!ok) failures.push(what);
  return ok;
}
function finish() {
  for (const failure of failures) console.log('FAIL', failure);
  process.exit(failures.length ? 1 : 0);
}

// Seeks the page's <video> to t, paused, and waits until the page has seen it (its own
// 'seeked' listener runs first, then a frame is drawn).
function seekTo(page, t) {
  return page.evaluate(t => new Promise(resolve => {
    const video = document.getElementById('player');
    video.pause();
    video.addEventListener('seeked', () => requestAnimationFrame(() => resolve()), {once: true});
    video.currentTime = t;
  }), t);
}

// What the page marks as now: the motion nodes with aria-current, and the YAML lines.
function marked(page) {
  return page.evaluate(() => ({
    current: [...document.querySelectorAll('g.node[aria-current="true"]')].map(g => g.id),
    lines: [...document.querySelectorAll('#yaml > li.current')].map(li => Number(li.id.slice(5))),
  }));
}

module.exports = {launch, check, finish, seekTo, marked};
