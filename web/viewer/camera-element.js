// The camera half of <sahne-viewer>: model-viewer's camera attributes, properties, methods and
// events (camera-orbit, camera-target, field-of-view and their limits, cameraOrbit,
// getCameraOrbit(), jumpCameraToGoal(), interpolationDecay, camera-change), the keyboard, the
// interaction prompt, `alt`, and the auto-rotate timing (auto-rotate-delay,
// rotation-per-second, prefers-reduced-motion). SahneViewer extends this class; the one camera
// state is its `view`.

import { parseMilliseconds, parseRotationRate, orbitValue, targetValue } from './camera-attrs.js';
import { CameraControl, DEFAULT_DECAY_MS } from './camera-control.js';

/** model-viewer's default `auto-rotate-delay` and `interaction-prompt-threshold`, ms. */
export const DEFAULT_DELAY_MS = 3000;

/** The attributes this class handles (none of them rebuilds the studio). */
export const CAMERA_ATTRIBUTES = ['camera-orbit', 'camera-target', 'field-of-view', 'min-camera-orbit',
  'max-camera-orbit', 'min-field-of-view', 'max-field-of-view', 'camera-controls', 'disable-zoom', 'disable-pan',
  'interaction-prompt', 'interaction-prompt-threshold', 'auto-rotate-delay', 'rotation-per-second',
  'interpolation-decay', 'alt'];

/** The default `alt`: what a screen reader says of the picture without one. */
export const DEFAULT_ALT = 'A 3D model';

const REDUCED_MOTION = '(prefers-reduced-motion: reduce)';

/** A hand that says "drag me" (the prompt's default content). */
const PROMPT_ICON = `<svg viewBox="0 0 24 24" width="36" height="36" aria-hidden="true"><path fill="#fff"
  stroke="#333" stroke-width="1.2" stroke-linejoin="round" d="M9 11V5.5a1.5 1.5 0 0 1 3 0V10l.2-4a1.5 1.5 0 0 1 3
  0l-.2 4.5.3-3a1.5 1.5 0 0 1 3 .2L18 14c0 4-2.5 7-6 7-2.6 0-4-1.2-5.4-3.3L4.3 13.6a1.5 1.5 0 0 1 2.4-1.8L9 14z"/></svg>`;

/** The shadow DOM of the prompt (inside the element's root). */
export const PROMPT_HTML = `<div class="prompt" part="interaction-prompt" hidden><slot name="interaction-prompt">${PROMPT_ICON}</slot></div>
  <span id="camera-keys" hidden>Drag to turn the model. With the focus here, the arrow keys turn it and plus or minus zoom.</span>`;

/** The styles of the focus ring and the prompt. */
export const CAMERA_STYLE = `
canvas:focus-visible { outline: 2px solid #1a73e8; outline-offset: -2px; }
.prompt { position: absolute; left: 50%; top: 50%; transform: translate(-50%, -50%); pointer-events: none; }
.prompt svg { animation: sahne-wiggle 2s ease-in-out infinite; }
@keyframes sahne-wiggle { 0%, 100% { transform: translateX(-24px); } 50% { transform: translateX(24px); } }
@media (prefers-reduced-motion: reduce) { .prompt svg { animation: none; } }
`;

export class CameraElement extends HTMLElement {
  /** Sets up the camera of `canvas` (in the shadow root `root`): focusable, labelled by `alt`,
   * with the keyboard and the prompt. Called by the subclass's constructor. */
  initCamera(root, canvas) {
    this.camera = new CameraControl(this);
    this.parsedAttrs = new Map();
    this.promptEl = root.querySelector('.prompt');
    this.interacted = false;
    this.idleSince = null; // when the user last let go (or the first picture showed): the auto-rotate delay runs from it
    canvas.tabIndex = 0;
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', DEFAULT_ALT);
    // how to move it, read after the label (a hidden element still gives its text)
    canvas.setAttribute('aria-describedby', 'camera-keys');
    canvas.addEventListener('keydown', (e) => this.onKey(e));
    this.motion = typeof matchMedia === 'function' ? matchMedia(REDUCED_MOTION) : null;
    if (this.motion) this.motion.addEventListener('change', () => this.spin(this.progressive && this.progressive.frame));
  }

