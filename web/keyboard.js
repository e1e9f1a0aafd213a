// The page's keyboard shortcuts (the help overlay lists them): one keydown handler that maps keys
// to the page's actions, leaving fields their own keys.

// Fields take their own keys; the scrub slider leaves Space and the arrows to the player.
function typing(target, scrub) {
  if (!(target instanceof HTMLElement) || target === scrub) return false;
  if (target.isContentEditable || target.tagName === 'TEXTAREA' || target.tagName === 'SELECT') return true;
  return target.tagName === 'INPUT' && !['checkbox', 'button', 'file'].includes(target.type);
}

const pressable = (target) => target instanceof HTMLButtonElement ||
  (target instanceof HTMLInputElement && ['checkbox', 'file'].includes(target.type));

/**
 * The keydown handler. `act` holds the page's actions: helpOpen(), toggleHelp(open), scrub (the
 * slider element), plan, undo, redo, save, escape, closePolygon() and dropLastVertex() (true when
 * they did something), deleteSelected, toggleTool(tool), switchConfig, player(action) with action
 * 'toggle', 'nextEvent', 'previousEvent', 'home' or 'end'.
 */
export function keyboardHandler(act) {
  return (e) => {
    const mod = e.ctrlKey || e.metaKey;
    const key = e.key;
    if (act.helpOpen()) {
      if (key === 'Escape' || key === '?') {
        e.preventDefault();
        act.toggleHelp(false);
      }
      return;
    }
    if (mod && key === 'Enter') {
      e.preventDefault();
      act.plan();
      return;
    }
    if (typing(e.target, act.scrub)) {
      if (key === 'Escape') e.target.blur();
      return;
    }
    // A focused button or checkbox takes Space and Enter itself.
    if (pressable(e.target) && (key === ' ' || key === 'Enter')) return;
    const lower = key.toLowerCase();
    let handled = true;
    if (mod && lower === 'z' && !e.shiftKey) act.undo();
    else if (mod && (lower === 'y' || (lower === 'z' && e.shiftKey))) act.redo();
    else if (mod && lower === 's') act.save();
    else if (mod || e.altKey) handled = false;
    else if (key === '?') act.toggleHelp(true);
    else if (key === 'Escape') act.escape();
    else if (key === 'Enter') handled = act.closePolygon();
    else if (key === 'Backspace' && act.dropLastVertex()) handled = true;
    else if (key === 'Delete' || key === 'Backspace') act.deleteSelected();
    else if (lower === 'r') act.toggleTool('rect');
    else if (lower === 'p') act.toggleTool('polygon');
    else if (lower === 'g') act.switchConfig();
    else if (key === ' ') act.player('toggle');
    else if (key === 'ArrowRight') act.player('nextEvent');
    else if (key === 'ArrowLeft') act.player('previousEvent');
    else if (key === 'Home') act.player('home');
    else if (key === 'End') act.player('end');
    else handled = false;
    if (handled) e.preventDefault();
  };
}
