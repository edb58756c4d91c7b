// The side panel: items (visibility), colour mode and palette with legend, point size and
// budget, fit, picks, status.
import { cssGradient } from './palette.js';

const $ = (id) => document.getElementById(id);
const LABELS = { height: 'height', intensity: 'intensity', width: 'beam width', scan_id: 'scan id', rgb: 'file colours' };

export class Panel {
  constructor(api, style, onStyle, onFit) {
    this.style = style;
    $('mode').addEventListener('change', (e) => { style.mode = e.target.value; onStyle(); });
    $('palette').addEventListener('change', (e) => { style.palette = e.target.value; onStyle(); });
    $('size').value = style.pointSize;
    $('size-value').textContent = style.pointSize;
    $('size').addEventListener('input', (e) => { style.pointSize = Number(e.target.value); $('size-value').textContent = e.target.value; onStyle(); });
    $('budget').value = String(style.budget);
    $('budget').addEventListener('change', (e) => { style.budget = Number(e.target.value); onStyle(); });
    $('fit').addEventListener('click', onFit);
    const canvas = document.querySelector('#view');
    let down = null;
    canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
    canvas.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 3) return;
      const r = canvas.getBoundingClientRect();
      api.pick(e.clientX - r.left, e.clientY - r.top);
    });
  }

  items(summaries, objects, onChange) {
    const list = $('items');
    list.textContent = '';
    summaries.forEach((s, i) => {
      const label = document.createElement('label');
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.checked = true;
      box.addEventListener('change', () => { objects[i].visible = box.checked; onChange(); });
      label.append(box, ` ${s.name} — ${s.kind}, ${s.count.toLocaleString('en')}`);
      label.title = `${s.name}: ${s.kind}, ${s.count} (bounds ${s.bounds.min.map((v) => v.toFixed(1)).join(' ')} … ${s.bounds.max.map((v) => v.toFixed(1)).join(' ')} mm)`;
      list.append(label);
    });
  }

  modes(names) {
    const select = $('mode');
    select.textContent = '';
    for (const name of names) {
      const o = document.createElement('option');
      o.value = name;
      o.textContent = LABELS[name] ?? name;
      select.append(o);
    }
    select.value = this.style.mode;
  }

  legend(mode, palette, r) {
    const rgb = mode === 'rgb';
    $('legend-title').textContent = rgb ? 'colours from the file' : `${LABELS[mode] ?? mode} (${r.unit})`;
    $('legend-bar').style.background = rgb ? 'none' : cssGradient(palette);
    const digits = Math.abs(r.hi - r.lo) < 10 ? 2 : 1;
    $('legend-min').textContent = rgb ? '' : r.lo.toFixed(digits);
    $('legend-max').textContent = rgb ? '' : r.hi.toFixed(digits);
    $('mode').value = mode;
    $('palette').value = palette;
  }

  picked(picks, latest) {
    if (!latest) { $('pick').textContent = 'no point there'; return; }
    const f = (p) => p.position.map((v) => v.toFixed(3)).join('  ');
    const attrs = Object.entries(latest.attributes).map(([k, v]) => `${k}: ${v}`).join('\n');
    let text = `${latest.item}\n${f(latest)} mm${attrs ? `\n${attrs}` : ''}`;
    if (picks.length === 2) {
      const [a, b] = picks;
      const d = Math.hypot(...a.position.map((v, k) => v - b.position[k]));
      text += `\n\ndistance to the previous pick:\n${d.toFixed(3)} mm`;
    }
    $('pick').textContent = text;
  }

  status(stats, clouds) {
    const errors = clouds.map((c) => c.error).filter(Boolean);
    $('status').textContent = `points shown ${stats.points_shown.toLocaleString('en')}\nnodes loaded ${stats.nodes_loaded}\n`
      + `MB loaded ${(stats.bytes_loaded / 1e6).toFixed(1)}${errors.length ? `\n${errors.join('\n')}` : ''}`;
  }

  error(message) {
    $('error').textContent = message;
  }
}
