// Share links: framing, a deterministic raw DEFLATE encoder, base64url, and (natively) the
// decoder on zlib's inflate. web/link.js is the same encoder line for line; keep them together.

#include "dualarm/link.h"

#include "dualarm/scene_io.h"
#include "json_util.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <new>
#include <utility>

#if DUALARM_LINK_DECODER
#include <zlib.h>
#endif

namespace dualarm {
namespace {

[[noreturn]] void refuse(std::string message) {
  throw InputError({{"link", std::move(message)}});
}

// ---- LZ77 (docs/link-format.md) ----

constexpr std::size_t kWindow = 32768;  // bytes a match may reach back
constexpr std::size_t kMinMatch = 3;
constexpr std::size_t kMaxMatch = 258;
constexpr int kMaxCandidates = 64;  // chain entries tried at one position
constexpr int kHashShift = 17;      // keeps the top 15 bits of the 32-bit product
constexpr std::size_t kHashBuckets = std::size_t{1} << (32 - kHashShift);
constexpr std::int32_t kNone = -1;

std::uint32_t hash3(std::string_view b, std::size_t i) {
  const auto at = [&](std::size_t k) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(b[k]));
  };
  const std::uint32_t key = (at(i) << 16) | (at(i + 1) << 8) | at(i + 2);
  return (key * 2654435761u) >> kHashShift;
}

// ---- fixed Huffman codes (RFC 1951 3.2.5, 3.2.6) ----

constexpr std::array<std::uint16_t, 29> kLengthBase = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                                       15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                                       67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<std::uint8_t, 29> kLengthExtra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                                       2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::array<std::uint16_t, 30> kDistanceBase = {
    1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::array<std::uint8_t, 30> kDistanceExtra = {0, 0, 0,  0,  1,  1,  2,  2,  3,  3,
                                                         4, 4, 5,  5,  6,  6,  7,  7,  8,  8,
                                                         9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

// Bits packed from the least significant bit of each byte up.
class BitWriter {
 public:
  void bits(std::uint32_t value, int count) {
    buffer_ |= value << filled_;
    filled_ += count;
    while (filled_ >= 8) {
      out_.push_back(static_cast<char>(buffer_ & 0xFFu));
      buffer_ >>= 8;
      filled_ -= 8;
    }
  }
  // Huffman codes go most significant bit first.
  void code(std::uint32_t value, int count) {
    std::uint32_t reversed = 0;
    for (int k = 0; k < count; ++k) reversed |= ((value >> k) & 1u) << (count - 1 - k);
    bits(reversed, count);
  }
  std::string finish() {
    if (filled_ > 0) bits(0, 8 - filled_);  // pad the last byte with zeros
    return std::move(out_);
  }

 private:
  std::string out_;
  std::uint32_t buffer_ = 0;
  int filled_ = 0;
};

// A literal (0..255), the end of block (256) or a length code (257..285).
void write_symbol(BitWriter& w, std::uint32_t symbol) {
  if (symbol <= 143) {
    w.code(0x30 + symbol, 8);
  } else if (symbol <= 255) {
    w.code(0x190 + (symbol - 144), 9);
  } else if (symbol <= 279) {
    w.code(symbol - 256, 7);
  } else {
    w.code(0xC0 + (symbol - 280), 8);
  }
}

void write_match(BitWriter& w, std::uint32_t length, std::uint32_t distance) {
  std::size_t l = kLengthBase.size() - 1;
  while (kLengthBase[l] > length) --l;
  write_symbol(w, 257 + static_cast<std::uint32_t>(l));
  w.bits(length - kLengthBase[l], kLengthExtra[l]);
  std::size_t d = kDistanceBase.size() - 1;
  while (kDistanceBase[d] > distance) --d;
  w.code(static_cast<std::uint32_t>(d), 5);
  w.bits(distance - kDistanceBase[d], kDistanceExtra[d]);
}

// ---- base64url ----

constexpr std::string_view kAlphabet =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

int sextet(unsigned char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '-') return 62;
  if (c == '_') return 63;
  return -1;
}

// The code point of the valid UTF-8 sequence of `n` bytes at s[i].
std::uint32_t code_point(std::string_view s, std::size_t i, std::size_t n) {
  const auto byte = [&](std::size_t k) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(s[k]));
  };
  if (n == 1) return byte(i);
  std::uint32_t cp = byte(i) & (0x7Fu >> n);
  for (std::size_t k = 1; k < n; ++k) cp = (cp << 6) | (byte(i + k) & 0x3Fu);
  return cp;
}

