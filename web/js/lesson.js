// Lesson mode: the current scene rendered again step by step, one term of Whitted's sum at a
// time (primary rays, local lighting, shadows, reflection, refraction, then depth 1..N), each
// step with a sentence of what it adds. The workers render with `Renderer.setTerms`. A path
// traced scene goes on with the path tracer: direct light, one bounce, all N bounces
// (`Renderer.setPathDepth`).

import { el } from './inspector.js';

/** The steps for a scene whose depth limit is `n`: `{ title, text, terms }`, `terms` being
 * `[flat, local, shadows, reflection, refraction, max_depth]` (max_depth 0: the scene's). With
 * `path` (the scene is path traced) these steps show the Whitted integrator on the scene, and
 * the path tracer's steps follow (`path: true`): terms `['path', max_depth]` with the format's
 * max_depth (1: the camera ray and the light gathered where it lands, direct light only; 2: one
 * bounce more), the last (terms null) the scene's own picture at its depth `n`. */
export function lessonSteps(n, path = false) {
  const steps = [
    { title: 'Primary rays', terms: [1, 0, 0, 0, 0, 1],
      text: 'One ray from the eye through each pixel finds the nearest surface, and the pixel takes that surface\'s colour: visibility only, no light yet.' },
    { title: 'Local lighting', terms: [0, 1, 0, 0, 0, 1],
      text: 'Ambient light plus, for each light, diffuse k_d C (N·L) and specular k_s (R·V)^n shading give the objects their shape, but every light still reaches every point.' },
    { title: 'Shadows', terms: [0, 1, 1, 0, 0, 1],
      text: 'A shadow ray from each hit towards each light: a light that an object blocks adds nothing there (S = 0), and glass lets only k_t of it through.' },
    { title: 'Reflection', terms: [0, 1, 1, 1, 0, 0],
      text: 'A mirror-like surface sends a reflected ray and adds k_r times the colour it brings back, so mirrors show the rest of the scene.' },
    { title: 'Refraction', terms: [0, 1, 1, 1, 1, 0],
      text: 'A transparent surface also sends a ray bent by Snell\'s law (reflected totally past the critical angle) and adds k_t times what it sees through the object.' },
  ];
  for (let d = 1; d <= n; d++) {
    steps.push({ title: `Depth ${d} of ${n}`, terms: [0, 1, 1, 1, 1, d],
      text: d === 1 ? 'With a depth limit of 1 the tree stops at the primary ray and its shadow rays: no reflected or refracted light at all.'
        : d === n ? `Depth ${d}, the scene's own limit: this is the full picture; rays deeper than ${n} add nothing.`
          : `Depth ${d}: light may bounce ${d - 1} time${d > 2 ? 's' : ''} after the first hit, so reflections show reflections and glass shows what lies behind it.` });
  }
  if (path) {
    steps[steps.length - 1].text = `Depth ${n}, the scene's own limit: Whitted's full picture of this scene. It is path traced, so the next steps show what the path tracer renders, bounce by bounce.`;
    steps.push(...pathSteps(n));
  }
  return steps;
}

/** The path tracer's steps for a scene of depth limit `n`: direct light (max_depth 1), one
 * bounce (2), then all of the scene's bounces (its own picture, terms null). */
export function pathSteps(n) {
  const last = (d) => (d >= n ? null : ['path', d]);
  const own = ' This is the scene\'s picture.';
  const steps = [{ title: 'Direct light', terms: last(1), path: true,
    text: 'The path tracer, light arriving directly only: at the first surface each pixel\'s paths sample a point on a light (or a direction of the environment) and a direction of the surface\'s BSDF, and weigh the two by multiple importance sampling. No ambient term: what no light reaches directly is black.' + (n <= 1 ? own : '') }];
  if (n >= 2) {
    steps.push({ title: 'One bounce', terms: last(2), path: true,
      text: 'Each path goes on once, in the direction its BSDF sample drew, and gathers direct light there too: light bounced off the walls and the floor fills the shadows and colours its neighbours (colour bleeding).' + (n === 2 ? own : '') });
  }
  if (n > 2) {
    steps.push({ title: `${n - 1} bounces`, terms: null, path: true,
      text: `The scene's own max_depth ${n}: paths bounce up to ${n - 1} times (Russian roulette ends the dim ones early, without bias), so light reaches corners by many bounces and glass shows what lies behind it.${own}` });
  }
  return steps;
}

const isPath = (app) => Boolean(app.committed && app.committed.integrator === 'path');

export class Lesson {
  constructor(app, panel) {
    this.app = app;
    this.panel = panel;
    this.enabled = false;
    this.index = 0;
    this.steps = [];
  }

  setEnabled(on) {
    this.enabled = on;
    this.panel.hidden = !on;
    if (on) {
      this.steps = lessonSteps((this.app.committed && this.app.committed.maxDepth) || 5, isPath(this.app));
      return this.go(0);
    }
    this.panel.replaceChildren();
    return this.app.setTerms(null);
  }

  /** After a new scene: the steps of its depth limit, from the first. */
  reset() {
    if (!this.enabled) return;
    this.steps = lessonSteps((this.app.committed && this.app.committed.maxDepth) || 5, isPath(this.app));
    this.go(0);
  }

  go(i) {
    this.index = Math.max(0, Math.min(this.steps.length - 1, i));
    const s = this.steps[this.index];
    this.show();
    return this.app.setTerms(s.terms);
  }

  show() {
    const s = this.steps[this.index];
    const dots = el('span', { class: 'lesson-dots' }, ...this.steps.map((x, i) => el('button', {
      class: `lesson-dot${i === this.index ? ' on' : ''}`, title: x.title, 'aria-label': `step ${i + 1}: ${x.title}`,
      onclick: () => this.go(i),
    })));
    this.panel.dataset.step = String(this.index);
    // a path traced scene: say which integrator each step shows
    const path = isPath(this.app);
    this.panel.dataset.integrator = path && !s.path ? 'whitted' : path ? 'path' : 'whitted';
    const note = path ? el('span', { id: 'lesson-integrator', class: 'muted' },
      s.path ? ' (path tracer)' : ' (the Whitted integrator: this scene is path traced)') : '';
    this.panel.replaceChildren(
      el('button', { id: 'lesson-prev', onclick: () => this.go(this.index - 1), disabled: this.index === 0 ? '' : null }, '◀ Back'),
      el('div', { class: 'lesson-text' },
        el('b', { id: 'lesson-title' }, `${this.index + 1}. ${s.title}`), note, ' ',
        el('span', { id: 'lesson-sentence' }, s.text), el('br'), dots),
      el('button', { id: 'lesson-next', onclick: () => this.go(this.index + 1), disabled: this.index === this.steps.length - 1 ? '' : null }, 'Next ▶'));
  }
}
