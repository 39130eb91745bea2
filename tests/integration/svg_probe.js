// Loaded by visual.rs into a page that inlines an SVG and nothing else.
// Reads what the browser drew: each text's colour against what is painted
// behind it, its size, and whether it stays inside its box.
window.addEventListener('load', () => {
  const svg = document.querySelector('svg');
  const rgb = (c) => (c.match(/[\d.]+/g) || ['0', '0', '0']).slice(0, 3).map(Number);
  const lum = (c) => {
    const f = (v) => { v /= 255; return v <= 0.03928 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4); };
    return 0.2126 * f(c[0]) + 0.7152 * f(c[1]) + 0.0722 * f(c[2]);
  };
  const contrast = (a, b) => { const [x, y] = [lum(a), lum(b)].sort((p, q) => q - p); return (x + 0.05) / (y + 0.05); };
  const texts = [];
  for (const t of svg.querySelectorAll('text')) {
    t.scrollIntoView({ block: 'center', inline: 'center' });
    const r = t.getBoundingClientRect();
    const cx = r.left + r.width / 2, cy = r.top + r.height / 2;
    const behind = document.elementsFromPoint(cx, cy)
      .filter((e) => e instanceof SVGGeometryElement && getComputedStyle(e).fill !== 'none');
    const under = behind[0];
    const box = under ? under.getBoundingClientRect() : null;
    const paint = under ? rgb(getComputedStyle(under).fill) : [255, 255, 255];
    texts.push({
      text: t.textContent,
      contrast: contrast(rgb(getComputedStyle(t).fill), paint),
      behind: paint.join(','),
      height: r.height,
      inside: !box || (r.left >= box.left - 0.5 && r.right <= box.right + 0.5),
    });
  }
  const size = svg.getBoundingClientRect();
  const result = { width: size.width, height: size.height, texts };
  const pre = document.createElement('pre');
  pre.id = 'result';
  pre.textContent = JSON.stringify(result);
  document.body.appendChild(pre);
});
