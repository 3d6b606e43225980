// The phone demo's screen (web/viewer/index.html): its menus drawn on a canvas, which the page
// gives the phone's `screen` material as its emissive texture (setTexture). The side buttons
// walk the menus: volume up and down move the selection, power opens it (or goes back home
// from a menu), a press on the screen opens the selection too.

/** The menus: each a title and its entries; an entry that names a menu opens it. */
export const MENUS = {
  home: { title: 'Home', items: ['Messages', 'Music', 'Camera', 'Settings'] },
  Messages: { title: 'Messages', items: ['Ada: see you at 8', 'Lin: the photos!', 'Ozan: ray traced?', 'Back'] },
  Music: { title: 'Music', items: ['Now playing', 'Albums', 'Radio', 'Back'] },
  Camera: { title: 'Camera', items: ['Photo', 'Video', 'Portrait', 'Back'] },
  Settings: { title: 'Settings', items: ['Wi-Fi', 'Brightness', 'Colour', 'Back'] },
};

const COLORS = { home: '#3d6fd8', Messages: '#2f9e57', Music: '#c94a8a', Camera: '#40464f', Settings: '#8a6d3b' };

/** The state of the screen: which menu, which entry is selected. */
export class PhoneScreen {
  constructor(width = 256, height = 512) {
    this.canvas = new OffscreenCanvas(width, height);
    this.menu = 'home';
    this.selected = 0;
  }

  /** Volume up (-1) or down (+1): the selection moves, round the menu's end. */
  move(step) {
    const n = MENUS[this.menu].items.length;
    this.selected = (this.selected + step + n) % n;
  }

  /** Opens the selected entry: a menu, or `Back` home; another entry stays. */
  open() {
    const item = MENUS[this.menu].items[this.selected];
    if (item === 'Back') this.home();
    else if (MENUS[item]) { this.menu = item; this.selected = 0; }
  }

  home() { this.menu = 'home'; this.selected = 0; }

  /** The screen as it is now, drawn on the canvas (returned). */
  draw() {
    const { width: w, height: h } = this.canvas;
    const g = this.canvas.getContext('2d');
    const m = MENUS[this.menu];
    const grad = g.createLinearGradient(0, 0, 0, h);
    grad.addColorStop(0, COLORS[this.menu]);
    grad.addColorStop(1, '#10131c');
    g.fillStyle = grad;
    g.fillRect(0, 0, w, h);
    g.fillStyle = 'rgba(0,0,0,0.35)';
    g.fillRect(0, 0, w, 24);
    g.fillStyle = '#eef';
    g.font = 'bold 13px sans-serif';
    g.fillText('9:41', 12, 17);
    g.font = 'bold 28px sans-serif';
    g.fillText(m.title, 20, 76);
    g.font = '19px sans-serif';
    m.items.forEach((item, i) => {
      const y = 112 + i * 64;
      if (i === this.selected) {
        g.fillStyle = 'rgba(255,255,255,0.9)';
        g.beginPath();
        g.roundRect(14, y, w - 28, 50, 12);
        g.fill();
        g.fillStyle = '#111';
      } else {
        g.fillStyle = 'rgba(255,255,255,0.14)';
        g.beginPath();
        g.roundRect(14, y, w - 28, 50, 12);
        g.fill();
        g.fillStyle = '#eef';
      }
      g.fillText(item, 28, y + 32);
    });
    return this.canvas;
  }
}