  /** `fn(value, attr)` of attribute `attr`, parsed once per value (a bad value warns once). */
  parsed(attr, fn) {
    const value = this.getAttribute(attr);
    const hit = this.parsedAttrs.get(attr);
    if (hit && hit.value === value) return hit.result;
    const result = fn(value, attr);
    this.parsedAttrs.set(attr, { value, result });
    return result;
  }

  /** Handles a change of one of CAMERA_ATTRIBUTES. */
  cameraAttributeChanged(name, value) {
    if (name === 'alt') {
      this.canvas.setAttribute('aria-label', value || DEFAULT_ALT);
    } else if (['camera-orbit', 'camera-target', 'field-of-view'].includes(name)) {
      this.camera.applyAttributes({ only: name });
    } else if (name.startsWith('min-') || name.startsWith('max-')) {
      // the view (or the goal it heads for) moves inside the new limits
      const s = this.camera.goal || this.camera.current();
      if (s && this.camera.frame) this.camera.setGoal(s, 'none');
    } else if (name === 'camera-controls' || name.startsWith('interaction-prompt')) {
      this.schedulePrompt();
    }
  }

  // ---- model-viewer's camera API ----

  /** `camera-orbit` ("θ φ r"); setting it moves the camera there (smoothly). */
  get cameraOrbit() { return this.getAttribute('camera-orbit') || 'auto auto auto'; }
  set cameraOrbit(v) { this.setAttribute('camera-orbit', String(v)); }
  /** `camera-target` ("x y z"). */
  get cameraTarget() { return this.getAttribute('camera-target') || 'auto auto auto'; }
  set cameraTarget(v) { this.setAttribute('camera-target', String(v)); }
  /** `field-of-view` (an angle). */
  get fieldOfView() { return this.getAttribute('field-of-view') || 'auto'; }
  set fieldOfView(v) { this.setAttribute('field-of-view', String(v)); }
  get minCameraOrbit() { return this.getAttribute('min-camera-orbit') || 'auto auto auto'; }
  set minCameraOrbit(v) { this.setAttribute('min-camera-orbit', String(v)); }
  get maxCameraOrbit() { return this.getAttribute('max-camera-orbit') || 'auto auto auto'; }
  set maxCameraOrbit(v) { this.setAttribute('max-camera-orbit', String(v)); }
  get minFieldOfView() { return this.getAttribute('min-field-of-view') || 'auto'; }
  set minFieldOfView(v) { this.setAttribute('min-field-of-view', String(v)); }
  get maxFieldOfView() { return this.getAttribute('max-field-of-view') || 'auto'; }
  set maxFieldOfView(v) { this.setAttribute('max-field-of-view', String(v)); }
  get cameraControls() { return this.hasAttribute('camera-controls'); }
  set cameraControls(on) { this.toggleAttribute('camera-controls', !!on); }
  get disableZoom() { return this.hasAttribute('disable-zoom'); }
  set disableZoom(on) { this.toggleAttribute('disable-zoom', !!on); }
  get disablePan() { return this.hasAttribute('disable-pan'); }
  set disablePan(on) { this.toggleAttribute('disable-pan', !!on); }
  get alt() { return this.getAttribute('alt'); }
  set alt(v) { if (v === null || v === undefined) this.removeAttribute('alt'); else this.setAttribute('alt', v); }
  get interactionPrompt() { return this.getAttribute('interaction-prompt') === 'none' ? 'none' : 'auto'; }
  set interactionPrompt(v) { this.setAttribute('interaction-prompt', v); }

  /** Milliseconds after the first picture (while the user has not touched the camera) before
   * the interaction prompt shows: `interaction-prompt-threshold`, default 3000. */
  get interactionPromptThreshold() {
    return this.parsed('interaction-prompt-threshold', (v, a) => parseMilliseconds(v, DEFAULT_DELAY_MS, a));
  }
  set interactionPromptThreshold(ms) { this.setAttribute('interaction-prompt-threshold', String(ms)); }

  /** Milliseconds of no interaction before auto-rotate turns: `auto-rotate-delay`, default 3000. */
  get autoRotateDelay() {
    return this.parsed('auto-rotate-delay', (v, a) => parseMilliseconds(v, DEFAULT_DELAY_MS, a));
  }
  set autoRotateDelay(ms) { this.setAttribute('auto-rotate-delay', String(ms)); }