// "'%'" for printable ASCII, "U+00E9" for the rest, as web/link.js writes them.
std::string character_text(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  char text[48];
  if (c > 0x20 && c < 0x7F) {
    std::snprintf(text, sizeof text, "'%c'", static_cast<char>(c));
  } else if (const std::size_t n = json_util::utf8_sequence_length(s, i); n > 0) {
    std::snprintf(text, sizeof text, "U+%04X", static_cast<unsigned>(code_point(s, i, n)));
  } else {
    std::snprintf(text, sizeof text, "the byte 0x%02X, not UTF-8", static_cast<unsigned>(c));
  }
  return text;
}

bool is_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = json_util::utf8_sequence_length(s, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string too_long(std::string_view what, std::size_t limit, std::string_view unit,
                     std::size_t got) {
  std::string text(what);
  text += " longer than ";
  text += std::to_string(limit);
  text += ' ';
  text += unit;
  text += " (got ";
  text += std::to_string(got);
  text += ")";
  return text;
}

#if DUALARM_LINK_DECODER

// Characters as a person (and JavaScript's code points) count them: bytes that begin one.
std::size_t character_count(std::string_view s) {
  return static_cast<std::size_t>(std::count_if(
      s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0u) != 0x80u; }));
}

// Raw DEFLATE (windowBits -15), refused once the output passes kMaxLinkTextBytes: a bomb costs at
// most that much memory and the time to produce it.
std::string inflate_capped(std::string_view deflated) {
  struct Stream {
    z_stream z{};
    bool open = false;
    ~Stream() {
      if (open) inflateEnd(&z);
    }
  } stream;
  z_stream& z = stream.z;
  const int init = inflateInit2(&z, -15);
  if (init == Z_MEM_ERROR) throw std::bad_alloc();
  if (init != Z_OK) refuse("cannot start inflating (zlib error " + std::to_string(init) + ")");
  stream.open = true;
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(deflated.data()));
  z.avail_in = static_cast<uInt>(deflated.size());  // at most 49152 bytes: see the payload limit

  std::string out;
  std::array<char, 16384> chunk{};
  for (;;) {
    const std::size_t room = kMaxLinkTextBytes + 1 - out.size();
    if (room == 0) break;  // one byte past the limit is enough to refuse
    z.next_out = reinterpret_cast<Bytef*>(chunk.data());
    z.avail_out = static_cast<uInt>(std::min(room, chunk.size()));
    const int status = inflate(&z, Z_NO_FLUSH);
    out.append(chunk.data(), std::min(room, chunk.size()) - z.avail_out);
    if (status == Z_MEM_ERROR) throw std::bad_alloc();
    if (status == Z_STREAM_END) {
      // bytes after the end of the stream are not from an encoder; refuse them as Chromium does
      if (z.avail_in != 0) refuse("the payload is not raw DEFLATE data");
      break;
    }
    if (status != Z_OK) refuse("the payload is not raw DEFLATE data");
  }
  if (out.size() > kMaxLinkTextBytes) {
    refuse("the scene inflates to more than " + std::to_string(kMaxLinkTextBytes) + " bytes");
  }
  return out;
}

#endif

}  // namespace

std::vector<LzToken> lz77_tokens(std::string_view b) {
  const std::size_t n = b.size();
  std::vector<std::int32_t> head(kHashBuckets, kNone);
  std::vector<std::int32_t> prev(kWindow, kNone);
  const auto insert = [&](std::size_t pos) {
    const std::uint32_t h = hash3(b, pos);
    prev[pos & (kWindow - 1)] = head[h];
    head[h] = static_cast<std::int32_t>(pos);
  };

  std::vector<LzToken> tokens;
  std::size_t i = 0;
  while (i < n) {
    std::size_t best_length = 0;
    std::size_t best_distance = 0;
    if (i + kMinMatch <= n) {
      // the chain of positions with this hash, nearest first
      const std::size_t longest = std::min(kMaxMatch, n - i);
      std::int32_t candidate = head[hash3(b, i)];
      for (int tried = 0; candidate != kNone && tried < kMaxCandidates; ++tried) {
        const auto c = static_cast<std::size_t>(candidate);
        if (i - c > kWindow) break;
        std::size_t length = 0;
        while (length < longest && b[c + length] == b[i + length]) ++length;
        // strictly longer: ties go to the nearest, found first
        if (length > best_length) {
          best_length = length;
          best_distance = i - c;
          if (length == longest) break;  // nothing further can be longer
        }
        candidate = prev[c & (kWindow - 1)];
      }
    }
    if (best_length >= kMinMatch) {
      tokens.push_back(
          {static_cast<std::uint16_t>(best_length), static_cast<std::uint16_t>(best_distance), 0});
    } else {
      best_length = 1;
      tokens.push_back({0, 0, static_cast<std::uint8_t>(b[i])});
    }
    // every position consumed joins the chains, in order
    for (std::size_t k = 0; k < best_length; ++k, ++i) {
      if (i + kMinMatch <= n) insert(i);
    }
  }
  return tokens;
}

