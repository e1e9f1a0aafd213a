// Share links: a scene document and the planner settings in a URL fragment,
//   <base>#scene=<base64url(raw DEFLATE("dualarm-link/1\n" settings "\n" scene))>
// (docs/link-format.md). The encoder is the deterministic compressor of core/src/link.cpp, line for
// line, so that this module and the C++ core give the same link byte for byte. Decoding inflates
// with the platform's DecompressionStream('deflate-raw'), capped. Pure: no DOM, no dependencies;
// runs in browsers, workers and Node 20.

/** Limits, the same as core/include/dualarm/link.h. */
export const MAX_PAYLOAD_CHARS = 65536;
export const MAX_TEXT_BYTES = 1048576;
export const MAX_SETTINGS_BYTES = 4096;
export const LINK_HEADER = 'dualarm-link/1';
export const LINK_FRAGMENT = '#scene=';

function refuse(message) {
  return new Error(`link: ${message}`);
}

function tooLong(what, limit, unit, got) {
  return refuse(`${what} longer than ${limit} ${unit} (got ${got})`);
}

// ---- LZ77 (docs/link-format.md) ----

const WINDOW = 32768;
const MIN_MATCH = 3;
const MAX_MATCH = 258;
const MAX_CANDIDATES = 64;
const HASH_SHIFT = 17;
const HASH_BUCKETS = 1 << (32 - HASH_SHIFT);

function hash3(b, i) {
  const key = (b[i] << 16) | (b[i + 1] << 8) | b[i + 2];
  return Math.imul(key, 2654435761) >>> HASH_SHIFT;
}

/**
 * The greedy LZ77 parse of `b` (a Uint8Array), as core/src/link.cpp's lz77_tokens: calls
 * `literal(byte)` or `match(length, distance)` in order.
 */
function lz77(b, literal, match) {
  const n = b.length;
  const head = new Int32Array(HASH_BUCKETS).fill(-1);
  const prev = new Int32Array(WINDOW).fill(-1);
  const insert = (pos) => {
    const h = hash3(b, pos);
    prev[pos & (WINDOW - 1)] = head[h];
    head[h] = pos;
  };
  let i = 0;
  while (i < n) {
    let bestLength = 0;
    let bestDistance = 0;
    if (i + MIN_MATCH <= n) {
      // the chain of positions with this hash, nearest first
      const longest = Math.min(MAX_MATCH, n - i);
      let candidate = head[hash3(b, i)];
      for (let tried = 0; candidate !== -1 && tried < MAX_CANDIDATES; ++tried) {
        if (i - candidate > WINDOW) break;
        let length = 0;
        while (length < longest && b[candidate + length] === b[i + length]) ++length;
        // strictly longer: ties go to the nearest, found first
        if (length > bestLength) {
          bestLength = length;
          bestDistance = i - candidate;
          if (length === longest) break;  // nothing further can be longer
        }
        candidate = prev[candidate & (WINDOW - 1)];
      }
    }
    if (bestLength >= MIN_MATCH) {
      match(bestLength, bestDistance);
    } else {
      bestLength = 1;
      literal(b[i]);
    }
    // every position consumed joins the chains, in order
    for (let k = 0; k < bestLength; ++k, ++i) {
      if (i + MIN_MATCH <= n) insert(i);
    }
  }
}

// ---- fixed Huffman codes (RFC 1951 3.2.5, 3.2.6) ----

const LENGTH_BASE = [3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67,
  83, 99, 115, 131, 163, 195, 227, 258];
const LENGTH_EXTRA = [0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5,
  5, 5, 0];
const DISTANCE_BASE = [1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513,
  769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577];
const DISTANCE_EXTRA = [0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10,
  11, 11, 12, 12, 13, 13];

// Bits packed from the least significant bit of each byte up.
class BitWriter {
  constructor(capacity) {
    this.out = new Uint8Array(Math.max(capacity, 16));
    this.size = 0;
    this.buffer = 0;
    this.filled = 0;
  }

  bits(value, count) {
    this.buffer |= value << this.filled;
    this.filled += count;
    while (this.filled >= 8) {
      if (this.size === this.out.length) {
        const grown = new Uint8Array(this.out.length * 2);
        grown.set(this.out);
        this.out = grown;
      }
      this.out[this.size++] = this.buffer & 0xff;
      this.buffer >>>= 8;
      this.filled -= 8;
    }
  }

  // Huffman codes go most significant bit first.
  code(value, count) {
    let reversed = 0;
    for (let k = 0; k < count; ++k) reversed |= ((value >>> k) & 1) << (count - 1 - k);
    this.bits(reversed, count);
  }

  finish() {
    if (this.filled > 0) this.bits(0, 8 - this.filled);  // pad the last byte with zeros
    return this.out.subarray(0, this.size);
  }
}

