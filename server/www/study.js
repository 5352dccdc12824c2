/* study.js - one study (/studies/ID), read from the study API of DESIGN.md "Studies": the
 * member counts, the member table (table.csv: member, job, status, each variable in SI, each
 * response), a scatter of any response against any variable, and each analysis: the V50 curve
 * (probit or logit) with the band its ci95 gives and the member outcomes, Sobol' indices as
 * bars with their intervals, and a histogram of each numeric response (statistics). */
'use strict';
(function () {
  const id = WT.idFromPath();
  const $ = s => document.getElementById(s);
  let charts = [], scatter = null, table = null, study = null, analysis = null;

  /* RFC 4180 CSV: rows of fields (quoted fields may hold commas, quotes and newlines). */
  function parseCsv(text) {
    const rows = [];
    let row = [], f = '', q = false;
    for (let i = 0; i < text.length; i++) {
      const c = text[i];
      if (q) {
        if (c === '"' && text[i + 1] === '"') { f += '"'; i++; } else if (c === '"') q = false; else f += c;
      } else if (c === '"') q = true;
      else if (c === ',') { row.push(f); f = ''; }
      else if (c === '\n' || c === '\r') {
        if (c === '\r' && text[i + 1] === '\n') i++;
        row.push(f); rows.push(row); row = []; f = '';
      } else f += c;
    }
    if (f !== '' || row.length) { row.push(f); rows.push(row); }
    return rows;
  }

  function columns(rows) {
    const head = rows[0] || [], body = rows.slice(1).filter(r => r.length === head.length);
    const cols = {};
    head.forEach((h, k) => {
      const raw = body.map(r => r[k]);
      const num = raw.map(x => (x === '' ? NaN : Number(x)));
      cols[h] = { raw, num, numeric: raw.length > 0 && num.filter(Number.isFinite).length >= raw.length / 2 };
    });
    return { head, body, cols };
  }

  const normalCdf = x => 0.5 * (1 + erf(x / Math.SQRT2));
  function erf(x) { /* Abramowitz and Stegun 7.1.26, |error| < 1.5e-7 */
    const s = Math.sign(x), a = Math.abs(x), t = 1 / (1 + 0.3275911 * a);
    const y = 1 - (((((1.061405429 * t - 1.453152027) * t) + 1.421413741) * t - 0.284496736) * t + 0.254829592) * t * Math.exp(-a * a);
    return s * y;
  }
  const pHit = (v, v50, sigma, link) => (link === 'logit' ? 1 / (1 + Math.exp(-(v - v50) / sigma)) : normalCdf((v - v50) / sigma));

  /* The variable of a v50 analysis: its own `variable` when it names one, else the impact velocity's
   * column, else the first numeric column after status (the first variable in table.csv's order). */
  function v50Variable(a) {
    if (a.variable && table.cols[a.variable]) return a.variable;
    const after = table.head.slice(table.head.indexOf('status') + 1);
    return after.find(h => /\/impact\/velocity$/.test(h)) || after.find(h => table.cols[h].numeric);
  }

  function v50Plot(box, a) {
    const variable = v50Variable(a);
    const col = table.cols[variable];
    const vs = col ? col.num : [];
    const out = table.cols[a.response] ? table.cols[a.response].raw : [];
    const hit = out.map(o => (a.perforated || ['perforated']).includes(o) ? 1 : 0);
    const [lo0, hi0] = WT.range(vs.concat([a.v50_mps - 3 * a.sigma_mps, a.v50_mps + 3 * a.sigma_mps]));
    const xs = [];
    for (let i = 0; i <= 100; i++) xs.push(lo0 + (hi0 - lo0) * i / 100);
    const ci = a.ci95 || [a.v50_mps, a.v50_mps];
    const series = [ /* the members first: data set 0 is what a test counts */
      { label: 'members', xs: vs, ys: hit, points: true, color: '#D55E00' },
      { label: 'band low (v50 ' + WT.show('velocity', ci[1]) + ')', xs, ys: xs.map(v => pHit(v, ci[1], a.sigma_mps, a.link)), color: 'rgba(0,114,178,0.35)' },
      { label: 'band high (v50 ' + WT.show('velocity', ci[0]) + ')', xs, ys: xs.map(v => pHit(v, ci[0], a.sigma_mps, a.link)), color: 'rgba(0,114,178,0.35)', fill: '-1' },
      { label: `P(${(a.perforated || ['perforated']).join('|')}), ${a.link || 'probit'}`, xs, ys: xs.map(v => pHit(v, a.v50_mps, a.sigma_mps, a.link)), color: '#0072B2' },
    ];
    const c = WTPlot.card(box, 'v50' + (box.querySelector('[id^=plot-v50]') ? '-' + a.link : ''), `V50 (${a.link || 'probit'}) = ${WT.show('velocity', a.v50_mps)} (95% ${WT.show('velocity', ci[0])} to ${WT.show('velocity', ci[1])}), n = ${a.n}`);
    return WTPlot.line(c, series, { x: [variable, 'velocity'], y: ['probability', 'none'] });
  }

  function sobolPlot(box, a) {
    const names = Object.keys(a.indices || {});
    const get = k => names.map(n => a.indices[n][k]);
    const c = WTPlot.card(box, 'sobol', `Sobol' indices of ${a.response || ''}`, 'whiskers: 95% intervals');
    return WTPlot.bars(c, names, [{ label: 'first order', values: get('first'), intervals: get('first_ci95') },
      { label: 'total', values: get('total'), intervals: get('total_ci95') }], 'index');
  }

  function analyses() {
    for (const c of charts) c.destroy();
    charts = [];
    const box = $('analyses');
    box.replaceChildren();
    for (const a of (analysis && analysis.analyses) || []) {
      if (a.error)
        box.append(WT.el('div', { class: 'card', 'data-kind': a.kind }, WT.el('h3', { text: a.kind + (a.response ? ' of ' + a.response : '') }),
          WT.el('p', { class: 'error analysis-error', text: `${a.error.code}: ${a.error.message}` })));
      else if (a.kind === 'v50' && a.fit === 'none') { /* separated outcomes: no fit, the bracket V50 lies in */
        const b = a.bracket_mps || [null, null], v = x => (x === null || x === undefined ? 'none' : WT.show('velocity', x));
        box.append(WT.el('div', { class: 'card', 'data-kind': 'v50' }, WT.el('h3', { text: `V50 (${a.link || 'probit'}): no fit (${a.separation})` }),
          WT.el('p', { text: `between ${v(b[0])} (highest not perforating) and ${v(b[1])} (lowest perforating), n = ${a.n}` }),
          WT.el('p', { class: 'muted', text: a.reason || '' })));
      } else if (a.kind === 'v50') charts.push(v50Plot(box, a));
      else if (a.kind === 'sobol') charts.push(sobolPlot(box, a));
      else if (a.kind === 'probability')
        box.append(WT.el('div', { class: 'card', 'data-kind': 'probability' }, WT.el('h3', { text: 'Probability' }),
          WT.el('p', { text: `p = ${WT.fmt(a.p)} (95% ${WT.fmt(a.ci95 && a.ci95[0])} to ${WT.fmt(a.ci95 && a.ci95[1])}), n = ${a.n}` })));
      else if (a.kind === 'statistics') {
        const rows = [WT.el('tr', {}, ...['response', 'mean', 'sd', 'min', 'max'].map(h => WT.el('th', { text: h })))];
        Object.entries(a.responses || {}).forEach(([path, s], k) => {
          rows.push(WT.el('tr', {}, WT.el('td', { text: path }), ...['mean', 'sd', 'min', 'max'].map(q => WT.el('td', { class: 'num', text: WT.fmt(s[q]) }))));
          const col = table.cols[path], card = () => WTPlot.card(box, 'hist-' + k, 'Histogram of ' + path);
          if (s.histogram && s.histogram.counts) charts.push(WTPlot.binned(card(), s.histogram.edges, s.histogram.counts, path));
          else if (col && col.numeric) charts.push(WTPlot.histogram(card(), col.num, path));
        });
        box.prepend(WT.el('div', { class: 'card', 'data-kind': 'statistics' }, WT.el('h3', { text: 'Statistics' }), WT.el('table', {}, ...rows)));
      }
    }
  }

  function memberTable() {
    const head = WT.el('tr', {}, ...table.head.map(h => WT.el('th', { text: h })));
    const jobCol = table.head.indexOf('job');
    const shown = table.body.slice(0, 1000); /* a large study's whole table is table.csv */
    const rows = shown.map(r => WT.el('tr', {}, ...r.map((v, k) => WT.el('td', { class: table.cols[table.head[k]].numeric ? 'num' : '' },
      k === jobCol && v ? WT.el('a', { href: '/jobs/' + v, text: '#' + v }) : WT.fmt(Number.isFinite(Number(v)) && v !== '' ? Number(v) : v, 6)))));
    $('members').replaceChildren(WT.el('thead', {}, head), WT.el('tbody', {}, ...rows));
    if (shown.length < table.body.length)
      $('members').after(WT.el('p', { class: 'muted', text: `the first ${shown.length} of ${table.body.length} members; table.csv holds them all` }));
  }

  function scatterPlot() {
    if (scatter) scatter.destroy();
    const x = table.cols[$('sx').value], y = table.cols[$('sy').value];
    if (!x || !y) return;
    scatter = WTPlot.line($('scatter'), [{ label: $('sy').value, xs: x.num, ys: y.num }],
      { x: [$('sx').value, null], y: [$('sy').value, null] }, { scatter: true });
  }

  /* x: the first numeric column after status (a variable, in table.csv's order), y: the last (a response). */
  function selectors() {
    const numeric = table.head.filter(h => table.cols[h].numeric && !['member', 'job'].includes(h));
    for (const [sel, pick] of [['sx', numeric[0]], ['sy', numeric[numeric.length - 1]]]) {
      $(sel).replaceChildren(...numeric.map(h => WT.el('option', { value: h, text: h })));
      if (pick) $(sel).value = pick;
      $(sel).addEventListener('change', scatterPlot);
    }
  }

  (async function () {
    $('title').textContent = 'Study #' + id;
    for (;;) {
      study = await WT.api('/v1/studies/' + id);
      const m = study.members || {};
      $('status').textContent = `${study.status} · ${study.progress || 0}%`;
      $('counts').replaceChildren(...Object.entries(m).map(([k, v]) => WT.el('tr', {}, WT.el('th', { text: k }), WT.el('td', { class: 'num', text: String(v) }))));
      if (!['accepted', 'running'].includes(study.status)) break;
      await new Promise(r => setTimeout(r, 1000));
    }
    $('csv').href = `/v1/studies/${id}/table.csv`;
    const [csv, an] = await Promise.all([WT.text(`/v1/studies/${id}/table.csv`), WT.api(`/v1/studies/${id}/analysis`)]);
    table = columns(parseCsv(csv));
    analysis = an;
    window.wtStudy = { study, table, analysis };
    memberTable();
    selectors();
    scatterPlot();
    analyses();
    WT.unitSwitch(() => { scatterPlot(); analyses(); });
    WT.ready();
  })().catch(WT.fail);
})();
