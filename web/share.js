// Share links: the scene and the settings packed into a #scene= fragment (link.js, loaded when
// first needed), copied to the clipboard, and opened again from the address.

import { setDocument } from './document.js';
import { openBundled, showSource } from './files.js';
import { parts, setStatus, state, ui } from './page.js';

// A share link's fragment starts with this.
export const fragmentKey = '#scene=';

async function linkCodec() {
  try {
    return await import('./link.js');
  } catch (error) {
    throw new Error(`the link codec (link.js) cannot be loaded: ${error.message}`);
  }
}

export async function copyLink() {
  let link;
  try {
    const { encodeLink } = await linkCodec();
    link = encodeLink(state.text, parts.form.linkSettingsText(), window.location.origin + window.location.pathname);
  } catch (error) {
    setStatus(`Cannot make a link: ${error.message}`, 'error');
    return;
  }
  ui.linkOutput.value = link;
  try {
    if (!navigator.clipboard?.writeText) throw new Error('no clipboard');
    await navigator.clipboard.writeText(link);
    setStatus(`Link copied to the clipboard (${link.length} characters)`, 'ok');
  } catch {
    setStatus(`Link below, not copied: the clipboard is not available here (${link.length} characters)`, 'ok');
  }
  ui.linkOutput.select();
}

/** Opens the scene and settings of a #scene= fragment; throws with what is wrong. */
async function openLink(fragment) {
  const { decodeLink } = await linkCodec();
  const { sceneText, settingsText } = await decodeLink(fragment);
  const report = JSON.parse(state.api.validateScene(sceneText));
  if (!report.valid) {
    throw new Error(`the link's scene is invalid: ${report.errors.join('; ')}`);
  }
  parts.form.fromLink(settingsText);
  parts.form.show(ui.extraOptions);
  showSource(null, '(from a link)');
  setDocument(sceneText, 'link');
  const name = report.name || 'scene';
  setStatus(`${name}: opened from the link`, 'ok');
}

/** Opens the address's link; when it cannot, the first bundled scene and why not. */
export async function openFromFragment() {
  try {
    await openLink(window.location.hash);
    return true;
  } catch (error) {
    const first = state.scenes[0];
    if (first) await openBundled(first.file);
    setStatus(`Cannot open the link: ${error.message}`, 'error');
    return false;
  }
}
