#include "foon/present/detail/review_page_assets.h"

namespace foon::annotate::detail {

// The page: the drawing, steps and problems on the left; on the right, kept in view, the
// player, the annotation's YAML (the unit the video is in highlighted) and the details of
// the node chosen.
const char* const review_page_style = R"(
body{font:15px/1.45 system-ui,sans-serif;margin:0;display:grid;grid-template-columns:minmax(0,1fr) minmax(22rem,36%);min-height:100vh}
main{padding:1rem 1.5rem;min-width:0}
aside{border-left:1px solid #ccc;background:#fafafa;position:sticky;top:0;height:100vh;box-sizing:border-box;display:flex;flex-direction:column;min-width:0}
h1{font-size:1.3rem;margin:.2rem 0}figure{margin:0;border:1px solid #eee}figure svg{display:block;max-width:100%;height:auto;margin:0 auto}
figure.old{opacity:.55;filter:grayscale(.7);border:2px dashed #92400e}.stale{background:#fef3c7;border:1px solid #d97706;padding:.4rem .8rem}
.legend span{display:inline-block;padding:0 .4rem;margin:.1rem .2rem .1rem 0;border:1px solid #555}
g.node{cursor:pointer}g.node:focus{outline:none}g.node:focus>ellipse,g.node:focus>polygon{stroke:#1a56db;stroke-width:4}
g.node.has-problem>ellipse,g.node.has-problem>polygon{stroke:#d97706;stroke-width:3;stroke-dasharray:5 3}
g.node.current>polygon{stroke:#1a56db;stroke-width:6;stroke-dasharray:none}
.problems li.error{color:#b91c1c}.problems li.warning{color:#92400e}button.link{background:none;border:0;color:#1a56db;text-decoration:underline;cursor:pointer;font:inherit;padding:0}
ol.steps li{margin:.2rem 0}ol.steps li[data-unit]{cursor:pointer}ol.steps li.current{background:#dbeafe;outline:2px solid #1a56db}.assumed{color:#666;font-style:italic}
#player-box video{display:block;width:100%;max-height:45vh;background:#000}#player-box iframe{display:block;width:100%;aspect-ratio:16/9;border:0}
#youtube-player{padding:.5rem 1rem}
#yaml-box{flex:1 1 0;overflow:auto;position:relative;border-top:1px solid #ccc;min-height:6rem}
#yaml-box h2{font-size:.85rem;margin:0;padding:.3rem .8rem;color:#555;position:sticky;top:0;background:#fafafa;z-index:1;overflow-wrap:anywhere}
ol.yaml{margin:0;padding:0 .5rem 0 3.4rem;font:12px/1.5 ui-monospace,monospace}ol.yaml li{white-space:pre-wrap;overflow-wrap:anywhere}ol.yaml li::marker{color:#999}
ol.yaml li.current{background:#dbeafe;box-shadow:-3.4rem 0 0 #dbeafe,inset 3px 0 #1a56db}ol.yaml li.has-problem>code{text-decoration:underline wavy #d97706}
.line-problem{font:12px/1.4 system-ui,sans-serif;padding:0 .4rem;white-space:normal}.line-problem.error{color:#b91c1c;background:#fee2e2}.line-problem.warning{color:#92400e;background:#fef3c7}
#details{flex:0 1 auto;max-height:24vh;overflow:auto;border-top:1px solid #ccc;padding:.3rem 1rem}#details h2{font-size:1.05rem;margin:.3rem 0}#details h3{font-size:.95rem;margin:.4rem 0 .1rem}
)";

// Everything from the annotation reaches the page as JSON (the data island) or as escaped
// text, and goes into the DOM as text (textContent, setAttribute), never as HTML.
const char* const review_page_script = R"(
'use strict';
(() => {
const $ = id => document.getElementById(id);
let data, units, objects, selected = null, player = null, current = '';
const name = id => id.startsWith('u') ? units[id].motion + ' (' + units[id].time + ')' : objects[id].label;
function item(list, text, id) {
  const li = document.createElement('li');
  if (id) { const b = document.createElement('button'); b.className = 'link'; b.textContent = text; b.onclick = () => show(id, true); li.append(b); }
  else li.textContent = text;
  list.append(li);
}
function section(details, title, ids) {
  const h = document.createElement('h3'); h.textContent = title; details.append(h);
  const ul = document.createElement('ul'); ids.forEach(id => item(ul, name(id), id)); if (!ids.length) item(ul, 'none'); details.append(ul);
}

// The player: a <video> of the page, or YouTube's, once its script (the page's one
// script from elsewhere) has loaded; without a network the links to YouTube stay.
function html5Player(video) {
  for (const event of ['timeupdate', 'seeking', 'seeked', 'loadedmetadata']) video.addEventListener(event, () => markCurrent());
  return {ready: () => true, now: () => video.currentTime,
          seek(t) { video.currentTime = t; const played = video.play(); if (played) played.catch(() => {}); }};
}
let polling = null;
function youtubePlayer(box) {
  let yt = null, ready = false;
  const create = () => {
    yt = new YT.Player(box, {videoId: box.dataset.youtubeId, width: '100%', playerVars: {playsinline: 1, rel: 0},
                             events: {onReady: () => { ready = true; polling = polling || setInterval(() => markCurrent(), 250); }}});
  };
  // (A live page whose source became a YouTube page later finds the API loaded already.)
  if (window.YT && window.YT.Player) create();
  else {
    window.onYouTubeIframeAPIReady = create;
    if (!document.getElementById('youtube-api')) {
      const api = document.createElement('script');
      api.id = 'youtube-api'; api.src = 'https://www.youtube.com/iframe_api'; api.async = true; document.head.append(api);
    }
  }
  return {ready: () => ready, now: () => yt.getCurrentTime(), seek(t) { yt.seekTo(t, true); yt.playVideo(); }};
}
function setUpPlayer() {
  const video = $('player'), box = $('youtube-player');
  player = video ? html5Player(video) : box ? youtubePlayer(box) : null;
}
// Plays a unit from its start: whether the player could (else a link is followed).
function play(id) {
  const u = units[id];
  if (!u || u.start === undefined || !player || !player.ready()) return false;
  player.seek(u.start); markCurrent(u.start);
  return true;
}

// The units the video is in: from each start to its end, or to the next start when the
// end is not given.
function unitsAt(t) {
  const timed = data.units.filter(u => u.start !== undefined).sort((a, b) => a.start - b.start);
  return timed.filter((u, i) => {
    let until = u.end;
    if (until === undefined) until = timed.slice(i + 1).map(v => v.start).find(s => s > u.start) ?? Infinity;
    return u.start <= t && t < until;
  }).map(u => u.id);
}
function markCurrent(at) {
  if (!player || !data) return;
  const t = at !== undefined ? at : player.ready() ? player.now() : NaN;
  if (typeof t !== 'number' || Number.isNaN(t)) return;
  const now = unitsAt(t);
  if (now.join() === current) return;
  current = now.join();
  for (const g of document.querySelectorAll('svg g.node[data-kind="motion"]')) {
    const on = now.includes(g.id);
    if (on) g.setAttribute('aria-current', 'true'); else g.removeAttribute('aria-current');
    g.classList.toggle('current', on);
  }
  for (const li of document.querySelectorAll('#steps li')) li.classList.toggle('current', now.includes(li.dataset.unit));
  const lines = new Set();
  for (const id of now) for (let n = units[id].lines[0]; n <= units[id].lines[1]; n++) lines.add(n);
  for (const li of document.querySelectorAll('#yaml > li')) li.classList.toggle('current', lines.has(Number(li.id.slice(5))));
  // The unit's first line brought into the YAML's view; the page itself does not move.
  const first = now.length && $('yaml-' + units[now[0]].lines[0]), box = $('yaml-box');
  if (first && box && (first.offsetTop < box.scrollTop + 30 || first.offsetTop > box.scrollTop + box.clientHeight - 40)) {
    box.scrollTop = Math.max(0, first.offsetTop - 40);
  }
}

function show(id, focus) {
  selected = id;
  const details = $('details');
  details.replaceChildren();
  const h = document.createElement('h2'); h.textContent = name(id); details.append(h);
  if (id.startsWith('u')) {
    const u = units[id];
    const p = document.createElement('p');
    if (u.link) { const a = document.createElement('a'); a.href = u.link; a.textContent = 'watch from ' + u.time; a.onclick = e => { if (play(id)) e.preventDefault(); }; p.append(a); }
    else { p.textContent = u.time; p.className = 'assumed'; }
    details.append(p); section(details, 'inputs', u.inputs); section(details, 'outputs', u.outputs);
  } else {
    const o = objects[id];
    if (o.goal) { const p = document.createElement('p'); p.textContent = 'the goal of the video'; details.append(p); }
    section(details, 'states', []); details.lastChild.replaceChildren(); o.states.forEach(s => item(details.lastChild, s)); if (!o.states.length) item(details.lastChild, 'none');
    section(details, 'made by', o.made_by); section(details, 'used by', o.used_by);
  }
  const line = document.createElement('p'); line.textContent = 'YAML line ' + (id.startsWith('u') ? units[id] : objects[id]).line; details.append(line);
  const mine = data.problems.filter(p => p.target === id);
  if (mine.length) { const h3 = document.createElement('h3'); h3.textContent = 'problems'; details.append(h3); const ul = document.createElement('ul'); mine.forEach(p => item(ul, 'line ' + p.line + ': ' + p.message)); details.append(ul); }
  const node = $(id); if (focus && node) node.focus();
}

// What the page's data says, put on its drawing and steps: run when the page opens and
// again when a live page has replaced them.
function setUp() {
  data = JSON.parse($('review-data').textContent);
  units = Object.fromEntries(data.units.map(u => [u.id, u]));
  objects = Object.fromEntries(data.objects.map(o => [o.id, o]));
  for (const g of document.querySelectorAll('svg g.node')) {
    const id = g.id, known = units[id] || objects[id];
    if (!known) continue;
    const motion = id.startsWith('u');
    g.setAttribute('tabindex', '0'); g.setAttribute('role', 'button');
    g.setAttribute('aria-label', (motion ? 'motion ' : objects[id].goal ? 'goal object ' : 'object ') + name(id));
    g.dataset.kind = motion ? 'motion' : 'object';
    if (!motion && objects[id].goal) g.dataset.goal = 'true';
    g.addEventListener('click', () => { show(id, false); if (motion) play(id); });
    g.addEventListener('focus', () => show(id, false));
    g.addEventListener('keydown', e => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); show(id, false); if (motion) play(id); } });
  }
  for (const p of data.problems) {
    const node = p.target && $(p.target);
    if (node) { node.classList.add('has-problem'); node.dataset.problems = (Number(node.dataset.problems || 0) + 1).toString(); }
  }
  for (const li of document.querySelectorAll('#steps li[data-unit]')) {
    li.addEventListener('click', e => { show(li.dataset.unit, false); if (play(li.dataset.unit)) e.preventDefault(); });
  }
  current = '';
  markCurrent();
  if (selected && (units[selected] || objects[selected])) show(selected, false);
}

// A live page (foon-annotate --serve): when the file's version changes, the page is fetched
// again and its parts replaced in place; the player, and where the page and the YAML are
// scrolled to, stay.
function update(fresh) {
  const y = window.scrollY, box = $('yaml-box'), yamlScroll = box ? box.scrollTop : 0;
  for (const id of ['content', 'yaml-box', 'review-data']) {
    const mine = $(id), theirs = fresh.getElementById(id);
    if (mine && theirs) mine.replaceWith(document.importNode(theirs, true));
  }
  const mineBox = $('player-box'), theirBox = fresh.getElementById('player-box');
  if (mineBox && theirBox && mineBox.dataset.src !== theirBox.dataset.src) { mineBox.replaceWith(document.importNode(theirBox, true)); setUpPlayer(); }
  document.title = fresh.title;
  setUp();
  if ($('yaml-box')) $('yaml-box').scrollTop = yamlScroll;
  window.scrollTo(window.scrollX, y);
  document.body.dataset.updates = (Number(document.body.dataset.updates || 0) + 1).toString();
}
function watch(url) {
  let version = document.body.dataset.version;
  const poll = async () => {
    try {
      const answer = await fetch(url, {cache: 'no-store'});
      const now = (await answer.text()).trim();
      if (answer.ok && now !== version) {
        const page = await fetch(location.pathname, {cache: 'no-store'});
        if (page.ok) {
          const fresh = new DOMParser().parseFromString(await page.text(), 'text/html');
          version = fresh.body.dataset.version || now;
          update(fresh);
        }
      }
    } catch (e) {
      // The server stopped: the page stays as it was last.
    }
    setTimeout(poll, 300);
  };
  setTimeout(poll, 300);
}

setUpPlayer();
setUp();
if (document.body.dataset.live) watch(document.body.dataset.live);
document.body.dataset.ready = 'true';
document.body.dataset.readyMs = Math.round(performance.now()).toString();  // since the page was asked for
})();
)";

}  // namespace foon::annotate::detail
