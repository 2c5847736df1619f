// The checks of player_in_chromium.py, in Chromium: node player_checks.cjs NODE-FOLDER EXPECTED.json
'use strict';
const fs = require('fs');
const {launch, check, finish, seekTo, marked} = require('./chromium.cjs');

const [folder, expectedPath] = process.argv.slice(2);
const expected = JSON.parse(fs.readFileSync(expectedPath, 'utf8'));
const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);

// A click somewhere, and the time the video seeked to because of it: where the seek went
// (read as it starts: the video plays on from there once it is done), once it is done.
async function seekedBy(page, click) {
  await page.evaluate(() => {
    const video = document.getElementById('player');
    video.pause();
    window.seekingTo = null;
    window.seeked = false;
    video.addEventListener('seeking', () => { window.seekingTo = video.currentTime; }, {once: true});
    video.addEventListener('seeked', () => { window.seeked = true; }, {once: true});
  });
  await click();
  await page.waitForFunction(() => window.seeked, {timeout: 5000});
  return page.evaluate(() => window.seekingTo);
}

async function video(page) {
  await page.goto(expected.page);
  await page.waitForSelector('body[data-ready="true"]', {timeout: 10000});
  await page.waitForFunction(() => document.getElementById('player').readyState >= 1, {timeout: 10000});
  const player = await page.evaluate(() => {
    const v = document.getElementById('player');
    return {src: v.getAttribute('src'), duration: v.duration};
  });
  check(player.src === expected.video_src, `the player plays ${player.src}, not ${expected.video_src}`);
  check(Math.abs(player.duration - 10) < 0.5, `the video lasts ${player.duration} s, not 10`);

  for (const unit of expected.units) {
    const at = await seekedBy(page, () => page.click('#' + unit.id));
    check(Math.abs(at - unit.start) < 0.1, `a click on ${unit.id} seeked to ${at}, not ${unit.start}`);
    const now = await marked(page);
    check(now.current.includes(unit.id), `after a click on ${unit.id} the current units are ${now.current}`);
  }
  const last = expected.units[expected.units.length - 1], second = expected.units[1];
  let at = await seekedBy(page, () => page.click(`#step-${last.id} b`));
  check(Math.abs(at - last.start) < 0.1, `a click on the row of ${last.id} seeked to ${at}, not ${last.start}`);
  const before = page.url();
  at = await seekedBy(page, () => page.click(`a[data-unit="${second.id}"]`));
  check(Math.abs(at - second.start) < 0.1, `a click on the link of ${second.id} seeked to ${at}, not ${second.start}`);
  check(page.url() === before, `a click on the link of ${second.id} left the page for ${page.url()}`);

  for (const moment of expected.times) {
    await seekTo(page, moment.t);
    const now = await marked(page);
    check(same(now.current, moment.current), `at ${moment.t} s the current units are [${now.current}], not [${moment.current}]`);
    check(same(now.lines, moment.lines), `at ${moment.t} s the YAML lines highlighted are [${now.lines}], not [${moment.lines}]`);
  }
  // Visible: the current motion's box drawn thick and blue, its lines' background blue.
  await seekTo(page, expected.screenshot_time);
  const look = await page.evaluate(() => {
    const box = document.querySelector('g.node[aria-current="true"] > polygon');
    const line = document.querySelector('#yaml > li.current');
    return {stroke: box && getComputedStyle(box).stroke, width: box && getComputedStyle(box).strokeWidth,
            background: line && getComputedStyle(line).backgroundColor};
  });
  check(look.stroke === 'rgb(26, 86, 219)' && look.width === '6px', `the current motion is drawn ${JSON.stringify(look)}`);
  check(look.background === 'rgb(219, 234, 254)', `the current YAML lines have the background ${look.background}`);

  const goal = await page.evaluate(() => [...document.querySelectorAll('g.node[data-goal="true"]')].map(g => ({
    label: g.getAttribute('aria-label'), fill: g.querySelector('ellipse').getAttribute('fill')})));
  check(same(goal, [{label: 'goal object ' + expected.goal, fill: '#ffd54f'}]), `the goal nodes are ${JSON.stringify(goal)}`);
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({path: expected.screenshot});
}

async function youtube(page) {
  // No network: YouTube's player cannot load, and the page works without it.
  await page.goto(expected.youtube_page);
  await page.waitForSelector('body[data-ready="true"]', {timeout: 10000});
  const state = await page.evaluate(() => ({
    box: document.getElementById('youtube-player') && document.getElementById('youtube-player').dataset.youtubeId,
    links: [...document.querySelectorAll('a[data-unit]')].map(a => a.href),
    scripts: [...document.querySelectorAll('script[src]')].map(s => s.src),
    motions: document.querySelectorAll('g.node[data-kind="motion"]').length,
  }));
  check(state.box === 'dQw4w9WgXcQ' || state.box === undefined, `the YouTube player's box is for ${state.box}`);
  check(same(state.links, ['https://www.youtube.com/watch?v=dQw4w9WgXcQ&t=1']), `the YouTube links are ${state.links}`);
  check(same(state.scripts, ['https://www.youtube.com/iframe_api']), `the page loads the scripts ${state.scripts}`);
  check(state.motions === 1, `${state.motions} motions drawn`);
  await page.click('#u0');  // with no player, shows the unit and stays on the page
  const shown = await page.$eval('#details h2', h => h.textContent);
  check(shown.startsWith('crack'), `a click on the motion shows ${shown}`);
}

(async () => {
  const {browser, close} = await launch(folder);
  try {
    const page = await browser.newPage();
    await page.setViewport({width: 1400, height: 900});
    const errors = [];
    page.on('pageerror', error => errors.push(error.message));
    await video(page);
    await youtube(page);
    check(errors.length === 0, `the page's script threw: ${errors}`);
  } finally {
    await close();
  }
  finish();
})().catch(error => {
  console.log('FAIL', error.stack);
  process.exit(1);
});