// A literal (0..255), the end of block (256) or a length code (257..285).
function writeSymbol(w, symbol) {
  if (symbol <= 143) {
    w.code(0x30 + symbol, 8);
  } else if (symbol <= 255) {
    w.code(0x190 + (symbol - 144), 9);
  } else if (symbol <= 279) {
    w.code(symbol - 256, 7);
  } else {
    w.code(0xc0 + (symbol - 280), 8);
  }
}

function writeMatch(w, length, distance) {
  let l = LENGTH_BASE.length - 1;
  while (LENGTH_BASE[l] > length) --l;
  writeSymbol(w, 257 + l);
  w.bits(length - LENGTH_BASE[l], LENGTH_EXTRA[l]);
  let d = DISTANCE_BASE.length - 1;
  while (DISTANCE_BASE[d] > distance) --d;
  w.code(d, 5);
  w.bits(distance - DISTANCE_BASE[d], DISTANCE_EXTRA[d]);
}

/** Raw DEFLATE of `bytes` (a Uint8Array): one block of fixed Huffman codes, as the C++ core. */
export function deflateFixed(bytes) {
  const w = new BitWriter(bytes.length + 16);
  w.bits(1, 1);  // BFINAL: the only block
  w.bits(1, 2);  // BTYPE 01: fixed Huffman codes
  lz77(bytes, (byte) => writeSymbol(w, byte), (length, distance) => writeMatch(w, length, distance));
  writeSymbol(w, 256);  // end of block
  return w.finish();
}

// ---- base64url ----

const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';

function sextet(c) {
  if (c >= 65 && c <= 90) return c - 65;
  if (c >= 97 && c <= 122) return c - 97 + 26;
  if (c >= 48 && c <= 57) return c - 48 + 52;
  if (c === 45) return 62;
  if (c === 95) return 63;
  return -1;
}

/** RFC 4648 section 5 without padding. */
export function base64urlEncode(bytes) {
  const parts = [];
  let chunk = '';
  let i = 0;
  for (; i + 3 <= bytes.length; i += 3) {
    const v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    chunk += ALPHABET[(v >>> 18) & 63] + ALPHABET[(v >>> 12) & 63] + ALPHABET[(v >>> 6) & 63] +
      ALPHABET[v & 63];
    if (chunk.length >= 8192) {
      parts.push(chunk);
      chunk = '';
    }
  }
  const rest = bytes.length - i;
  if (rest === 1) {
    const v = bytes[i] << 16;
    chunk += ALPHABET[(v >>> 18) & 63] + ALPHABET[(v >>> 12) & 63];
  } else if (rest === 2) {
    const v = (bytes[i] << 16) | (bytes[i + 1] << 8);
    chunk += ALPHABET[(v >>> 18) & 63] + ALPHABET[(v >>> 12) & 63] + ALPHABET[(v >>> 6) & 63];
  }
  parts.push(chunk);
  return parts.join('');
}

// "'%'" for printable ASCII, "U+00E9" for the rest, as the C++ core writes them.
function characterText(codePoint) {
  if (codePoint > 0x20 && codePoint < 0x7f) return `'${String.fromCodePoint(codePoint)}'`;
  return `U+${codePoint.toString(16).toUpperCase().padStart(4, '0')}`;
}

/** The bytes of an unpadded base64url text; throws "link: the payload is not base64url (...)". */
export function base64urlDecode(text) {
  for (let i = 0; i < text.length; ++i) {
    // the characters before the first bad one are ASCII, so its index counts characters
    if (sextet(text.charCodeAt(i)) < 0) {
      throw refuse(`the payload is not base64url (character ${i + 1} is ` +
        `${characterText(text.codePointAt(i))})`);
    }
  }
  if (text.length % 4 === 1) {
    throw refuse(`the payload is not base64url (its length, ${text.length} characters, cannot be ` +
      'whole bytes)');
  }
  const out = new Uint8Array(Math.floor((text.length * 3) / 4));
  let size = 0;
  let buffer = 0;
  let filled = 0;
  for (let i = 0; i < text.length; ++i) {
    buffer = ((buffer << 6) | sextet(text.charCodeAt(i))) & 0xffffff;
    filled += 6;
    if (filled >= 8) {
      filled -= 8;
      out[size++] = (buffer >>> filled) & 0xff;
    }
  }
  return out.subarray(0, size);
}

// ---- framing ----

const encoder = new TextEncoder();
// A lone surrogate has no UTF-8 form: TextEncoder would silently write U+FFFD instead.
const LONE_SURROGATE = /\p{Surrogate}/u;

function characterCount(text) {
  if (text.length <= MAX_PAYLOAD_CHARS) return text.length;  // never more code points than units
  let count = 0;
  for (let i = 0; i < text.length; ++i) {
    const unit = text.charCodeAt(i);
    // the second half of a surrogate pair is not a character of its own
    if (unit < 0xdc00 || unit > 0xdfff || i === 0 || !(text.charCodeAt(i - 1) >= 0xd800 &&
        text.charCodeAt(i - 1) <= 0xdbff)) {
      ++count;
    }
  }
  return count;
}