std::string deflate_fixed(std::string_view bytes) {
  BitWriter w;
  w.bits(1, 1);  // BFINAL: the only block
  w.bits(1, 2);  // BTYPE 01: fixed Huffman codes
  for (const LzToken& t : lz77_tokens(bytes)) {
    if (t.length == 0) {
      write_symbol(w, t.literal);
    } else {
      write_match(w, t.length, t.distance);
    }
  }
  write_symbol(w, 256);  // end of block
  return w.finish();
}

std::string base64url_encode(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() * 4 + 2) / 3);
  const auto byte = [&](std::size_t k) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k]));
  };
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = (byte(i) << 16) | (byte(i + 1) << 8) | byte(i + 2);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63u];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest == 1) {
    const std::uint32_t v = byte(i) << 16;
    out += kAlphabet[(v >> 18) & 63u];
    out += kAlphabet[(v >> 12) & 63u];
  } else if (rest == 2) {
    const std::uint32_t v = (byte(i) << 16) | (byte(i + 1) << 8);
    out += kAlphabet[(v >> 18) & 63u];
    out += kAlphabet[(v >> 12) & 63u];
    out += kAlphabet[(v >> 6) & 63u];
  }
  return out;
}

std::string base64url_decode(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    // the characters before the first bad one are ASCII, so its byte index counts characters
    if (sextet(static_cast<unsigned char>(text[i])) < 0) {
      refuse("the payload is not base64url (character " + std::to_string(i + 1) + " is " +
             character_text(text, i) + ")");
    }
  }
  if (text.size() % 4 == 1) {
    refuse("the payload is not base64url (its length, " + std::to_string(text.size()) +
           " characters, cannot be whole bytes)");
  }
  std::string out;
  out.reserve(text.size() * 3 / 4);
  std::uint32_t buffer = 0;
  int filled = 0;
  for (const char c : text) {
    buffer = (buffer << 6) | static_cast<std::uint32_t>(sextet(static_cast<unsigned char>(c)));
    filled += 6;
    if (filled >= 8) {
      filled -= 8;
      out += static_cast<char>((buffer >> filled) & 0xFFu);
    }
  }
  return out;
}

std::string encode_link(std::string_view scene_text, std::string_view settings_text,
                        std::string_view base) {
  if (base.find('#') != std::string_view::npos) refuse("the base must not hold a '#'");
  if (settings_text.find('\n') != std::string_view::npos) {
    refuse("the settings must be one line (they hold a line break)");
  }
  if (settings_text.size() > kMaxLinkSettingsBytes) {
    refuse(too_long("the settings are", kMaxLinkSettingsBytes, "bytes", settings_text.size()));
  }
  if (!is_utf8(settings_text) || !is_utf8(scene_text)) refuse("the text is not UTF-8");
  std::string text(kLinkHeader);
  text += '\n';
  text += settings_text;
  text += '\n';
  text += scene_text;
  if (text.size() > kMaxLinkTextBytes) {
    refuse(too_long("the text is", kMaxLinkTextBytes, "bytes", text.size()));
  }
  const std::string payload = base64url_encode(deflate_fixed(text));
  if (payload.size() > kMaxLinkPayloadChars) {
    refuse(too_long("the payload is", kMaxLinkPayloadChars, "characters", payload.size()));
  }
  std::string link(base);
  link += kLinkFragment;
  link += payload;
  return link;
}

#if DUALARM_LINK_DECODER

LinkTexts decode_link(std::string_view link) {
  // the fragment is what follows the first '#'
  const std::size_t hash = link.find('#');
  if (hash == std::string_view::npos || link.substr(hash, kLinkFragment.size()) != kLinkFragment) {
    refuse("no '#scene=' fragment");
  }
  const std::string_view payload = link.substr(hash + kLinkFragment.size());
  if (payload.empty()) refuse("the payload is empty");
  if (const std::size_t chars = character_count(payload); chars > kMaxLinkPayloadChars) {
    refuse(too_long("the payload is", kMaxLinkPayloadChars, "characters", chars));
  }
  const std::string text = inflate_capped(base64url_decode(payload));
  if (!is_utf8(text)) refuse("the text is not UTF-8");

  const std::string_view view(text);
  std::string header(kLinkHeader);
  header += '\n';
  if (view.substr(0, header.size()) != header) {
    refuse("the text does not start with '" + std::string(kLinkHeader) + "'");
  }
  const std::size_t end = view.find('\n', header.size());
  if (end == std::string_view::npos) refuse("the text has no line break after the settings");
  const std::string_view settings = view.substr(header.size(), end - header.size());
  if (settings.size() > kMaxLinkSettingsBytes) {
    refuse(too_long("the settings are", kMaxLinkSettingsBytes, "bytes", settings.size()));
  }
  return {std::string(view.substr(end + 1)), std::string(settings)};
}

#endif

}  // namespace dualarm
