// Scenes in links and in the browser's storage: the text in the address's
// hash as `#scene=` + base64url of its UTF-8 bytes (RFC 4648 section 5, no
// padding), and the last text autosaved in localStorage.

const STORAGE_KEY = 'minirt.playground.scene';

/** base64url (no padding) of the UTF-8 bytes of `text`. */
export function encodeScene(text) {
  const bytes = new TextEncoder().encode(text);
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** The text of a base64url string, or null when it is not one (or not UTF-8). */
export function decodeScene(encoded) {
  try {
    const base64 = encoded.replace(/-/g, '+').replace(/_/g, '/');
    const binary = atob(base64 + '='.repeat((4 - (base64.length % 4)) % 4));
    const bytes = Uint8Array.from(binary, (character) => character.charCodeAt(0));
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    return null;
  }
}

/** The scene in a location hash (`#scene=…`), or null. */
export function sceneFromHash(hash) {
  const match = /^#?(?:.*&)?scene=([A-Za-z0-9_-]*)/.exec(hash);
  return match ? decodeScene(match[1]) : null;
}

/** The hash that carries `text`. */
export function hashOf(text) {
  return `#scene=${encodeScene(text)}`;
}

/** Keeps `text` as the last scene in `storage` (quietly does nothing where storage is null or refused). */
export function autosave(storage, text) {
  try {
    storage?.setItem(STORAGE_KEY, text);
  } catch {
    // Private windows and full storage refuse; the page works without it.
  }
}

/** The last scene kept in `storage` (which may be null), or null. */
export function restore(storage) {
  try {
    return storage?.getItem(STORAGE_KEY) ?? null;
  } catch {
    return null;
  }
}