/**
 * `base + "#scene=" + payload`, the same bytes as the C++ core's encode_link. `settingsText` is
 * one line of compact JSON (JSON.stringify of the settings object). Throws an Error "link: ..."
 * for a link that a decoder would refuse.
 */
export function encodeLink(sceneText, settingsText, base) {
  for (const [name, value] of [['sceneText', sceneText], ['settingsText', settingsText],
    ['base', base]]) {
    if (typeof value !== 'string') throw new TypeError(`encodeLink: ${name} must be a string`);
  }
  if (base.includes('#')) throw refuse("the base must not hold a '#'");
  if (settingsText.includes('\n')) {
    throw refuse('the settings must be one line (they hold a line break)');
  }
  const settingsBytes = encoder.encode(settingsText);
  if (settingsBytes.length > MAX_SETTINGS_BYTES) {
    throw tooLong('the settings are', MAX_SETTINGS_BYTES, 'bytes', settingsBytes.length);
  }
  if (LONE_SURROGATE.test(settingsText) || LONE_SURROGATE.test(sceneText)) {
    throw refuse('the text is not UTF-8');
  }
  const text = encoder.encode(`${LINK_HEADER}\n${settingsText}\n${sceneText}`);
  if (text.length > MAX_TEXT_BYTES) throw tooLong('the text is', MAX_TEXT_BYTES, 'bytes', text.length);
  const payload = base64urlEncode(deflateFixed(text));
  if (payload.length > MAX_PAYLOAD_CHARS) {
    throw tooLong('the payload is', MAX_PAYLOAD_CHARS, 'characters', payload.length);
  }
  return base + LINK_FRAGMENT + payload;
}

// Raw DEFLATE through the platform's DecompressionStream, refused once the output passes
// MAX_TEXT_BYTES: the stream is read chunk by chunk and cancelled there, so a bomb costs at most
// that much memory.
async function inflateCapped(deflated) {
  const stream = new DecompressionStream('deflate-raw');
  const writer = stream.writable.getWriter();
  // not awaited: the writes wait for the reads below (backpressure); their failure is the read's
  writer.write(deflated).catch(() => {});
  writer.close().catch(() => {});
  const reader = stream.readable.getReader();
  const chunks = [];
  let size = 0;
  for (;;) {
    let step;
    try {
      step = await reader.read();
    } catch {
      throw refuse('the payload is not raw DEFLATE data');
    }
    if (step.done) break;
    size += step.value.length;
    if (size > MAX_TEXT_BYTES) {
      reader.cancel().catch(() => {});
      throw refuse(`the scene inflates to more than ${MAX_TEXT_BYTES} bytes`);
    }
    chunks.push(step.value);
  }
  const out = new Uint8Array(size);
  let at = 0;
  for (const chunk of chunks) {
    out.set(chunk, at);
    at += chunk.length;
  }
  return out;
}

/**
 * The texts of a link (a whole URL, or its fragment "#scene=...", as location.hash gives it):
 * `{sceneText, settingsText}`, exactly as encoded and not yet validated (give them to the wasm
 * module's validateScene and readPlanOptions). Throws an Error "link: ..." naming what is wrong,
 * with the C++ core's messages.
 */
export async function decodeLink(linkOrFragment) {
  if (typeof linkOrFragment !== 'string') throw new TypeError('decodeLink: the link must be a string');
  // the fragment is what follows the first '#'
  const hash = linkOrFragment.indexOf('#');
  if (hash < 0 || !linkOrFragment.startsWith(LINK_FRAGMENT, hash)) {
    throw refuse("no '#scene=' fragment");
  }
  const payload = linkOrFragment.slice(hash + LINK_FRAGMENT.length);
  if (payload.length === 0) throw refuse('the payload is empty');
  const chars = characterCount(payload);
  if (chars > MAX_PAYLOAD_CHARS) throw tooLong('the payload is', MAX_PAYLOAD_CHARS, 'characters', chars);
  const bytes = await inflateCapped(base64urlDecode(payload));

  let text;
  try {
    // fatal: refuse what is not UTF-8; ignoreBOM: keep a leading BOM, so the header check sees it
    text = new TextDecoder('utf-8', { fatal: true, ignoreBOM: true }).decode(bytes);
  } catch {
    throw refuse('the text is not UTF-8');
  }
  const header = `${LINK_HEADER}\n`;
  if (!text.startsWith(header)) throw refuse(`the text does not start with '${LINK_HEADER}'`);
  const end = text.indexOf('\n', header.length);
  if (end < 0) throw refuse('the text has no line break after the settings');
  const settingsText = text.slice(header.length, end);
  const settingsSize = encoder.encode(settingsText).length;
  if (settingsSize > MAX_SETTINGS_BYTES) {
    throw tooLong('the settings are', MAX_SETTINGS_BYTES, 'bytes', settingsSize);
  }
  const sceneText = text.slice(end + 1);
  return { sceneText, settingsText };
}
