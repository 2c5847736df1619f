// The checks of serve_in_chromium.py in Chromium: node serve_checks.cjs NODE-FOLDER EXPECTED.json
'use strict';
const fs = require('fs');
const {launch, check, finish, seekTo} = require('./chromium.cjs');

const [folder, expectedPath] = process.argv.slice(2);
const expected = JSON.parse(fs.readFileSync(expectedPath, 'utf8'));

(async () => {
  const {browser, close} = await launch(folder);
  try {
    const page = await browser.newPage();
    // A small window, so that the page scrolls.
    await page.setViewport({width: 900, height: 500});
    const errors = [];
    page.on('pageerror', error => errors.push(error.message));
    await page.goto(expected.page);
    await page.waitForSelector('body[data-ready="true"]', {timeout: 10000});
    await page.waitForFunction(() => document.getElementById('player').readyState >= 1, {timeout: 10000});
    await seekTo(page, 4.5);
    await page.evaluate(() => { window.keptAcrossUpdates = 42; window.scrollTo(0, 200); });
    const scrolled = await page.evaluate(() => window.scrollY);
    check(scrolled > 0, 'the page does not scroll');

    fs.appendFileSync(expected.file, expected.new_unit);
    const began = Date.now();
    try {
      await page.waitForSelector('g.node[data-kind="motion"][aria-label^="motion garnish"]', {timeout: 2000});
    } catch (error) {
      check(false, 'the appended unit did not appear within 2 s');
    }
    const after = await page.evaluate(() => ({
      kept: window.keptAcrossUpdates, time: document.getElementById('player').currentTime, y: window.scrollY,
      updates: document.body.dataset.updates, motions: document.querySelectorAll('g.node[data-kind="motion"]').length,
      current: [...document.querySelectorAll('g.node[aria-current="true"]')].map(g => g.id)}));
    check(after.kept === 42, 'the page was reloaded: a property of its window is gone');
    check(Math.abs(after.time - 4.5) < 0.01, `the player is at ${after.time} s, not 4.5`);
    check(after.y === scrolled, `the page is scrolled to ${after.y}, not ${scrolled}`);
    check(after.updates === '1', `the page updated ${after.updates} times, not once`);
    check(after.motions === 6, `${after.motions} motions after the save, not 6`);
    check(JSON.stringify(after.current) === '["u1"]', `the current units after the save are ${after.current}`);
    console.log(`the appended unit appeared after ${Date.now() - began} ms`);

    fs.appendFileSync(expected.file, expected.broken);
    try {
      await page.waitForSelector('#stale', {timeout: 2000});
    } catch (error) {
      check(false, 'the broken save is not shown within 2 s');
    }
    const stale = await page.evaluate(() => ({
      old: !!document.querySelector('figure#drawing.old'),
      motions: [...document.querySelectorAll('g.node[data-kind="motion"]')].map(g => g.getAttribute('aria-label')),
      errorLines: [...document.querySelectorAll('#yaml > li')].filter(li => li.querySelector('.line-problem.error'))
        .map(li => Number(li.id.slice(5))),
      kept: window.keptAcrossUpdates}));
    check(stale.old, 'the drawing is not marked old');
    check(stale.motions.length === 6 && stale.motions.some(label => label.startsWith('motion garnish')),
          `the old drawing has ${stale.motions}`);
    check(JSON.stringify(stale.errorLines) === JSON.stringify(expected.error_lines),
          `the problems are shown at lines ${stale.errorLines}, not ${expected.error_lines}`);
    check(stale.kept === 42, 'the page was reloaded by the broken save');

    const text = fs.readFileSync(expected.file, 'utf8');
    fs.writeFileSync(expected.file, text.slice(0, text.length - expected.broken.length));
    try {
      await page.waitForFunction(() => !document.getElementById('stale') && !document.querySelector('figure.old'),
                                 {timeout: 2000});
    } catch (error) {
      check(false, 'the mended file does not make the page current within 2 s');
    }
    check(errors.length === 0, `the page's script threw: ${errors}`);
  } finally {
    await close();
  }
  finish();
})().catch(error => {
  console.log('FAIL', error.stack);
  process.exit(1);
});