  /** Auto-rotate's speed, radians a second (`rotation-per-second`, default π/32). */
  get rotationPerSecond() { return this.parsed('rotation-per-second', parseRotationRate); }
  set rotationPerSecond(v) { this.setAttribute('rotation-per-second', String(v)); }

  /** The time (ms) in which most of a move towards the goal happens: a critically damped spring
   * of natural frequency 1/interpolationDecay per ms; 0 jumps. `interpolation-decay`, default 50. */
  get interpolationDecay() {
    return this.parsed('interpolation-decay', (v, a) => parseMilliseconds(v, DEFAULT_DECAY_MS, a));
  }
  set interpolationDecay(ms) { this.setAttribute('interpolation-decay', String(ms)); }

  /** The camera's orbit now: { theta, phi (radians), radius (metres), toString() }; null
   * before the first picture. */
  getCameraOrbit() {
    const s = this.camera.current();
    return s ? orbitValue(s) : null;
  }

  /** The point the camera orbits now: { x, y, z (metres), toString() }; null before the first picture. */
  getCameraTarget() {
    const s = this.camera.current();
    return s ? targetValue([s.x, s.y, s.z]) : null;
  }

  /** The vertical field of view now, degrees; null before the first picture. */
  getFieldOfView() {
    return this.view ? this.view.fov : null;
  }

  /** Ends a smooth move at once: the camera is at its goal for the next picture. */
  jumpCameraToGoal() {
    this.camera.jump();
  }

  // ---- showing a view ----

  /** Shows view `v` and fires `camera-change` with detail.source `source` ('user-interaction',
   * 'automatic' for auto-rotate, or 'none'). */
  showView(v, source = 'none') {
    this.view = v;
    this.render();
    this.dispatchEvent(new CustomEvent('camera-change', { detail: { source } }));
  }

  /** A view from a gesture or a key (`kind`: 'orbit', 'zoom' or 'pan'): refused for a kind
   * that is off (disable-zoom, disable-pan), kept inside the limits, ends a smooth move. */
  userView(v, kind = 'orbit') {
    if ((kind === 'zoom' && this.disableZoom) || (kind === 'pan' && this.disablePan)) return;
    this.noteInteraction();
    this.camera.stop();
    this.showView(this.camera.constrain(v), 'user-interaction');
  }

  /** The user touched the camera: the prompt goes, auto-rotate waits its delay again. */
  noteInteraction() {
    this.interacted = true;
    this.idleSince = performance.now();
    this.lastSpin = null;
    if (this.promptEl) this.promptEl.hidden = true;
    clearTimeout(this.promptTimer);
  }

  onKey(e) {
    if (!this.cameraControls || e.altKey || e.ctrlKey || e.metaKey || !this.view) return;
    const g = this.camera.keyGoal(e.key, { zoom: !this.disableZoom });
    if (!g) return;
    // the page does not scroll while the model turns
    e.preventDefault();
    this.noteInteraction();
    this.camera.setGoal(g, 'user-interaction');
  }

  /** True when auto-rotate may turn: the page has not asked for reduced motion. */
  motionAllowed() {
    return !(this.motion && this.motion.matches);
  }

  /** Milliseconds until auto-rotate may turn (0: now); starts the delay at the first call. */
  spinWait() {
    const now = performance.now();
    if (this.idleSince === null) this.idleSince = now;
    return Math.max(0, this.idleSince + this.autoRotateDelay - now);
  }

  /** Shows the interaction prompt after the threshold, with camera-controls and
   * interaction-prompt not `none`, until the user touches the camera. */
  schedulePrompt() {
    clearTimeout(this.promptTimer);
    const on = this.cameraControls && this.interactionPrompt !== 'none' && !this.interacted && this.view;
    if (!on) {
      if (this.promptEl) this.promptEl.hidden = true;
      return;
    }
    this.promptTimer = setTimeout(() => {
      if (!this.interacted && this.cameraControls && this.interactionPrompt !== 'none') this.promptEl.hidden = false;
    }, this.interactionPromptThreshold);
  }
}
