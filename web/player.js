// The plan's player: the time along the plan, play and pause at a speed, the scrub slider, steps
// from event to event, and the timeline under the canvas (segments coloured by kind, events
// marked, both clickable).

import { nextEventTime, previousEventTime } from './timeline.js';

const kindNames = {
  transfer: 'transfer',
  one_arm_transit: 'one-arm transit',
  two_arm_transit: 'two-arm transit',
};

function element(tag, className, text) {
  const node = document.createElement(tag);
  if (className) node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

export class Player {
  /** ui: play, speed, scrub, prev, next, timeline, time (elements); onFrame(t) redraws. */
  constructor(ui, onFrame) {
    this.ui = ui;
    this.onFrame = onFrame;
    this.timeline = null;
    this.time = 0;
    this.speed = 1;
    this.playing = false;
    this.lastTick = null;
    this.raf = 0;

    ui.play.addEventListener('click', () => this.toggle());
    ui.speed.addEventListener('change', () => this.setSpeed(Number(ui.speed.value)));
    ui.scrub.addEventListener('input', () => {
      this.pause();
      this.seek(Number(ui.scrub.value));
    });
    ui.prev.addEventListener('click', () => this.previousEvent());
    ui.next.addEventListener('click', () => this.nextEvent());
    ui.timeline.addEventListener('click', (e) => {
      if (!this.timeline || e.target.closest('.event')) return;
      const r = ui.timeline.getBoundingClientRect();
      if (r.width <= 0) return;
      this.pause();
      this.seek(((e.clientX - r.left) / r.width) * this.timeline.duration);
    });
    this.setSpeed(Number(ui.speed.value) || 1);
    this.load(null);
  }

  get duration() {
    return this.timeline?.duration ?? 0;
  }

  /** Shows a plan's timeline (planTimeline's output), or none; the time goes back to 0. */
  load(timeline) {
    this.pause();
    this.timeline = timeline;
    this.time = 0;
    const usable = timeline !== null;
    for (const control of [this.ui.play, this.ui.scrub, this.ui.prev, this.ui.next]) control.disabled = !usable;
    this.ui.scrub.min = '0';
    this.ui.scrub.max = String(usable ? timeline.duration : 0);
    this.ui.scrub.step = 'any';
    this.buildTimeline();
    this.update();
  }

  buildTimeline() {
    const { timeline } = this;
    const bar = this.ui.timeline;
    if (!timeline) {
      bar.replaceChildren();
      bar.dataset.empty = 'true';
      return;
    }
    delete bar.dataset.empty;
    const total = timeline.duration;
    const share = (t) => (total > 0 ? (100 * t) / total : 0);
    const nodes = [];
    timeline.segments.forEach((seg, s) => {
      if (seg.times.length === 0) return;
      const node = element('div', 'segment');
      node.dataset.kind = seg.kind;
      node.dataset.segment = String(s);
      node.style.left = `${share(seg.start)}%`;
      // A segment that takes no time still shows as a sliver.
      node.style.width = `${Math.max(share(seg.end - seg.start), 0.3)}%`;
      node.title = `${kindNames[seg.kind] ?? seg.kind}: ${seg.start.toFixed(2)}–${seg.end.toFixed(2)} s`;
      nodes.push(node);
    });
    for (const event of timeline.events) {
      if (event.kind === 'start' || event.kind === 'goal') continue;
      const node = element('button', 'event');
      node.type = 'button';
      node.dataset.kind = event.kind;
      node.style.left = `${share(event.time)}%`;
      node.title = `${event.label} at ${event.time.toFixed(2)} s`;
      node.setAttribute('aria-label', node.title);
      node.addEventListener('click', () => {
        this.pause();
        this.seek(event.time);
      });
      nodes.push(node);
    }
    this.playhead = element('div', 'playhead');
    nodes.push(this.playhead);
    bar.replaceChildren(...nodes);
  }

  setSpeed(speed) {
    this.speed = Number.isFinite(speed) && speed > 0 ? speed : 1;
    if (this.ui.speed.value !== String(speed)) this.ui.speed.value = String(this.speed);
  }

  seek(t) {
    if (!this.timeline) return;
    this.time = Math.min(Math.max(Number.isFinite(t) ? t : 0, 0), this.duration);
    this.update();
  }

  play() {
    if (!this.timeline || this.playing) return;
    if (this.time >= this.duration) this.time = 0;
    this.playing = true;
    this.lastTick = null;
    this.raf = requestAnimationFrame((now) => this.tick(now));
    this.update();
  }

  pause() {
    if (!this.playing) return;
    this.playing = false;
    cancelAnimationFrame(this.raf);
    this.update();
  }

  toggle() {
    if (this.playing) this.pause();
    else this.play();
  }

  nextEvent() {
    if (!this.timeline) return;
    this.pause();
    this.seek(nextEventTime(this.timeline, this.time));
  }

  previousEvent() {
    if (!this.timeline) return;
    this.pause();
    this.seek(previousEventTime(this.timeline, this.time));
  }

  tick(now) {
    if (!this.playing) return;
    if (this.lastTick !== null) {
      this.time = Math.min(this.duration, this.time + ((now - this.lastTick) / 1000) * this.speed);
    }
    this.lastTick = now;
    if (this.time >= this.duration) {
      this.playing = false;
      this.update();
      return;
    }
    this.update();
    this.raf = requestAnimationFrame((t) => this.tick(t));
  }

  update() {
    const { ui } = this;
    ui.play.textContent = this.playing ? 'Pause' : 'Play';
    ui.play.setAttribute('aria-pressed', String(this.playing));
    if (this.timeline) {
      ui.scrub.value = String(this.time);
      ui.time.textContent = `${this.time.toFixed(2)} / ${this.duration.toFixed(2)} s`;
      if (this.playhead) {
        this.playhead.style.left = `${this.duration > 0 ? (100 * this.time) / this.duration : 0}%`;
      }
    } else {
      ui.scrub.value = '0';
      ui.time.textContent = '';
    }
    this.onFrame(this.time);
  }
}
